// SPDX-License-Identifier: MIT
// Real files: the glTF corpus written by others (tests/data/corpus, see its SOURCES.md), the
// lecture assets, and what illum writes, checked by the Khronos glTF-Validator.
#include "lighting/shading_model.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>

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

class ValidCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(ValidCorpus, LoadsAndRendersWithEveryProgram) {
  test::ScratchDir out;
  const auto result = test::runIllum({"render", (kCorpus / "valid" / GetParam()).string(), "--size",
                                      "64x48", "--out", out.path().string()});
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_EQ(test::entryCount(out.path()), kPrograms.size()) << result.output;
}

INSTANTIATE_TEST_SUITE_P(Corpus, ValidCorpus,
                         ::testing::ValuesIn(filesIn(kCorpus / "valid", ".gltf")),
                         [](const auto& testInfo) { return testName(testInfo.param); });

class InvalidCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(InvalidCorpus, IsRefusedWithAMessageOrRenders) {
  test::ScratchDir out;
  const auto path = kCorpus / "invalid" / GetParam();
  const auto result = test::runIllum({"render", path.string(), "--model", "phong", "--size",
                                      "32x32", "--out", out.path().string()},
                                     "timeout 30");
  ASSERT_TRUE(result.exitCode == 0 || result.exitCode == 2)
      << "exit " << result.exitCode << " (a crash or hang is never acceptable):\n"
      << result.output;
  if (result.exitCode == 2) {
    EXPECT_EQ(result.output.rfind("illum: error: " + path.string() + ": ", 0), 0u) << result.output;
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
    EXPECT_EQ(test::entryCount(out.path()), 0u);
  } else {
    EXPECT_EQ(test::entryCount(out.path()), 1u);
  }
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
}

INSTANTIATE_TEST_SUITE_P(Assets, LectureAsset,
                         ::testing::ValuesIn(filesIn(test::sourceDir() / "assets", ".gltf")),
                         [](const auto& testInfo) { return testName(testInfo.param); });

TEST(GltfValidator, AcceptsEverythingIllumWrites) {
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
  test::ScratchDir out;
  std::ofstream(out / "bad.gltf") << R"({"asset": {"version": "2.0"},
    "buffers": [{"byteLength": 4, "uri": "data:application/octet-stream;base64,AAAAAA=="}],
    "bufferViews": [{"buffer": 0, "byteLength": 4}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}]})";
  const auto result = test::runCommand(
      ILLUM_NODE " '" + (test::sourceDir() / "tests/validator/validate.mjs").string() + "' '" +
      (out / "bad.gltf").string() + "'");
  EXPECT_EQ(result.exitCode, 1) << result.output;
}

}  // namespace
}  // namespace illum
