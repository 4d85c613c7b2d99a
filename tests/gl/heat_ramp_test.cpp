// SPDX-License-Identifier: MIT
//
// One heat ramp: the difference pane (shaders/present.frag) and the legend the panel and the
// picture draw (heatColor) give each difference the same colour.
#include "ui/heat_ramp.h"
#include "gl/render_target.h"
#include "render/presenter.h"
#include "render/shader_library.h"

#include "gl/gl.h"
#include "gl/pass_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace illum {
namespace {

TEST(HeatRamp, ThePaneAndItsLegendAgreeAtEveryDifference) {
  constexpr int kWidth = 256, kHeight = 4;
  auto frame = gl::RenderTarget::create(kWidth, kHeight, gl::ColorFormat::Rgba32F);
  auto reference = gl::RenderTarget::create(kWidth, kHeight, gl::ColorFormat::Rgba32F);
  auto shown = gl::RenderTarget::create(kWidth, kHeight, gl::ColorFormat::Rgba8);
  ASSERT_TRUE(frame && reference && shown);
  // Column x differs from the reference by x / 255 in green: t = x / 255 at a scale of 1.
  frame->bind();
  glEnable(GL_SCISSOR_TEST);
  for (int x = 0; x < kWidth; ++x) {
    glScissor(x, 0, 1, kHeight);
    glClearColor(0.0f, float(x) / 255.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  reference->bind();
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  auto presenter = Presenter::create(embeddedShaderFiles());
  ASSERT_TRUE(presenter) << presenter.error().line();
  shown->bind();
  gl::PassState::over(0, 0, kWidth, kHeight).apply();
  PresentOptions options;
  options.showDifference = true;
  options.differenceScale = 1.0f;
  presenter->present(frame->colorTexture(), reference->colorTexture(), {0, 0, kWidth, kHeight},
                     options);
  const std::vector<std::uint8_t> rgba = shown->readRgba8();
  for (int x = 0; x < kWidth; ++x) {
    const glm::vec3 legend = heatColor(float(x) / 255.0f);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(double(rgba[std::size_t(x) * 4 + std::size_t(c)]), 255.0 * legend[c], 1.0)
          << "difference " << x << " levels, channel " << c;
  }
}

}  // namespace
}  // namespace illum
