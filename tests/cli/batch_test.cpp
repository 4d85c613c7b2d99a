// SPDX-License-Identifier: MIT
// `illum render` for CI: batches of scenes in one process, --shard, --check and --update
// against goldens, the float formats and --timings, with every exit code.
#include "core/version.h"
#include "image/exr.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <png.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

namespace illum {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = test::sourceDir() / "assets";
const std::vector<std::string> kSceneStems = {"coarse-sphere", "coloured-lights", "fine-sphere",
                                              "grazing-floor", "sharp-vs-rough",  "torus"};

// A folder with copies of the lecture scenes (and whatever else a test adds).
void copyScenes(const fs::path& folder, const std::vector<std::string>& stems = kSceneStems) {
  for (const std::string& stem : stems)
    fs::copy_file(kAssets / (stem + ".gltf"), folder / (stem + ".gltf"));
}

// The subfolders of out, by name.
std::set<std::string> folders(const fs::path& out) {
  std::set<std::string> names;
  if (!fs::is_directory(out)) return names;
  for (const auto& entry : fs::directory_iterator(out))
    if (entry.is_directory()) names.insert(entry.path().filename().string());
  return names;
}

std::vector<std::string> render(const std::vector<std::string>& extra) {
  std::vector<std::string> arguments = {"render", "--size", "64x48", "--model", "phong"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return arguments;
}

TEST(Batch, RendersEverySceneOfAFolderIntoItsOwnSubfolder) {
  test::ScratchDir scenes, out;
  copyScenes(scenes.path());
  const auto result =
      test::runIllum(render({scenes.path().string(), "--out", out.path().string()}));
  ASSERT_EQ(result.exitCode, 0) << result.output;
  EXPECT_EQ(folders(out.path()), std::set<std::string>(kSceneStems.begin(), kSceneStems.end()));
  for (const std::string& stem : kSceneStems) {
    const auto frame = test::readPng(out / (stem + "/phong-0000.png"));
    ASSERT_TRUE(frame) << stem;
    EXPECT_EQ(frame->width, 64);
  }
  // Progress counts the scenes, in name order.
  EXPECT_NE(result.output.find("[1/6] " + (scenes / "coarse-sphere.gltf").string()),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("[6/6] " + (scenes / "torus.gltf").string()), std::string::npos);
  // One context for all of them.
  std::size_t contexts = 0;
  for (auto at = result.output.find("llvmpipe"); at != std::string::npos;
       at = result.output.find("llvmpipe", at + 1))
    ++contexts;
  EXPECT_LE(contexts, 1u) << result.output;
}

TEST(Batch, NothingLeaksFromOneSceneToTheNext) {
  // Each scene of a batch must come out byte for byte as it does alone, in any position.
  test::ScratchDir batch, alone;
  std::vector<std::string> files;
  for (const char* stem : {"coloured-lights", "sharp-vs-rough", "coarse-sphere"})
    files.push_back((kAssets / (std::string(stem) + ".gltf")).string());
  auto arguments = render(files);
  arguments[4] = "all";  // every program, so every cached program is reused across scenes
  arguments.insert(arguments.end(), {"--out", batch.path().string()});
  ASSERT_EQ(test::runIllum(arguments).exitCode, 0);
  for (const std::string& file : files) {
    const std::string stem = fs::path(file).stem().string();
    const auto result =
        test::runIllum({"render", file, "--size", "64x48", "--out", (alone / stem).string()});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    for (const char* model : {"gouraud", "phong", "blinn", "gouraud-blinn"}) {
      const std::string name = std::string(model) + "-0000.png";
      EXPECT_EQ(test::fileBytes(batch / (stem + "/" + name)),
                test::fileBytes(alone / (stem + "/" + name)))
          << stem << " " << name << " differs in the batch";
    }
  }
}

TEST(Batch, ABadSceneFailsAloneWithExit2) {
  test::ScratchDir scenes, out;
  copyScenes(scenes.path(), {"coarse-sphere", "torus"});
  std::ofstream(scenes / "broken.gltf") << "{ this is not glTF";
  const auto result =
      test::runIllum(render({scenes.path().string(), "--out", out.path().string()}));
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("illum: error: " + (scenes / "broken.gltf").string() + ": "),
            std::string::npos)
      << result.output;
  EXPECT_TRUE(test::readPng(out / "coarse-sphere/phong-0000.png"));
  EXPECT_TRUE(test::readPng(out / "torus/phong-0000.png"));  // after the bad one, in name order
  EXPECT_FALSE(fs::exists(out / "broken"));
  EXPECT_NE(result.output.find("rendered 2 of 3 scene(s); 1 failed"), std::string::npos)
      << result.output;
}

TEST(Batch, AMissingFileAmongOthersFailsAlone) {
  test::ScratchDir out;
  const auto result = test::runIllum(
      render({(kAssets / "torus.gltf").string(), "nosuch.glb", "--out", out.path().string()}));
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("illum: error: nosuch.glb: no such file"), std::string::npos)
      << result.output;
  EXPECT_TRUE(test::readPng(out / "torus/phong-0000.png"));
}

