// SPDX-License-Identifier: MIT
// The cases of docs/stability.md, one named scene each, rendered by every program into an
// RGBA32F target: no NaN or Inf anywhere (an 8-bit target would hide them), and agreement
// with the CPU reference on interior pixels wherever the model is defined and well
// conditioned. Inputs are uniforms, never constants, so nothing is folded away (F16).
#include "gl_support.h"
#include "scene/shapes.h"
#include "test_scenes.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

namespace illum {
namespace {

using test::lookingAt;

constexpr int kWidth = 65, kHeight = 49;  // odd, so a ray runs through the frame's exact centre

struct StabilityCase {
  std::string id;  // the case number in docs/stability.md
  std::string description;
  std::function<void(Scene&, Camera&)> build;
  bool compareWithReference = true;  // false where the case is ill-conditioned by design
  // What this case shows of one program beyond the agreement with the reference, if anything:
  // called with the program's unclamped frame.
  std::function<void(ShadingModel, const Scene&, const Camera&, const std::vector<float>&)> expect =
      nullptr;
};

float peakRed(const std::vector<float>& pixels) {
  float peak = 0.0f;
  for (std::size_t i = 0; i < pixels.size(); i += 4) peak = std::max(peak, pixels[i]);
  return peak;
}

// F5: the highlight's peak, against renormalized per-pixel Phong's in the CPU reference. A
// per-pixel Phong-lobe program that renormalizes keeps it; one that uses the interpolated
// normal as it is loses most of it, since that normal is short between the vertices of a
// coarse mesh and n = 128 magnifies the loss. (Per-vertex programs lose it for another reason,
// Blinn's lobe is another lobe: neither is F5's point.)
void expectThePeakOnlyWithARenormalizedNormal(ShadingModel model, const Scene& scene,
                                              const Camera& camera,
                                              const std::vector<float>& pixels) {
  const ProgramInfo& program = programInfo(model);
  if (program.evaluation != Evaluation::PerPixel || program.lobe != lighting::Lobe::Phong) return;
  const auto phong = reference::render(scene, camera, ShadingModel::Phong, kWidth, kHeight);
  double expected = 0.0;
  for (const glm::dvec3& color : phong.color) expected = std::max(expected, color.r);
  const double peak = peakRed(pixels);
  if (program.unitNormal)
    EXPECT_GT(peak, 0.98 * expected) << nameOf(model) << " lost the peak with a unit normal";
  else
    EXPECT_LT(peak, 0.5 * expected) << nameOf(model) << " kept the peak without renormalizing";
}

// A sphere in front of the camera with one light; the cases vary it.
void sphereScene(Scene& scene, Camera& camera, double shininess, glm::dvec3 light) {
  scene.meshes.push_back(uvSphere(1.0, 24, 12));
  Material material;
  material.constants.shininess = shininess;
  scene.materials.push_back(material);
  scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  scene.lights.push_back({"light", light, {1, 1, 1}, 1.0});
  camera = lookingAt({0, 0.5, 3.0}, {0, 0, 0});
}

// A quad facing +Z at z = 0, seen from +Z: the centre pixel's ray is the Z axis, since the
// frame has odd sides.
void quadScene(Scene& scene, Camera& camera, glm::vec3 normal, glm::dvec3 light) {
  Mesh quad = grid(2.0, 2);
  for (glm::vec3& p : quad.positions) p = glm::vec3(p.x, -p.z, 0.0f);  // XZ plane to XY plane
  for (glm::vec3& n : quad.normals) n = normal;
  scene.meshes.push_back(quad);
  scene.materials.push_back({});
  scene.materials[0].constants.shininess = 8.0;
  scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  scene.lights.push_back({"light", light, {1, 1, 1}, 1.0});
  camera = lookingAt({0, 0, 3}, {0, 0, 0});
}

std::vector<StabilityCase> cases() {
  return {
      {"F1", "pow of a negative base: R.V < 0 over most of the sphere",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 7.3, {-3, 1, -2});
       }},
      {"F2", "n = 0: x^0 = 1 everywhere the light reaches",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 0.0, {2, 2, 3});
       }},
      {"F3", "V = -L: normals turned away, light straight behind the centre point",
       [](Scene& s, Camera& c) {
         quadScene(s, c, {0, 0, -1}, {0, 0, -2});
       },
       // The centre pixel sits exactly on the V = -L singularity; everywhere else the lobe
       // is well defined, so the comparison stays on.
       true},
      {"F4", "zero vertex normals, and a zero-area triangle",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 16.0, {2, 2, 3});
         Mesh& mesh = s.meshes[0];
         for (std::size_t i = 0; i < mesh.normals.size(); i += 5) mesh.normals[i] = glm::vec3(0.0f);
         mesh.indices.insert(mesh.indices.end(), {0, 0, 0});
       },
       false},  // a zero normal is repaired to face the eye: defined, but not the sphere
      {"F4s", "non-uniform scale: normals through the inverse transpose",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 32.0, {2, 2, 3});
         s.draws[0].worldFromLocal = glm::scale(glm::dmat4(1.0), glm::dvec3(1.6, 0.5, 1.0));
       }},
      {"F5", "coarse mesh, n = 128: the per-pixel normal must be renormalized",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 128.0, {2, 2, 3});
         s.meshes[0] = uvSphere(1.0, 8, 4);
       },
       true, expectThePeakOnlyWithARenormalizedNormal},
      {"F6", "light behind the object",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 32.0, {0.3, 0.2, -4});
       }},
      {"F7", "back faces of a double-sided quad",
       [](Scene& s, Camera& c) {
         quadScene(s, c, {0, 0, 1}, {0.5, 0.5, -2});
         s.materials[0].doubleSided = true;
         c = lookingAt({0.3, 0.2, -3}, {0, 0, 0});
       }},
      {"F8a", "n = 1e6",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 1e6, {2, 2, 3});
       },
       false},
      {"F8b", "n = 1e30, beyond any lobe a float can hold",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 1e30, {2, 2, 3});
       },
       false},
      {"F9", "n = 0.001: hypersensitive near the terminator",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 0.001, {2, 2, 3});
       },
       false},
      {"F10", "light exactly on a visible vertex",
       [](Scene& s, Camera& c) {
         quadScene(s, c, {0, 0, 1}, {0, 0, 0});
       }},
      {"F11", "light at the centre of the sphere",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 32.0, {0, 0, 0});
       }},
      {"F17", "vertex intensity far above 1: clamped once, at output",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 8.0, {2, 2, 3});
         s.lights[0].intensity = 6.0;
       }},
      {"F18", "a rim light: the terminator crosses the visible half (see FailureFigures.F18)",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 16.0, {-3.0, 0.3, -2.0});
       }},
      {"F18b", "the same under (4b) and (10e): S times N.L, Blinn's exact factor",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 16.0, {-3.0, 0.3, -2.0});
         s.materials[0].constants.form = {true, true};
       }},
      {"F19", "a light 0.3 above a two-triangle floor",
       [](Scene& s, Camera& c) {
         quadScene(s, c, {0, 0, 1}, {0, 0, 0.3});
       }},
      {"F20", "a coarse sphere whose interpolated normals face away at the silhouette",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 32.0, {2, 2, 3});
         s.meshes[0] = uvSphere(1.0, 8, 4);
       }},
      {"L0", "no lights: ambient only",
       [](Scene& s, Camera& c) {
         sphereScene(s, c, 32.0, {2, 2, 3});
         s.lights.clear();
       }},
  };
}

