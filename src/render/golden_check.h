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
#include <optional>
#include <set>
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
  // What the run is, for the manifest's checks: the stems of every scene before sharding, and
  // whether goldens are per scene. Stale goldens are looked for only when the run names whole
  // folders (a run of some files of a set says nothing of the others), by shard 1 alone.
  struct Run {
    std::vector<std::string> allStems;
    bool perSceneFolders = false;
    bool wholeFolders = false;
  };

  // Reads GOLDEN_DIR's manifest. A malformed one is bad input: manifestError() says so, and the
  // checker still writes the reports, with it as their one error.
  static GoldenChecker open(const RenderJob& job, PhaseTimings& timings,
                            const std::function<void(const std::string&)>& log, Run run);
  const std::optional<Error>& manifestError() const { return manifestError_; }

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

  // How many goldens a whole --update of this run writes: the manifest is rewritten only
  // after all of them were.
  void expectFrames(std::size_t frames) { expectedFrames_ = frames; }

  // Writes the JSON report into the output folder when a frame failed or errored (or when
  // --report asked for it), and the JUnit file whenever one was asked for (a CI system wants it
  // from passing runs too), each folder created as needed; with --update, the manifest, last,
  // and only when the manifest read well and every golden of the run was written.
  Status finish();

 private:
  GoldenChecker(const RenderJob& job, PhaseTimings& timings,
                const std::function<void(const std::string&)>& log);
  // The defaults, under the manifest's thresholds, under its scene's, under those given (or
  // those given alone, with --thresholds-only).
  CompareThresholds thresholdsFor(const std::filesystem::path& sceneFolder) const;
  // The manifest's key for a scene's own thresholds: its folder, or, for a run of one scene
  // file, that scene's stem (one resolution, named alone or in a folder batch).
  std::string sceneKey(const std::filesystem::path& sceneFolder) const;
  void findStaleGoldens();
  // A warning on stderr that the JSON report repeats.
  void warn(const std::string& text);
  Status finishUpdate();
  // Writes (or, when it is the same, keeps) one golden and says what changed.
  Status updateGolden(const RenderedFrame& frame, const std::filesystem::path& golden);
  // " (torus by the manifest's: max 20, mean 0.5)" for the scenes checked under their own.
  std::string ownThresholds() const;

  Status compareWithGolden(const RenderedFrame& frame, const std::filesystem::path& sceneFolder,
                           const std::string& name);

  const RenderJob& job_;
  PhaseTimings& timings_;
  std::function<void(const std::string&)> log_;
  CompareOptions options_;
  CompareOutcome outcome_;
  std::size_t updated_ = 0;
  // What --update found: goldens new, changed (each said with its figure) and the same.
  std::size_t added_ = 0, changed_ = 0, unchanged_ = 0;
  std::size_t expectedFrames_ = 0;          // what a whole --update writes (0: unknown)
  std::optional<GoldenManifest> manifest_;  // as read from GOLDEN_DIR
  std::string renderer_, glVersion_;
  Run run_;
  std::optional<Error> manifestError_;
  std::set<std::string> scenesWithOwnThresholds_;  // checked under a manifest scene entry
};

}  // namespace illum
