// SPDX-License-Identifier: MIT
//
// `illum bench`: cost and error of every program over tessellation, light count and
// resolution, against an analytic sphere, written as CSV for the charts in docs/.
#pragma once

#include "core/error.h"
#include "headless/headless.h"

#include <filesystem>
#include <functional>
#include <string>

namespace illum {

struct BenchJob {
  bool quick = false;  // CI's matrix: under two minutes on two cores
  std::filesystem::path out = "out/bench";
  std::filesystem::path executable;  // this binary, for the whole-process timing
  // The current context; a compatibility-profile one adds the fixed-function peer.
  const HeadlessContext* context = nullptr;
};

// Needs a current GL context. Writes DIR/bench.csv (one row per cell), DIR/highlight.csv,
// DIR/blinn_rule.csv, DIR/albedo.csv and DIR/targets.csv; progress goes to `log`.
Status runBench(const BenchJob& job, const std::function<void(const std::string&)>& log);

}  // namespace illum
