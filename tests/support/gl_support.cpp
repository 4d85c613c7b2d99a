// SPDX-License-Identifier: MIT
#include "gl_support.h"

#include "headless/headless.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

namespace illum::test {
namespace {

// Created before the first test and destroyed after the last; ILLUM_TEST_BACKEND picks the
// backend (auto by default), so the same tests can run on OSMesa too.
class GlEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    const char* name = std::getenv("ILLUM_TEST_BACKEND");
    const auto backend = backendNamed(name ? name : "auto");
    ASSERT_TRUE(backend) << "ILLUM_TEST_BACKEND must be auto, egl or osmesa";
    auto created = createHeadlessContext(*backend);
    ASSERT_TRUE(created) << created.error().line();
    context_ = std::move(created.value());
    description_ = context_->description();
    std::printf("GL tests run on %s\n", description_.c_str());
  }
  void TearDown() override { context_.reset(); }

  static std::string description_;

 private:
  std::unique_ptr<HeadlessContext> context_;
};

std::string GlEnvironment::description_;

[[maybe_unused]] auto* const environment = ::testing::AddGlobalTestEnvironment(new GlEnvironment);

gl::RenderTarget drawn(const Scene& scene, const Camera& camera, ShadingModel model, int width,
                       int height, gl::ColorFormat format) {
  auto target = gl::RenderTarget::create(width, height, format);
  EXPECT_TRUE(target) << target.error().line();
  Renderer renderer;
  renderer.upload(scene);
  target->bind();
  const Status status = renderer.draw(scene, camera, model, {0, 0, width, height});
  EXPECT_TRUE(status) << status.error().line();
  return std::move(target.value());
}

}  // namespace

const Tolerances& tolerances() {
  static const Tolerances llvmpipe{"llvmpipe", 1, 0.002, 3e-5};
  static const Tolerances other{"other", 2, 0.5, 1e-4};
  // The goldens' own renderer: llvmpipe of Mesa 22.3 (Debian 12).
  const std::string& renderer = glDescription();
  return renderer.find("llvmpipe") != std::string::npos &&
                 renderer.find("Mesa 22.3") != std::string::npos
             ? llvmpipe
             : other;
}

const std::string& glDescription() {
  return GlEnvironment::description_;
}

Image renderRgba8(const Scene& scene, const Camera& camera, ShadingModel model, int width,
                  int height) {
  return {width, height,
          drawn(scene, camera, model, width, height, gl::ColorFormat::Rgba8).readRgba8()};
}

std::vector<float> renderRgba32F(const Scene& scene, const Camera& camera, ShadingModel model,
                                 int width, int height) {
  return drawn(scene, camera, model, width, height, gl::ColorFormat::Rgba32F).readRgba32F();
}

Difference compare(const Image& frame, const reference::Frame& expected,
                   const std::vector<bool>& mask) {
  Difference result;
  double sum = 0.0;
  for (std::size_t i = 0; i < expected.color.size(); ++i) {
    if (!mask[i]) continue;
    ++result.pixels;
    for (int c = 0; c < 3; ++c) {
      const int difference =
          std::abs(int(frame.rgba[4 * i + c]) - int(reference::toByte(expected.color[i][c])));
      result.maxLevels = std::max(result.maxLevels, difference);
      sum += difference;
    }
  }
  result.meanLevels = result.pixels ? sum / (3.0 * double(result.pixels)) : 0.0;
  return result;
}

Image differenceImage(const Image& a, const Image& b, int gain) {
  Image result{a.width, a.height, std::vector<std::uint8_t>(a.rgba.size(), 255)};
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3)
      result.rgba[i] =
          std::uint8_t(std::min(255, gain * std::abs(int(a.rgba[i]) - int(b.rgba[i]))));
  return result;
}

}  // namespace illum::test
