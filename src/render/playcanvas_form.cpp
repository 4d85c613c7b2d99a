// SPDX-License-Identifier: MIT
#include "render/playcanvas_form.h"

#include "render/shader_library.h"

#include <sstream>
#include <vector>

namespace illum {
namespace {

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

std::string inPlayCanvasForm(const std::string& source) {
  std::vector<std::string> lines;
  std::istringstream in(source);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    // The checks for a define with no value: `#elif (0 - X - 1) == 1` and the two lines that
    // make X 1, or `#if (0 - X - 1) == 1` and its #error, whose #elif then opens the block.
    if (startsWith(line, "#elif (0 - ")) {
      i += 2;  // #undef X, #define X 1
      continue;
    }
    if (startsWith(line, "#if (0 - ")) {
      ++i;  // its #error
      if (i + 1 < lines.size() && startsWith(lines[i + 1], "#elif "))
        lines[i + 1] = "#if " + lines[i + 1].substr(6);
      continue;
    }
    std::string replaced = line;
    for (const char* name : kProgramSwitches) {
      const std::string theSwitch = name;
      // An off switch is left undefined: defined at all, PlayCanvas takes it as on.
      if (line == "#ifndef " + theSwitch && i + 1 < lines.size() &&
          startsWith(lines[i + 1], "#define " + theSwitch + " 0")) {
        while (i < lines.size() && lines[i] != "#endif") ++i;
        replaced = "// " + theSwitch + ": off unless defined";
      } else if (line == "#if " + theSwitch) {
        replaced = "#ifdef " + theSwitch;
      } else if (line == "#elif " + theSwitch) {
        replaced = "#elif defined(" + theSwitch + ")";
      }
    }
    out += replaced + "\n";
  }
  return out;
}

}  // namespace illum
