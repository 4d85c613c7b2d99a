// SPDX-License-Identifier: MIT
// The natural baseline for per-vertex lighting: gouraud-blinn with normalization off must
// draw what Mesa's legacy fixed-function pipeline draws (glLight, glMaterial, local viewer)
// within 1/255. Its own binary, since it needs a compatibility-profile context.
#include "bench/fixed_function.h"
#include "gl/render_target.h"
#include "reference/reference_renderer.h"
#include "scene/shapes.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace illum {
namespace {

std::unique_ptr<HeadlessContext> gContext;

// Values stay below 1 at every vertex: the legacy pipeline clamps per vertex, illum once at
// output (docs/stability.md F17), and the two agree only where neither clamps.
Scene peerScene(int lights, double shininess) {
  Scene scene;
  scene.meshes.push_back(uvSphere(1.0, 40, 20));
  Material material;
  material.constants.baseColor = {0.8, 0.5, 0.3};
  material.constants.kAmbient = 0.1;
  material.constants.kDiffuse = 0.5;
  material.constants.kSpecular = 0.35;
  material.constants.shininess = shininess;
  material.constants.normalized = false;
  scene.materials.push_back(material);
  scene.draws.push_back({0, 0, glm::translate(glm::dmat4(1.0), glm::dvec3(0.1, -0.05, 0.0))});
  scene.ambient = glm::dvec3(0.8);
  for (int j = 0; j < lights; ++j)
    scene.lights.push_back(
        {"l", {2.0 * std::cos(j * 2.1), 1.5 + 0.3 * j, 3.0 - j}, {1.0, 0.9, 0.8}, 0.9 / lights});
  Camera camera;
  camera.yfov = 0.8;
  camera.znear = 0.5;
  camera.zfar = 20.0;
  camera.worldFromCamera =
      glm::inverse(glm::lookAt(glm::dvec3(0.3, 0.8, 3.5), glm::dvec3(0.0), glm::dvec3(0, 1, 0)));
  scene.camera = camera;
  return scene;
}

class FixedFunction : public ::testing::TestWithParam<std::pair<int, double>> {};

TEST_P(FixedFunction, GouraudBlinnMatchesTheLegacyPipeline) {
  const auto [lights, shininess] = GetParam();
  auto peer = bench::FixedFunctionPeer::load(*gContext);
  ASSERT_TRUE(peer) << peer.error().line();
  const Scene scene = peerScene(lights, shininess);
  const int width = 160, height = 120;
  auto target = gl::RenderTarget::create(width, height, gl::ColorFormat::Rgba8);
  ASSERT_TRUE(target);
  Renderer renderer;
  renderer.upload(scene);
  target->bind();
  ASSERT_TRUE(
      renderer.draw(scene, *scene.camera, ShadingModel::GouraudBlinn, {0, 0, width, height}));
  const auto ours = target->readRgba8();
  target->bind();
  peer->draw(scene, *scene.camera, {0, 0, width, height});
  const auto legacy = target->readRgba8();

  // Interior pixels only: the two pipelines compose the matrices in different precision,
  // which can move a silhouette pixel.
  const auto interior = reference::interiorPixels(
      reference::render(scene, *scene.camera, ShadingModel::GouraudBlinn, width, height));
  int maxLevels = 0;
  std::size_t compared = 0, lit = 0;
  for (std::size_t i = 0; i < interior.size(); ++i) {
    if (!interior[i]) continue;
    ++compared;
    lit += ours[4 * i] > 60;
    for (int c = 0; c < 3; ++c)
      maxLevels = std::max(maxLevels, std::abs(int(ours[4 * i + c]) - int(legacy[4 * i + c])));
  }
  EXPECT_GT(compared, std::size_t(width * height) / 5);
  EXPECT_GT(lit, compared / 4) << "too dark to compare anything";
  EXPECT_LE(maxLevels, 1) << lights << " lights, n = " << shininess;
}

INSTANTIATE_TEST_SUITE_P(Scenes, FixedFunction,
                         ::testing::Values(std::pair{1, 8.0}, std::pair{2, 32.0},
                                           std::pair{4, 100.0}));

}  // namespace
}  // namespace illum

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  auto context =
      illum::createHeadlessContext(illum::Backend::Egl, nullptr, illum::GlProfile::Compatibility);
  if (!context) {
    std::fprintf(stderr, "%s\n", context.error().line().c_str());
    return 1;
  }
  illum::gContext = std::move(context.value());
  std::printf("peer tests run on %s\n", illum::gContext->description().c_str());
  const int result = RUN_ALL_TESTS();
  illum::gContext.reset();
  return result;
}