TEST(Batch, TwoScenesWithOneStemAreRefusedBeforeAnythingIsWritten) {
  test::ScratchDir a, b, out;
  copyScenes(a.path(), {"torus"});
  copyScenes(b.path(), {"torus"});
  const auto result = test::runIllum(render(
      {(a / "torus.gltf").string(), (b / "torus.gltf").string(), "--out", out.path().string()}));
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("same name as"), std::string::npos) << result.output;
  EXPECT_EQ(test::entryCount(out.path()), 0u);
}

TEST(Batch, AFolderWithoutScenesIsBadInput) {
  test::ScratchDir empty;
  const auto result = test::runIllum(render({empty.path().string()}));
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("holds no .gltf or .glb file"), std::string::npos);
}

TEST(Shard, ShardsPartitionTheScenesExactlyAndDeterministically) {
  test::ScratchDir scenes;
  copyScenes(scenes.path());
  constexpr int kShards = 4;  // more than one scene per shard for some, one for others
  std::set<std::string> all;
  std::size_t total = 0;
  for (int index = 1; index <= kShards; ++index) {
    const std::string shard = std::to_string(index) + "/" + std::to_string(kShards);
    test::ScratchDir out, again;
    for (const auto* dir : {&out, &again}) {
      const auto result = test::runIllum(
          render({scenes.path().string(), "--shard", shard, "--out", dir->path().string()}));
      ASSERT_EQ(result.exitCode, 0) << result.output;
    }
    const std::set<std::string> mine = folders(out.path());
    EXPECT_EQ(mine, folders(again.path())) << "shard " << shard << " is not deterministic";
    EXPECT_FALSE(mine.empty()) << shard;
    total += mine.size();
    all.insert(mine.begin(), mine.end());
  }
  EXPECT_EQ(total, kSceneStems.size()) << "a scene is in two shards";
  EXPECT_EQ(all, std::set<std::string>(kSceneStems.begin(), kSceneStems.end()));
}

TEST(Shard, AShardWithNothingLeftSucceedsEmpty) {
  test::ScratchDir out;
  const auto result = test::runIllum(
      render({(kAssets / "torus.gltf").string(), "--shard", "2/3", "--out", out.path().string()}));
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_NE(result.output.find("shard 2/3: 0 of 1 scene(s)"), std::string::npos) << result.output;
  EXPECT_EQ(test::entryCount(out.path()), 0u);
}

TEST(Shard, BadValuesAreExit2NamingTheOption) {
  for (const char* value : {"0/3", "4/3", "1/0", "a/b", "3", "1/3/2", "-1/3", ""}) {
    const auto result = test::runIllum({"render", "--shard", value});
    EXPECT_EQ(result.exitCode, 2) << value << ": " << result.output;
    EXPECT_EQ(result.output.rfind("illum: error: --shard: ", 0), 0u) << result.output;
  }
}

// The project's goldens through the CLI, with the thresholds of tests/golden/thresholds.txt.
std::vector<std::string> goldenThresholds() {
  const CompareThresholds thresholds = test::goldenThresholds();
  std::vector<std::string> options;
  if (thresholds.max) options.insert(options.end(), {"--max", std::to_string(*thresholds.max)});
  if (thresholds.mean) options.insert(options.end(), {"--mean", std::to_string(*thresholds.mean)});
  return options;
}

