// SPDX-License-Identifier: MIT
// The pieces of `illum render` for CI without a GL: the options, the shard split, the golden
// names, and the PNG colour chunks and 16-bit samples, read back by libpng and zlib.
#include "batch/render_batch.h"
#include "image/png.h"
#include "options.h"
#include "render/golden_check.h"
#include "render_options.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <png.h>
#include <zlib.h>

#include <fstream>
#include <map>
#include <set>

namespace illum {
namespace {

Expected<CommandLine> parse(std::vector<std::string> arguments) {
  return parseCommandLine(arguments);
}

TEST(CiOptions, RenderTakesManyScenesAndTheCiOptions) {
  auto result = parse({"render", "a.gltf", "dir", "b.glb", "--shard=2/5", "--check", "goldens",
                       "--update", "--max", "3", "--flip=0.05", "--junit", "r.xml", "--timings"});
  ASSERT_TRUE(result) << result.error().line();
  const RenderJob& job = result->render;
  EXPECT_EQ(job.scenes, (std::vector<std::filesystem::path>{"a.gltf", "dir", "b.glb"}));
  ASSERT_TRUE(job.shard);
  EXPECT_EQ(job.shard->index, 2);
  EXPECT_EQ(job.shard->count, 5);
  ASSERT_TRUE(job.check);
  EXPECT_EQ(job.check->goldenDir, "goldens");
  EXPECT_TRUE(job.check->update);
  EXPECT_EQ(job.check->thresholds.max, 3.0);
  EXPECT_EQ(job.check->thresholds.flipMean, 0.05);
  EXPECT_FALSE(job.check->thresholds.mean);
  EXPECT_EQ(job.check->junit, std::filesystem::path("r.xml"));
  EXPECT_TRUE(job.timings);
  EXPECT_EQ(job.format, FrameFormat::Png);
}

TEST(CiOptions, AGivenThresholdAddsToTheDefaultsUnlessOnlyTheGivenCount) {
  CompareThresholds given;
  given.max = 5.0;
  given.flipMean = 0.1;
  const CompareThresholds both = thresholdsInEffect(given, false);
  EXPECT_EQ(both.max, 5.0);
  EXPECT_EQ(both.mean, 0.01);  // the default kept
  EXPECT_EQ(both.flipMean, 0.1);
  EXPECT_EQ(describeThresholds(both), "max 5, mean 0.01, flip 0.1");
  const CompareThresholds only = thresholdsInEffect(given, true);
  EXPECT_FALSE(only.mean);
  EXPECT_EQ(describeThresholds(thresholdsInEffect({}, false)), "max 2, mean 0.01");
  auto compare = parse({"compare", "a.png", "b.png", "--p99", "1"});
  ASSERT_TRUE(compare) << compare.error().line();
  EXPECT_EQ(describeThresholds(compare->compare.options.thresholds), "max 2, mean 0.01, p99 1");
  EXPECT_FALSE(parse({"compare", "a.png", "b.png", "--thresholds-only"}));
  EXPECT_FALSE(parse({"render", "--check", "g", "--thresholds-only"}));
}

TEST(CiOptions, ModelsMayBeListed) {
  auto listed = parse({"render", "--model", "phong,gouraud-blinn"});
  ASSERT_TRUE(listed) << listed.error().line();
  EXPECT_EQ(listed->render.models,
            (std::vector<ShadingModel>{ShadingModel::Phong, ShadingModel::GouraudBlinn}));
  EXPECT_EQ(parse({"render", "--model", "phong,phong"}).error().line(),
            "illum: error: --model: 'phong' is listed twice");
  EXPECT_FALSE(parse({"render", "--model", "phong,"}));
}

TEST(CiOptions, FormatsAndBadValues) {
  auto png16 = parse({"render", "--format", "png16"});
  ASSERT_TRUE(png16);
  EXPECT_EQ(png16->render.format, FrameFormat::Png16);
  for (const auto& [arguments, subject] :
       std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"render", "--format", "jpeg"}, "--format"},
           {{"render", "--shard", "0/2"}, "--shard"},
           {{"render", "--shard", "3/2"}, "--shard"},
           {{"render", "--shard", "1/"}, "--shard"},
           {{"render", "--shard"}, "--shard"},
           {{"render", "--update"}, "--check"},
           {{"render", "--check", ".", "--p99", "-1"}, "--p99"},
           {{"render", "--check", ".", "--bad-share", "2"}, "--bad-share"},
           {{"render", "--check", ".", "--format", "png16"}, "--check"},
           {{"render", "--check="}, "--check"},
       }) {
    auto result = parse(arguments);
    ASSERT_FALSE(result) << ::testing::PrintToString(arguments);
    EXPECT_EQ(result.error().subject, subject) << result.error().line();
    EXPECT_EQ(exitCodeFor(result.error().kind), 2);
  }
}

