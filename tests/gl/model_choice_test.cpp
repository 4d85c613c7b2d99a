// SPDX-License-Identifier: MIT
// --max-error on scenes it was never tuned on: the frame it picks must be within the bound of
// each material's reference, by the CPU reference, and every candidate of less work must not be.
//
// Tolerance: the choice measures against the GL's own per-pixel frames and its own interior
// mask; the CPU reference differs from them by float rounding (exact frames: within a level at a
// few pixels) and edge pixels. Both bounds get 3% of slack here, far below what any program swap
// changes: on this project's machine the closest miss is 2.9 times its bound (Gouraud on the
// shiny sphere at 30%), and the one pick that is not a reference itself (Gouraud-Blinn on the
// mixed scene at 40%) uses 0.79 of it.
#include "choice/model_choice.h"
#include "gl_support.h"
#include "scene/shapes.h"
#include "test_scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace illum {
namespace {

using test::lookingAt;

constexpr double kSlack = 1.03;

Material material(double kSpecular, double shininess, glm::dvec3 color,
                  std::optional<lighting::Lobe> reference = lighting::Lobe::Phong) {
  Material m;
  m.constants.baseColor = color;
  m.constants.kAmbient = 0.1;
  m.constants.kDiffuse = 0.6;
  m.constants.kSpecular = kSpecular;
  m.constants.shininess = shininess;
  m.reference = reference;
  return m;
}

// The first scene: a fine sphere over a floor of two triangles, a light 0.3 above it.
Scene sphereOverCoarseFloor() {
  Scene scene;
  scene.meshes = {uvSphere(1.0, 192, 96), grid(6.0, 1)};
  scene.materials = {material(0.4, 8.0, {0.8, 0.3, 0.2}), material(0.3, 8.0, {0.6, 0.6, 0.55})};
  scene.draws = {{0, 0, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 1, 0))},
                 {1, 1, glm::dmat4(1.0)}};
  scene.lights = {{"near", {1.4, 0.3, 1.2}, {1, 1, 1}, 1.0}, {"key", {-3, 4, 3}, {1, 1, 1}, 0.6}};
  scene.camera = lookingAt({0, 2.5, 5.5}, {0, 0.6, 0});
  return scene;
}

// A dull material on a fine mesh, whose author allows either lobe.
Scene dullFineSphere() {
  Scene scene;
  scene.meshes = {uvSphere(1.0, 128, 64)};
  scene.materials = {material(0.05, 4.0, {0.3, 0.6, 0.3}, std::nullopt)};
  scene.draws = {{0, 0, glm::dmat4(1.0)}};
  scene.lights = {{"key", {2, 3, 4}, {1, 1, 1}, 1.0}};
  scene.camera = lookingAt({0, 0.5, 3.2}, {0, 0, 0});
  return scene;
}

// A sharp highlight on a coarse sphere.
Scene shinyCoarseSphere() {
  Scene scene;
  scene.meshes = {uvSphere(1.0, 24, 12)};
  scene.materials = {material(0.5, 256.0, {0.2, 0.3, 0.8})};
  scene.draws = {{0, 0, glm::dmat4(1.0)}};
  scene.lights = {{"key", {2, 2, 4}, {1, 1, 1}, 1.0}, {"rim", {-3, 1, -2}, {1, 0.8, 0.6}, 0.5}};
  scene.camera = lookingAt({0, 0.3, 3.2}, {0, 0, 0});
  return scene;
}

// A double-sided floor of two triangles seen from below, lit from below by a near light: every
// pixel is a back face, drawn with -N, and Gouraud loses the pool.
Scene undersideOfADoubleSidedFloor() {
  Scene scene;
  scene.meshes = {grid(4.0, 1)};
  scene.materials = {material(0.3, 16.0, {0.6, 0.6, 0.55})};
  scene.materials[0].doubleSided = true;
  scene.draws = {{0, 0, glm::dmat4(1.0)}};
  scene.lights = {{"under", {0.3, -0.4, 0.2}, {1, 1, 1}, 1.0}};
  scene.camera = lookingAt({0, -3.0, 3.0}, {0, 0, 0});
  return scene;
}

double encoded(double linear, bool srgb) {
  const double v = std::clamp(linear, 0.0, 1.0);
  return 255.0 * (!srgb || v <= 0.0031308 ? (srgb ? 12.92 * v : v)
                                          : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055);
}

struct Measured {
  double rmseLevels = 0.0, relative = 0.0;
};

// A frame's loss against each material's reference, all in the CPU reference's terms.
Measured loss(const Scene& scene, const std::vector<double>& frame, ShadingModel model, int width,
              int height, bool srgb) {
  const Camera camera = *scene.camera;
  const reference::Frame phong =
      reference::render(scene, camera, ShadingModel::Phong, width, height);
  const reference::Frame blinn =
      reference::render(scene, camera, ShadingModel::Blinn, width, height);
  const std::vector<bool> interior = reference::interiorPixels(phong);
  double levels = 0.0, error = 0.0, norm = 0.0;
  std::size_t pixels = 0;
  for (std::size_t i = 0; i < interior.size(); ++i) {
    if (!interior[i]) continue;
    const auto lobe =
        scene.materials[scene.draws[std::size_t(phong.draw[i])].material].reference.value_or(
            programInfo(model).lobe);
    const glm::dvec3 want = (lobe == lighting::Lobe::Phong ? phong : blinn).color[i];
    for (int c = 0; c < 3; ++c) {
      const double got = frame[3 * i + std::size_t(c)];
      const double d = encoded(got, srgb) - encoded(want[c], srgb);
      levels += d * d, error += (got - want[c]) * (got - want[c]), norm += want[c] * want[c];
    }
    ++pixels;
  }
  return {std::sqrt(levels / (3.0 * double(pixels))), std::sqrt(error / norm)};
}

