// SPDX-License-Identifier: MIT
//
// `illum render`: frames of a scene, each program, an orbit of the camera, written as PNG.
#pragma once

#include "core/error.h"
#include "headless/headless.h"
#include "lighting/shading_model.h"
#include "scene/scene.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace illum {

// The largest frame side `illum render` accepts; the GL's own limit may be lower.
inline constexpr int kMaxFrameSide = 16384;
inline constexpr int kMaxFrames = 100000;

struct RenderJob {
  std::optional<std::filesystem::path> scene;  // none: the embedded default scene
  std::vector<ShadingModel> models{kAllShadingModels.begin(), kAllShadingModels.end()};
  int width = 1280;
  int height = 720;
  int frames = 1;
  std::filesystem::path out = "out";
  Backend backend = Backend::Auto;
  bool srgb = false;
  std::optional<std::filesystem::path> shaderDir;  // none: the shaders built into the binary
  // --max-error: pick the cheapest program (and tessellation, for the built-in scene) whose
  // RMSE stays within 255 maxError levels and highlight loss within maxError.
  std::optional<double> maxError;
  // --video FILE.mp4: the frames go into one H.264 MP4 (through ffmpeg) instead of PNGs.
  std::optional<std::filesystem::path> video;
};

// DIR/<model>-<frame, 4 digits>.png
std::filesystem::path framePath(const std::filesystem::path& folder, ShadingModel model, int frame);

// Renders every frame of the job with the current context into folder job.out (created if
// missing). Each file is written whole or not at all. `log` receives progress lines.
// stopRequested is polled between frames: when it says so, the job ends with an
// Interrupted error, every frame written so far complete.
Status runRenderJob(
    const RenderJob& job, const Scene& scene, const std::function<void(const std::string&)>& log,
    const std::function<bool()>& stopRequested = [] { return false; });

}  // namespace illum
