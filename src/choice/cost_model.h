// SPDX-License-Identifier: MIT
//
// The cost model behind --max-error, the viewer's "auto" and `illum bench SCENE`: a frame's time
// predicted from what it draws. Its coefficients come from frames timed as ratios against one
// floor frame, in alternation, so a busy machine stretches every frame alike and the model ranks
// programs as a quiet machine does (docs/accuracy.md, "Model no more than a scene needs").
#pragma once

#include "core/error.h"
#include "lighting/shading_model.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace illum::choice {

// What a frame draws, which the cost model prices.
struct Work {
  std::size_t triangles = 0;
  std::size_t vertices = 0;
  std::size_t pixels = 0;  // covered after the depth test
  int lights = 0;
};

// Per-vertex programs evaluate the lights at each vertex, per-pixel ones at each covered pixel;
// every frame pays for its triangles and pixels. Milliseconds as the floor frame took when the
// model was measured: the ratios are the measurement, the milliseconds only its unit.
struct CostModel {
  double perTriangle = 0.0, perVertexLight = 0.0, perPixel = 0.0, perPixelLight = 0.0;  // ms
  double floorMs = 0.0;  // the floor frame when measured
  // How far apart two measurements' predictions may fall: the widest 95% interval of the
  // ratios it was measured from, relative. Costs closer than this are a tie (5% to 10%).
  double spread = 0.0;
  std::string measuredAt;  // UTC
  bool fromCache = false;
  std::string note;  // why a cached model was measured again, or why a new one is not trusted
};
double predictedMs(const CostModel& model, const Work& work, ShadingModel program);

// Costs this close (relative) are a tie, which the smaller error wins: the model's spread, from
// 5% to 10%.
double tieFraction(const CostModel& model);

// The frames the model is measured on (the benchmark sphere at 640x360): the floor frame is the
// coarse sphere unlit; each ratio is a median over pairs in alternation with its 95% interval.
struct Ratio {
  double median = 1.0;
  double spread = 0.0;  // half the interval's width, relative to the median
};
struct CostRatios {
  Work coarse, fine;  // one light each; the 16-light frames draw the same meshes
  int manyLights = 16;
  double floorMs = 0.0;
  Ratio fineUnlit;          // the fine sphere unlit, against the floor
  Ratio fineGouraud;        // the fine sphere, Gouraud with one light, against the floor
  Ratio fineGouraudLights;  // Gouraud, 16 lights against one, on the fine sphere
  Ratio coarsePhong;        // the coarse sphere, Phong with one light, against the floor
  Ratio coarsePhongLights;  // Phong, 16 lights against one, on the coarse sphere
};
// The coefficients from the ratios. A difference no larger than what the measurement resolves
// (its interval, at least 1% of the floor frame) is taken as that resolution, so each
// coefficient is positive: a cost too small to see is small, never free.
CostModel costModelFrom(const CostRatios& ratios);

// The machine's model, measured on the current context, or read from cost-model.csv beside
// cacheFile. A cached model is checked first with a few frames against the floor, as a ratio,
// and measured again when the check is off by more than a busy machine explains.
Expected<CostModel> measureCostModel(const std::optional<std::filesystem::path>& cacheFile);
// The model cached beside cacheFile for the current context's GL, as it is, unchecked: the one
// a pick just used.
std::optional<CostModel> cachedCostModel(const std::filesystem::path& cacheFile);

}  // namespace illum::choice
