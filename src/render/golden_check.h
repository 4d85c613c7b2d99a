// SPDX-License-Identifier: MIT
//
// `illum render --check GOLDEN_DIR [--update]`: each frame against the golden of the same
// name, with `illum compare`'s figures and thresholds (image/compare.h).
#pragma once

#include "image/compare.h"
#include "render/golden_manifest.h"
#include "render/render_job.h"

#include <filesystem>
#include <functional>
#include <string>

namespace illum {

// The golden of a frame, relative to GOLDEN_DIR: <model>.png for a one-frame render (so a set
// of stills reads phong.png, blinn.png, ...), <model>-<frame>.png with --frames N > 1; under
// <scene stem>/ when the frames are (a batch).
std::filesystem::path goldenName(const std::filesystem::path& sceneFolder, ShadingModel model,
                                 int frame, int frameCount);

// The name of the JSON report written into the output folder when a frame fails.
inline constexpr const char* kCheckReportName = "check-report.json";

class GoldenChecker {
 public:
  // Reads GOLDEN_DIR's manifest (bad input when it is malformed). allStems are the stems of
  // every scene of the run before sharding; with per-scene folders, a golden folder of no such
  // scene is stale.
  static Expected<GoldenChecker> open(const RenderJob& job, PhaseTimings& timings,
                                      const std::function<void(const std::string&)>& log,
                                      std::vector<std::string> allStems, bool perSceneFolders);

  // The GL renderer and version the frames come from: recorded by --update, compared with the
  // manifest's by --check (a warning when they differ). Call once the context is current.
  void noteRenderer();

  // Compares (or, with --update, rewrites) the golden of one frame. sceneFolder is the
  // frame's folder relative to the output folder ("" or the scene's stem). An Error is bad
  // input: the golden is missing, unreadable or of another size. A frame over a threshold is
  // no Error: it is counted, and its diff images are written beside it.
  // Such an Error is also kept as an errored frame of the reports.
  Status check(const RenderedFrame& frame, const std::filesystem::path& sceneFolder);
  // A scene that could not be rendered: an errored test case named `name` in the reports.
  void recordError(const std::string& name, const Error& error);

  std::size_t failedFrames() const;

  // Writes the JSON report into the output folder when a frame failed or errored, and the
  // JUnit file whenever one was asked for (a CI system wants it from passing runs too), each
  // folder created as needed; with --update, the manifest.
  Status finish();

 private:
  GoldenChecker(const RenderJob& job, PhaseTimings& timings,
                const std::function<void(const std::string&)>& log);
  // The defaults, under the manifest's thresholds, under its scene's, under those given (or
  // those given alone, with --thresholds-only).
  CompareThresholds thresholdsFor(const std::filesystem::path& sceneFolder) const;
  void findStaleGoldens();

  Status compareWithGolden(const RenderedFrame& frame, const std::filesystem::path& sceneFolder,
                           const std::string& name);

  const RenderJob& job_;
  PhaseTimings& timings_;
  std::function<void(const std::string&)> log_;
  CompareOptions options_;
  CompareOutcome outcome_;
  std::size_t updated_ = 0;
  std::optional<GoldenManifest> manifest_;  // as read from GOLDEN_DIR
  std::string renderer_, glVersion_;
  std::vector<std::string> allStems_;
  bool perSceneFolders_ = false;
};

}  // namespace illum
