// SPDX-License-Identifier: MIT
#include "image/exr.h"

#ifdef ILLUM_HAVE_OPENEXR
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>

#include <exception>
#endif

namespace illum {

#ifdef ILLUM_HAVE_OPENEXR
namespace {

constexpr const char* kChannels[4] = {"R", "G", "B", "A"};

// Slices of an interleaved RGBA float buffer whose first row is `origin`; OpenEXR addresses
// pixel (x, y) as base + x * xStride + y * yStride, so a data window that does not start at
// 0 needs the base moved back.
Imf::FrameBuffer sliced(float* rgba, int width, int originX, int originY) {
  Imf::FrameBuffer frameBuffer;
  const std::size_t xStride = 4 * sizeof(float), yStride = xStride * std::size_t(width);
  for (int channel = 0; channel < 4; ++channel) {
    char* base = reinterpret_cast<char*>(rgba + channel) - std::ptrdiff_t(originX) * xStride -
                 std::ptrdiff_t(originY) * yStride;
    frameBuffer.insert(kChannels[channel], Imf::Slice(Imf::FLOAT, base, xStride, yStride, 1, 1,
                                                      channel == 3 ? 1.0 : 0.0));
  }
  return frameBuffer;
}

}  // namespace

bool exrSupported() {
  return true;
}

Expected<std::vector<std::uint8_t>> encodeExr(const FloatImage& image) {
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* channel : kChannels)
      header.channels().insert(channel, Imf::Channel(Imf::FLOAT));
    Imf::StdOSStream stream;
    {
      Imf::OutputFile file(stream, header, 1);  // one thread: the same bytes every time
      // OpenEXR reads through the frame buffer without writing it.
      file.setFrameBuffer(sliced(const_cast<float*>(image.rgba.data()), image.width, 0, 0));
      file.writePixels(image.height);
    }
    const std::string bytes = stream.str();
    return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
  } catch (const std::exception& error) {
    return Error{ErrorKind::OutputFailed, "--format exr", error.what()};
  }
}

Expected<FloatImage> readExr(const std::filesystem::path& path) {
  try {
    Imf::InputFile file(path.c_str(), 1);
    const Imath::Box2i window = file.header().dataWindow();
    FloatImage image;
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    image.rgba.resize(std::size_t(image.width) * image.height * 4);
    file.setFrameBuffer(sliced(image.rgba.data(), image.width, window.min.x, window.min.y));
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const std::exception& error) {
    return Error{ErrorKind::FileUnreadable, path.string(), error.what()};
  }
}

#else

bool exrSupported() {
  return false;
}

Expected<std::vector<std::uint8_t>> encodeExr(const FloatImage&) {
  return Error{ErrorKind::BadOption, "--format",
               "exr: this build has no OpenEXR (install libopenexr-dev and reconfigure)"};
}

Expected<FloatImage> readExr(const std::filesystem::path& path) {
  return Error{ErrorKind::FileUnreadable, path.string(), "this build has no OpenEXR"};
}

#endif

}  // namespace illum
