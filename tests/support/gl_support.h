// SPDX-License-Identifier: MIT
//
// The GL tier: one headless context for the whole test binary, and frames rendered through
// the real Renderer into an offscreen target.
#pragma once

#include "gl/render_target.h"
#include "image/png.h"
#include "reference/reference_renderer.h"
#include "render/renderer.h"

#include <string>
#include <vector>

namespace illum::test {

// GL_RENDERER and GL_VERSION of the context the tests run on, for failure messages.
const std::string& glDescription();

// How close the GL must come to the CPU reference. The "llvmpipe" profile is what the suite is
// calibrated on (Mesa 22.3's llvmpipe, Debian 12), at a small factor of what it shows: exact
// frames max 1 level and mean 8e-5 levels over interior pixels, the GLSL twins 8.9e-6
// relative. A uniform bias of 0.1 level (about one pixel in ten a level off) fails it. Any
// other renderer (another Mesa driver, a GPU) gets the looser "other" profile.
struct Tolerances {
  const char* profile;
  int frameMaxLevels;
  double frameMeanLevels;
  double twinRelative;
};
const Tolerances& tolerances();

Image renderRgba8(const Scene& scene, const Camera& camera, ShadingModel model, int width,
                  int height);
// Unclamped floats, RGBA, row 0 at the top.
std::vector<float> renderRgba32F(const Scene& scene, const Camera& camera, ShadingModel model,
                                 int width, int height);

struct Difference {
  int maxLevels = 0;        // largest channel difference, in 8-bit levels
  double meanLevels = 0.0;  // mean channel difference over the pixels compared
  std::size_t pixels = 0;   // how many pixels were compared
};

// Compares a frame with the CPU reference on the pixels where mask is true.
Difference compare(const Image& frame, const reference::Frame& expected,
                   const std::vector<bool>& mask);

// A picture of where two frames differ: each channel's difference times `gain`.
Image differenceImage(const Image& a, const Image& b, int gain);

}  // namespace illum::test
