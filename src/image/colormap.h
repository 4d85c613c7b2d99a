// SPDX-License-Identifier: MIT
//
// The two colour scales `illum compare --diff` paints with.
#pragma once

#include "image/png.h"

#include <array>
#include <cstdint>
#include <vector>

namespace illum {

using Rgb8 = std::array<std::uint8_t, 3>;

// The viewer's difference scale (shaders/present.frag; ui/panel.cpp's heatColor, in float): black,
// red, yellow, white as t goes from 0 to 1, clamped outside.
Rgb8 heatRgb8(float t);

// Matplotlib's magma, the map FLIP's tool paints its error maps with: entry round(255 e).
Rgb8 magmaRgb8(float error);

// An opaque image of width x height from one value per pixel, row 0 at the top.
Image heatImage(const std::vector<float>& values, int width, int height, float scale);
Image magmaImage(const std::vector<float>& errors, int width, int height);

}  // namespace illum
