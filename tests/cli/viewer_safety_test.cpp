// SPDX-License-Identifier: MIT
// The viewer keeps the command line's promises (docs/reliability.md): no write of its lands on
// a file it reads, default names never replace an earlier session's files, and an edit of the
// shader folder reloads the programs without a key. The real window under Xvfb.
#include "cli_support.h"
#include "test_support.h"
#include "viewer/actions.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>

namespace illum {
namespace {

namespace fs = std::filesystem;

using test::contains;

// A textured triangle whose buffer is tri.bin and whose image is tex.png, named in the file by
// `imageUri` (percent-encoded, through a folder: the loader resolves it to tex.png).
void writeTexturedScene(const fs::path& folder, const std::string& name,
                        const std::string& imageUri) {
  const float data[] = {-1, -1, 0, 1, -1,   0, 0, 1, 0,  // positions
                        0,  0,  1, 0, 0,    1, 0, 0, 1,  // normals
                        0,  0,  1, 0, 0.5f, 1};          // texture coordinates
  if (!fs::exists(folder / "tri.bin"))
    std::ofstream(folder / "tri.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(data), sizeof data);
  if (!fs::exists(folder / "tex.png")) {
    ASSERT_TRUE(
        writePng(folder / "tex.png", Image{2, 2, std::vector<std::uint8_t>(16, 200)}, true));
  }
  std::ofstream(folder / name) << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,
"TEXCOORD_0":2},"material":0}]}],"materials":[{"pbrMetallicRoughness":{"baseColorTexture":
{"index":0}}}],"textures":[{"source":0}],"images":[{"uri":")" +
                                      imageUri + R"("}],
"buffers":[{"uri":"tri.bin","byteLength":96}],"bufferViews":[
{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":36},
{"buffer":0,"byteOffset":72,"byteLength":24}],"accessors":[
{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"},
{"bufferView":2,"componentType":5126,"count":3,"type":"VEC2"}]})";
}

// Every file under a folder, by its path, with its bytes.
std::map<fs::path, std::string> filesUnder(const fs::path& folder) {
  std::map<fs::path, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) files[entry.path()] = test::fileBytes(entry.path());
  return files;
}

class ViewerSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::canStartDisplays()) GTEST_SKIP() << "no Xvfb: scripts/setup --tests installs it";
  }
  // The viewer at 320x180, run in `folder` (relative names land there), bounded: a hang fails.
  test::ProcessResult view(const fs::path& folder, std::vector<std::string> arguments,
                           const std::function<void(const std::string&)>& onLine = nullptr,
                           const std::string& environment = "") {
    arguments.insert(arguments.begin(), {"view", "--size", "320x180"});
    return test::runIllum(arguments,
                          "cd '" + folder.string() + "' && " + environment + " timeout -s KILL 120",
                          onLine);
  }
  test::ScratchDir scratch_;
};

TEST_F(ViewerSafety, NoWriteItIsAskedForLandsOnAFileTheSceneReads) {
  const fs::path folder = scratch_.path();
  fs::create_directories(folder / "img");
  writeTexturedScene(folder, "s.gltf", "tex.png");
  writeTexturedScene(folder, "encoded.gltf", "img/../t%65x.png");
  const auto before = filesUnder(folder);
  const std::string absolute = (folder / "tex.png").string();
  struct Attempt {
    std::string scene;
    std::vector<std::string> arguments;
  };
  std::vector<Attempt> attempts;
  for (const std::string& victim :
       {std::string("tex.png"), std::string("tri.bin"), std::string("s.gltf"), absolute,
        std::string("./img/../tex.png")}) {
    for (const char* verb : {"screenshot ", "save ", "record "})
      attempts.push_back(
          {"s.gltf", {"--actions", "wait 2; " + std::string(verb) + victim + "; quit"}});
    attempts.push_back({"s.gltf", {"--screenshot=" + victim}});
  }
  // The loader decodes the URI: the scene reads tex.png, whatever the file spells.
  attempts.push_back({"encoded.gltf", {"--actions", "screenshot tex.png; quit"}});
  for (const Attempt& attempt : attempts) {
    std::vector<std::string> arguments = {attempt.scene};
    arguments.insert(arguments.end(), attempt.arguments.begin(), attempt.arguments.end());
    const auto result = view(folder, arguments);
    const std::string asked = attempt.scene + " " + attempt.arguments.back();
    EXPECT_EQ(result.exitCode, 2) << asked << "\n" << result.output;
    EXPECT_TRUE(contains(result.output, "which illum reads; it never writes to a file it reads"))
        << asked << "\n"
        << result.output;
    // Refused before the window opened, as a bad option is: one line, nothing drawn.
    EXPECT_FALSE(contains(result.output, "window:")) << asked << "\n" << result.output;
  }
  EXPECT_EQ(filesUnder(folder), before) << "the viewer wrote into the scene's folder";
}

