// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"
#include "scene/scene.h"

#include <filesystem>
#include <optional>
#include <string>

namespace illum {

struct ViewerOptions {
  int width = 1280;  // window size in screen units
  int height = 720;
  bool builtInScene = false;  // offers the tessellation slider
  bool showPanel = true;
  // Watched for changes (and read on Ctrl+R) to rebuild the programs.
  std::optional<std::filesystem::path> shaderDir;
  // Written after exitAfterFrames frames, then the viewer exits (the whole window, panel too).
  std::optional<std::filesystem::path> screenshot;
  int exitAfterFrames = 0;  // 0: run until the window closes
  // Scripted input, ';'-separated, run from the first frame: "key 2", "wait 3",
  // "set k_specular 0.8", "add-light", "panel off", "reload [DIR]", "save FILE",
  // "screenshot FILE", "orbit-lights", "report" (RSS and GL object count to stderr),
  // "quit". Keys go through the same handler as the keyboard.
  std::string actions;
};

// Opens the viewer window on the scene and returns when it is closed. Without a display it
// fails at once with a NoBackend error that points to `illum render`.
Status runViewer(Scene scene, const ViewerOptions& options);

}  // namespace illum
