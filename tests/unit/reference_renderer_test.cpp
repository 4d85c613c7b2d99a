// SPDX-License-Identifier: MIT
// The CPU reference renderer against closed-form answers: a plane seen through a pinhole,
// intersected analytically, lit with the equations directly.
#include "reference/reference_renderer.h"
#include "scene/shapes.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace illum {
namespace {

// A grid rotated and stretched so that its normal is only right through the inverse
// transpose (docs/stability.md F4): mat3(model) * normal would tilt it.
Scene stretchedPlane() {
  Scene scene;
  scene.meshes.push_back(grid(2.0, 3));
  scene.materials.push_back({});
  scene.materials[0].constants.shininess = 20.0;
  const glm::dmat4 model = glm::scale(glm::dmat4(1.0), glm::dvec3(3.0, 1.0, 1.0)) *
                           glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::dvec3(0, 0, 1));
  scene.draws.push_back({0, 0, model});
  scene.lights.push_back({"a", {0.5, 2.0, 1.0}, {1, 1, 1}, 1.0});
  Camera camera;
  camera.yfov = 0.9;
  camera.zfar = 20.0;
  camera.worldFromCamera =
      glm::inverse(glm::lookAt(glm::dvec3(0.3, 3.0, 2.0), glm::dvec3(0.0), glm::dvec3(0, 1, 0)));
  scene.camera = camera;
  return scene;
}

TEST(ReferenceRenderer, PerPixelOnAPlaneIsTheModelAtTheTrueHitPoint) {
  const Scene scene = stretchedPlane();
  const Camera& camera = *scene.camera;
  const int width = 48, height = 36;
  const auto frame = reference::render(scene, camera, ShadingModel::Phong, width, height);

  // The plane through the origin, its normal from two transformed tangents.
  const glm::dmat4 model = scene.draws[0].worldFromLocal;
  const glm::dvec3 tangentX(model * glm::dvec4(1, 0, 0, 0)),
      tangentZ(model * glm::dvec4(0, 0, 1, 0));
  const glm::dvec3 normalWorld = glm::normalize(glm::cross(tangentZ, tangentX));
  const glm::dmat4 view = viewFromWorld(camera);
  const glm::dvec3 normalView = glm::normalize(glm::dmat3(view) * normalWorld);
  const glm::dvec3 eyeWorld(camera.worldFromCamera[3]);
  const glm::dmat4 clipToWorld = glm::inverse(clipFromView(camera, double(width) / height) * view);
  const std::vector<lighting::PointLight> lights = {
      {glm::dvec3(view * glm::dvec4(scene.lights[0].positionWorld, 1.0)), glm::dvec3(1.0)}};

  int checked = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const glm::dvec4 far =
          clipToWorld * glm::dvec4((x + 0.5) / width * 2 - 1, 1 - (y + 0.5) / height * 2, 0.5, 1.0);
      const glm::dvec3 direction = glm::dvec3(far) / far.w - eyeWorld;
      const double t = -glm::dot(eyeWorld, normalWorld) / glm::dot(direction, normalWorld);
      const glm::dvec3 hitLocal = glm::inverse(model) * glm::dvec4(eyeWorld + t * direction, 1.0);
      const bool onGrid = std::abs(hitLocal.x) < 0.98 && std::abs(hitLocal.z) < 0.98;
      const bool offGrid = std::abs(hitLocal.x) > 1.02 || std::abs(hitLocal.z) > 1.02;
      const std::size_t i = frame.index(x, y);
      if (offGrid) {
        EXPECT_EQ(frame.draw[i], -1);
      }
      if (!onGrid) continue;
      ASSERT_EQ(frame.draw[i], 0) << x << "," << y;
      const glm::dvec3 positionView(view * glm::dvec4(eyeWorld + t * direction, 1.0));
      const glm::dvec3 expected = lighting::illuminate(
          scene.materials[0].constants, scene.ambient, lights, normalView,
          lighting::viewDirection(positionView), positionView, lighting::Lobe::Phong);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(frame.color[i][c], expected[c], 1e-9);
      ++checked;
    }
  }
  EXPECT_GT(checked, width * height / 10);
}

TEST(ReferenceRenderer, GouraudIsTheInterpolatedVertexLighting) {
  // One quad, light and eye above its centre, n = 50 (docs/stability.md F13): no vertex sees the
  // highlight, so Gouraud shows none, and the centre is far darker than per-pixel.
  Scene scene;
  scene.meshes.push_back(grid(2.0, 1));
  scene.materials.push_back({});
  scene.materials[0].constants.shininess = 50.0;
  scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  scene.lights.push_back({"above", {0, 1, 0}, {1, 1, 1}, 1.0});
  Camera camera;
  camera.worldFromCamera =
      glm::inverse(glm::lookAt(glm::dvec3(0, 2, 0), glm::dvec3(0.0), glm::dvec3(0, 0, -1)));
  const auto gouraud = reference::render(scene, camera, ShadingModel::Gouraud, 33, 33);
  const auto phong = reference::render(scene, camera, ShadingModel::Phong, 33, 33);
  // By hand: the model at a corner (1, 0, 1) and at the centre, in view space. The four
  // corners see light and eye alike, so the interpolated lighting is the corner's everywhere.
  const glm::dmat4 view = viewFromWorld(camera);
  const std::vector<lighting::PointLight> lights = {
      {glm::dvec3(view * glm::dvec4(0, 1, 0, 1)), glm::dvec3(1.0)}};
  const glm::dvec3 normalView = glm::normalize(glm::dmat3(view) * glm::dvec3(0, 1, 0));
  const auto lit = [&](glm::dvec3 world) {
    const glm::dvec3 positionView(view * glm::dvec4(world, 1.0));
    return lighting::illuminate(scene.materials[0].constants, scene.ambient, lights, normalView,
                                lighting::viewDirection(positionView), positionView,
                                lighting::Lobe::Phong);
  };
  const glm::dvec3 corner = lit({1, 0, 1}), centre = lit({0, 0, 0});
  int onQuad = 0;
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 33; ++x) {
      const std::size_t i = gouraud.index(x, y);
      if (gouraud.draw[i] != 0) continue;
      ++onQuad;
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(gouraud.color[i][c], corner[c], 1e-9) << "pixel " << x << "," << y;
    }
  EXPECT_GT(onQuad, 33 * 33 / 4);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(phong.color[gouraud.index(16, 16)][c], centre[c], 1e-3);
  EXPECT_GT(centre.g, 4.0 * corner.g) << "the highlight Gouraud loses";
}

TEST(ReferenceRenderer, InteriorExcludesEdgesAndBorders) {
  reference::Frame frame;
  frame.width = 5;
  frame.height = 4;
  frame.draw = {-1, 0, 0, 0, 0,  //
                -1, 0, 0, 0, 0,  //
                -1, 0, 0, 0, 0,  //
                -1, 0, 0, 0, 0};
  frame.color.resize(20);
  const auto interior = reference::interiorPixels(frame);
  std::vector<bool> expected(20, false);
  expected[frame.index(2, 1)] = expected[frame.index(3, 1)] = true;
  expected[frame.index(2, 2)] = expected[frame.index(3, 2)] = true;
  EXPECT_EQ(interior, expected);
}

TEST(ReferenceRenderer, ToByteRoundsAndClamps) {
  EXPECT_EQ(reference::toByte(-1.0), 0);
  EXPECT_EQ(reference::toByte(0.5), 128);  // 127.5 rounds up
  EXPECT_EQ(reference::toByte(0.998), 254);
  EXPECT_EQ(reference::toByte(7.0), 255);
}

}  // namespace
}  // namespace illum
