// SPDX-License-Identifier: MIT
// illum's PNG encoder, read back by libpng: an independent decoder.
#include "image/png.h"
#include "core/atomic_file.h"
#include "scene/scene.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <png.h>
#include <zlib.h>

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

// A write that fails part-way (a full disk, simulated deterministically) must leave the old
// file whole: illum writes a new file and links it into place, never into the old one.
TEST(AtomicFile, AWriteThatFailsPartWayLeavesTheOldFileWhole) {
  test::ScratchDir scratch;
  const auto path = scratch / "frame.bin";
  ASSERT_TRUE(writeFileAtomically(path, std::string("the old frame, whole")));
  for (std::size_t after : {0u, 1u, 7u, 4095u}) {
    failWritesAfterBytesForTesting(after);
    const Status status = writeFileAtomically(path, std::string(10000, 'n'));
    failWritesAfterBytesForTesting(std::nullopt);
    ASSERT_FALSE(status) << "the injected failure after " << after << " bytes did not fail";
    EXPECT_EQ(status.error().message, "No space left on device");
    std::ifstream in(path, std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "the old frame, whole")
        << "after " << after << " bytes the old file was changed";
    EXPECT_EQ(test::entryCount(scratch.path()), 1u) << "a temporary was left";
  }
  const auto fresh = scratch / "new.bin";
  failWritesAfterBytesForTesting(3);
  EXPECT_FALSE(writeFileAtomically(fresh, std::string("never half")));
  failWritesAfterBytesForTesting(std::nullopt);
  EXPECT_FALSE(std::filesystem::exists(fresh)) << "a half-written file got its name";
}

// readPng, illum's decoder, against the encoder and against libpng's writer.

void writeBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

TEST(PngReader, ReadsWhatTheEncoderWrote) {
  test::ScratchDir scratch;
  const Image image = gradient(37, 21);
  ASSERT_TRUE(writePng(scratch / "a.png", image, true));
  const auto decoded = readPng(scratch / "a.png");
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->width, 37);
  EXPECT_EQ(decoded->height, 21);
  EXPECT_EQ(decoded->rgba, image.rgba);
}

// The 16-bit path (render --format png16, another tool's 16-bit PNG): each sample scaled to
// 8 bits, k * 257 to k exactly.
TEST(PngReader, ScalesSixteenBitSamplesToEightBits) {
  test::ScratchDir scratch;
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = 5;
  png.height = 1;
  png.format = PNG_FORMAT_LINEAR_RGB;
  std::vector<std::uint16_t> samples;
  const std::vector<int> levels = {0, 1, 128, 200, 255};
  for (int level : levels) samples.insert(samples.end(), 3, std::uint16_t(level * 257));
  const std::string path = (scratch / "sixteen.png").string();
  ASSERT_TRUE(png_image_write_to_file(&png, path.c_str(), 0, samples.data(), 0, nullptr));
  const auto decoded = readPng(path);
  ASSERT_TRUE(decoded) << "a 16-bit PNG: " << decoded.error().line();
  ASSERT_EQ(decoded->rgba.size(), 20u);
  for (std::size_t i = 0; i < levels.size(); ++i)
    EXPECT_EQ(decoded->rgba[4 * i], levels[i]) << "pixel " << i;
  // illum's own png16 frames read back the same way.
  Image16 ours{2, 1, {0, 257 * 10, 65535, 65535, 257 * 128, 257 * 129, 0, 65535}};
  std::ofstream(scratch / "ours.png", std::ios::binary) << [&] {
    const auto bytes = encodePng16(ours, false);
    return std::string(bytes.begin(), bytes.end());
  }();
  const auto back = readPng(scratch / "ours.png");
  ASSERT_TRUE(back) << back.error().line();
  EXPECT_EQ(back->rgba, (std::vector<std::uint8_t>{0, 10, 255, 255, 128, 129, 0, 255}));
}