TEST(CiOptions, ShardsAreOneBasedAsCiMatricesCount) {
  auto shard = parseShard("1/1");
  ASSERT_TRUE(shard);
  EXPECT_EQ(shard->index, 1);
  EXPECT_FALSE(parseShard("0/1"));
}

TEST(Shards, PartitionEveryCountExactly) {
  for (std::size_t scenes : {0u, 1u, 2u, 7u, 50u, 101u})
    for (int count = 1; count <= 9; ++count) {
      std::map<std::size_t, int> owner;
      std::size_t largest = 0, smallest = scenes;
      for (int index = 1; index <= count; ++index) {
        const auto mine = shardIndices(scenes, {index, count});
        largest = std::max(largest, mine.size());
        smallest = std::min(smallest, mine.size());
        for (std::size_t k : mine) {
          EXPECT_LT(k, scenes);
          EXPECT_TRUE(owner.emplace(k, index).second) << k << " is in two shards";
        }
      }
      EXPECT_EQ(owner.size(), scenes) << scenes << " scenes, " << count << " shards";
      EXPECT_LE(largest - std::min(smallest, largest), 1u) << "unbalanced";
    }
}

// The planner over a real folder: every scene of the sorted list lands in exactly one shard,
// the last one included.
TEST(Shards, ThePlanOfEveryShardTogetherHoldsEveryScene) {
  test::ScratchDir scratch;
  std::set<std::string> all;
  for (int i = 0; i < 7; ++i) {
    const std::string name = "scene-" + std::to_string(i) + ".gltf";
    std::ofstream(scratch / name) << "{}";
    all.insert((scratch / name).string());
  }
  for (int count = 1; count <= 8; ++count) {
    std::map<std::string, int> owner;
    for (int index = 1; index <= count; ++index) {
      RenderJob job;
      job.scenes = {scratch.path()};
      job.shard = Shard{index, count};
      auto plan = planBatch(job);
      ASSERT_TRUE(plan) << plan.error().line();
      EXPECT_EQ(plan->totalScenes, all.size());
      for (const BatchScene& scene : plan->scenes)
        EXPECT_TRUE(owner.emplace(scene.path.string(), index).second)
            << scene.path << " is in two shards of " << count;
    }
    for (const std::string& scene : all)
      EXPECT_EQ(owner.count(scene), 1u) << scene << " is in no shard of " << count;
  }
}

TEST(Goldens, StillsAreNamedByProgramAndOrbitsByFrame) {
  EXPECT_EQ(goldenName("", ShadingModel::Phong, 0, 1), "phong.png");
  EXPECT_EQ(goldenName("torus", ShadingModel::GouraudBlinn, 0, 1), "torus/gouraud-blinn.png");
  EXPECT_EQ(goldenName("torus", ShadingModel::Blinn, 3, 8), "torus/blinn-0003.png");
  const CompareThresholds defaults = defaultThresholds();
  EXPECT_EQ(defaults.max, 2.0);  // golden_check.h
  EXPECT_EQ(defaults.mean, 0.01);
}

struct Chunk {
  std::string type;
  std::vector<std::uint8_t> data;
  bool crcMatches = false;
};

std::uint32_t bigEndian(const std::uint8_t* bytes) {
  return std::uint32_t(bytes[0]) << 24 | std::uint32_t(bytes[1]) << 16 |
         std::uint32_t(bytes[2]) << 8 | bytes[3];
}