bool onLlvmpipe(const std::string& output) {
  return output.find("llvmpipe") != std::string::npos;
}

TEST(Check, TheProjectsGoldensPass) {
  test::ScratchDir out;
  std::vector<std::string> arguments = {"render",
                                        "--size",
                                        "320x180",
                                        "--check",
                                        (test::sourceDir() / "tests/golden").string(),
                                        "--out",
                                        out.path().string()};
  const auto thresholds = goldenThresholds();
  ASSERT_EQ(thresholds.size(), 4u) << "tests/golden/thresholds.txt lacks a threshold";
  arguments.insert(arguments.end(), thresholds.begin(), thresholds.end());
  const auto result = test::runIllum(arguments);
  if (!onLlvmpipe(result.output)) GTEST_SKIP() << "the goldens are llvmpipe's";
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_NE(result.output.find("all within the thresholds"), std::string::npos);
  // The report says so on a passing run too, so no earlier failure's report is left to read.
  EXPECT_NE(test::fileBytes(out / "check-report.json").find("\"passed\": true"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "phong-0000.diff.png"));
}

TEST(Check, UpdateThenCheckPassesAndAChangedFrameFails) {
  test::ScratchDir scenes, goldens, out, junit;
  copyScenes(scenes.path(), {"coarse-sphere", "torus"});
  const auto update =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--update",
                             "--out", out.path().string()}));
  ASSERT_EQ(update.exitCode, 0) << update.output;
  EXPECT_NE(update.output.find("updated 2 golden(s)"), std::string::npos) << update.output;
  // Stills are named by program alone, under the scene's stem.
  ASSERT_TRUE(test::readPng(goldens / "torus/phong.png"));
  ASSERT_TRUE(test::readPng(goldens / "coarse-sphere/phong.png"));

  const auto pass =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--out",
                             out.path().string(), "--junit", (junit / "a.xml").string()}));
  EXPECT_EQ(pass.exitCode, 0) << pass.output;
  EXPECT_NE(test::fileBytes(out / "check-report.json").find("\"passed\": true"), std::string::npos);
  // --report: written where asked, on a passing run too.
  const auto reported = test::runIllum(
      render({scenes.path().string(), "--check", goldens.path().string(), "--out",
              out.path().string(), "--report", (junit / "new" / "report.json").string()}));
  EXPECT_EQ(reported.exitCode, 0) << reported.output;
  EXPECT_NE(test::fileBytes(junit / "new" / "report.json").find("\"passed\": true"),
            std::string::npos);
  EXPECT_NE(test::fileBytes(junit / "a.xml").find("failures=\"0\""), std::string::npos);

  // Paint one golden's top-left quarter white: that frame alone fails.
  auto golden = test::readPng(goldens / "torus/phong.png");
  for (int y = 0; y < golden->height / 2; ++y)
    for (int x = 0; x < golden->width / 2; ++x)
      std::fill_n(golden->rgba.begin() + 4 * (y * golden->width + x), 3, std::uint8_t(255));
  ASSERT_TRUE(writePng(goldens / "torus/phong.png", *golden, false));
  const auto fail =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--out",
                             out.path().string(), "--junit", (junit / "b.xml").string()}));
  EXPECT_EQ(fail.exitCode, 1) << fail.output;
  EXPECT_NE(fail.output.find("torus/phong-0000.png: max "), std::string::npos) << fail.output;
  EXPECT_NE(fail.output.find("FAILED"), std::string::npos);
  EXPECT_TRUE(test::readPng(out / "torus/phong-0000.diff.png"));
  EXPECT_TRUE(test::readPng(out / "torus/phong-0000.flip.png"));
  EXPECT_FALSE(fs::exists(out / "coarse-sphere/phong-0000.diff.png"));  // it passed
  const std::string report = test::fileBytes(out / "check-report.json");
  EXPECT_NE(report.find("\"passed\": false"), std::string::npos) << report;
  EXPECT_NE(report.find("torus/phong-0000.png"), std::string::npos);
  const std::string xml = test::fileBytes(junit / "b.xml");
  EXPECT_NE(xml.find("failures=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure"), std::string::npos);

  // A threshold given replaces its figure's default and keeps the others: a loose --max alone
  // still fails on the default mean; with --thresholds-only it lets the changed frame through.
  const auto loose =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--max",
                             "255", "--out", out.path().string()}));
  EXPECT_EQ(loose.exitCode, 1) << "--max dropped the default mean:\n" << loose.output;
  EXPECT_NE(loose.output.find("with thresholds max 255, mean 0.01"), std::string::npos)
      << loose.output;
  const auto only =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--max",
                             "255", "--thresholds-only", "--out", out.path().string()}));
  EXPECT_EQ(only.exitCode, 0) << only.output;
}

