// SPDX-License-Identifier: MIT
//
// GOLDEN_DIR/illum-goldens.json: what made a golden set (illum's version, the GL renderer, the
// frame size and encoding) and the thresholds it is checked with, for every scene and per
// scene. `--update` writes it; `--check` reads it, warns when another renderer checks the
// goldens and applies its thresholds beneath the ones given on the command line.
#pragma once

#include "core/error.h"
#include "image/compare.h"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace illum {

inline constexpr const char* kGoldenManifestName = "illum-goldens.json";

struct GoldenManifest {
  std::string illumVersion;
  std::string renderer;   // GL_RENDERER
  std::string glVersion;  // GL_VERSION
  int width = 0;
  int height = 0;
  bool srgb = false;
  int frames = 1;
  CompareThresholds thresholds;                     // every scene's, over the defaults
  std::map<std::string, CompareThresholds> scenes;  // by scene stem, over `thresholds`
};

// Nothing when the folder has no manifest; bad input naming the field when it is malformed.
Expected<std::optional<GoldenManifest>> readGoldenManifest(const std::filesystem::path& goldenDir);

// The same from the file's bytes; `name` is the subject of any Error. (The fuzzer's entry.)
Expected<GoldenManifest> parseGoldenManifest(std::string_view bytes, const std::string& name);

std::string goldenManifestJson(const GoldenManifest& manifest);

}  // namespace illum
