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

// A 16-bit RGBA image, row 0 at the top (`--format png16`).
struct Image16 {
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> rgba;
};

// docs/model.md (13): the sRGB curve e(x), for x in [0, 1].
double srgbEncoded(double linear);

// Encodes as an 8-bit RGB PNG (alpha is always opaque in illum's frames and is dropped).
// Tuned for speed: no row filters and the fastest deflate level, which at 1080p is about ten
// times faster than a default encoder for files about twice the size. With srgb the file
// carries an sRGB chunk (and gAMA 45455, which the PNG spec asks of sRGB writers for decoders
// that predate sRGB); without it a gAMA chunk of 1.0 (100000), since the values are linear:
// viewers that honour gAMA (Chromium, ImageMagick) then show them as intended
// instead of too dark.
std::vector<std::uint8_t> encodePng(const Image& image, bool srgb);
// The same for 16 bits per sample, big-endian as PNG stores them.
std::vector<std::uint8_t> encodePng16(const Image16& image, bool srgb);

Status writePng(const std::filesystem::path& path, const Image& image, bool srgb);

// The largest side readPng accepts, checked before anything is allocated: a corrupt or hostile
// header cannot ask for gigabytes.
constexpr int kMaxPngSide = 16384;

// Decodes any PNG into 8-bit RGBA with the stored values as they are: no gamma or colour
// conversion (gAMA, sRGB and iCCP chunks are ignored), so a linear frame reads back as the
// numbers illum wrote. Palette, grey and alpha-less files are expanded; 16-bit samples are
// rounded to 8 bits, which is all `illum compare` needs. Never crashes on a corrupt file: the
// Error (FileNotFound or FileUnreadable) names the file and what libpng found wrong.
Expected<Image> readPng(const std::filesystem::path& path);

// A PNG's width and height from its header alone, so that a frame of the wrong size is refused
// before a 16384x16384 one is decoded whole. Errors as readPng's.
struct ImageSize {
  int width = 0, height = 0;
  bool operator==(const ImageSize& other) const {
    return width == other.width && height == other.height;
  }
  std::string text() const { return std::to_string(width) + "x" + std::to_string(height); }
};
Expected<ImageSize> readPngSize(const std::filesystem::path& path);

// The same from bytes in memory (a glTF image), at most maxPixels pixels, checked before the
// image is allocated. The Error (BadScene, no subject) says what is wrong.
Expected<Image> decodePngBytes(const unsigned char* bytes, std::size_t size, std::size_t maxPixels);

// A baseline or progressive JPEG from bytes in memory, as 8-bit RGBA (alpha 255), at most
// maxPixels pixels, checked before anything is allocated. libjpeg-turbo decodes it.
Expected<Image> decodeJpegBytes(const unsigned char* bytes, std::size_t size,
                                std::size_t maxPixels);

}  // namespace illum
