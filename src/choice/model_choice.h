// SPDX-License-Identifier: MIT
//
// "Model no more than a scene needs": the cheapest program (and, where illum can rebuild the
// meshes, tessellation) whose error stays within a bound, from measurements on this machine.
#pragma once

#include "core/error.h"
#include "lighting/shading_model.h"
#include "scene/scene.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace illum::choice {

// One program at one tessellation, measured on the benchmark sphere.
struct Candidate {
  ShadingModel model = ShadingModel::Phong;
  int segments = 0;
  double cost = 0.0;           // frame time over the unlit floor's, in alternating frames
  double rmseLevels = 0.0;     // against the exact sphere, 8-bit levels
  double highlightKept = 0.0;  // share of the true specular peak
};

// Measures every choosable program (ProgramInfo::choosable) at 12 to 192 segments for this light
// count, shininess and frame size, or reads the same measurements from cacheFile when it has them
// (the key includes the GL renderer, so another machine or driver measures afresh). Needs a current
// context.
Expected<std::vector<Candidate>> calibrate(int lights, double shininess, int width, int height,
                                           const std::optional<std::filesystem::path>& cacheFile,
                                           const std::function<void(const std::string&)>& log);

struct Choice {
  std::optional<Candidate> picked;  // none when nothing meets the bound
  std::string explanation;          // what was picked and why, one line
};

// The cheapest candidate with rmse <= 255 maxError and highlight loss <= maxError, among
// those at `segments` when the scene's tessellation is fixed (nullopt: any tessellation).
Choice choose(const std::vector<Candidate>& candidates, double maxError,
              std::optional<int> segments);

// The --max-error pick for a scene: calibrated for its light count, its sharpest material and
// the frame size; tessellation is free for the built-in scene (rebuilt by the caller) and,
// for a file, read off its densest mesh. Logs what it picked and why; when nothing meets the
// bound it says so and returns the most accurate candidate.
Expected<Candidate> pickForScene(const Scene& scene, bool builtInScene, double maxError, int width,
                                 int height, const std::optional<std::filesystem::path>& cacheFile,
                                 const std::function<void(const std::string&)>& log);

// $XDG_CACHE_HOME/illum/calibration.csv, or ~/.cache/illum/calibration.csv; none without a home.
std::optional<std::filesystem::path> defaultCalibrationCache();

}  // namespace illum::choice
