// SPDX-License-Identifier: MIT
// The viewer's layouts without a window: the grid shows every program of the table once,
// inside the frame, with no two panes overlapping.
#include "viewer/panes.h"

#include <gtest/gtest.h>

#include <set>

namespace illum {
namespace {

bool overlap(const Viewport& a, const Viewport& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

TEST(Panes, TheGridShowsEveryProgramOnceInsideTheFrame) {
  const int width = 1280, height = 720;
  const std::vector<Pane> panes = panesFor(Layout::Grid, ShadingModel::Phong, width, height);
  ASSERT_EQ(panes.size(), kPrograms.size());
  std::set<ShadingModel> shown;
  for (std::size_t i = 0; i < panes.size(); ++i) {
    const Viewport& v = panes[i].viewport;
    shown.insert(panes[i].model);
    EXPECT_TRUE(v.x >= 0 && v.y >= 0 && v.x + v.width <= width && v.y + v.height <= height)
        << nameOf(panes[i].model);
    EXPECT_GT(v.width * v.height, width * height / 9) << nameOf(panes[i].model);
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_FALSE(overlap(v, panes[j].viewport))
          << nameOf(panes[i].model) << " and " << nameOf(panes[j].model);
  }
  EXPECT_EQ(shown.size(), kPrograms.size());
}

TEST(Panes, FourMakeTwoByTwoAndFiveThreeOverTwoCentred) {
  const std::vector<Viewport> four = gridViewports(4, 200, 100);
  ASSERT_EQ(four.size(), 4u);
  EXPECT_EQ(four[0].x, 0);
  EXPECT_EQ(four[0].y, 50);  // first row at the top
  EXPECT_EQ(four[3].x, 100);
  EXPECT_EQ(four[3].y, 0);
  const std::vector<Viewport> five = gridViewports(5, 300, 100);
  ASSERT_EQ(five.size(), 5u);
  EXPECT_EQ(five[2].x, 200);
  EXPECT_EQ(five[2].width, 100);
  EXPECT_EQ(five[3].x, 50);  // the short last row, centred
  EXPECT_EQ(five[4].x, 150);
  EXPECT_EQ(five[4].y, 0);
}

}  // namespace
}  // namespace illum