TEST(Check, AMissingGoldenIsExit2AndTheOthersAreStillChecked) {
  test::ScratchDir scenes, goldens, out;
  copyScenes(scenes.path(), {"coarse-sphere", "torus"});
  const auto update =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--update",
                             "--out", out.path().string()}));
  ASSERT_EQ(update.exitCode, 0) << update.output;
  fs::remove(goldens / "coarse-sphere/phong.png");
  const auto result = test::runIllum(render(
      {scenes.path().string(), "--check", goldens.path().string(), "--out", out.path().string()}));
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("illum: error: " + (goldens / "coarse-sphere/phong.png").string() +
                               ": no golden for"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("torus/phong-0000.png: max 0"), std::string::npos) << result.output;
}

TEST(Check, BadCombinationsAreExit2) {
  test::ScratchDir goldens;
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--update"}, "illum: error: --check: "},
      {{"--junit", "a.xml"}, "illum: error: --check: "},
      {{"--max", "3"}, "illum: error: --check: "},
      {{"--check", goldens.path().string(), "--format", "exr"}, "illum: error: --check: "},
      {{"--check", (goldens / "nosuch").string()},
       "illum: error: " + (goldens / "nosuch").string()},
      {{"--check", goldens.path().string(), "--max", "300"}, "illum: error: --max: "},
      {{"--format", "tiff"}, "illum: error: --format: "},
      {{"--format", "exr", "--srgb"}, "illum: error: --srgb: "},
      {{"--timings=yes"}, "illum: error: --timings: takes no value"},
  };
  for (const auto& [extra, start] : cases) {
    std::vector<std::string> arguments = {"render"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    const auto result = test::runIllum(arguments);
    EXPECT_EQ(result.exitCode, 2) << extra[0] << ": " << result.output;
    EXPECT_EQ(result.output.rfind(start, 0), 0u) << result.output;
  }
}

// libpng decodes the 16-bit file: illum's encoder is not its own judge.
std::optional<std::vector<std::uint16_t>> readPng16(const fs::path& path, int& width, int& height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return std::nullopt;
  // The "linear" format keeps 16-bit samples; libpng's simplified API would otherwise apply
  // the file's gamma, which for gAMA 1.0 is no change, as the test wants.
  image.format = PNG_FORMAT_LINEAR_RGB_ALPHA;
  std::vector<std::uint16_t> pixels(PNG_IMAGE_SIZE(image) / 2);
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return std::nullopt;
  width = int(image.width);
  height = int(image.height);
  return pixels;
}

