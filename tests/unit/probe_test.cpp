// SPDX-License-Identifier: MIT
// The pixel probe is the CPU reference's own arithmetic: its value is reference::render's
// pixel exactly, its terms add up to it, and Gouraud's value interpolates the three vertex
// values it lists. The lobe plot's curves peak in the mirror direction, and 4n matches.
#include "reference/probe.h"
#include "reference/reference_renderer.h"
#include "scene/default_scene.h"
#include "ui/lobe_plot.h"
#include "viewer/overlay.h"

#include <gtest/gtest.h>

#include <cmath>

namespace illum {
namespace {

TEST(Probe, EveryProgramsValueIsTheReferencePixelAndTheTermsAddUp) {
  const Scene scene = defaultScene();
  const Camera camera = sceneCamera(scene);
  const int width = 160, height = 90;
  for (const ProgramInfo& program : kPrograms) {
    const reference::Frame frame = reference::render(scene, camera, program.model, width, height);
    for (const auto& [x, y] : {std::pair{40, 45}, {80, 40}, {125, 44}, {10, 80}, {5, 5}}) {
      const reference::Probe probe =
          reference::probePixel(scene, camera, program.model, width, height, x, y);
      const glm::dvec3 expected = frame.color[frame.index(x, y)];
      EXPECT_EQ(probe.value, expected) << program.name << " at " << x << ", " << y;
      EXPECT_EQ(probe.hit, frame.draw[frame.index(x, y)] >= 0);
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(probe.bytes[std::size_t(c)], reference::toByte(expected[c]));
      if (!probe.hit) continue;
      glm::dvec3 sum = probe.ambient;
      for (const reference::ProbeLight& light : probe.lights) sum += light.diffuse + light.specular;
      EXPECT_NEAR(glm::length(sum - probe.perPixel), 0.0, 1e-12) << program.name;
      if (probe.perVertex) {
        glm::dvec3 interpolated(0.0);
        double weights = 0.0;
        for (const reference::ProbeVertex& vertex : probe.vertices)
          interpolated += vertex.weight * vertex.color, weights += vertex.weight;
        EXPECT_NEAR(weights, 1.0, 1e-12);
        EXPECT_NEAR(glm::length(interpolated - probe.value), 0.0, 1e-12) << program.name;
      }
    }
  }
}

TEST(Probe, ItsLinesNameEveryVectorAndTerm) {
  const Scene scene = defaultScene();
  const reference::Probe probe =
      reference::probePixel(scene, sceneCamera(scene), ShadingModel::Gouraud, 160, 90, 40, 45);
  ASSERT_TRUE(probe.hit);
  std::string all;
  for (const std::string& line : reference::probeLines(probe)) all += line + "\n";
  for (const char* word : {"N (", "V (", "light 0: L (", "R (", "H (", "N.L ", "R.V ", "N.H ",
                           "diffuse (", "specular (", "ambient I_a k_a C (", "vertex ",
                           "value before the clamp (", "value after the clamp (0..255) "})
    EXPECT_NE(all.find(word), std::string::npos) << word << " in\n" << all;
}

TEST(LobePlot, BothLobesPeakInTheMirrorDirectionAndBlinnIsWider) {
  const double incidence = 0.6;
  const LobeCurve phong = lobeCurve(lighting::Lobe::Phong, 32.0, true, incidence);
  const LobeCurve blinn = lobeCurve(lighting::Lobe::Blinn, 32.0, true, incidence);
  const double step = lighting::kPi / 720.0;
  EXPECT_NEAR(phong.peakAngle, incidence, step);
  EXPECT_NEAR(blinn.peakAngle, incidence, step);
  EXPECT_GT(blinn.halfWidth, 1.8 * phong.halfWidth);  // N.H turns half as fast as R.V
  // 4n: the same width and, normalized, the same peak (f_B(4n) = f_P(n)), near the mirror.
  const LobeCurve matched = lobeCurve(lighting::Lobe::Blinn, 128.0, true, incidence);
  EXPECT_NEAR(matched.halfWidth, phong.halfWidth, 2.0 * step);
  EXPECT_NEAR(matched.peak / phong.peak, 1.0, 1e-9);
}

// Across the plane of incidence (through R, at right angles to it) Phong's lobe is as wide as in
// it, being round about R; Blinn's with 4n matches it there only at normal incidence, and
// drifts as L and V part: what the in-plane cut cannot show.
TEST(LobePlot, AcrossThePlaneTheFourNRuleDriftsWithIncidence) {
  const double step = lighting::kPi / 720.0;
  for (double incidence : {0.0, 0.5, 1.0}) {
    const LobeCurve phong =
        lobeCurve(lighting::Lobe::Phong, 32.0, true, incidence, 721, LobeCut::Across);
    const LobeCurve inPlane = lobeCurve(lighting::Lobe::Phong, 32.0, true, incidence);
    EXPECT_NEAR(phong.halfWidth, inPlane.halfWidth, 2.0 * step) << incidence;
    EXPECT_NEAR(phong.peakAngle, 0.0, step) << "across, the peak is at R";
  }
  const auto drift = [](double incidence) {
    const LobeCurve phong =
        lobeCurve(lighting::Lobe::Phong, 32.0, true, incidence, 721, LobeCut::Across);
    const LobeCurve blinn =
        lobeCurve(lighting::Lobe::Blinn, 128.0, true, incidence, 721, LobeCut::Across);
    return blinn.halfWidth / phong.halfWidth - 1.0;
  };
  EXPECT_NEAR(drift(0.0), 0.0, 0.02);
  // Across, H leaves N 1 / cos(incidence) faster than in the plane: Blinn's lobe narrows as
  // the incidence grows.
  EXPECT_LT(drift(0.5), -0.05);
  EXPECT_LT(drift(1.0), drift(0.5) - 0.05);
}

// The fixed scale keeps the outer ring where it is, so a sharper (normalized, higher) lobe
// reaches further out; the default scale puts each peak on the outer ring.
TEST(LobePlot, AFixedScaleShowsTheSharperLobeBrighter) {
  const double dull = lobeCurve(lighting::Lobe::Phong, 8.0, true, 0.5).peak;
  const double sharp = lobeCurve(lighting::Lobe::Phong, 512.0, true, 0.5).peak;
  EXPECT_DOUBLE_EQ(lobeRadius(dull, dull, false), 1.0);
  EXPECT_DOUBLE_EQ(lobeRadius(sharp, sharp, false), 1.0);
  EXPECT_LT(lobeRadius(dull, 100.0, false), 0.05);
  EXPECT_GT(lobeRadius(sharp, 100.0, false), 0.8);
  EXPECT_GT(lobeRadius(sharp, 100.0, true), lobeRadius(dull, 100.0, true) + 0.4);
  EXPECT_DOUBLE_EQ(lobeRadius(1e6, 100.0, false), 1.0) << "past the scale: on the outer ring";
  const std::vector<double> linear = lobeRingValues(20.0, false), log = lobeRingValues(20.0, true);
  EXPECT_EQ(linear, (std::vector<double>{5.0, 10.0, 15.0, 20.0}));
  ASSERT_EQ(log.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(log[std::size_t(i)], 20.0 * std::pow(10.0, i - 3), 1e-12);
}

// Light labels keep clear of the caption's band and of each other: two lights at one spot get
// two labels, one under the other.
TEST(Overlay, LabelsKeepClearOfTheCaptionAndOfEachOther) {
  TakenRects taken;
  taken.rects.push_back({0.0f, 0.0f, 400.0f, 50.0f});  // a caption's band
  const glm::vec2 size(60.0f, 20.0f), down(0.0f, 22.0f);
  const glm::vec2 first = taken.place({100.0f, 40.0f}, size, down);
  EXPECT_GE(first.y, 50.0f) << "on the caption";
  const glm::vec2 second = taken.place({100.0f, 40.0f}, size, down);
  EXPECT_GE(second.y, first.y + size.y) << "on the first label";
  EXPECT_EQ(taken.place({300.0f, 200.0f}, size, down), glm::vec2(300.0f, 200.0f))
      << "moved where nothing was";
}

TEST(Overlay, ALightOutOfViewGetsAMarkerOnTheEdgeTowardsIt) {
  const PaneRect pane{100.0f, 0.0f, 400.0f, 300.0f};
  EXPECT_FALSE(edgeMarkerPosition(pane, {0.2, 0.3, 0.5, 1.0}, 10.0f)) << "in view";
  const auto right = edgeMarkerPosition(pane, {3.0, 0.0, 0.5, 1.0}, 10.0f);
  ASSERT_TRUE(right);
  EXPECT_FLOAT_EQ(right->x, 490.0f);
  EXPECT_FLOAT_EQ(right->y, 150.0f);
  const auto above = edgeMarkerPosition(pane, {0.0, 5.0, 0.5, 1.0}, 10.0f);
  ASSERT_TRUE(above);
  EXPECT_FLOAT_EQ(above->y, 10.0f);  // y grows downwards
  // Behind the eye, to the right: the projection flips the sign, the marker does not.
  const auto behind = edgeMarkerPosition(pane, {-3.0, 0.0, 0.5, -1.0}, 10.0f);
  ASSERT_TRUE(behind);
  EXPECT_FLOAT_EQ(behind->x, 490.0f);
}

}  // namespace
}  // namespace illum
