// SPDX-License-Identifier: MIT
// What --max-error and the bench measure with, without a GL: the error of a frame against the
// exact sphere in 8-bit levels, and the exact sphere itself (its coverage of the frame).
#include "choice/measure.h"
#include "choice/exact_sphere.h"
#include "scene/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace illum::choice {
namespace {

ExactFrame uniformExact(int width, int height, double value) {
  ExactFrame exact;
  exact.width = width;
  exact.height = height;
  const std::size_t n = std::size_t(width) * height;
  exact.color.assign(n, glm::dvec3(value));
  exact.covered.assign(n, true);
  exact.interior.assign(n, true);
  return exact;
}

// One level off on every channel of every interior pixel is an RMSE of 1 level; the pixels
// the exact frame leaves out, or the mesh does not cover (-1), are not counted.
TEST(Measure, AnErrorIsCountedInLevelsOnInteriorPixelsOnly) {
  ExactFrame exact = uniformExact(4, 4, 0.5);
  exact.interior[0] = false;
  std::vector<float> frame(4 * 16, float(0.5 + 1.0 / 255.0));
  for (int c = 0; c < 4; ++c) frame[4 * 5 + c] = -1.0f;  // background
  const Accuracy accuracy = compare(frame, exact, {}, {});
  EXPECT_EQ(accuracy.pixels, 14u);
  EXPECT_NEAR(accuracy.rmse, 1.0, 1e-4);
  EXPECT_NEAR(accuracy.maxError, 1.0, 1e-4);
  EXPECT_EQ(accuracy.badShare, 0.0);
  // Three levels off on one pixel: over 2 levels there, so 1 of 14 is bad.
  frame[4 * 9] = float(0.5 + 3.0 / 255.0);
  const Accuracy worse = compare(frame, exact, {}, {});
  EXPECT_NEAR(worse.maxError, 3.0, 1e-4);
  EXPECT_NEAR(worse.badShare, 1.0 / 14.0, 1e-9);
}

// The benchmark sphere covers about a third of a 16:9 frame, as its camera's distance says, and
// its interior lies inside what it covers.
TEST(Measure, TheBenchSphereCoversAThirdOfTheFrame) {
  const Scene scene = benchScene(64, 1, 32.0);
  ASSERT_TRUE(scene.camera);
  const ExactFrame exact = exactSphere(kRadius, scene.materials[0].constants, scene, *scene.camera,
                                       320, 180, lighting::Lobe::Phong);
  const auto covered = std::count(exact.covered.begin(), exact.covered.end(), true);
  const auto interior = std::count(exact.interior.begin(), exact.interior.end(), true);
  // A sphere at distance d fills a disc of angular radius asin(r / d) on screen.
  const double distance = glm::length(glm::dvec3(scene.camera->worldFromCamera[3]));
  const double discRadius =
      std::tan(std::asin(kRadius / distance)) / std::tan(0.5 * scene.camera->yfov);  // of h/2
  const double share = 3.14159265358979 * discRadius * discRadius / 4.0 * (180.0 / 320.0);
  EXPECT_NEAR(share, 0.37, 0.05);  // "about a third"
  EXPECT_NEAR(double(covered) / (320.0 * 180.0), share, 0.005);
  EXPECT_GT(interior, covered * 9 / 10);
  for (std::size_t i = 0; i < exact.interior.size(); ++i) {
    if (exact.interior[i]) {
      ASSERT_TRUE(exact.covered[i]) << i;
    }
  }
}

}  // namespace
}  // namespace illum::choice