TEST(Formats, Png16AndExrCarryTheFrameWithoutEightBitRounding) {
  test::ScratchDir png, png16, exr;
  for (auto [format, dir] : {std::pair{"png", &png}, {"png16", &png16}, {"exr", &exr}}) {
    const auto result = test::runIllum({"render", "--size", "96x64", "--model", "blinn", "--format",
                                        format, "--out", dir->path().string()});
    ASSERT_EQ(result.exitCode, 0) << result.output;
  }
  const auto eight = test::readPng(png / "blinn-0000.png");
  ASSERT_TRUE(eight);
  int width = 0, height = 0;
  const auto sixteen = readPng16(png16 / "blinn-0000.png", width, height);
  ASSERT_TRUE(sixteen);
  ASSERT_EQ(width, 96);
  ASSERT_EQ(height, 64);
  // IHDR says 16 bits.
  EXPECT_EQ(test::fileBytes(png16 / "blinn-0000.png")[24], 16);
#ifndef ILLUM_HAVE_OPENEXR
  GTEST_SKIP() << "built without OpenEXR";
#else
  const auto floats = readExr(exr / "blinn-0000.exr");
  ASSERT_TRUE(floats) << floats.error().line();
  ASSERT_EQ(floats->width, 96);
  ASSERT_EQ(floats->height, 64);
  int worstEight = 0, worstSixteen = 0, fractional = 0;
  for (std::size_t i = 0; i < floats->rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double value = std::clamp(double(floats->rgba[i]), 0.0, 1.0);
    // The 8-bit frame is the GL's rounding of the same value: within a level.
    worstEight = std::max(worstEight, std::abs(int(std::lround(255.0 * value)) - eight->rgba[i]));
    // The 16-bit frame is that value rounded once to 16 bits: exact.
    worstSixteen =
        std::max(worstSixteen, std::abs(int(std::lround(65535.0 * value)) - int((*sixteen)[i])));
    // ... and it keeps what 8 bits lose.
    if ((*sixteen)[i] % 257 != 0) ++fractional;
  }
  EXPECT_LE(worstEight, 1);
  EXPECT_EQ(worstSixteen, 0);
  EXPECT_GT(fractional, 1000) << "the 16-bit frame looks like an 8-bit one widened";

  // --srgb: the same values through the sRGB formula of docs/model.md (13), written out here,
  // against the stored samples (stb_image reads them raw; libpng's simplified reader would
  // decode with its own 2.2 approximation of sRGB).
  test::ScratchDir srgb16;
  const auto encoded = test::runIllum({"render", "--size", "96x64", "--model", "blinn", "--format",
                                       "png16", "--srgb", "--out", srgb16.path().string()});
  ASSERT_EQ(encoded.exitCode, 0) << encoded.output;
  int channels = 0;
  stbi_us* stored =
      stbi_load_16((srgb16 / "blinn-0000.png").c_str(), &width, &height, &channels, 4);
  ASSERT_NE(stored, nullptr);
  int worstSrgb = 0;
  for (std::size_t i = 0; i < floats->rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double x = std::clamp(double(floats->rgba[i]), 0.0, 1.0);
    const double formula = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
    worstSrgb = std::max(worstSrgb, std::abs(int(std::lround(65535.0 * formula)) - stored[i]));
  }
  stbi_image_free(stored);
  EXPECT_LE(worstSrgb, 1) << "the sRGB encoding is not docs/model.md (13), in 1/65535 units";
#endif
}

TEST(Timings, PrintsALinePerPhase) {
  test::ScratchDir out;
  const auto result = test::runIllum(render({"--timings", "--out", out.path().string()}));
  ASSERT_EQ(result.exitCode, 0) << result.output;
  for (const char* phase : {"start-up", "context", "scene load", "pick", "compile", "draw",
                            "readback", "encode", "write", "check", "total"})
    EXPECT_NE(result.output.find(std::string("illum: time: ") + phase), std::string::npos)
        << phase << " missing from:\n"
        << result.output;
  EXPECT_EQ(test::runIllum(render({"--out", out.path().string()})).output.find("time:"),
            std::string::npos)
      << "timings without --timings";
}

// GL_RENDERER, from the line a render logs first: "illum: <platform>: <renderer>, OpenGL ...".
std::string rendererLogged(const std::string& output) {
  const std::size_t end = output.find(", OpenGL ");
  if (end == std::string::npos) return "?";
  const std::size_t line = output.rfind('\n', end) + 1;  // npos + 1 is 0: the first line
  const std::size_t platform = output.find(": ", line + 7);
  return output.substr(platform + 2, end - platform - 2);
}

