// SPDX-License-Identifier: MIT
// illum's PNG encoder, read back by libpng: an independent decoder.
#include "image/png.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace illum {
namespace {

Image gradient(int width, int height) {
  Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* pixel = &image.rgba[(std::size_t(y) * width + x) * 4];
      pixel[0] = std::uint8_t(x * 7);
      pixel[1] = std::uint8_t(y * 13);
      pixel[2] = std::uint8_t(x ^ y);
      pixel[3] = 255;
    }
  }
  return image;
}

TEST(Png, RoundTripsThroughLibpng) {
  test::ScratchDir scratch;
  const Image image = gradient(37, 21);  // odd sizes catch row-stride mistakes
  ASSERT_TRUE(writePng(scratch / "a.png", image, false));
  const auto decoded = test::readPng(scratch / "a.png");
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->width, 37);
  EXPECT_EQ(decoded->height, 21);
  EXPECT_EQ(decoded->rgba, image.rgba);
}

TEST(Png, SrgbChunkOnlyWhenAsked) {
  const Image image = gradient(4, 4);
  const auto hasChunk = [](const std::vector<std::uint8_t>& png) {
    const std::string text(png.begin(), png.end());
    return text.find("sRGB") != std::string::npos;
  };
  EXPECT_FALSE(hasChunk(encodePng(image, false)));
  EXPECT_TRUE(hasChunk(encodePng(image, true)));
}

TEST(Png, FailedWriteLeavesNothing) {
  test::ScratchDir scratch;
  const Status status = writePng(scratch / "missing" / "a.png", gradient(2, 2), false);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().kind, ErrorKind::OutputFailed);
  EXPECT_EQ(test::entryCount(scratch.path()), 0u);
}

TEST(Png, WriteToAFullDiskFailsCleanly) {
  // /dev/full accepts the open and refuses every byte with ENOSPC. It must be written in
  // place: renaming a temporary over it would replace the device node (as root, it would).
  const Status status = writePng("/dev/full", gradient(64, 64), false);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().line(), "illum: error: /dev/full: No space left on device");
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full"));
}

TEST(Png, ReplacesAnExistingFileWhole) {
  test::ScratchDir scratch;
  ASSERT_TRUE(writePng(scratch / "a.png", gradient(8, 8), false));
  ASSERT_TRUE(writePng(scratch / "a.png", gradient(3, 3), false));
  EXPECT_EQ(test::readPng(scratch / "a.png")->width, 3);
  EXPECT_EQ(test::entryCount(scratch.path()), 1u);  // no temporary left behind
}

}  // namespace
}  // namespace illum
