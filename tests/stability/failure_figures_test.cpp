// SPDX-License-Identifier: MIT
// The figures of docs/stability.md's cases F18 to F21, each measured on its scene: the GL's
// RGBA32F frame where the figure is the program's, the CPU reference where it is the model's.
// Each test prints its figures ("figure:" lines, which the docs quote) and holds them to a
// band, so the docs' numbers cannot drift from what illum does.
#include "gl_support.h"
#include "scene/shapes.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace illum {
namespace {

using test::lookingAt;

// Where each pixel's ray meets the scene, in view space, from the reference's own ray casting
// and interpolation: the point and the interpolated normal (not renormalized; zero where the
// ray meets nothing).
struct PixelGeometry {
  std::vector<glm::dvec3> position, normal;
  std::vector<lighting::PointLight> lights;
};

PixelGeometry pixelGeometry(const Scene& scene, const Camera& camera, int width, int height) {
  const auto space = reference::toViewSpace(scene, camera, ShadingModel::Phong, width, height);
  PixelGeometry geometry{{}, {}, space.lights};
  for (const reference::Hit& hit : reference::castRays(scene, space, 0, 0, width - 1, height - 1)) {
    glm::dvec3 position(0.0), normal(0.0);
    if (hit.draw >= 0) {
      const auto& draw = space.draws[std::size_t(hit.draw)];
      const auto& indices = scene.meshes[scene.draws[std::size_t(hit.draw)].mesh].indices;
      const double weights[3] = {1.0 - hit.u - hit.v, hit.u, hit.v};
      for (int k = 0; k < 3; ++k) {
        const std::size_t vertex = indices[3 * hit.triangle + std::size_t(k)];
        position += weights[k] * draw.positions[vertex];
        normal += weights[k] * draw.normals[vertex];
      }
    }
    geometry.position.push_back(position);
    geometry.normal.push_back(normal);
  }
  return geometry;
}

// F18: a sphere lit from behind and to the side, so the terminator crosses its visible half
// where the mirror direction points at the eye. (4) cuts the highlight off there; (4b) fades it.
Scene rimLitSphere(const lighting::ModelForm& form) {
  Scene scene;
  scene.meshes.push_back(uvSphere(1.0, 96, 48));
  Material material;
  material.constants.kAmbient = 0.05;
  material.constants.kDiffuse = 0.5;
  material.constants.kSpecular = 0.4;
  material.constants.shininess = 16.0;
  material.constants.form = form;
  scene.materials.push_back(material);
  scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  scene.lights.push_back({"rim", {-3.0, 0.3, -2.0}, {1, 1, 1}, 1.0});
  return scene;
}

// The largest step of the red channel, unclamped, between horizontal or vertical neighbours
// that are interior pixels and lie on either side of the terminator (N.L > 0 on one, <= 0 on
// the other).
double stepAcrossTheTerminator(const std::vector<float>& pixels, const reference::Frame& frame,
                               const PixelGeometry& geometry) {
  const std::vector<bool> interior = reference::interiorPixels(frame);
  const auto lit = [&](std::size_t i) {
    const glm::dvec3 L = glm::normalize(geometry.lights[0].position - geometry.position[i]);
    return glm::dot(geometry.normal[i], L) > 0.0;
  };
  double largest = 0.0;
  for (int y = 0; y + 1 < frame.height; ++y)
    for (int x = 0; x + 1 < frame.width; ++x) {
      const std::size_t i = frame.index(x, y);
      if (!interior[i]) continue;
      for (std::size_t j : {frame.index(x + 1, y), frame.index(x, y + 1)})
        if (interior[j] && lit(i) != lit(j))
          largest = std::max(largest, double(std::abs(pixels[4 * i] - pixels[4 * j])));
    }
  return largest;
}

TEST(FailureFigures, F18TheTerminatorIsAnEdgeThatTheBrdfFormRemoves) {
  const Camera camera = lookingAt({0, 0, 3.2}, {0, 0, 0});
  const int width = 160, height = 120;
  const PixelGeometry geometry = pixelGeometry(rimLitSphere({}), camera, width, height);
  for (ShadingModel model : {ShadingModel::Phong, ShadingModel::Blinn}) {
    double step[2] = {0.0, 0.0};
    for (bool brdf : {false, true}) {
      const Scene scene = rimLitSphere({false, brdf});
      const auto frame = reference::render(scene, camera, model, width, height);
      step[brdf] = stepAcrossTheTerminator(test::renderRgba32F(scene, camera, model, width, height),
                                           frame, geometry);
    }
    std::printf("figure: F18 %s step across the terminator (linear): (4) %.3f, (4b) %.3f\n",
                std::string(nameOf(model)).c_str(), step[0], step[1]);
    // What is left under (4b) is the shading's own slope between neighbours, steep here, where
    // the terminator runs close to the silhouette.
    EXPECT_GT(step[0], 0.25) << nameOf(model) << ": (4) should cut the highlight at N.L = 0";
    EXPECT_LT(step[1], 0.15 * step[0]) << nameOf(model) << ": (4b) should leave no edge";
  }
}

// F19: a near light 0.3 above the centre of a floor cell of side s. The pool of diffuse light
// under it is what the vertices never see: Gouraud keeps the cell corners' N.L,
// 0.3 / sqrt(s^2 / 2 + 0.09) of the peak (0.21 for the two-triangle floor, s = 2).
TEST(FailureFigures, F19GouraudLosesTheNearLightsPool) {
  const Camera camera = lookingAt({0, 3.0, 0}, {0, 0, 0}, {0, 0, -1});
  for (int cells : {1, 3, 5, 9, 17}) {  // odd, so a cell is centred under the light
    Scene scene;
    scene.meshes.push_back(grid(2.0, cells));
    Material material;
    material.constants.kAmbient = material.constants.kSpecular = 0.0;
    material.constants.kDiffuse = 1.0;
    scene.materials.push_back(material);
    scene.draws.push_back({0, 0, glm::dmat4(1.0)});
    scene.lights.push_back({"near", {0.0, 0.3, 0.0}, {1, 1, 1}, 1.0});
    const auto peakOf = [&](ShadingModel model) {
      const std::vector<float> pixels = test::renderRgba32F(scene, camera, model, 129, 129);
      float peak = 0.0f;
      for (std::size_t i = 0; i < pixels.size(); i += 4) peak = std::max(peak, pixels[i]);
      return double(peak);
    };
    const double kept = peakOf(ShadingModel::Gouraud) / peakOf(ShadingModel::Phong);
    std::printf("figure: F19 %d x %d cells of %.2f m: Gouraud keeps %.3f of the pool's peak\n",
                cells, cells, 2.0 / cells, kept);
    const double side = 2.0 / cells;
    EXPECT_NEAR(kept, 0.3 / std::sqrt(0.5 * side * side + 0.09), 0.005) << cells;
  }
}

// F20: at a coarse mesh's silhouette the interpolated normal can face away from the eye
// (N.V < 0) on a triangle that faces it. The share of the sphere's pixels where it does, from
// the reference's own interpolation.
double shareFacingAway(int segments) {
  Scene scene;
  scene.meshes.push_back(uvSphere(1.0, segments, segments / 2));
  scene.materials.push_back({});
  scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  const PixelGeometry geometry =
      pixelGeometry(scene, lookingAt({0, 0.4, 3.2}, {0, 0, 0}), 320, 240);
  std::size_t covered = 0, away = 0;
  for (std::size_t i = 0; i < geometry.normal.size(); ++i) {
    if (geometry.normal[i] == glm::dvec3(0.0)) continue;
    ++covered;
    away += glm::dot(geometry.normal[i], -geometry.position[i]) < 0.0 ? 1 : 0;
  }
  return double(away) / double(covered);
}

TEST(FailureFigures, F20ShadingNormalsFaceAwayAtTheSilhouette) {
  double previous = 1.0;
  for (int segments : {8, 16, 32, 64}) {
    const double share = shareFacingAway(segments);
    std::printf("figure: F20 %d segments: N.V < 0 on %.4f of the sphere's pixels\n", segments,
                share);
    EXPECT_LT(share, previous) << segments;
    previous = share;
    if (segments == 8) {
      EXPECT_GT(share, 0.01);
    }
  }
}

// F21: Mach bands are where the slope of the shading changes abruptly, which the eye
// exaggerates: the largest second difference |I(x-1) - 2 I(x) + I(x+1)| along rows and
// columns, in 8-bit levels, over interior pixels away from the terminator (N.L > 0.1, since
// max(N.L, 0) has a kink of its own there) and from the silhouette (N.V > 0.5, where
// foreshortening bends every program's shading from pixel to pixel). Inside a Gouraud triangle the
// colour is linear, so all of it sits on the edges; the per-pixel programs' normal is continuous
// but its slope is not, so they show a smaller jump on the same edges.
double largestSlopeJump(const std::vector<float>& pixels, const reference::Frame& frame,
                        const PixelGeometry& geometry) {
  std::vector<bool> interior = reference::interiorPixels(frame);
  for (std::size_t i = 0; i < interior.size(); ++i) {
    const glm::dvec3 L = glm::normalize(geometry.lights[0].position - geometry.position[i]);
    const glm::dvec3 N = glm::normalize(geometry.normal[i]),
                     V = glm::normalize(-geometry.position[i]);
    if (glm::dot(N, L) <= 0.1 || glm::dot(N, V) <= 0.5) interior[i] = false;
  }
  double largest = 0.0;
  for (int y = 1; y + 1 < frame.height; ++y)
    for (int x = 1; x + 1 < frame.width; ++x) {
      const std::size_t i = frame.index(x, y);
      const std::size_t neighbours[2][2] = {{frame.index(x - 1, y), frame.index(x + 1, y)},
                                            {frame.index(x, y - 1), frame.index(x, y + 1)}};
      for (const auto& pair : neighbours) {
        if (!interior[i] || !interior[pair[0]] || !interior[pair[1]]) continue;
        const double jump = pixels[4 * pair[0]] - 2.0 * pixels[4 * i] + pixels[4 * pair[1]];
        largest = std::max(largest, 255.0 * std::abs(jump));
      }
    }
  return largest;
}

// RMSE falls with the square of the tessellation, the jump only linearly: on a fine mesh RMSE
// calls the bands gone long before they are.
TEST(FailureFigures, F21MachBandsAreJumpsInTheSlopeThatFallSlowerThanRmse) {
  const Camera camera = lookingAt({0, 0.4, 3.2}, {0, 0, 0});
  const int width = 320, height = 240;
  double previous = 1e9, firstJump = 0.0, firstRmse = 0.0, jumpAt64 = 0.0, rmseAt64 = 0.0;
  for (int segments : {8, 16, 32, 64}) {
    Scene scene;
    scene.meshes.push_back(uvSphere(1.0, segments, segments / 2));
    Material material;
    material.constants.kAmbient = 0.1;
    material.constants.kDiffuse = 0.8;
    material.constants.kSpecular = 0.0;  // diffuse only: the bands need no highlight
    scene.materials.push_back(material);
    scene.draws.push_back({0, 0, glm::dmat4(1.0)});
    scene.lights.push_back({"key", {2.0, 2.0, 3.0}, {1, 1, 1}, 1.0});
    double jump[2] = {0.0, 0.0};
    double rmse = 0.0;
    const auto phong = test::renderRgba32F(scene, camera, ShadingModel::Phong, width, height);
    const auto gouraud = test::renderRgba32F(scene, camera, ShadingModel::Gouraud, width, height);
    const auto frame = reference::render(scene, camera, ShadingModel::Phong, width, height);
    const PixelGeometry geometry = pixelGeometry(scene, camera, width, height);
    jump[0] = largestSlopeJump(gouraud, frame, geometry);
    jump[1] = largestSlopeJump(phong, frame, geometry);
    const std::vector<bool> interior = reference::interiorPixels(frame);
    std::size_t count = 0;
    for (std::size_t i = 0; i < interior.size(); ++i) {
      if (!interior[i]) continue;
      const double d = 255.0 * (gouraud[4 * i] - phong[4 * i]);
      rmse += d * d;
      ++count;
    }
    rmse = std::sqrt(rmse / double(count));
    std::printf(
        "figure: F21 %d segments: largest slope jump gouraud %.2f, phong %.2f levels; gouraud "
        "RMSE against phong %.2f levels\n",
        segments, jump[0], jump[1], rmse);
    EXPECT_GT(jump[0], 1.3 * jump[1]) << segments;
    EXPECT_LT(jump[0], previous) << segments;
    previous = jump[0];
    if (segments == 8) firstJump = jump[0], firstRmse = rmse;
    if (segments == 64) jumpAt64 = jump[0], rmseAt64 = rmse;
  }
  EXPECT_GT(firstRmse / rmseAt64, 2.0 * firstJump / jumpAt64);
}

}  // namespace
}  // namespace illum