// The manifest --update writes beside the goldens: what made them, and the thresholds --check
// then applies, for every scene and per scene, beneath those given on the command line.
TEST(Goldens, TheManifestSaysWhatMadeThemAndCarriesTheirThresholds) {
  test::ScratchDir scenes, goldens, out;
  copyScenes(scenes.path(), {"torus", "fine-sphere"});
  const auto update =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--update",
                             "--max", "3", "--out", out.path().string()}));
  ASSERT_EQ(update.exitCode, 0) << update.output;
  const std::string manifest = test::fileBytes(goldens / "illum-goldens.json");
  EXPECT_NE(manifest.find("\"renderer\": \"" + rendererLogged(update.output) + "\""),
            std::string::npos)
      << manifest;
  EXPECT_NE(manifest.find("\"illum\": \"" + std::string(illumVersion()) + "\""), std::string::npos)
      << manifest;
  EXPECT_NE(manifest.find("\"encoding\": \"linear\""), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"max\": 3.0"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"size\": [\n    64,\n    48\n  ]"), std::string::npos) << manifest;
  const auto check = test::runIllum(render(
      {scenes.path().string(), "--check", goldens.path().string(), "--out", out.path().string()}));
  EXPECT_EQ(check.exitCode, 0) << check.output;
  EXPECT_NE(check.output.find("with thresholds max 3, mean 0.01:"), std::string::npos)
      << check.output;

  // A brighter torus fails; a threshold for that scene alone in the manifest lets it through
  // while the other scene keeps the set's, and a later --update keeps the scene's entry.
  std::string torus = test::fileBytes(scenes / "torus.gltf");
  const auto at = torus.find("\"shininess\"");
  ASSERT_NE(at, std::string::npos);
  torus.replace(at, torus.find_first_of(",}", at) - at, "\"shininess\": 3");
  std::ofstream(scenes / "torus.gltf") << torus;
  const auto changed = test::runIllum(render(
      {scenes.path().string(), "--check", goldens.path().string(), "--out", out.path().string()}));
  EXPECT_EQ(changed.exitCode, 1) << changed.output;
  std::string edited = test::fileBytes(goldens / "illum-goldens.json");
  edited.replace(edited.find("\"scenes\": {}"), 12,
                 "\"scenes\": {\"torus\": {\"max\": 255, \"mean\": 255}}");
  std::ofstream(goldens / "illum-goldens.json") << edited;
  const auto perScene = test::runIllum(render(
      {scenes.path().string(), "--check", goldens.path().string(), "--out", out.path().string()}));
  EXPECT_EQ(perScene.exitCode, 0) << perScene.output;
  // --thresholds-only drops the manifest's: a scene entry that no frame can meet is ignored.
  edited = test::fileBytes(goldens / "illum-goldens.json");
  const std::string lenient = "{\"max\": 255, \"mean\": 255}";
  ASSERT_NE(edited.find(lenient), std::string::npos) << edited;
  edited.replace(edited.find(lenient), lenient.size(), "{\"mean\": 0}");
  std::ofstream(goldens / "illum-goldens.json") << edited;
  const auto given =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--max",
                             "255", "--thresholds-only", "--out", out.path().string()}));
  EXPECT_EQ(given.exitCode, 0) << "--thresholds-only still took the manifest's:\n" << given.output;
  const auto again =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--update",
                             "--out", out.path().string()}));
  ASSERT_EQ(again.exitCode, 0) << again.output;
  const std::string kept = test::fileBytes(goldens / "illum-goldens.json");
  EXPECT_NE(kept.find("\"torus\": {\n      \"mean\": 0.0\n    }"), std::string::npos) << kept;
  // The run's own thresholds are those given to this --update: none, so none are kept.
  EXPECT_NE(kept.find("\"thresholds\": {}"), std::string::npos) << kept;

  // A manifest that is not what it should be is bad input, naming the field.
  edited = test::fileBytes(goldens / "illum-goldens.json");
  edited.replace(edited.find("\"mean\": 0.0"), 12, "\"mean\": -1");
  std::ofstream(goldens / "illum-goldens.json") << edited;
  const auto broken = test::runIllum(render(
      {scenes.path().string(), "--check", goldens.path().string(), "--out", out.path().string()}));
  EXPECT_EQ(broken.exitCode, 2) << broken.output;
  EXPECT_NE(broken.output.find("illum-goldens.json: scenes.torus: mean must be a number from 0 "
                               "to 255"),
            std::string::npos)
      << broken.output;
  std::ofstream(goldens / "illum-goldens.json") << "{\"thresholds\": {\"max\": 2,}";
  const auto notJson = test::runIllum(
      render({scenes.path().string(), "--check", goldens.path().string(), "--out",
              out.path().string(), "--junit", (out / "new" / "junit.xml").string()}));
  EXPECT_EQ(notJson.exitCode, 2) << notJson.output;
  EXPECT_NE(
      notJson.output.find("illum-goldens.json: not valid JSON: parse error at line 1, column 26"),
      std::string::npos)
      << notJson.output;
  EXPECT_NE(test::fileBytes(out / "new" / "junit.xml").find("illum-goldens.json"),
            std::string::npos)
      << "a broken manifest still writes the JUnit file, with it as the error";
}

