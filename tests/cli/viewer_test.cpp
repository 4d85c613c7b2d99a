// SPDX-License-Identifier: MIT
// The real viewer window under Xvfb, driven by scripted input that goes through the same
// key handler as the keyboard (--actions). scripts/test provides the display.
#include "lighting/shading_model.h"
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>

namespace illum {
namespace {

int maxDifference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return 256;
  int largest = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3) largest = std::max(largest, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
  return largest;
}

// Each channel of b minus a, summed over the frame: which way a change went.
long long brightening(const Image& a, const Image& b) {
  long long sum = 0;
  for (std::size_t i = 0; i < std::min(a.rgba.size(), b.rgba.size()); ++i)
    if (i % 4 != 3) sum += int(b.rgba[i]) - int(a.rgba[i]);
  return sum;
}

// Pixels where b is brighter than a in some channel, and where it is darker in some channel.
std::pair<std::size_t, std::size_t> brighterAndDarker(const Image& a, const Image& b) {
  std::size_t brighter = 0, darker = 0;
  for (std::size_t i = 0; i + 3 < std::min(a.rgba.size(), b.rgba.size()); i += 4) {
    bool up = false, down = false;
    for (int c = 0; c < 3; ++c) {
      up |= b.rgba[i + c] > a.rgba[i + c] + 2;
      down |= b.rgba[i + c] + 2 < a.rgba[i + c];
    }
    brighter += up;
    darker += down;
  }
  return {brighter, darker};
}

class Viewer : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::canStartDisplays()) GTEST_SKIP() << "no Xvfb: scripts/setup --tests installs it";
  }
  // Runs the viewer on the built-in scene at 320x180 with the actions given.
  test::ProcessResult view(const std::string& actions, std::vector<std::string> extra = {}) {
    std::vector<std::string> arguments = {"view", "--size", "320x180", "--actions", actions};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return test::runIllum(arguments, "timeout 60");
  }
  Image shot(const std::string& name) {
    auto image = test::readPng(scratch_ / name);
    EXPECT_TRUE(image) << name << " was not written";
    return image ? *image : Image{};
  }
  Image headless(const std::string& model) {
    const auto result = test::runIllum({"render", "--model", model, "--size", "320x180", "--out",
                                        (scratch_ / "headless").string()});
    EXPECT_EQ(result.exitCode, 0) << result.output;
    auto image = test::readPng(scratch_ / "headless" / (model + "-0000.png"));
    return image ? *image : Image{};
  }
  std::string at(const std::string& name) const { return (scratch_ / name).string(); }
  test::ScratchDir scratch_;
};