class Stability : public ::testing::TestWithParam<std::tuple<int, ShadingModel>> {};

TEST_P(Stability, NoNonFiniteValueAndAgreementWithTheReference) {
  const auto [index, model] = GetParam();
  const StabilityCase stabilityCase = cases()[std::size_t(index)];
  Scene scene;
  Camera camera;
  stabilityCase.build(scene, camera);
  const int width = kWidth, height = kHeight;

  const std::vector<float> pixels = test::renderRgba32F(scene, camera, model, width, height);
  std::size_t nonFinite = 0;
  for (float value : pixels) nonFinite += std::isfinite(value) ? 0 : 1;
  EXPECT_EQ(nonFinite, 0u) << stabilityCase.id << " (" << stabilityCase.description << ")";
  if (stabilityCase.expect) stabilityCase.expect(model, scene, camera, pixels);

  if (!stabilityCase.compareWithReference) return;
  const auto expected = reference::render(scene, camera, model, width, height);
  const auto interior = reference::interiorPixels(expected);
  int maxLevels = 0;
  // Above 1, unclamped and relative: the 8-bit levels of such a value are all 255 whatever it
  // was (F17's point), and the RGBA32F target keeps it. 2%: F10's light on the surface, where
  // L turns fastest, reaches 1.04% on llvmpipe; a clamp in the wrong place is off by tens.
  double worstRelative = 0.0;
  std::size_t compared = 0, aboveOne = 0;
  for (std::size_t i = 0; i < interior.size(); ++i) {
    if (!interior[i]) continue;
    ++compared;
    aboveOne += glm::any(glm::greaterThan(expected.color[i], glm::dvec3(1.0))) ? 1 : 0;
    for (int c = 0; c < 3; ++c) {
      const double actual = double(pixels[4 * i + c]), wanted = expected.color[i][c];
      maxLevels = std::max(
          maxLevels, std::abs(int(reference::toByte(actual)) - int(reference::toByte(wanted))));
      if (wanted <= 1.0) continue;
      worstRelative = std::max(worstRelative, std::abs(actual - wanted) / wanted);
    }
  }
  EXPECT_GT(compared, std::size_t(width * height) / 10) << stabilityCase.id;
  EXPECT_LE(maxLevels, 2) << stabilityCase.id << " (" << stabilityCase.description << ") on "
                          << test::glDescription();
  EXPECT_LE(worstRelative, 0.02) << stabilityCase.id << ": values above 1, unclamped";
  if (stabilityCase.id == "F17") {
    EXPECT_GT(aboveOne, compared / 10) << "F17 exceeds 1 on too few pixels";
  }
}

INSTANTIATE_TEST_SUITE_P(EveryCaseAndProgram, Stability,
                         ::testing::Combine(::testing::Range(0, int(cases().size())),
                                            ::testing::ValuesIn(kAllShadingModels)),
                         [](const auto& testInfo) {
                           std::string name = cases()[std::size_t(std::get<0>(testInfo.param))].id +
                                              "_" +
                                              std::string(nameOf(std::get<1>(testInfo.param)));
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace illum
