// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace illum {

// An 8-bit RGBA image, row 0 at the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

// Encodes as an 8-bit RGB PNG (alpha is always opaque in illum's frames and is dropped).
// Tuned for speed: no row filters and the fastest deflate level, which at 1080p is about ten
// times faster than a default encoder for files about twice the size. With srgb the file
// carries an sRGB chunk; without it, no colour chunk, since the values are linear.
std::vector<std::uint8_t> encodePng(const Image& image, bool srgb);

Status writePng(const std::filesystem::path& path, const Image& image, bool srgb);

}  // namespace illum
