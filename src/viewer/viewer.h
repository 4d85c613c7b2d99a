// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"
#include "core/output_plan.h"
#include "viewer/actions.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace illum {

struct Scene;

struct ViewerOptions {
  int width = 1280;  // window size in screen units
  int height = 720;
  bool builtInScene = false;  // offers the tessellation slider
  bool showPanel = true;
  float uiScale = 1.0f;  // --ui-scale: the presentation scale, times the automatic one
  // Watched for changes (and read on Ctrl+R) to rebuild the programs.
  std::optional<std::filesystem::path> shaderDir;
  // Written after exitAfterFrames frames, then the viewer exits (the whole window, panel too).
  std::optional<std::filesystem::path> screenshot;
  int exitAfterFrames = 0;  // 0: run until the window closes
  // Scripted input (--actions), parsed before the window opens (actions.h), run from the
  // first frame. Keys go through the same handler as the keyboard.
  std::vector<Action> actions;
  // What the viewer reads (viewer_reads.h): no screenshot, save or recording may be written
  // over it.
  OutputPlan inputs;
  // Where "auto" keeps its measurements: none when a file of it is one the viewer reads.
  std::optional<std::filesystem::path> calibrationCache;
};

// Opens the viewer window on the scene and returns when it is closed. Without a display it
// fails at once with a NoBackend error that points to `illum render`.
Status runViewer(Scene scene, const ViewerOptions& options);

}  // namespace illum
