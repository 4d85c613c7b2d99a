// SPDX-License-Identifier: MIT
//
// `illum bench`: cost and error of every program over tessellation, light count and
// resolution, against an analytic sphere, written as CSV for the charts in docs/.
#pragma once

#include "core/error.h"
#include "headless/headless.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace illum {

struct BenchJob {
  bool quick = false;  // CI's matrix: under two minutes on two cores
  std::filesystem::path out = "out/bench";
  std::filesystem::path executable;  // this binary, for the whole-process timing
  // The current context; a compatibility-profile one adds the fixed-function peer.
  const HeadlessContext* context = nullptr;
  // A scene to chart instead of the matrix: a glTF file, or the built-in scene.
  std::optional<std::filesystem::path> scene;
  bool builtInScene = false;
  int width = 640, height = 360;  // the scene chart's frame size
  bool srgb = false;              // the scene chart's RMSE in sRGB levels instead of linear
};

// Needs a current GL context. Writes DIR/bench.csv (one row per cell), DIR/highlight.csv,
// DIR/blinn_rule.csv, DIR/albedo.csv and DIR/targets.csv; progress goes to `log`.
Status runBench(const BenchJob& job, const std::function<void(const std::string&)>& log);

// With job.scene or job.builtInScene: every program's error against each material's reference
// and its cost, on that scene, as DIR/STEM.csv and the chart DIR/STEM-error-vs-cost.svg (STEM:
// the file's stem, or built-in).
Status runSceneBench(const BenchJob& job, const std::function<void(const std::string&)>& log);

}  // namespace illum