TEST(PngReader, ExpandsGreyToOpaqueRgba) {
  // A file from libpng's own writer, 8-bit grey: each value copied into R, G and B.
  test::ScratchDir scratch;
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = 3;
  png.height = 1;
  png.format = PNG_FORMAT_GRAY;
  png.flags = 0;
  const std::uint8_t grey[3] = {0, 100, 255};
  const std::string path = (scratch / "grey.png").string();
  ASSERT_TRUE(png_image_write_to_file(&png, path.c_str(), 0, grey, 0, nullptr));
  const auto decoded = readPng(path);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->rgba,
            (std::vector<std::uint8_t>{0, 0, 0, 255, 100, 100, 100, 255, 255, 255, 255, 255}));
}

TEST(PngReader, CorruptFilesAreErrorsNamingTheFile) {
  test::ScratchDir scratch;
  const std::vector<std::uint8_t> good = encodePng(gradient(64, 64), false);
  struct Case {
    std::string name;
    std::vector<std::uint8_t> bytes;
    std::string message;  // the line starts with it
  };
  std::vector<std::uint8_t> truncated(good.begin(), good.begin() + std::ptrdiff_t(good.size() / 2));
  std::vector<std::uint8_t> badCrc = good;
  badCrc[29] ^= 0xff;  // inside IHDR's CRC
  std::vector<std::uint8_t> huge = good;
  // Width 20000 with a correct CRC: refused before any pixel memory is allocated.
  huge[16] = 0, huge[17] = 0, huge[18] = 0x4e, huge[19] = 0x20;
  const auto crc = std::uint32_t(crc32(0, huge.data() + 12, 17));
  for (int i = 0; i < 4; ++i) huge[29 + i] = std::uint8_t(crc >> (24 - 8 * i));
  const std::vector<Case> cases = {
      {"empty.png", {}, "not a PNG file"},
      {"text.png", {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'}, "not a PNG file"},
      {"truncated.png", truncated, "corrupt PNG: "},
      {"crc.png", badCrc, "corrupt PNG: IHDR: CRC error"},
      {"huge.png", huge, "corrupt PNG: larger than 16384 pixels on a side"},
  };
  for (const Case& c : cases) {
    writeBytes(scratch / c.name, c.bytes);
    const auto decoded = readPng(scratch / c.name);
    ASSERT_FALSE(decoded) << c.name;
    EXPECT_EQ(decoded.error().kind, ErrorKind::FileUnreadable);
    const std::string expected = "illum: error: " + (scratch / c.name).string() + ": " + c.message;
    EXPECT_EQ(decoded.error().line().rfind(expected, 0), 0u) << decoded.error().line();
  }
}

TEST(PngReader, AMissingFileIsFileNotFound) {
  const auto decoded = readPng("/nonexistent/a.png");
  ASSERT_FALSE(decoded);
  EXPECT_EQ(decoded.error().line(), "illum: error: /nonexistent/a.png: no such file");
}

// (13), the sRGB transfer function, at values from the sRGB standard's own tables.
TEST(Png, SrgbEncodingIsTheStandardsCurve) {
  EXPECT_NEAR(srgbEncoded(0.5), 0.735357, 1e-6);
  EXPECT_NEAR(srgbEncoded(0.2), 0.484529, 1e-6);
  EXPECT_NEAR(srgbEncoded(0.001), 0.01292, 1e-9);  // the linear toe
  EXPECT_DOUBLE_EQ(srgbEncoded(1.0), 1.0);
}

// docs/shaders.md: a host writing sRGB clears to illum's background encoded, about
// (0.31, 0.31, 0.35).
TEST(Png, TheDocumentedSrgbClearColourIsTheBackgroundEncoded) {
  const glm::dvec3 background = Scene{}.background;
  const double documented[] = {0.31, 0.31, 0.35};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(srgbEncoded(background[c]), documented[c], 0.005) << c;
}

}  // namespace
}  // namespace illum
