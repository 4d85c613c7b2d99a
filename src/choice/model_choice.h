// SPDX-License-Identifier: MIT
//
// "Model no more than a scene needs": the cheapest program (and, for the built-in scene,
// tessellation) whose frame stays within a bound of what each material means, measured on the
// scene itself: its meshes, materials, lights, camera and frame size (README, "Model no more than
// a scene needs"; the reference of each material: docs/model.md, section 7).
#pragma once

#include "choice/cost_model.h"
#include "core/error.h"
#include "core/output_plan.h"
#include "lighting/shading_model.h"
#include "render/shader_library.h"
#include "scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace illum::choice {

// What a candidate's frame loses against the reference frame, over the interior pixels (those
// whose 3x3 neighbourhood sees one draw in both frames: edges depend on coverage, not shading).
struct Loss {
  double rmseLevels = 0.0;  // 8-bit levels of the frame as written: sRGB or linear
  double maxLevels = 0.0;
  double relative = 0.0;  // unclamped linear values: |frame - reference| / |reference|, L2
  std::size_t pixels = 0;
  std::optional<double> flipMean;  // LDR-FLIP of the sRGB frames, when asked for
};

struct Candidate {
  ShadingModel model = ShadingModel::Phong;
  double tessellation = 1.0;  // the built-in scene's sphere multiplier; 1 for a file
  Work work;
  Loss loss;
  double cost = 0.0;  // predicted ms per frame
};

struct Measurement {
  std::vector<Candidate> candidates;
  std::string measuredAt;  // UTC, when the losses were measured (maybe on an earlier run)
  bool fromCache = false;
};

// The scenes to measure: `sceneAt(t)` for each tessellation t (the last is the finest, whose
// per-pixel frames are the reference); a file is {1}.
struct SceneUnderTest {
  std::function<Scene(double)> sceneAt;
  std::vector<double> tessellations;
  std::vector<ShaderFile> shaders = embeddedShaderFiles();  // --shader-dir's, when given
};
// The built-in scene's spheres at 1, 2, 4 and 8 times their segments, its materials and lights
// as `scene` has them (the viewer's sliders may have changed them); a file's scene as it is.
SceneUnderTest sceneUnderTest(const Scene& scene, bool builtInScene);

struct MeasureOptions {
  std::vector<ShadingModel> programs;  // empty: the choosable ones (and then cached)
  bool flip = false;                   // LDR-FLIP too, which costs more than the rest
};
// Renders every program asked for (at each tessellation, for the built-in scene) and the per-pixel
// reference of each material, and measures each candidate's loss. Needs a current context.
Expected<Measurement> measure(const SceneUnderTest& scene, int width, int height, bool srgb,
                              const std::optional<std::filesystem::path>& cacheFile,
                              const MeasureOptions& options = {});

struct Choice {
  std::optional<Candidate> picked;  // none when nothing meets the bound
  std::string explanation;          // what was picked and why, one line
};

// The candidate of least cost whose RMSE is within 255 maxError levels and whose unclamped error
// is within maxError. Costs within `tie` (relative) of the least are a tie: a difference the cost
// model cannot resolve. A tie goes to the smaller unclamped error.
Choice choose(const std::vector<Candidate>& candidates, double maxError, double tie = 0.05);

// A hash of every value of the scene a frame depends on: meshes with their colours and texture
// coordinates, materials, textures and their samplers, lights with their type, falloff, range
// and cones, camera, ambient and background. The loss cache's key, so no edit reuses old losses.
std::uint64_t sceneFingerprint(const Scene& scene);

// The --max-error (and the viewer's "auto") pick for a scene; the built-in scene's tessellation is
// free (1, 2, 4 or 8 times its spheres). Logs each candidate, the pick and why; when nothing
// meets the bound it says so and returns the candidate of least unclamped error.
Expected<Candidate> pickForScene(const Scene& scene, bool builtInScene, double maxError, int width,
                                 int height, bool srgb,
                                 const std::optional<std::filesystem::path>& cacheFile,
                                 const std::function<void(const std::string&)>& log,
                                 const std::vector<ShaderFile>& shaders = embeddedShaderFiles());

// The per-pixel program whose lobe is `lobe`: a material's reference.
ShadingModel referenceProgram(lighting::Lobe lobe);

// $XDG_CACHE_HOME/illum/choice.csv, or ~/.cache/illum/choice.csv; none without a home. The cost
// model is kept beside it, in cost-model.csv.
std::optional<std::filesystem::path> defaultCalibrationCache();

// The default cache, unless one of its files is a file the command reads (a scene's buffer
// named choice.csv in the cache folder): then none, with a warning, so that the cache is never
// written over an input.
std::optional<std::filesystem::path> usableCalibrationCache(
    const OutputPlan& reads, const std::function<void(const std::string&)>& warn);

}  // namespace illum::choice