// Walks the chunks as the PNG spec lays them out, checking each CRC with zlib.
std::vector<Chunk> chunksOf(const std::vector<std::uint8_t>& png) {
  std::vector<Chunk> chunks;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t length = bigEndian(&png[at]);
    Chunk chunk;
    chunk.type.assign(png.begin() + at + 4, png.begin() + at + 8);
    chunk.data.assign(png.begin() + at + 8, png.begin() + at + 8 + length);
    const uLong crc = crc32(0, &png[at + 4], uInt(length + 4));
    chunk.crcMatches = crc == bigEndian(&png[at + 8 + length]);
    chunks.push_back(chunk);
    at += 12 + length;
  }
  return chunks;
}

Image flatImage() {
  return Image{3, 2, std::vector<std::uint8_t>(3 * 2 * 4, 128)};
}

TEST(PngChunks, LinearFramesSayGammaOne) {
  const auto chunks = chunksOf(encodePng(flatImage(), false));
  std::vector<std::string> types;
  for (const Chunk& chunk : chunks) {
    types.push_back(chunk.type);
    EXPECT_TRUE(chunk.crcMatches) << chunk.type;
  }
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "gAMA", "IDAT", "IEND"}));
  ASSERT_EQ(chunks[1].data.size(), 4u);
  EXPECT_EQ(bigEndian(chunks[1].data.data()), 100000u);  // gamma 1.0
}

TEST(PngChunks, SrgbFramesKeepTheSrgbChunk) {
  const auto chunks = chunksOf(encodePng(flatImage(), true));
  std::map<std::string, std::vector<std::uint8_t>> byType;
  for (const Chunk& chunk : chunks) byType[chunk.type] = chunk.data;
  ASSERT_TRUE(byType.count("sRGB"));
  EXPECT_EQ(byType["sRGB"], std::vector<std::uint8_t>{0});  // perceptual
  // The gAMA the PNG spec asks of an sRGB writer, for decoders that predate the sRGB chunk.
  ASSERT_TRUE(byType.count("gAMA"));
  EXPECT_EQ(bigEndian(byType["gAMA"].data()), 45455u);
}

TEST(PngChunks, ALibpngViewerHonoursTheLinearTag) {
  // libpng's simplified API colour-manages as a viewer does: asked for sRGB bytes, it lifts a
  // linear 0.5 (128) to about 186 (libpng converts with a 2.2 power, sRGB would give 188), and
  // leaves an sRGB-tagged 128 alone.
  for (const bool srgb : {false, true}) {
    const auto bytes = encodePng(flatImage(), srgb);
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    ASSERT_TRUE(png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()));
    image.format = PNG_FORMAT_RGBA;
    std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(image));
    ASSERT_TRUE(png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr));
    EXPECT_NEAR(pixels[0], srgb ? 128 : 187, 2) << (srgb ? "sRGB" : "linear");
  }
}

TEST(Png16, RoundTripsThroughLibpngWithEverySample) {
  Image16 image{5, 3, std::vector<std::uint16_t>(5 * 3 * 4)};
  for (std::size_t i = 0; i < image.rgba.size(); ++i)
    image.rgba[i] = i % 4 == 3 ? 65535 : std::uint16_t(i * 4099 + 1);  // low bytes set
  const auto bytes = encodePng16(image, false);
  png_image decoded{};
  decoded.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&decoded, bytes.data(), bytes.size()));
  EXPECT_EQ(decoded.width, 5u);
  EXPECT_NE(decoded.format & PNG_FORMAT_FLAG_LINEAR, 0u) << "not a 16-bit file";
  decoded.format = PNG_FORMAT_LINEAR_RGB_ALPHA;  // 16 bits, and gAMA 1.0 leaves them as stored
  std::vector<std::uint16_t> pixels(PNG_IMAGE_SIZE(decoded) / 2);
  ASSERT_TRUE(png_image_finish_read(&decoded, nullptr, pixels.data(), 0, nullptr));
  EXPECT_EQ(pixels, image.rgba);
}

}  // namespace
}  // namespace illum