TEST_F(ViewerSafety, AScriptNeverWritesOverAShaderItReloadsOrTheCache) {
  const fs::path shaders = scratch_ / "shaders";
  fs::copy(test::sourceDir() / "shaders", shaders);
  fs::create_directories(scratch_ / "cache" / "illum");
  std::ofstream(scratch_ / "cache" / "illum" / "choice.csv") << "kept\n";
  const auto before = filesUnder(scratch_.path());
  for (const std::string& script :
       {"reload " + shaders.string() + "; screenshot " + (shaders / "per_pixel.frag").string(),
        "screenshot " + (scratch_ / "cache" / "illum" / "choice.csv").string(),
        "save " + (scratch_ / "cache" / "illum" / "cost-model.csv").string()}) {
    const auto result = view(scratch_.path(), {"--actions", script + "; quit"}, nullptr,
                             "XDG_CACHE_HOME='" + (scratch_ / "cache").string() + "'");
    EXPECT_EQ(result.exitCode, 2) << script << "\n" << result.output;
    EXPECT_TRUE(contains(result.output, "illum: error: --actions: action ")) << result.output;
    EXPECT_FALSE(contains(result.output, "window:")) << result.output;
  }
  EXPECT_EQ(filesUnder(scratch_.path()), before);
}

TEST_F(ViewerSafety, DefaultNamesNeverReplaceAnEarlierSessionsFiles) {
  const std::string script = "key F12; wait 2; save; record; wait 3; record stop; quit";
  const auto first = view(scratch_.path(), {"--actions", script});
  ASSERT_EQ(first.exitCode, 0) << first.output;
  const auto made = filesUnder(scratch_.path());
  for (const char* name : {"illum-capture-0.png", "illum-scene-0.gltf", "illum-recording-0.mp4"})
    EXPECT_EQ(made.count(scratch_ / name), 1u) << name << "\n" << first.output;
  // A link where the next capture would go, even one to the session's own file, is passed by.
  fs::create_symlink(scratch_ / "illum-scene-0.gltf", scratch_ / "illum-capture-1.png");
  const auto second = view(scratch_.path(), {"--actions", script});
  ASSERT_EQ(second.exitCode, 0) << second.output;
  const auto after = filesUnder(scratch_.path());
  for (const auto& [path, bytes] : made)
    EXPECT_EQ(after.at(path), bytes) << path << " was replaced by the second session";
  for (const char* name : {"illum-capture-2.png", "illum-scene-1.gltf", "illum-recording-1.mp4"})
    EXPECT_EQ(after.count(scratch_ / name), 1u) << name << "\n" << second.output;
  EXPECT_TRUE(contains(second.output, "captured illum-capture-2.png")) << second.output;
}

// The red of the error banner along the picture's bottom rows.
std::size_t bannerPixels(const Image& image) {
  std::size_t red = 0;
  for (int y = image.height - 12; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = &image.rgba[(std::size_t(y) * image.width + x) * 4];
      red += p[0] > 110 && p[1] < 60 && p[2] < 60;
    }
  return red;
}

TEST_F(ViewerSafety, AKeysWriteThatFailsIsSaidOnThePictureAndOnStderr) {
  // /proc takes no new file: F12's capture there fails as a refused one does.
  const fs::path after = scratch_ / "after.png";
  const auto result = view("/proc", {"--actions", "panel off; key F12; wait 2; screenshot " +
                                                      after.string() + "; quit"});
  ASSERT_EQ(result.exitCode, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "illum: error: ")) << result.output;
  const auto shot = test::readPng(after);
  ASSERT_TRUE(shot);
  EXPECT_GT(bannerPixels(*shot), std::size_t(shot->width) * 12 / 2) << "no banner on the picture";
}

// Pixels far more magenta (or green) than anything the lecture scene holds.
std::size_t pixelsOf(const Image& image, bool magenta) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const int r = image.rgba[i], g = image.rgba[i + 1], b = image.rgba[i + 2];
    count += magenta ? (r > 200 && b > 200 && g < 40) : (g > 200 && r < 40 && b < 40);
  }
  return count;
}

// Rewrites a shader the way editors save (a new file renamed over the old one).
void replaceOutput(const fs::path& shader, const std::string& colour) {
  std::string text = test::fileBytes(shader);
  const std::string output = "illumFragColor = illumEncodeOutput(color);";
  ASSERT_NE(text.find(output), std::string::npos);
  text.replace(text.find(output), output.size(), "illumFragColor = vec4(" + colour + ", 1.0);");
  std::ofstream(shader.string() + ".new") << text;
  fs::rename(shader.string() + ".new", shader);
}

