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

// A label's box on the chart's canvas, in its pixels from the top left.
struct LabelBox {
  double x = 0.0, y = 0.0, width = 0.0, height = 0.0;
  double area() const { return width * height; }
  double overlap(const LabelBox& other) const;  // the shared area
};

// The labels' font: 15 px DejaVu Sans, whose characters are at most 8.6 px wide on average
// for the labels the bench writes (names, digits, commas).
inline constexpr double kLabelHeight = 15.0;
double labelWidth(const std::string& label);

// Round steps (1, 2 or 5 times a power of ten) from 0 to at least `top`, about `count` of them.
std::vector<double> niceTicks(double top, int count);

}  // namespace illum