struct Case {
  const char* name;
  Scene (*make)();
  double budget;
  bool srgb;
  int width = 256, height = 144;
};

void PrintTo(const Case& test, std::ostream* out) {
  *out << test.name;
}

class MaxErrorOnUnseenScenes : public ::testing::TestWithParam<Case> {};

TEST_P(MaxErrorOnUnseenScenes, PicksTheCheapestFrameWithinTheBound) {
  const Case& test = GetParam();
  const int width = test.width, height = test.height;
  const Scene scene = test.make();
  std::vector<std::string> said;
  // A cache of its own, so that the cost model read below is the one the choice used.
  test::ScratchDir cache;
  auto picked =
      choice::pickForScene(scene, false, test.budget, width, height, test.srgb,
                           cache / "choice.csv", [&](const std::string& s) { said.push_back(s); });
  ASSERT_TRUE(picked) << picked.error().line();
  ASSERT_FALSE(said.empty());
  std::string log;
  for (const std::string& line : said) log += line + "\n";
  SCOPED_TRACE(log);
  EXPECT_EQ(said.back().rfind("--max-error", 0), 0u) << said.back();

  // The GL's frame of the pick, against the CPU reference.
  const std::vector<float> rgba =
      test::renderRgba32F(scene, *scene.camera, picked->model, width, height);
  std::vector<double> frame;
  for (std::size_t i = 0; i < rgba.size(); ++i)
    if (i % 4 != 3) frame.push_back(rgba[i]);
  const Measured got = loss(scene, frame, picked->model, width, height, test.srgb);
  EXPECT_LE(got.rmseLevels, kSlack * 255.0 * test.budget) << nameOf(picked->model);
  EXPECT_LE(got.relative, kSlack * test.budget) << nameOf(picked->model);

  // Every program of less work misses the bound, by the CPU reference's frame of it.
  const auto costs = choice::cachedCostModel(cache / "choice.csv");
  ASSERT_TRUE(costs);
  for (ShadingModel model : kAllShadingModels) {
    if (!programInfo(model).choosable) continue;
    // Cheaper beyond the tie: a near tie may go to the pick for its smaller error.
    if (choice::predictedMs(*costs, picked->work, model) >=
        choice::predictedMs(*costs, picked->work, picked->model) /
            (1.0 + choice::tieFraction(*costs)))
      continue;
    const reference::Frame cheaper = reference::render(scene, *scene.camera, model, width, height);
    std::vector<double> values;
    for (const glm::dvec3& c : cheaper.color) values.insert(values.end(), {c.r, c.g, c.b});
    const Measured miss = loss(scene, values, model, width, height, test.srgb);
    EXPECT_TRUE(miss.rmseLevels > 255.0 * test.budget / kSlack ||
                miss.relative > test.budget / kSlack)
        << nameOf(model) << " is cheaper than " << nameOf(picked->model)
        << " and within the bound: " << miss.rmseLevels << " levels, " << miss.relative;
  }
}

// What the choice says each candidate loses is what the CPU reference says it loses.
TEST_P(MaxErrorOnUnseenScenes, EachCandidatesLossIsTheCpuReferences) {
  const Case& test = GetParam();
  const Scene scene = test.make();
  auto measured = choice::measure({[&](double) { return scene; }, {1.0}}, test.width, test.height,
                                  test.srgb, std::nullopt);
  ASSERT_TRUE(measured) << measured.error().line();
  ASSERT_EQ(measured->candidates.size(), 4u);
  for (const choice::Candidate& candidate : measured->candidates) {
    const reference::Frame frame =
        reference::render(scene, *scene.camera, candidate.model, test.width, test.height);
    std::vector<double> values;
    for (const glm::dvec3& c : frame.color) values.insert(values.end(), {c.r, c.g, c.b});
    const Measured cpu = loss(scene, values, candidate.model, test.width, test.height, test.srgb);
    EXPECT_NEAR(candidate.loss.rmseLevels, cpu.rmseLevels, 0.1 + 0.03 * cpu.rmseLevels)
        << nameOf(candidate.model);
    EXPECT_NEAR(candidate.loss.relative, cpu.relative, 0.002 + 0.03 * cpu.relative)
        << nameOf(candidate.model);
  }
}

INSTANTIATE_TEST_SUITE_P(
    UnseenScenes, MaxErrorOnUnseenScenes,
    ::testing::Values(Case{"mixed_tight", sphereOverCoarseFloor, 0.02, true, 640, 360},
                      Case{"mixed_loose", sphereOverCoarseFloor, 0.4, true, 640, 360},
                      Case{"dull_tight", dullFineSphere, 0.005, false},
                      Case{"dull_loose", dullFineSphere, 0.02, false},
                      Case{"shiny_tight", shinyCoarseSphere, 0.02, true},
                      Case{"shiny_loose", shinyCoarseSphere, 0.3, false},
                      Case{"underside_tight", undersideOfADoubleSidedFloor, 0.05, true}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace illum
