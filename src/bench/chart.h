// SPDX-License-Identifier: MIT
//
// A scatter chart as SVG: what `illum bench SCENE` draws. Points of one series are joined in the
// order given and share a colour; each point carries its own label.
#pragma once

#include <string>
#include <vector>

namespace illum {

struct ChartPoint {
  std::string series;
  std::string label;
  double x = 0.0, y = 0.0;
};

struct Chart {
  std::string title, xLabel, yLabel;
  std::vector<ChartPoint> points;
};

std::string svgChart(const Chart& chart);

// Round steps (1, 2 or 5 times a power of ten) from 0 to at least `top`, about `count` of them.
std::vector<double> niceTicks(double top, int count);

}  // namespace illum