TEST(View, WithoutADisplaySaysSoAndPointsToRender) {
  const auto result = test::runIllum({}, "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(result.exitCode, 3) << result.output;
  EXPECT_EQ(result.output,
            "illum: error: display: no display to open a window on; 'illum render' renders "
            "headless to PNG\n");
}

TEST_F(Viewer, OpensAndShowsTheSceneAndThePanel) {
  const auto result = view("wait 3; screenshot " + at("panel.png") +
                           "; panel off; wait 1; screenshot " + at("bare.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const Image panel = shot("panel.png"), bare = shot("bare.png");
  // Tagged as what the screen shows (sRGB), not as linear values (gAMA 1.0).
  std::ifstream file(scratch_ / "bare.png", std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(file), {}};
  EXPECT_NE(bytes.find("sRGB"), std::string::npos);
  EXPECT_EQ(bytes.find(std::string("gAMA\0\x01\x86\xa0", 8)), std::string::npos);
  ASSERT_EQ(panel.width, 320);
  ASSERT_EQ(panel.height, 180);
  // The scene: the red spheres are there (many pixels far redder than green).
  std::size_t red = 0;
  for (std::size_t i = 0; i < bare.rgba.size(); i += 4) red += bare.rgba[i] > bare.rgba[i + 1] + 60;
  EXPECT_GT(red, bare.rgba.size() / 4 / 20) << "no spheres in the frame";
  // The panel: its top-left corner differs from the bare frame, and its title bar is ImGui's
  // blue (about 41, 74, 122).
  std::size_t changed = 0, blue = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 120; ++x) {
      const std::size_t i = (std::size_t(y) * 320 + x) * 4;
      changed += panel.rgba[i] != bare.rgba[i] || panel.rgba[i + 2] != bare.rgba[i + 2];
      blue += panel.rgba[i + 2] > panel.rgba[i] + 40;
    }
  EXPECT_GT(changed, 3000u) << "no panel in the corner";
  EXPECT_GT(blue, 200u) << "no ImGui title bar";
}

TEST_F(Viewer, AutoPicksOnTheSceneOnScreenAndSaysWhy) {
  const auto result =
      test::runIllum({"view", "--size", "320x180", "--actions", "auto 0.02; wait 2; quit"},
                     "timeout 60 env XDG_CACHE_HOME='" + at("cache") + "'");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  EXPECT_NE(result.output.find("illum: --max-error 0.02: picked "), std::string::npos)
      << result.output;
  EXPECT_TRUE(std::filesystem::exists(scratch_ / "cache" / "illum" / "choice.csv"));
  EXPECT_TRUE(std::filesystem::exists(scratch_ / "cache" / "illum" / "cost-model.csv"));
}

TEST_F(Viewer, KeysSwitchProgramsAndTheSceneMatchesTheHeadlessFrame) {
  // Key N is the N-th program of the table.
  std::string actions = "panel off; key L";
  for (std::size_t i = 1; i <= kPrograms.size(); ++i)
    actions += "; key " + std::to_string(i) + "; screenshot " + at(std::to_string(i) + ".png");
  const auto result = view(actions + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  std::vector<Image> frames;
  for (std::size_t i = 1; i <= kPrograms.size(); ++i)
    frames.push_back(shot(std::to_string(i) + ".png"));
  for (std::size_t i = 0; i < kPrograms.size(); ++i) {
    const std::string model(kPrograms[i].name);
    for (std::size_t j = i + 1; j < kPrograms.size(); ++j)
      EXPECT_GT(maxDifference(frames[i], frames[j]), 20) << model << " vs " << kPrograms[j].name;
    // One renderer, two front ends: within 1/255 of `illum render`.
    EXPECT_LE(maxDifference(frames[i], headless(model)), 1) << model;
  }
}

TEST_F(Viewer, SplitAndDifferenceViewsShowMoreThanOneProgram) {
  const auto result =
      view("panel off; key L; key 1; screenshot " + at("single.png") + "; key S; screenshot " +
           at("pair.png") + "; key S; screenshot " + at("three.png") + "; key S; screenshot " +
           at("four.png") + "; key S; key D; screenshot " + at("difference.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const Image single = shot("single.png"), pair = shot("pair.png"), three = shot("three.png"),
              four = shot("four.png"), difference = shot("difference.png");
  EXPECT_GT(maxDifference(single, pair), 20);
  EXPECT_GT(maxDifference(pair, three), 20);
  EXPECT_GT(maxDifference(three, four), 20);
  // The heat map is black where Gouraud equals Phong (the background among them) and bright
  // where it loses the highlight.
  std::size_t black = 0, bright = 0;
  for (std::size_t i = 0; i < difference.rgba.size(); i += 4) {
    black += difference.rgba[i] == 0 && difference.rgba[i + 1] == 0 && difference.rgba[i + 2] == 0;
    bright += difference.rgba[i] == 255;
  }
  EXPECT_GT(black, difference.rgba.size() / 4 / 4);
  EXPECT_GT(bright, 20u);
}

TEST_F(Viewer, MaterialChangesAndAddedLightsAlterTheFrame) {
  const auto result = view("panel off; key L; screenshot " + at("before.png") +
                           "; set k_specular 0.9; screenshot " + at("specular.png") +
                           "; add-light; screenshot " + at("light.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const Image before = shot("before.png"), specular = shot("specular.png"),
              light = shot("light.png");
  EXPECT_GT(maxDifference(before, specular), 20);
  EXPECT_GT(maxDifference(specular, light), 20);
  // More k_s and one more light only ever add light: brighter somewhere, darker nowhere.
  const auto [moreSpecular, lessSpecular] = brighterAndDarker(before, specular);
  EXPECT_GT(moreSpecular, 20u) << "k_s 0.9 brightened nothing";
  EXPECT_EQ(lessSpecular, 0u) << "raising k_s darkened pixels";
  const auto [lit, unlit] = brighterAndDarker(specular, light);
  EXPECT_GT(lit, 100u) << "the added light lit nothing";
  EXPECT_EQ(unlit, 0u) << "adding a light darkened pixels";
  EXPECT_GT(brightening(specular, light), 0);
}

// The model's switches, from a script as from the panel's check boxes: without f(n) Blinn's
// highlight only darkens (at n = 64 the factor is about 2.9), and Blinn's exact factor (10e)
// moves it a little.
TEST_F(Viewer, TheModelsSwitchesChangeTheFrameTheWayTheyShould) {
  const auto result =
      view("panel off; key L; key 3; screenshot " + at("normalized.png") +
           "; set normalize 0; screenshot " + at("plain.png") +
           "; set normalize 1; set exact-blinn-factor 1; screenshot " + at("exact.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const Image normalized = shot("normalized.png"), plain = shot("plain.png");
  // Below the caption "Blinn, not normalized", which the switch brings.
  const auto below = [](Image image) {
    image.rgba.erase(image.rgba.begin(), image.rgba.begin() + std::ptrdiff_t(image.width) * 4 * 45);
    image.height -= 45;
    return image;
  };
  const auto [brighter, darker] = brighterAndDarker(below(normalized), below(plain));
  EXPECT_GT(darker, 50u) << "the unnormalized highlight is not dimmer";
  EXPECT_EQ(brighter, 0u) << "dropping f(n) brightened pixels";
  const int moved = maxDifference(normalized, shot("exact.png"));
  EXPECT_GT(moved, 0) << "the exact factor changed nothing";
  EXPECT_LT(moved, maxDifference(normalized, plain)) << "the exact factor is a small change";
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST_F(Viewer, HotReloadKeepsTheLastGoodProgramAndRecovers) {
  const auto shaders = test::sourceDir() / "shaders";
  for (const char* folder : {"good", "broken"}) {
    std::filesystem::create_directories(scratch_ / folder);
    for (const auto& entry : std::filesystem::directory_iterator(shaders))
      std::filesystem::copy_file(entry.path(), scratch_ / folder / entry.path().filename());
  }
  // Break lighting.glsl: illumPhongNormalization now returns an undeclared name.
  std::string library = test::fileBytes(scratch_ / "broken" / "lighting.glsl");
  const std::string body = "return (n + 2.0) / (2.0 * ILLUM_PI);";
  const auto at = library.find(body);
  ASSERT_NE(at, std::string::npos);
  const int line = int(std::count(library.begin(), library.begin() + long(at), '\n')) + 1;
  library.replace(at, body.size(), "return undeclaredName;");
  writeText(scratch_ / "broken" / "lighting.glsl", library);

  const auto result =
      view("panel off; key L; screenshot " + this->at("a.png") + "; reload " + this->at("broken") +
               "; screenshot " + this->at("b.png") + "; reload " + this->at("good") +
               "; key 3; screenshot " + this->at("c.png") + "; quit",
           {"--shader-dir", this->at("good")});
  ASSERT_EQ(result.exitCode, 0) << result.output;
  // The error names the file and the line.
  EXPECT_NE(result.output.find("lighting.glsl:" + std::to_string(line)), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("shaders reloaded from " + this->at("good")), std::string::npos)
      << result.output;
  // The program, the stage and the count of further errors, on one line.
  EXPECT_NE(result.output.find("(the gouraud program's vertex stage"), std::string::npos)
      << result.output;
  // Above the error's banner the picture is the last good program's; the banner is red.
  const Image before = shot("a.png"), broken = shot("b.png");
  ASSERT_EQ(before.width, broken.width);
  const auto rows = [](const Image& image, int from, int to) {
    return std::vector<unsigned char>(image.rgba.begin() + long(from) * image.width * 4,
                                      image.rgba.begin() + long(to) * image.width * 4);
  };
  EXPECT_EQ(rows(before, 0, 60), rows(broken, 0, 60)) << "the last good program was not kept";
  std::size_t red = 0;
  for (int y = broken.height - 12; y < broken.height; ++y)
    for (int x = 0; x < broken.width; ++x) {
      const unsigned char* p = &broken.rgba[(std::size_t(y) * broken.width + x) * 4];
      red += p[0] > 110 && p[1] < 60 && p[2] < 60;
    }
  EXPECT_GT(red, std::size_t(broken.width) * 12 / 2) << "no banner on the picture";
  EXPECT_LE(maxDifference(shot("c.png"), headless("blinn")), 1)
      << "the fixed shaders were not used";
}

TEST_F(Viewer, AShaderFolderThatDoesNotCompileIsBadInputAtStart) {
  std::filesystem::create_directories(scratch_ / "broken");
  for (const auto& entry : std::filesystem::directory_iterator(test::sourceDir() / "shaders"))
    std::filesystem::copy_file(entry.path(), scratch_ / "broken" / entry.path().filename());
  std::string vertex = test::fileBytes(scratch_ / "broken" / "per_vertex.vert");
  const std::string main = "void main() {";
  ASSERT_NE(vertex.find(main), std::string::npos);
  vertex.replace(vertex.find(main), main.size(), "void main() { undeclaredName;");
  writeText(scratch_ / "broken" / "per_vertex.vert", vertex);
  const auto result = view("wait 2; quit", {"--shader-dir", this->at("broken")});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  std::smatch line;
  ASSERT_TRUE(std::regex_search(
      result.output, line,
      std::regex(
          R"(illum: error: per_vertex\.vert:\d+\(\d+\): error: `undeclaredName' undeclared \(the gouraud program's vertex stage(; \d+ more errors?)?\)\n)")))
      << result.output;
  EXPECT_EQ(result.output.find("window:"), std::string::npos) << "it drew a frame first";
}

TEST_F(Viewer, LightsAndTheCameraMoveFromAScript) {
  const auto result = view("panel off; key L; screenshot " + at("a.png") +
                           "; light 0 off; light 1 off; screenshot " + at("dark.png") +
                           "; light 0 on; light 0 colour 0 0 1; screenshot " + at("blue.png") +
                           "; camera orbit 40 0; screenshot " + at("turned.png") +
                           "; camera reset; light 0 colour 1 1 1; light 1 on; screenshot " +
                           at("back.png") + "; light 5 on; quit");
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("illum: error: --actions: action 16 ('light 5 on'): no light 5 "
                               "(the scene has 2)"),
            std::string::npos)
      << result.output;
  const Image lit = shot("a.png");
  EXPECT_LT(brightening(lit, shot("dark.png")), 0) << "switching the lights off";
  const Image blue = shot("blue.png");
  long long redLost = 0;
  for (std::size_t i = 0; i < lit.rgba.size(); i += 4)
    redLost += int(lit.rgba[i]) - int(blue.rgba[i]);
  EXPECT_GT(redLost, 0) << "a blue light 0 should light less red";
  EXPECT_GT(maxDifference(lit, shot("turned.png")), 40) << "the camera did not orbit";
  EXPECT_EQ(maxDifference(lit, shot("back.png")), 0) << "reset and white again";
}

// A probe is of a pixel of the window: one outside it is the script's mistake, not nothing.
TEST_F(Viewer, AProbeOutsideTheWindowIsBadInput) {
  const auto result = view("probe 10000 10; quit");
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("illum: error: --actions: action 1 ('probe 10000 10'): outside "
                               "the 320x180 window"),
            std::string::npos)
      << result.output;
}

// The arrow keys orbit and = and - zoom exactly as `camera orbit` and `camera zoom` do.
TEST_F(Viewer, TheCameraKeysMoveItAsTheCameraActionsDo) {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"key left", "camera orbit 15 0"}, {"key right", "camera orbit -15 0"},
      {"key up", "camera orbit 0 15"},   {"key down", "camera orbit 0 -15"},
      {"key =", "camera zoom 1"},        {"key -", "camera zoom -1"}};
  std::string actions = "panel off; key L; screenshot " + at("still.png");
  for (std::size_t i = 0; i < pairs.size(); ++i)
    actions += "; camera reset; " + pairs[i].first + "; screenshot " +
               at(std::to_string(i) + "k.png") + "; camera reset; " + pairs[i].second +
               "; screenshot " + at(std::to_string(i) + "a.png");
  const auto result = view(actions + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const Image still = shot("still.png");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Image byKey = shot(std::to_string(i) + "k.png");
    EXPECT_GT(maxDifference(still, byKey), 20) << pairs[i].first << " moved nothing";
    EXPECT_EQ(maxDifference(byKey, shot(std::to_string(i) + "a.png")), 0)
        << pairs[i].first << " is not " << pairs[i].second;
  }
}

// One program in its default state has no caption; under "match Phong" it says so, since
// the slider still shows n.
TEST_F(Viewer, AStateThePictureWouldHideIsCaptioned) {
  const auto result = view("panel off; key L; key 3; screenshot " + at("plain.png") +
                           "; key M; wait 2; screenshot " + at("matched.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const auto whiteInTheCorner = [](const Image& image) {
    std::size_t white = 0;
    for (int y = 0; y < image.height / 5; ++y)
      for (int x = 0; x < image.width / 2; ++x) {
        const unsigned char* p = &image.rgba[(std::size_t(y) * image.width + x) * 4];
        white += p[0] > 180 && p[1] > 180 && p[2] > 180;  // small text is antialiased
      }
    return white;
  };
  EXPECT_EQ(whiteInTheCorner(shot("plain.png")), 0u);
  EXPECT_GT(whiteInTheCorner(shot("matched.png")), 40u) << "no caption after M";
}

// Values above 1 (the normalized highlight is about 3): exposure brings them into view, and
// the false colour shows what the clamp cuts.
TEST_F(Viewer, ExposureAndTheFalseColourShowWhatTheClampCuts) {
  const auto result =
      view("panel off; key L; key 2; screenshot " + at("plain.png") +
           "; set exposure -2; wait 2; screenshot " + at("darker.png") +
           "; set exposure 0; set over-one 1; wait 2; screenshot " + at("over.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  EXPECT_LT(brightening(shot("plain.png"), shot("darker.png")), 0);
  const Image over = shot("over.png");
  std::size_t cyan = 0;
  for (std::size_t i = 0; i < over.rgba.size(); i += 4)
    cyan += over.rgba[i] == 0 && over.rgba[i + 1] == 255 && over.rgba[i + 2] == 255;
  EXPECT_GT(cyan, 10u) << "the highlights are above 1 and should be cyan";
  EXPECT_LT(cyan, over.rgba.size() / 4 / 10) << "only the highlights are above 1";
}

// The difference view carries its scale on the picture: the heat ramp, bottom right.
TEST_F(Viewer, TheDifferenceViewShowsItsScaleOnThePicture) {
  const auto result =
      // White at 255 levels: the picture itself stays dark red, the legend spans to white.
      view("panel off; key 1; key D; set heat 255; wait 2; screenshot " + at("heat.png") +
           "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const Image heat = shot("heat.png");
  std::size_t yellow = 0;
  for (int y = 0; y < heat.height / 4; ++y)
    for (int x = heat.width / 2; x < heat.width; ++x) {
      const unsigned char* p = &heat.rgba[(std::size_t(y) * heat.width + x) * 4];
      yellow += p[0] > 230 && p[1] > 180 && p[2] < 120;  // the ramp's yellow third
    }
  EXPECT_GT(yellow, 20u) << "no heat legend at the picture's top right";
}

TEST_F(Viewer, SaveThenLoadRoundTripsLightsAndMaterials) {
  const auto file = scratch_ / "saved.gltf";
  const auto result =
      view("set k_specular 0.77; set shininess 123.25; set k_diffuse 0.1; add-light; save " +
           file.string() + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  auto scene = loadGltfScene(file);
  ASSERT_TRUE(scene) << scene.error().line();
  ASSERT_EQ(scene->materials.size(), 2u);
  const lighting::MaterialConstants& shiny = scene->materials[1].constants;
  EXPECT_EQ(shiny.kSpecular, 0.77);
  EXPECT_EQ(shiny.kDiffuse, 0.1);
  EXPECT_EQ(shiny.shininess, 123.25);
  EXPECT_EQ(scene->materials[0].constants.kDiffuse, 0.7);  // the floor, untouched
  ASSERT_EQ(scene->lights.size(), 3u);
  EXPECT_EQ(scene->lights[0].positionWorld, glm::dvec3(-3.0, 5.0, 4.0));
  EXPECT_EQ(scene->lights[1].color, glm::dvec3(1.0, 0.7, 0.4));
  EXPECT_EQ(scene->lights[1].intensity, 0.6);
  const Light added = addedLight(defaultScene());  // the third light, placed for the scene
  EXPECT_EQ(scene->lights[2].positionWorld, added.positionWorld);
  EXPECT_EQ(scene->lights[2].color, added.color);
  EXPECT_EQ(scene->lights[2].intensity, added.intensity);
  // And it renders headless with the same look.
  const auto render = test::runIllum(
      {"render", file.string(), "--model", "phong", "--size", "64x36", "--out", at("out")});
  EXPECT_EQ(render.exitCode, 0) << render.output;
}

TEST(View, ABadActionFailsBeforeAnyWindowNamingItsPosition) {
  // No display needed: the script is parsed before the window would open.
  const auto result = test::runIllum({"view", "--actions", "key 2; wait 3; dance; quit"},
                                     "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_EQ(result.output.find("illum: error: --actions: action 3 ('dance'): unknown action"), 0u)
      << result.output;
  const auto key = test::runIllum({"view", "--actions", "key ctrl+q"}, "env -u DISPLAY");
  EXPECT_EQ(key.exitCode, 2) << key.output;
  EXPECT_NE(key.output.find("action 1 ('key ctrl+q'): unknown key 'ctrl+q'"), std::string::npos)
      << key.output;
}

TEST(View, EachCommandsHelpIsItsOwnAndTheViewersListsTheKeys) {
  const auto view = test::runIllum({"view", "--help"});
  EXPECT_EQ(view.exitCode, 0);
  for (const char* word :
       {"--ui-scale", "orbit-lights", "report", "auto [E]", "Ctrl+R", "F12", "probe X Y", "record"})
    EXPECT_NE(view.output.find(word), std::string::npos) << word << " in\n" << view.output;
  for (const auto& [command, word] : {std::pair{"render", "--video"},
                                      {"export-shaders", "--target"},
                                      {"bench", "--quick"},
                                      {"compare", "--flip"}}) {
    const auto help = test::runIllum({command, "--help"});
    EXPECT_EQ(help.exitCode, 0) << command;
    EXPECT_EQ(help.output.find("usage: illum " + std::string(command)), 0u) << help.output;
    EXPECT_NE(help.output.find(word), std::string::npos) << command;
  }
}

TEST(ViewerLongRun, TwoThousandFramesWithLightsOrbitingKeepMemoryAndObjectsFlat) {
  if (!test::canStartDisplays()) GTEST_SKIP() << "no Xvfb: scripts/setup --tests installs it";
  const auto result =
      test::runIllum({"view", "--size", "160x90", "--actions",
                      "orbit-lights; wait 100; report; wait 1900; report; quit"},
                     // ASan keeps freed memory in quarantine, which would read as growth.
                     "ASAN_OPTIONS=\"$ASAN_OPTIONS:quarantine_size_mb=0\" timeout 240");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const std::regex report(R"(frame (\d+): RSS (\d+) KiB, GL objects (\d+))");
  std::vector<std::smatch> reports;
  for (auto it = std::sregex_iterator(result.output.begin(), result.output.end(), report);
       it != std::sregex_iterator(); ++it)
    reports.push_back(*it);
  ASSERT_EQ(reports.size(), 2u) << result.output;
  std::printf("viewer: %s; %s\n", reports[0].str().c_str(), reports[1].str().c_str());
  EXPECT_EQ(reports[1][1], "2000");
  EXPECT_EQ(reports[0][3], reports[1][3]) << "GL objects changed";
  EXPECT_LE(std::stol(reports[1][2]), std::stol(reports[0][2]) + 4096) << "RSS grew";
}

}  // namespace
}  // namespace illum
