// SPDX-License-Identifier: MIT
#include "image/png.h"

#include "core/atomic_file.h"

#include <libdeflate.h>
#include <cmath>

#include <cassert>
#include <cstring>
#include <memory>

namespace illum {
namespace {

constexpr std::uint32_t kLinearGamma = 100000;
constexpr std::uint32_t kSrgbGamma = 45455;

void putBigEndian(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(std::uint8_t(value >> shift));
}

void putChunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data,
              std::size_t length) {
  putBigEndian(out, std::uint32_t(length));
  const std::size_t typeStart = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + length);
  // The CRC covers the type and the data.
  putBigEndian(out, libdeflate_crc32(0, out.data() + typeStart, length + 4));
}

// Deflates the scanlines (each led by its filter byte) and wraps them in IHDR, the colour
// chunks, IDAT and IEND.
std::vector<std::uint8_t> assemblePng(int width, int height, int bitDepth,
                                      const std::vector<std::uint8_t>& scanlines, bool srgb) {
  std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> compressor(
      libdeflate_alloc_compressor(1), libdeflate_free_compressor);
  std::vector<std::uint8_t> compressed(
      libdeflate_zlib_compress_bound(compressor.get(), scanlines.size()));
  compressed.resize(libdeflate_zlib_compress(compressor.get(), scanlines.data(), scanlines.size(),
                                             compressed.data(), compressed.size()));

  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  putBigEndian(header, std::uint32_t(width));
  putBigEndian(header, std::uint32_t(height));
  // RGB, deflate, no filter, no interlace
  header.insert(header.end(), {std::uint8_t(bitDepth), 2, 0, 0, 0});
  putChunk(png, "IHDR", header.data(), header.size());
  // gAMA holds the file's gamma times 100000: 1/2.2 for sRGB, 1 for linear values.
  std::vector<std::uint8_t> gamma;
  putBigEndian(gamma, srgb ? kSrgbGamma : kLinearGamma);
  if (srgb) {
    const std::uint8_t perceptual = 0;
    putChunk(png, "sRGB", &perceptual, 1);
  }
  putChunk(png, "gAMA", gamma.data(), gamma.size());
  putChunk(png, "IDAT", compressed.data(), compressed.size());
  putChunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image, bool srgb) {
  assert(image.rgba.size() == std::size_t(image.width) * image.height * 4);
  const std::size_t rowBytes = 1 + std::size_t(image.width) * 3;
  std::vector<std::uint8_t> scanlines(rowBytes * image.height);
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* row = scanlines.data() + y * rowBytes;
    const std::uint8_t* source = image.rgba.data() + std::size_t(y) * image.width * 4;
    row[0] = 0;  // filter type None
    for (int x = 0; x < image.width; ++x) std::memcpy(row + 1 + 3 * x, source + 4 * x, 3);
  }
  return assemblePng(image.width, image.height, 8, scanlines, srgb);
}

std::vector<std::uint8_t> encodePng16(const Image16& image, bool srgb) {
  assert(image.rgba.size() == std::size_t(image.width) * image.height * 4);
  const std::size_t rowBytes = 1 + std::size_t(image.width) * 6;
  std::vector<std::uint8_t> scanlines(rowBytes * image.height);
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* row = scanlines.data() + y * rowBytes;
    const std::uint16_t* source = image.rgba.data() + std::size_t(y) * image.width * 4;
    row[0] = 0;  // filter type None
    for (int x = 0; x < image.width; ++x)
      for (int channel = 0; channel < 3; ++channel) {
        const std::uint16_t sample = source[4 * x + channel];
        row[1 + 6 * x + 2 * channel] = std::uint8_t(sample >> 8);
        row[2 + 6 * x + 2 * channel] = std::uint8_t(sample & 0xff);
      }
  }
  return assemblePng(image.width, image.height, 16, scanlines, srgb);
}

Status writePng(const std::filesystem::path& path, const Image& image, bool srgb) {
  return writeFileAtomically(path, encodePng(image, srgb));
}

double srgbEncoded(double linear) {
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

}  // namespace illum
