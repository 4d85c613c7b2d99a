// SPDX-License-Identifier: MIT
// The viewer's layouts without a window: the grid shows every program of the table once,
// inside the frame, with no two panes overlapping.
#include "viewer/panes.h"
#include "scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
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

TEST(Panes, EveryLayoutTilesTheSceneAreaPixelForPixel) {
  const Viewport area{449, 0, 831, 720};  // beside the docked panel at 1280x720
  for (int layout = 0; layout < kLayoutCount; ++layout) {
    const std::vector<Pane> panes = panesFor(Layout(layout), ShadingModel::Gouraud, area);
    long covered = 0;
    for (std::size_t i = 0; i < panes.size(); ++i) {
      const Viewport& v = panes[i].viewport;
      EXPECT_TRUE(v.x >= area.x && v.y >= area.y && v.x + v.width <= area.x + area.width &&
                  v.y + v.height <= area.y + area.height)
          << "layout " << layout << " pane " << i;
      covered += long(v.width) * v.height;
      for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(overlap(v, panes[j].viewport));
    }
    if (Layout(layout) != Layout::Grid) {  // the grid's short last row leaves two half cells
      EXPECT_EQ(covered, long(area.width) * area.height) << "layout " << layout;
    }
  }
  const std::vector<Pane> three = panesFor(Layout::SideBySide, ShadingModel::Phong, area);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_EQ(three[2].viewport.x + three[2].viewport.width, 1280) << "a column left uncovered";
}

TEST(Panes, TheDockedPanelAndTheSceneShareTheWindowWithoutOverlap) {
  const WindowLayout docked = windowLayout(PanelMode::Docked, 1280, 720, 1280, 720, 449.4f, 40);
  EXPECT_EQ(docked.panelWidth, 449.0f);
  EXPECT_EQ(docked.scene.x, 449);
  EXPECT_EQ(docked.scene.width, 831);
  const WindowLayout bar = windowLayout(PanelMode::Bar, 1280, 720, 1280, 720, 449.4f, 40);
  EXPECT_EQ(bar.scene.height, 680);
  EXPECT_EQ(bar.scene.y, 0);  // the bar is at the top; viewports count from the bottom
  const WindowLayout hidden = windowLayout(PanelMode::Hidden, 1280, 720, 1280, 720, 449.4f, 40);
  EXPECT_EQ(hidden.scene.width, 1280);
  EXPECT_EQ(hidden.panelWidth, 0.0f);
  // A high-density screen: the panel in window units, the scene in framebuffer pixels.
  const WindowLayout dense = windowLayout(PanelMode::Docked, 1280, 720, 2560, 1440, 449.0f, 40);
  EXPECT_EQ(dense.scene.x, 898);
}

TEST(Panes, ANarrowPaneWidensItsFieldToKeepTheWholeView) {
  Camera camera;
  camera.yfov = 0.7;
  EXPECT_EQ(paneCamera(camera, 16.0 / 9.0).yfov, 0.7);
  EXPECT_EQ(paneCamera(camera, 2.5).yfov, 0.7);
  const Camera narrow = paneCamera(camera, 16.0 / 27.0);  // a third of 16:9
  EXPECT_NEAR(std::tan(0.5 * narrow.yfov) * 16.0 / 27.0, std::tan(0.35) * 16.0 / 9.0, 1e-12)
      << "the horizontal field changed";
}

// "this | its difference" and "this | lobe plot": the current program in the first pane, and
// beside it the same program's heat map, or the plot.
TEST(Panes, AProgramStandsBesideItsDifferenceOrTheLobePlot) {
  const Viewport area{449, 0, 831, 720};
  for (Layout layout : {Layout::WithDifference, Layout::WithLobe}) {
    const std::vector<Pane> panes = panesFor(layout, ShadingModel::Gouraud, area, 16.0 / 9.0);
    ASSERT_EQ(panes.size(), 2u);
    EXPECT_EQ(panes[0].model, ShadingModel::Gouraud);
    EXPECT_EQ(panes[0].shows, PaneShows::Picture);
    EXPECT_EQ(panes[1].model, ShadingModel::Gouraud);
    EXPECT_EQ(panes[1].shows,
              layout == Layout::WithLobe ? PaneShows::LobePlot : PaneShows::Difference);
    EXPECT_EQ(panes[0].viewport.width, 831) << "a 16:9 scene in 831x720 goes in rows";
  }
  EXPECT_EQ(panesFor(Layout::Difference, ShadingModel::Blinn, area).front().shows,
            PaneShows::Difference);
}

// Presenting: the picture is the whole window, and the panel first appears at its top right.
TEST(Panes, PresentingGivesTheWholeWindowToThePicture) {
  const WindowLayout floating =
      windowLayout(PanelMode::Floating, 1280, 720, 2560, 1440, 449.4f, 40);
  EXPECT_EQ(floating.scene.x, 0);
  EXPECT_EQ(floating.scene.y, 0);
  EXPECT_EQ(floating.scene.width, 2560);
  EXPECT_EQ(floating.scene.height, 1440);
  EXPECT_NEAR(floating.panelX + floating.panelWidth, 1280.0f, 0.03f * 720.0f);
  EXPECT_LT(floating.panelY, 0.05f * 720.0f);
}

TEST(Panes, AClickFindsItsPane) {
  const std::vector<Pane> panes = panesFor(Layout::Pair, ShadingModel::Blinn, {100, 0, 200, 50});
  EXPECT_EQ(paneAt(panes, 50, 150, 10), 0);
  EXPECT_EQ(paneAt(panes, 50, 250, 49), 1);
  EXPECT_EQ(paneAt(panes, 50, 50, 10), -1);  // on the panel
}

// A pane's RMSE counts the pane's pixels inside the frame only: one reaching past the frame's
// top or left edge (a pane dragged half out of the window) reads nothing beyond it.
TEST(Panes, ThePaneErrorCountsOnlyPixelsInsideTheFrame) {
  const int width = 8, height = 6;
  std::vector<float> frame(std::size_t(width) * height * 4, 0.5f);
  std::vector<float> reference = frame;
  // Two levels off in the frame's top rows (frame row 0 is the top) and left columns.
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (y < 2 && x < 3)
        for (int c = 0; c < 3; ++c) frame[(std::size_t(y) * width + x) * 4 + c] += 2.0f / 255.0f;
  // GL's viewport: y from the bottom. This pane covers rows 0..1 and columns 0..2 of the
  // frame and reaches 4 rows above it and 5 columns left of it.
  const Viewport pane{-5, 4, 8, 6};
  EXPECT_NEAR(paneRmseLevels(frame, reference, width, height, pane), 2.0, 1e-3);
}

}  // namespace
}  // namespace illum