TEST(Goldens, AnotherRendererIsWarnedAboutAndStaleGoldensAreListed) {
  test::ScratchDir scenes, goldens, out;
  copyScenes(scenes.path(), {"torus", "fine-sphere"});
  const auto update =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--update",
                             "--out", out.path().string()}));
  ASSERT_EQ(update.exitCode, 0) << update.output;
  fs::remove(scenes / "fine-sphere.gltf");  // its goldens are now stale
  fs::copy_file(kAssets / "coarse-sphere.gltf", scenes / "coarse-sphere.gltf");
  const auto check =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--out",
                             out.path().string(), "--report", (out / "report.json").string()}));
  EXPECT_EQ(check.exitCode, 2) << check.output;  // coarse-sphere has no golden
  EXPECT_NE(check.output.find("warning: " + (goldens / "fine-sphere/").string() +
                              ": no scene of this run is named fine-sphere: stale goldens"),
            std::string::npos)
      << check.output;
  EXPECT_NE(check.output.find("1 passed, 0 failed, 1 error, 1 stale golden folder(s)"),
            std::string::npos)
      << check.output;
  EXPECT_NE(test::fileBytes(out / "report.json").find("\"stale\": [\"fine-sphere/\"]"),
            std::string::npos);

  // Mesa's softpipe is another renderer on the same machine.
  const auto softpipe =
      test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(), "--out",
                             out.path().string()}),
                     "env GALLIUM_DRIVER=softpipe");
  if (softpipe.output.find(": softpipe, OpenGL") == std::string::npos)
    GTEST_SKIP() << "this Mesa has no softpipe:\n" << softpipe.output;
  EXPECT_NE(softpipe.output.find("warning: " + (goldens / "illum-goldens.json").string() +
                                 ": the goldens were made with " + rendererLogged(update.output)),
            std::string::npos)
      << softpipe.output;
  EXPECT_NE(softpipe.output.find("this run renders with softpipe, OpenGL"), std::string::npos)
      << softpipe.output;
}

// A run that cannot render at all (no GL) exits 3, and its JUnit file still holds every scene
// it meant to check, each a runtime error, not an input one.
TEST(Goldens, ARunThatCannotRenderReportsEverySceneAsARuntimeError) {
  test::ScratchDir scenes, goldens, out;
  copyScenes(scenes.path(), {"torus", "fine-sphere", "coarse-sphere"});
  ASSERT_EQ(test::runIllum(render({scenes.path().string(), "--check", goldens.path().string(),
                                   "--update", "--out", out.path().string()}))
                .exitCode,
            0);
  const auto broken = test::runIllum(
      render({scenes.path().string(), "--check", goldens.path().string(), "--out",
              out.path().string(), "--junit", (out / "junit.xml").string()}),
      // As in HostileEnvironment: Mesa's unloaded driver leaks where LeakSanitizer cannot tell.
      "env LIBGL_ALWAYS_SOFTWARE=0 GALLIUM_DRIVER=nosuch "
      "ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\"");
  EXPECT_EQ(broken.exitCode, 3) << broken.output;
  const std::string xml = test::fileBytes(out / "junit.xml");
  std::size_t runtimeErrors = 0;
  for (auto at = xml.find("<error type=\"runtime\""); at != std::string::npos;
       at = xml.find("<error type=\"runtime\"", at + 1))
    ++runtimeErrors;
  EXPECT_EQ(runtimeErrors, 3u) << xml;
  EXPECT_EQ(xml.find("type=\"input\""), std::string::npos) << xml;
  EXPECT_NE(broken.output.find("checked 3 test case(s)"), std::string::npos) << broken.output;
}

}  // namespace
}  // namespace illum
