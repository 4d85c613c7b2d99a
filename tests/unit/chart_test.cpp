// SPDX-License-Identifier: MIT
#include "bench/chart.h"

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

namespace illum {
namespace {

// The labels as the SVG places them: 15 px text whose baseline is `y`.
std::vector<std::pair<std::string, LabelBox>> labelsOf(const std::string& svg) {
  std::vector<std::pair<std::string, LabelBox>> labels;
  const std::regex text(
      R"re(<text x="([-0-9.e]+)" y="([-0-9.e]+)" fill="[^"]+" font-size="15">([^<]*)</text>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator();
       ++it) {
    const std::string label = (*it)[3];
    const double x = std::stod((*it)[1]), baseline = std::stod((*it)[2]);
    labels.push_back({label, {x, baseline - kLabelHeight + 3.0, labelWidth(label), kLabelHeight}});
  }
  return labels;
}

// The built-in scene's chart as it came out before labels were placed: five series whose
// points crowd each other at the left and along a flat line.
TEST(Chart, CrowdedLabelsNeitherOverlapNorLeaveThePlot) {
  Chart chart{"crowded", "ms", "levels", {}};
  const char* names[] = {"gouraud", "gouraud-blinn", "phong-unnormalized", "blinn", "phong"};
  const double ys[][4] = {{12.5, 8.7, 5.6, 3.6},
                          {11.6, 9.8, 8.4, 8.0},
                          {11.4, 8.2, 3.1, 0.9},
                          {7.7, 7.6, 7.6, 7.6},
                          {3.3, 0.8, 0.2, 0.0}};
  const double xs[] = {1.0, 2.0, 7.3, 25.0};
  for (int s = 0; s < 5; ++s)
    for (int t = 0; t < 4; ++t)
      chart.points.push_back({names[s],
                              std::string(names[s]) + " x" + std::to_string(1 << t) + ", " +
                                  std::to_string(4 << (2 * t)) + "k tris",
                              xs[t] + 0.3 * s, ys[s][t]});
  const auto labels = labelsOf(svgChart(chart));
  ASSERT_EQ(labels.size(), chart.points.size());
  const LabelBox plot{110, 70, 1200 - 110 - 40, 760 - 70 - 90};
  for (std::size_t i = 0; i < labels.size(); ++i) {
    EXPECT_DOUBLE_EQ(labels[i].second.overlap(plot), labels[i].second.area())
        << labels[i].first << " leaves the plot";
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      EXPECT_EQ(labels[i].second.overlap(labels[j].second), 0.0)
          << labels[i].first << " overlaps " << labels[j].first;
  }
}

}  // namespace
}  // namespace illum
