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

// The axis runs to the first tick at or past the largest value, in steps of 1, 2 or 5 times a
// power of ten, never a step past it.
TEST(Chart, TicksEndAtTheFirstOneAtOrPastTheTop) {
  for (const double top : {10.0, 7.3, 0.9, 125.0, 1.0}) {
    const std::vector<double> ticks = niceTicks(top, 5);
    ASSERT_GE(ticks.size(), 2u) << top;
    EXPECT_EQ(ticks.front(), 0.0);
    EXPECT_GE(ticks.back(), top);
    EXPECT_LT(ticks[ticks.size() - 2], top) << top << ": a tick past the first one at the top";
  }
  EXPECT_EQ(niceTicks(10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
}

// The axis titles sit inside the canvas, the x title under the middle of the plot.
TEST(Chart, TheAxisTitlesAreOnTheCanvas) {
  const std::string svg =
      svgChart({"title",
                "frame time, ms",
                "error, levels",
                {{"phong", "phong", 1.0, 2.0}, {"gouraud", "gouraud", 3.0, 1.0}}});
  const std::regex title(
      R"re(<text x="([-0-9.e]+)" y="([-0-9.e]+)" text-anchor="middle">frame time, ms<)re");
  std::smatch found;
  ASSERT_TRUE(std::regex_search(svg, found, title)) << svg.substr(0, 2000);
  const double x = std::stod(found[1]);
  EXPECT_NEAR(x, 110 + (1200 - 110 - 40) / 2.0, 1.0);
}

}  // namespace
}  // namespace illum
