// SPDX-License-Identifier: MIT
// Bad input through the real binary: the exit code, the one-line message, and no file left.
#include "lighting/shading_model.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>

namespace illum {
namespace {

struct BadInput {
  std::string name;
  std::vector<std::string> arguments;  // "@scene" is the scene file, "@folder" a folder
  std::string sceneText;               // written to the scene file when not empty
  int exitCode;
  std::string message;  // the whole line, "@scene" replaced
};

std::string replaced(std::string text, const std::string& placeholder, const std::string& value) {
  for (auto at = text.find(placeholder); at != std::string::npos; at = text.find(placeholder))
    text.replace(at, placeholder.size(), value);
  return text;
}

void PrintTo(const BadInput& bad, std::ostream* out) {
  *out << bad.name;
}

std::vector<BadInput> badInputs() {
  return {
      {"missing_file", {"render", "@scene"}, "", 2, "illum: error: @scene: no such file"},
      {"garbage", {"render", "@scene"}, "\x01\x02 this is not glTF", 2, "illum: error: @scene: "},
      {"truncated_json",
       {"render", "@scene"},
       R"({"asset": {"version": "2.0"}, "scenes": [)",
       2,
       "illum: error: @scene: "},
      {"wrong_type",
       {"render", "@scene"},
       R"({"asset": {"version": "2.0"}, "materials": [{"extras": {"illum": {"k_diffuse": "half"}}}]})",
       2,
       "illum: error: @scene: materials[0].extras.illum.k_diffuse: expected a number"},
      {"negative_shininess",
       {"render", "@scene"},
       R"({"asset": {"version": "2.0"}, "materials": [{"extras": {"illum": {"shininess": -1}}}]})",
       2,
       "illum: error: @scene: materials[0].extras.illum.shininess: must not be negative"},
      {"unknown_model",
       {"render", "--model", "toon"},
       "",
       2,
       "illum: error: --model: unknown model 'toon' (expected " + programNameList(", ") +
           " or all, or a list: phong,blinn)"},
      {"unknown_backend",
       {"render", "--backend", "metal"},
       "",
       2,
       "illum: error: --backend: unknown backend 'metal' (expected auto, egl or osmesa)"},
      {"unknown_flag",
       {"render", "--turbo"},
       "",
       2,
       "illum: error: --turbo: unknown option for 'illum render'"},
      {"unknown_command",
       {"paint"},
       "",
       2,
       "illum: error: paint: unknown command (expected view, render, compare, export-shaders, "
       "bench or make-assets)"},
      {"bad_size",
       {"render", "--size", "1280by720"},
       "",
       2,
       "illum: error: --size: expected WxH with each side from 1 to 16384, got '1280by720'"},
      {"zero_size",
       {"render", "--size", "0x720"},
       "",
       2,
       "illum: error: --size: expected WxH with each side from 1 to 16384, got '0x720'"},
      {"bad_frames",
       {"render", "--frames", "-3"},
       "",
       2,
       "illum: error: --frames: expected a whole number from 1 to 100000, got '-3'"},
      {"missing_value", {"render", "--frames"}, "", 2, "illum: error: --frames: needs a value"},
      // `illum render DIR` renders the scenes in DIR (a batch); the viewer takes one file.
      {"scene_is_a_folder",
       {"view", "@folder"},
       "",
       2,
       "illum: error: @folder: is a folder, not a regular file"},
      {"render_folder_without_scenes",
       {"render", "@folder"},
       "",
       2,
       "illum: error: @folder: holds no .gltf or .glb file"},
      {"missing_scene_for_view", {"view", "@scene"}, "", 2, "illum: error: @scene: no such file"},
  };
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsWithOneLineAndWritesNothing) {
  const BadInput& bad = GetParam();
  test::ScratchDir scratch;
  const std::string scene = (scratch / "scene.gltf").string();
  if (!bad.sceneText.empty()) std::ofstream(scene) << bad.sceneText;
  std::vector<std::string> arguments;
  const auto substituted = [&](const std::string& text) {
    return replaced(replaced(text, "@scene", scene), "@folder", scratch.path().string());
  };
  for (const std::string& argument : bad.arguments) arguments.push_back(substituted(argument));
  const auto out = scratch / "out";
  if (arguments[0] == "render") arguments.insert(arguments.end(), {"--out", out.string()});

  const test::ProcessResult result = test::runIllum(arguments);
  EXPECT_EQ(result.exitCode, bad.exitCode) << result.output;
  const std::string expected = substituted(bad.message);
  // One line, and it starts with (or is) the expected text.
  EXPECT_EQ(result.output.rfind(expected, 0), 0u) << "got: " << result.output;
  EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << "an output folder was created";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputTest, ::testing::ValuesIn(badInputs()),
                         [](const auto& testInfo) { return testInfo.param.name; });

TEST(BadOutput, UnwritableOutputFolderFailsWithoutPartialFiles) {
  test::ScratchDir scratch;
  std::ofstream(scratch / "file") << "not a folder";
  const auto result =
      test::runIllum({"render", "--size", "32x32", "--out", (scratch / "file" / "out").string()});
  // Known before the GL context: bad input, naming the part of the path that is a file.
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("' is a file, not a folder"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace illum