TEST_F(ViewerSafety, AnEditOfTheShaderFolderReloadsWithoutAKey) {
  for (const char* folder : {"a", "b"}) fs::copy(test::sourceDir() / "shaders", scratch_ / folder);
  const auto at = [&](const char* name) { return (scratch_ / name).string(); };
  const std::string script =
      "panel off; key L; screenshot " + at("0.png") + "; wait reload; screenshot " + at("1.png") +
      "; wait reload; screenshot " + at("2.png") + "; reload " + at("b") + "; screenshot " +
      at("3.png") + "; wait reload; screenshot " + at("4.png") + "; quit";
  // Each edit is made once the viewer says it captured the picture before it.
  const auto edit = [&](const std::string& line) {
    if (contains(line, "captured " + at("0.png")))
      replaceOutput(scratch_ / "a/per_pixel.frag", "1.0, 0.0, 1.0");
    if (contains(line, "captured " + at("1.png")))  // appended in place: no longer compiles
      std::ofstream(scratch_ / "a/per_pixel.frag", std::ios::app) << "undeclaredName;\n";
    if (contains(line, "captured " + at("3.png")))
      replaceOutput(scratch_ / "b/per_pixel.frag", "0.0, 1.0, 0.0");
  };
  // runCommand, not runIllum: the shaders are the test's to change while illum runs.
  const test::OwnDisplay display;
  const auto result =
      test::runCommand("export DISPLAY=" + display.name() + "; cd '" + scratch_.path().string() +
                           "' && timeout -s KILL 120 '" + test::executable().string() +
                           "' view --size 320x180 --shader-dir a --actions '" + script + "'",
                       edit);
  ASSERT_EQ(result.exitCode, 0) << result.output;
  std::vector<Image> shots;
  for (const char* name : {"0.png", "1.png", "2.png", "3.png", "4.png"}) {
    auto shot = test::readPng(scratch_ / name);
    ASSERT_TRUE(shot) << name;
    shots.push_back(*shot);
  }
  const std::size_t pixels = std::size_t(shots[0].width) * shots[0].height;
  EXPECT_EQ(pixelsOf(shots[0], true), 0u);
  EXPECT_GT(pixelsOf(shots[1], true), pixels / 2) << "the edit was not reloaded";
  // The broken edit: a banner, and above it the last good programs.
  EXPECT_GT(bannerPixels(shots[2]), std::size_t(shots[2].width) * 12 / 2) << result.output;
  const auto top = [](const Image& image) {
    return std::vector<std::uint8_t>(image.rgba.begin(),
                                     image.rgba.begin() + 40L * image.width * 4);
  };
  EXPECT_EQ(top(shots[2]), top(shots[1])) << "the last good programs were not kept";
  EXPECT_TRUE(contains(result.output, "per_pixel.frag:")) << result.output;
  // After `reload DIR`, DIR is the folder watched.
  EXPECT_EQ(pixelsOf(shots[3], false), 0u);
  EXPECT_GT(pixelsOf(shots[4], false), pixels / 2) << "an edit of the reloaded folder was missed";
}

TEST(ViewerDisplay, AStaleOrEmptyDisplayPointsToRenderAsAMissingOneDoes) {
  for (const char* environment :
       {"env -u WAYLAND_DISPLAY DISPLAY=:987", "env -u WAYLAND_DISPLAY DISPLAY="}) {
    const auto result = test::runIllum({}, environment);
    EXPECT_EQ(result.exitCode, 3) << environment << "\n" << result.output;
    EXPECT_TRUE(contains(result.output, "'illum render' renders headless to PNG"))
        << environment << "\n"
        << result.output;
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
  }
}

TEST_F(ViewerSafety, EveryNameSetTakesHasASetterInTheViewer) {
  // One script that sets every name the parser accepts, each to a value it accepts: a name the
  // viewer's table lacks fails the script.
  std::string script;
  for (const std::string& name : settableNames())
    for (const char* value : {"1", "3"})
      if (parseActions("set " + name + " " + value)) {
        script += "set " + name + " " + value + "; ";
        break;
      }
  ASSERT_EQ(std::count(script.begin(), script.end(), ';'), std::ptrdiff_t(settableNames().size()));
  const auto result = view(scratch_.path(), {"--actions", script + "quit"});
  EXPECT_EQ(result.exitCode, 0) << result.output;
}

TEST_F(ViewerSafety, ASeventeenthLightIsRefusedNamingTheLimit) {
  std::string script;
  for (int i = 0; i < 16; ++i) script += "add-light; ";
  const auto result = view(scratch_.path(), {"--actions", script + "quit"});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_TRUE(contains(result.output, "16 lights, as many as the programs take")) << result.output;
}

}  // namespace
}  // namespace illum
