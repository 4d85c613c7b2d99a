// SPDX-License-Identifier: MIT
// 2,000 frames in one process: memory stays flat and the GL objects held stay the same.
#include "core/process_stats.h"
#include "gl_support.h"
#include "scene/default_scene.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace illum {
namespace {

// Allowed RSS growth between frame 100 (everything warmed up, every program compiled) and
// frame 2,000. A leak of one small buffer per frame would already exceed it.
constexpr std::size_t kMaxGrowthKiB = 2048;

TEST(LongRun, TwoThousandFramesKeepMemoryAndObjectsFlat) {
  Scene scene = defaultScene();
  const Camera camera = sceneCamera(scene);
  auto target = gl::RenderTarget::create(64, 36, gl::ColorFormat::Rgba8);
  ASSERT_TRUE(target);
  Renderer renderer;
  renderer.upload(scene);
  std::size_t rssAt100 = 0;
  long objectsAt100 = 0;
  std::vector<std::uint8_t> pixels;
  for (int frame = 1; frame <= 2000; ++frame) {
    // The lights orbit and the program changes every frame, as in a lecture.
    const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), 0.01, glm::dvec3(0, 1, 0));
    for (Light& light : scene.lights)
      light.positionWorld = glm::dvec3(turn * glm::dvec4(light.positionWorld, 1.0));
    target->bind();
    ASSERT_TRUE(renderer.draw(scene, camera,
                              kAllShadingModels[std::size_t(frame) % kAllShadingModels.size()],
                              {0, 0, 64, 36}));
    pixels = target->readRgba8();
    if (frame == 100) {
      rssAt100 = residentKiB();
      objectsAt100 = gl::liveObjectCount();
    }
  }
  const std::size_t rssAt2000 = residentKiB();
  std::printf("RSS after 100 frames %zu KiB, after 2000 frames %zu KiB; GL objects %ld and %ld\n",
              rssAt100, rssAt2000, objectsAt100, gl::liveObjectCount());
  EXPECT_EQ(gl::liveObjectCount(), objectsAt100);
#if defined(ILLUM_SANITIZED)
  // ASan holds freed memory in quarantine (and this process cannot turn that off once it
  // runs), so RSS grows without a leak; LeakSanitizer checks for real leaks at exit.
  std::printf("RSS bound of %zu KiB not checked under AddressSanitizer\n", kMaxGrowthKiB);
#else
  EXPECT_LE(rssAt2000, rssAt100 + kMaxGrowthKiB);
#endif
}

}  // namespace
}  // namespace illum
