// SPDX-License-Identifier: MIT
//
// Small helpers the CLI tests share: a tiny render, and a bounded run of illum.
#pragma once

#include "test_support.h"

#include <filesystem>
#include <string>
#include <vector>

namespace illum::test {

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// `illum render` of Phong at 32x24, then the extra arguments.
inline std::vector<std::string> tinyRender(std::vector<std::string> extra) {
  std::vector<std::string> arguments = {"render", "--size", "32x24", "--model", "phong"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return arguments;
}

// Bounded: a hang is a failure (exit 137), not a stuck suite.
inline ProcessResult runBounded(const std::vector<std::string>& arguments,
                                const std::string& env = "") {
  return runIllum(arguments, env + (env.empty() ? "" : " ") + "timeout -s KILL 60");
}

// Makes Phong's 64x48 golden in `goldens` Gouraud's frame instead: a drift every check sees.
// Returns false when Gouraud's frame could not be rendered (into `scratch`/gouraud).
inline bool driftPhongsGolden(const std::filesystem::path& goldens,
                              const std::filesystem::path& scratch) {
  const std::filesystem::path gouraud = scratch / "gouraud";
  if (runIllum({"render", "--size", "64x48", "--model", "gouraud", "--out", gouraud.string()})
          .exitCode != 0)
    return false;
  std::filesystem::copy_file(gouraud / "gouraud-0000.png", goldens / "phong.png",
                             std::filesystem::copy_options::overwrite_existing);
  return true;
}

}  // namespace illum::test
