// SPDX-License-Identifier: MIT
//
// `--format exr`: float frames as OpenEXR, the linear RGBA32F target as it was read back, with
// nothing clamped or rounded. Compiled in when the build finds OpenEXR (ILLUM_HAVE_OPENEXR).
#pragma once

#include "core/error.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace illum {

// A float RGBA image, row 0 at the top.
struct FloatImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgba;
};

// Whether this build can write EXR at all.
bool exrSupported();

// A scanline EXR with R, G, B and A as 32-bit floats, ZIP-compressed (lossless), row 0 at the
// top. Fails with BadOption naming --format in a build without OpenEXR.
Expected<std::vector<std::uint8_t>> encodeExr(const FloatImage& image);

// For the tests and tools: OpenEXR's own reader, any scanline file with R, G, B (and A).
Expected<FloatImage> readExr(const std::filesystem::path& path);

}  // namespace illum
