// SPDX-License-Identifier: MIT
// Real files: the glTF corpus written by others (tests/data/corpus, see its SOURCES.md), the
// lecture assets, and what illum writes, checked by the Khronos glTF-Validator.
#include "lighting/shading_model.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>

namespace illum {
namespace {

std::vector<std::string> filesIn(const std::filesystem::path& folder,
                                 const std::string& extension) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == extension) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string testName(const std::string& file) {
  std::string name = file.substr(0, file.rfind('.'));
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

const std::filesystem::path kCorpus = test::sourceDir() / "tests/data/corpus";

// A frame in which the scene is seen: at least 1% of the pixels away from the background
// (illum's default, linear 0.08, 0.08, 0.1: bytes 20, 20, 26) by more than 2 levels.
// With nothing to draw, every pixel is the background instead.
void expectSomethingDrawn(const std::filesystem::path& frame, bool nothingToDraw = false) {
  const auto image = test::readPng(frame);
  ASSERT_TRUE(image) << frame << " is missing or unreadable";
  const std::uint8_t background[3] = {20, 20, 26};
  std::size_t drawn = 0;
  const std::size_t pixels = std::size_t(image->width) * image->height;
  for (std::size_t i = 0; i < pixels; ++i) {
    int difference = 0;
    for (int c = 0; c < 3; ++c)
      difference = std::max(difference, std::abs(int(image->rgba[4 * i + c]) - background[c]));
    drawn += difference > 2 ? 1 : 0;
  }
  if (nothingToDraw) {
    EXPECT_EQ(drawn, 0u) << frame << ": a scene without triangles drew something";
    return;
  }
  EXPECT_GT(drawn, pixels / 100) << frame << ": only " << drawn << " of " << pixels
                                 << " pixels show the scene";
}

class ValidCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(ValidCorpus, LoadsAndRendersWithEveryProgram) {
  test::ScratchDir out;
  const auto result = test::runIllum({"render", (kCorpus / "valid" / GetParam()).string(), "--size",
                                      "64x48", "--out", out.path().string()});
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_EQ(test::entryCount(out.path()), kPrograms.size()) << result.output;
  expectSomethingDrawn(
      out / "phong-0000.png",
      result.output.find("the scene has no triangles to draw") != std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Corpus, ValidCorpus,
                         ::testing::ValuesIn(filesIn(kCorpus / "valid", ".gltf")),
                         [](const auto& testInfo) { return testName(testInfo.param); });

class InvalidCorpus : public ::testing::TestWithParam<std::string> {};

// invalid-expected.tsv: each file's outcome, "renders" or its error line.
std::map<std::string, std::string> invalidOutcomes() {
  std::map<std::string, std::string> outcomes;
  std::ifstream in(kCorpus / "invalid-expected.tsv");
  for (std::string line; std::getline(in, line);)
    if (const auto tab = line.find('\t'); line[0] != '#' && tab != std::string::npos)
      outcomes[line.substr(0, tab)] = line.substr(tab + 1);
  return outcomes;
}

TEST_P(InvalidCorpus, GivesItsExpectedOutcome) {
  test::ScratchDir out;
  const auto path = kCorpus / "invalid" / GetParam();
  const auto outcomes = invalidOutcomes();
  const auto expected = outcomes.find(GetParam());
  ASSERT_NE(expected, outcomes.end()) << GetParam() << " has no row in invalid-expected.tsv";
  const auto result = test::runIllum({"render", path.string(), "--model", "phong", "--size",
                                      "32x32", "--out", out.path().string()},
                                     "timeout 30");
  if (expected->second == "renders") {
    EXPECT_EQ(result.exitCode, 0) << result.output;
    EXPECT_TRUE(test::readPng(out / "phong-0000.png")) << result.output;
    return;
  }
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_EQ(result.output, "illum: error: " + path.string() + ": " + expected->second + "\n");
  EXPECT_EQ(test::entryCount(out.path()), 0u) << "a refused scene wrote something";
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidCorpus,
                         ::testing::ValuesIn(filesIn(kCorpus / "invalid", ".gltf")),
                         [](const auto& testInfo) { return testName(testInfo.param); });

class LectureAsset : public ::testing::TestWithParam<std::string> {};

TEST_P(LectureAsset, RendersWithEveryProgramAndNoWarning) {
  test::ScratchDir out;
  const auto result =
      test::runIllum({"render", (test::sourceDir() / "assets" / GetParam()).string(), "--size",
                      "96x64", "--out", out.path().string()});
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_EQ(result.output.find("warning"), std::string::npos) << result.output;
  EXPECT_EQ(test::entryCount(out.path()), kPrograms.size());
  for (ShadingModel model : kAllShadingModels)
    expectSomethingDrawn(out / (std::string(nameOf(model)) + "-0000.png"));
}

INSTANTIATE_TEST_SUITE_P(Assets, LectureAsset,
                         ::testing::ValuesIn(filesIn(test::sourceDir() / "assets", ".gltf")),
                         [](const auto& testInfo) { return testName(testInfo.param); });

// The pinned validator must be installed: without it node fails with exit 1, which would pass
// CatchesABrokenFile for the wrong reason.
void requireValidator() {
  const auto package = test::sourceDir() / "tests/validator/node_modules/gltf-validator";
  ASSERT_TRUE(std::filesystem::is_directory(package))
      << package << " is missing: run scripts/setup --tests (npm ci in tests/validator)";
}

TEST(GltfValidator, AcceptsEverythingIllumWrites) {
  requireValidator();
  test::ScratchDir out;
  const auto made = test::runIllum({"make-assets", "--out", out.path().string()});
  ASSERT_EQ(made.exitCode, 0) << made.output;
  std::string command =
      ILLUM_NODE " '" + (test::sourceDir() / "tests/validator/validate.mjs").string() + "'";
  for (const std::string& file : filesIn(out.path(), ".gltf"))
    command += " '" + (out / file).string() + "'";
  const auto result = test::runCommand(command);
  EXPECT_EQ(result.exitCode, 0) << result.output;
  // One line per file, each "…: 0 errors, 0 warnings, 0 infos".
  EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 6) << result.output;
  std::size_t clean = 0;
  for (auto at = result.output.find(": 0 errors, 0 warnings"); at != std::string::npos;
       at = result.output.find(": 0 errors, 0 warnings", at + 1))
    ++clean;
  EXPECT_EQ(clean, 6u) << result.output;
}

TEST(GltfValidator, CatchesABrokenFile) {
  // The check above must be able to fail: a file with an accessor past its buffer.
  requireValidator();
  test::ScratchDir out;
  std::ofstream(out / "bad.gltf") << R"({"asset": {"version": "2.0"},
    "buffers": [{"byteLength": 4, "uri": "data:application/octet-stream;base64,AAAAAA=="}],
    "bufferViews": [{"buffer": 0, "byteLength": 4}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]})";
  const auto result = test::runCommand(
      ILLUM_NODE " '" + (test::sourceDir() / "tests/validator/validate.mjs").string() + "' '" +
      (out / "bad.gltf").string() + "'");
  EXPECT_EQ(result.exitCode, 1) << result.output;
  EXPECT_NE(result.output.find("bad.gltf: "), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find(": 0 errors"), std::string::npos) << "the validator found nothing";
}

}  // namespace
}  // namespace illum
