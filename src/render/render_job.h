// SPDX-License-Identifier: MIT
//
// `illum render`: frames of a scene, each program, an orbit of the camera, written as PNG or
// EXR. One SceneRenderer serves every scene of a batch (render_batch.h).
#pragma once

#include "core/error.h"
#include "gl/render_target.h"
#include "headless/headless.h"
#include "image/compare.h"
#include "lighting/shading_model.h"
#include "render/phase_timings.h"
#include "render/renderer.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace illum {

struct Scene;

// The largest frame side `illum render` accepts; the GL's own limit may be lower.
inline constexpr int kMaxFrameSide = 16384;
inline constexpr int kMaxFrames = 100000;

enum class FrameFormat {
  Png,    // 8-bit, linear (gAMA 1.0) or, with --srgb, sRGB
  Png16,  // 16-bit from the RGBA32F target: clamped once, no 8-bit rounding
  Exr,    // 32-bit float from the RGBA32F target, linear and unclamped
};

// --shard I/N: scene k (0-based) of the sorted list belongs to shard k mod N + 1.
struct Shard {
  int index = 1;  // 1..count, as a CI matrix lists it
  int count = 1;
};

// --check GOLDEN_DIR [--update]: see golden_check.h.
struct GoldenCheck {
  std::filesystem::path goldenDir;
  bool update = false;
  bool onlyMissing = false;      // --update-missing: write only the goldens that do not exist
  CompareThresholds thresholds;  // as given; thresholdsInEffect() adds the defaults
  bool thresholdsOnly = false;   // --thresholds-only: the given ones alone
  std::optional<double> pixelsPerDegree;  // --ppd: FLIP's viewing condition
  std::optional<std::filesystem::path> junit;
  // --report FILE: the JSON report, written on every run (default OUT/check-report.json).
  std::optional<std::filesystem::path> report;
};

struct RenderJob {
  // Scene files and folders (each folder: its .gltf and .glb files, not recursive); none:
  // the embedded default scene.
  std::vector<std::filesystem::path> scenes;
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
  FrameFormat format = FrameFormat::Png;
  std::optional<Shard> shard;
  std::optional<GoldenCheck> check;
  bool timings = false;  // --timings: a line per phase on stderr
  // --video FILE.mp4: the frames go into one H.264 MP4 (through ffmpeg) instead of PNGs.
  std::optional<std::filesystem::path> video;
  int fps = 30;  // --fps: the video's frame rate, so that --frames / --fps is its length
  std::optional<double> seconds;  // --seconds: the video's length; frames = seconds times fps
};

// DIR/<model>-<frame, 4 digits>.png (or .exr)
std::filesystem::path framePath(const std::filesystem::path& folder, ShadingModel model, int frame,
                                FrameFormat format = FrameFormat::Png);

// One frame as it was written; `image` is the 8-bit frame for --check (Png format only).
struct RenderedFrame {
  ShadingModel model;
  int frame = 0;
  std::filesystem::path path;
  Image image;
};

// What one process keeps across the scenes of a batch: the shaders, the render target and a
// Renderer whose programs, compiled per light count, are valid for any scene. Each scene is
// uploaded afresh and every draw sets all the state and uniforms it uses, so nothing of one
// scene reaches the next.
class SceneRenderer {
 public:
  // Needs a current context. Checks the frame fits in memory before the driver is asked.
  // `shaders`: embeddedShaderFiles() or those of --shader-dir, read before the context.
  static Expected<SceneRenderer> create(const RenderJob& job, PhaseTimings& timings,
                                        std::vector<ShaderFile> shaders);

  // Renders every model and frame of the job into folder (created only once the scene's
  // programs have compiled). onFrame sees each frame once written; an Error from it stops
  // the scene. stopRequested is polled between frames: when it says so, the scene ends with
  // an Interrupted error, every frame written so far complete.
  Status render(const Scene& scene, const std::vector<ShadingModel>& models,
                const std::filesystem::path& folder,
                const std::function<void(const std::string&)>& log,
                const std::function<bool()>& stopRequested,
                const std::function<Status(const RenderedFrame&)>& onFrame = nullptr);

 private:
  SceneRenderer(const RenderJob& job, PhaseTimings& timings, gl::RenderTarget target,
                std::vector<ShaderFile> shaders);
  Expected<std::vector<std::uint8_t>> readAndEncode(Image& image);

  const RenderJob* job_;
  PhaseTimings* timings_;
  gl::RenderTarget target_;
  Renderer renderer_;
};

}  // namespace illum
