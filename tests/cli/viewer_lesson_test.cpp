// SPDX-License-Identifier: MIT
// The viewer as a lecture uses it, under Xvfb, driven by --actions and checked from the
// pixels and from the probe's printed numbers: the panel beside the picture, the split and
// the grid as whole labelled views, the probe agreeing with the CPU reference and with
// `illum render`, the lobe plot, the light markers, framing, the frame rate and recording.
#include "reference/probe.h"
#include "reference/reference_renderer.h"
#include "scene/default_scene.h"
#include "test_support.h"
#include "viewer/panes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <regex>

namespace illum {
namespace {

class Lesson : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::canStartDisplays()) GTEST_SKIP() << "no Xvfb: scripts/setup --tests installs it";
  }
  test::ProcessResult view(const std::string& size, const std::string& actions,
                           const std::string& environment = "timeout 120") {
    return test::runIllum({"view", "--size", size, "--actions", actions}, environment);
  }
  Image shot(const std::string& name) {
    auto image = test::readPng(scratch_ / name);
    EXPECT_TRUE(image) << name << " was not written";
    return image ? *image : Image{};
  }
  std::string at(const std::string& name) const { return (scratch_ / name).string(); }
  test::ScratchDir scratch_;
};

const unsigned char* pixel(const Image& image, int x, int y) {
  return &image.rgba[(std::size_t(y) * image.width + x) * 4];
}

// The scene's background (the built-in scene's), where nothing is drawn.
bool isBackground(const unsigned char* p) {
  static const glm::dvec3 background = defaultScene().background;
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(p[c]) - int(reference::toByte(background[c]))) > 1) return false;
  return true;
}

// The probe's lines from the viewer's output, without the "illum: probe: " prefix.
std::vector<std::string> probeLines(const std::string& output) {
  std::vector<std::string> lines;
  const std::string prefix = "illum: probe: ";
  for (std::size_t at = output.find(prefix); at != std::string::npos;
       at = output.find(prefix, at + 1))
    lines.push_back(output.substr(at + prefix.size(), output.find('\n', at) - at - prefix.size()));
  return lines;
}

TEST_F(Lesson, TheDockedPanelLeavesThePictureUncoveredAndTheProbeReadsIt) {
  // A pixel on the coarse sphere, right of the panel.
  const auto result =
      view("1280x720", "key 1; probe 670 340; wait 2; screenshot " + at("docked.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const std::vector<std::string> lines = probeLines(result.output);
  ASSERT_FALSE(lines.empty()) << result.output;
  std::smatch size;
  ASSERT_TRUE(
      std::regex_search(lines[0], size, std::regex(R"(pixel (\d+) (\d+) of (\d+)x(\d+), gouraud)")))
      << lines[0];
  const int x = std::stoi(size[1]), y = std::stoi(size[2]);
  const int width = std::stoi(size[3]), height = std::stoi(size[4]);
  EXPECT_EQ(height, 720);
  EXPECT_GT(width, 1280 * 6 / 10) << "the panel takes more than 40% of the window";
  // Probed before the first frame: the layout is already the docked one.
  EXPECT_LT(width, 1280) << "the probe did not see the panel";
  EXPECT_EQ(x, 670 - (1280 - width));
  // The same numbers as the CPU reference, to the last printed digit.
  const Scene scene = defaultScene();
  const reference::Probe expected =
      reference::probePixel(scene, paneCamera(sceneCamera(scene), double(width) / height),
                            ShadingModel::Gouraud, width, height, x, y);
  ASSERT_TRUE(expected.hit);
  EXPECT_EQ(lines, reference::probeLines(expected));
  // And the picture is there, uncovered: the window shows the probed value (GL within 1/255).
  const Image docked = shot("docked.png");
  for (int c = 0; c < 3; ++c)
    EXPECT_LE(std::abs(int(pixel(docked, 670, 340)[c]) - expected.bytes[std::size_t(c)]), 1) << c;
  // Left of the scene is the panel: its tab bar is ImGui's blue.
  std::size_t blue = 0;
  for (int row = 30; row < 70; ++row)
    for (int column = 0; column < 1280 - width; ++column)
      blue += pixel(docked, column, row)[2] > pixel(docked, column, row)[0] + 60;
  EXPECT_GT(blue, 2000u);
}

// The probe's ring marks the pixel probed only while the picture under it is the one probed:
// another view, or a camera moved, takes it away.
TEST_F(Lesson, TheProbesMarkStaysOnlyOnThePictureItProbed) {
  const auto result =
      view("640x360", "panel off; key L; key 1; probe 300 170; wait 1; screenshot " + at("a.png") +
                          "; key S; wait 1; screenshot " + at("b.png") +
                          "; key S; key S; key S; "
                          "key left; wait 1; screenshot " +
                          at("c.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const auto ring = [&](const std::string& name) {
    const Image image = shot(name);
    std::size_t green = 0;
    for (int y = 140; y < 200; ++y)
      for (int x = 270; x < 330; ++x) {
        const unsigned char* p = pixel(image, x, y);
        green += p[0] > 100 && p[0] < 140 && p[1] > 240 && p[2] > 100 && p[2] < 140;
      }
    return green;
  };
  EXPECT_GT(ring("a.png"), 30u) << "no mark on the probed pixel";
  EXPECT_EQ(ring("b.png"), 0u) << "the mark stayed on another view";
  EXPECT_EQ(ring("c.png"), 0u) << "the mark stayed after the camera moved";
}

TEST_F(Lesson, AResizedWindowLaysItselfOutAgain) {
  const auto result = view("1280x720", "wait 2; resize 1920x1080; probe 1500 500; screenshot " +
                                           at("big.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const Image big = shot("big.png");
  EXPECT_EQ(big.width, 1920);
  EXPECT_EQ(big.height, 1080);
  const std::vector<std::string> lines = probeLines(result.output);
  ASSERT_FALSE(lines.empty()) << result.output;
  std::smatch size;
  ASSERT_TRUE(std::regex_search(lines[0], size, std::regex(R"(of (\d+)x(\d+))"))) << lines[0];
  EXPECT_EQ(std::stoi(size[2]), 1080);
  // The panel grew with the window (a larger font), and still leaves the scene 60%.
  const int width = std::stoi(size[1]);
  EXPECT_LT(width, 1920 - 600);
  EXPECT_GT(width, 1920 * 6 / 10);
}

TEST_F(Lesson, TheProbeMatchesIllumRenderPixelForPixel) {
  const auto result = view("320x180", "panel off; key 3; probe 160 95; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const std::vector<std::string> lines = probeLines(result.output);
  ASSERT_FALSE(lines.empty()) << result.output;
  std::smatch bytes;
  ASSERT_TRUE(std::regex_search(lines.back(), bytes,
                                std::regex(R"(after the clamp \(0..255\) (\d+) (\d+) (\d+))")));
  const auto render =
      test::runIllum({"render", "--model", "blinn", "--size", "320x180", "--out", at("headless")});
  ASSERT_EQ(render.exitCode, 0) << render.output;
  const auto frame = test::readPng(scratch_ / "headless" / "blinn-0000.png");
  ASSERT_TRUE(frame);
  for (int c = 0; c < 3; ++c)
    EXPECT_LE(std::abs(int(pixel(*frame, 160, 95)[c]) - std::stoi(bytes[std::size_t(c + 1)])), 1);
}

// The arrangement the viewer picks for the built-in scene: from what its camera frames.
double builtInContentAspect() {
  const Scene scene = defaultScene();
  return framingOf(sceneCamera(scene), contentCorners(scene)).aspect();
}

TEST_F(Lesson, TheThreeWaySplitShowsThreeWholeIdenticalViews) {
  const auto result =
      view("1280x720", "panel off; key L; key S; key S; wait 2; screenshot " + at("three.png") +
                           "; key S; wait 2; screenshot " + at("grid.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const Image three = shot("three.png");
  const std::vector<Pane> panes =
      panesFor(Layout::SideBySide, ShadingModel::Phong, {0, 0, 1280, 720}, builtInContentAspect());
  ASSERT_EQ(panes.size(), 3u);
  // The same geometry under the same camera: the panes' silhouettes agree (below the
  // captions), while their shading differs.
  const auto mask = [&](const Pane& pane, int x, int y) {
    const int top = 720 - pane.viewport.y - pane.viewport.height;
    return isBackground(pixel(three, pane.viewport.x + x, top + y));
  };
  std::size_t agree = 0, total = 0, objects = 0;
  for (int y = panes[0].viewport.height / 4; y < panes[0].viewport.height; y += 2)
    for (int x = 0; x < panes[0].viewport.width; x += 2) {
      const bool background = mask(panes[0], x, y);
      agree += background == mask(panes[1], x, y) && background == mask(panes[2], x, y);
      objects += !background;
      ++total;
    }
  EXPECT_GT(double(agree) / double(total), 0.995);
  EXPECT_GT(objects, total / 20) << "the scene is missing";
  // Each pane is labelled: a caption's white text on its dark band at the pane's top, or
  // beside it in the empty picture left of a short last row.
  for (const Pane& pane : panes) {
    std::size_t white = 0;
    const int top = 720 - pane.viewport.y - pane.viewport.height;
    const int left = &pane == &panes.back() ? std::max(0, pane.viewport.x - 200) : pane.viewport.x;
    for (int y = top; y < top + 60; ++y)
      for (int x = left; x < pane.viewport.x + pane.viewport.width; ++x)
        white += pixel(three, x, y)[0] > 240 && pixel(three, x, y)[1] > 240;
    EXPECT_GT(white, 60u) << nameOf(pane.model) << " has no caption";
  }
  // The grid: every program's pane holds the scene.
  const Image grid = shot("grid.png");
  for (const Pane& pane :
       panesFor(Layout::Grid, ShadingModel::Phong, {0, 0, 1280, 720}, builtInContentAspect())) {
    std::size_t drawn = 0;
    const int top = 720 - pane.viewport.y - pane.viewport.height;
    for (int y = top; y < top + pane.viewport.height; y += 2)
      for (int x = pane.viewport.x; x < pane.viewport.x + pane.viewport.width; x += 2)
        drawn += !isBackground(pixel(grid, x, y));
    EXPECT_GT(drawn, std::size_t(pane.viewport.width * pane.viewport.height) / 4 / 10)
        << nameOf(pane.model);
  }
  // The short last row's caption sits in the empty picture left of its pane, off the scene:
  // white text there, and the pane's own top left corner is bare background.
  const Pane last =
      panesFor(Layout::Grid, ShadingModel::Phong, {0, 0, 1280, 720}, builtInContentAspect()).back();
  ASSERT_GT(last.viewport.x, 200) << "the last row is no longer centred";
  const int top = 720 - last.viewport.y - last.viewport.height;
  std::size_t white = 0, covered = 0;
  for (int y = top; y < top + 60; ++y) {
    for (int x = last.viewport.x - 200; x < last.viewport.x; ++x)
      white += pixel(grid, x, y)[0] > 240 && pixel(grid, x, y)[1] > 240;
    for (int x = last.viewport.x; x < last.viewport.x + 100; ++x)
      covered += !isBackground(pixel(grid, x, y));
  }
  EXPECT_GT(white, 60u) << "no caption beside the last pane";
  EXPECT_EQ(covered, 0u) << "a caption on the last pane's scene";
  // Beside the short last row, under its caption, the background as the panes show it.
  std::size_t spare = 0;
  for (int y = top + 100; y < 720; y += 3)
    for (int x = 0; x < last.viewport.x; x += 3) spare += !isBackground(pixel(grid, x, y));
  EXPECT_EQ(spare, 0u) << "the grid's spare cells are not the background";
}

// Issue 20's measure: the share of the picture (the window beside the docked panel) that
// the scene covers. Captions (their dark band and white text) and background do not count,
// and nor do white highlights, so the figure errs low.
TEST_F(Lesson, TheComparisonViewsFillThePicture) {
  static const glm::dvec3 background = defaultScene().background;
  const auto isCaption = [](const unsigned char* p) {
    bool band = true, white = true;
    for (int c = 0; c < 3; ++c) {
      const int dimmed = int(reference::toByte(background[c])) * 85 / 255;  // black at 170/255
      band = band && std::abs(int(p[c]) - dimmed) <= 3;
      white = white && p[c] > 235;
    }
    return band || white;
  };
  for (const char* size : {"1280x720", "1920x1080"}) {
    const auto result =
        view(size, "key S; wait 2; screenshot " + at("pair.png") +
                       "; report; key S; wait 2; screenshot " + at("three.png") + "; quit");
    ASSERT_EQ(result.exitCode, 0) << result.output;
    std::smatch picture;
    ASSERT_TRUE(
        std::regex_search(result.output, picture, std::regex(R"(picture (\d+),(\d+) (\d+)x(\d+))")))
        << result.output;
    const int x0 = std::stoi(picture[1]), width = std::stoi(picture[3]);
    const int height = std::stoi(picture[4]);
    for (const char* name : {"pair.png", "three.png"}) {
      const Image image = shot(name);
      ASSERT_EQ(image.height, height) << "the picture is not the window's height";
      std::size_t covered = 0;
      for (int y = 0; y < height; ++y)
        for (int x = x0; x < x0 + width; ++x) {
          const unsigned char* p = pixel(image, x, y);
          covered += !isBackground(p) && !isCaption(p);
        }
      const double share = double(covered) / (double(width) * height);
      std::printf("figure: %s %s: the scene covers %.2f of the picture\n", size, name, share);
      EXPECT_GE(share, 0.45) << size << " " << name;
    }
  }
}

TEST_F(Lesson, CaptionsCanCarryEachPanesErrorAgainstPhong) {
  const auto result =
      // With the wireframe on: it is drawn over the picture, and is no program's error.
      view("640x360", "panel off; key W; key S; key S; set pane-errors 1; wait 2; report; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  std::smatch errors;
  ASSERT_TRUE(std::regex_search(result.output, errors,
                                std::regex(R"(pane RMSE vs Phong ([\d.]+) ([\d.]+) ([\d.]+))")))
      << result.output;
  EXPECT_GT(std::stod(errors[1]), 0.5) << "Gouraud";
  EXPECT_EQ(std::stod(errors[2]), 0.0) << "Phong against itself";
  EXPECT_GT(std::stod(errors[3]), 0.1) << "Blinn";
}

// The docs' screenshots come out the same bytes each time: with the timings off, nothing live
// is left in the picture (the panel's title would show the frame rate, which changes each
// frame).
TEST_F(Lesson, WithTheTimingsOffTheSameStateIsTheSameBytes) {
  const auto result = view("640x360", "set timings 0; key 1; wait 4; screenshot " + at("a.png") +
                                          "; wait 6; screenshot " + at("b.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  EXPECT_TRUE(test::fileBytes(scratch_ / "a.png") == test::fileBytes(scratch_ / "b.png"));
  const auto timed = view("640x360", "key 1; wait 4; screenshot " + at("c.png") +
                                         "; wait 6; screenshot " + at("d.png") + "; quit");
  ASSERT_EQ(timed.exitCode, 0) << timed.output;
  // The frame rate in the title bar, which is what "timings 0" takes out.
  EXPECT_FALSE(test::fileBytes(scratch_ / "c.png") == test::fileBytes(scratch_ / "d.png"));
}

// README.md's "A worked lesson", step by step as its script says it, at 1280x720 with the panel
// docked: each step does what the lesson says it shows.
TEST_F(Lesson, TheReadmesLessonRunsAsWritten) {
  const auto result =
      view("1280x720",
           // 1. Gouraud; S S: the three-way split; S S again: Gouraud alone.
           "key 1; wait 2; screenshot " + at("first.png") + "; key S; key S; wait 2; screenshot " +
               at("split.png") + "; key S; key S; wait 2; screenshot " + at("alone.png") +
               // 2. The probe where Phong's highlight sits on the coarse sphere; then mesh up.
               "; tab probe; probe 664 323; set mesh 3; wait 2; probe 664 323"
               // 3. Phong, the fine sphere's highlight, the lobe tab, M, the incidence slider.
               "; key 2; probe 1037 327; tab lobe; key M; set incidence 40; wait 2; screenshot " +
               at("lobe.png") +
               // 4. 1, then D: Gouraud against per-pixel Phong.
               "; key M; key 1; key D; wait 2; screenshot " + at("heat.png") + "; report; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  std::smatch picture;
  ASSERT_TRUE(
      std::regex_search(result.output, picture, std::regex(R"(picture (\d+),(\d+) (\d+)x(\d+))")));
  const int x0 = std::stoi(picture[1]), width = std::stoi(picture[3]);
  const auto captionPixels = [](const Image& image, int from, int to) {
    std::size_t white = 0;
    for (int y = 0; y < 60; ++y)
      for (int x = from; x < to; ++x)
        white += pixel(image, x, y)[0] > 200 && pixel(image, x, y)[1] > 200 &&
                 pixel(image, x, y)[2] > 200;
    return white;
  };
  // Step 1: three captioned panes, then one program again, uncaptioned.
  const Image first = shot("first.png"), split = shot("split.png"), alone = shot("alone.png");
  EXPECT_GT(captionPixels(split, x0, x0 + width), 300u) << "no split after S S";
  std::size_t differ = 0;
  for (int y = 0; y < 720; ++y)
    for (int x = x0; x < x0 + width; ++x) differ += pixel(first, x, y)[0] != pixel(alone, x, y)[0];
  EXPECT_EQ(differ, 0u) << "the picture after S S S S is not Gouraud alone again";
  // Step 2: Gouraud's value at the probed pixel rises once the mesh is finer.
  const std::vector<std::string> lines = probeLines(result.output);
  std::vector<int> reds;
  for (const std::string& line : lines) {
    std::smatch bytes;
    if (std::regex_search(line, bytes, std::regex(R"(after the clamp \(0..255\) (\d+) )")))
      reds.push_back(std::stoi(bytes[1]));
  }
  ASSERT_EQ(reds.size(), 3u) << result.output;
  EXPECT_LT(reds[0], 200) << "Gouraud kept the highlight on the coarse sphere";
  EXPECT_GT(reds[1], reds[0] + 40) << "the highlight did not return with the mesh";
  // Step 3: the third probe is Phong on the fine sphere's highlight, light 0 near the mirror.
  std::vector<std::string> phong;
  int probes = 0;
  for (const std::string& line : lines) {
    probes += line.rfind("pixel ", 0) == 0;
    if (probes == 3) phong.push_back(line);
  }
  ASSERT_FALSE(phong.empty()) << result.output;
  EXPECT_NE(phong[0].find(", phong"), std::string::npos) << phong[0];
  std::smatch mirror;
  for (const std::string& line : phong)
    if (std::regex_search(line, mirror, std::regex(R"(^light 0: N\.L [\d.]+ R\.V ([\d.]+))")))
      break;
  ASSERT_FALSE(mirror.empty());
  EXPECT_GT(std::stod(mirror[1]), 0.95) << "not the highlight";
  // Step 4: the heat map of Gouraud against Phong is not black.
  const Image heat = shot("heat.png");
  std::size_t hot = 0;
  for (int y = 0; y < 720; ++y)
    for (int x = x0; x < x0 + width; ++x) hot += pixel(heat, x, y)[0] > 60;
  EXPECT_GT(hot, 500u) << "D after 1 showed no difference";
}

// E: the program beside its own heat map against per-pixel Phong; B: beside the lobe plot,
// drawn as large as its pane allows, here cut across the plane of incidence.
TEST_F(Lesson, AProgramStandsBesideItsDifferenceOrTheLobePlot) {
  const auto result =
      view("1280x720", "panel off; key 1; key E; wait 2; screenshot " + at("error.png") +
                           "; key 2; key B; set across 1; wait 2; screenshot " + at("lobe.png") +
                           "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const auto panes = [](Layout layout, ShadingModel model) {
    return panesFor(layout, model, {0, 0, 1280, 720}, builtInContentAspect());
  };
  // The share of a pane's pixels (below its caption) on the heat ramp: black, red, yellow,
  // white, each channel full before the next starts.
  const auto onRamp = [](const Image& image, const Pane& pane) {
    std::size_t on = 0, total = 0;
    const int top = 720 - pane.viewport.y - pane.viewport.height;
    for (int y = top + 60; y < top + pane.viewport.height - 90; ++y)
      for (int x = pane.viewport.x; x < pane.viewport.x + pane.viewport.width; ++x, ++total) {
        const unsigned char* p = pixel(image, x, y);
        on += (p[0] >= 250 || (p[1] <= 4 && p[2] <= 4)) && (p[1] >= 250 || p[2] <= 4);
      }
    return double(on) / double(total);
  };
  const Image error = shot("error.png");
  const std::vector<Pane> beside = panes(Layout::WithDifference, ShadingModel::Gouraud);
  ASSERT_EQ(beside.size(), 2u);
  EXPECT_LT(onRamp(error, beside[0]), 0.8) << "the first pane is not the picture";
  EXPECT_GT(onRamp(error, beside[1]), 0.99) << "the second pane is not the heat map";
  std::size_t hot = 0;
  const int top = 720 - beside[1].viewport.y - beside[1].viewport.height;
  for (int y = top; y < top + beside[1].viewport.height; ++y)
    for (int x = beside[1].viewport.x; x < beside[1].viewport.x + beside[1].viewport.width; ++x)
      hot += pixel(error, x, y)[0] > 60;
  EXPECT_GT(hot, 500u) << "Gouraud's difference from Phong is black";
  // The heat map is of this pane's own pixels: where the picture beside it shows background,
  // so does the heat map (black: background less background), pixel for pixel.
  ASSERT_EQ(beside[0].viewport.width, beside[1].viewport.width);
  std::size_t background = 0, misplaced = 0;
  const int top0 = 720 - beside[0].viewport.y - beside[0].viewport.height;
  // Left of the heat legend, which takes the pane's top right.
  for (int y = 60; y < beside[0].viewport.height - 90; ++y)
    for (int x = 0; x < beside[0].viewport.width * 6 / 10; ++x)
      if (isBackground(pixel(error, beside[0].viewport.x + x, top0 + y))) {
        ++background;
        const unsigned char* heat = pixel(error, beside[1].viewport.x + x, top + y);
        misplaced += heat[0] > 8 || heat[1] > 8 || heat[2] > 8;
      }
  EXPECT_GT(background, 5000u);
  EXPECT_EQ(misplaced, 0u) << "the heat map is not of its own pane's pixels";

  const Image lobe = shot("lobe.png");
  const std::vector<Pane> plot = panes(Layout::WithLobe, ShadingModel::Phong);
  ASSERT_EQ(plot.size(), 2u);
  ASSERT_EQ(plot[1].shows, PaneShows::LobePlot);
  std::size_t phong = 0, blinn = 0, scene = 0, light = 0;
  const int plotTop = 720 - plot[1].viewport.y - plot[1].viewport.height;
  for (int y = plotTop; y < plotTop + plot[1].viewport.height; ++y)
    for (int x = plot[1].viewport.x; x < plot[1].viewport.x + plot[1].viewport.width; ++x) {
      const unsigned char* p = pixel(lobe, x, y);
      const auto near = [p](int r, int g, int b) {
        return std::abs(p[0] - r) < 30 && std::abs(p[1] - g) < 30 && std::abs(p[2] - b) < 30;
      };
      phong += near(255, 150, 60);
      blinn += near(80, 200, 255);
      scene += near(150, 40, 30);   // a sphere's red
      light += near(255, 230, 90);  // L, drawn in the plane of incidence only
    }
  EXPECT_GT(phong, 200u) << "no Phong curve in the plot's pane";
  EXPECT_GT(blinn, 200u) << "no Blinn curve in the plot's pane";
  EXPECT_EQ(scene, 0u) << "the scene drawn under the plot";
  EXPECT_EQ(light, 0u) << "L drawn: the plot is not cut across the plane of incidence";
}

// F5, the presentation mode: the picture is the whole window, the frame `illum render` draws
// below the captions and markers, with the program's caption at the top left and the panel
// folded to its title bar at the top right; F5 again docks it.
TEST_F(Lesson, PresentingFillsTheWindowWithTheCaptionedPicture) {
  const auto result = view("1280x720", "key L; key 1; panel float; wait 2; report; screenshot " +
                                           at("present.png") + "; key F5; wait 2; report; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  std::vector<std::string> pictures;
  const std::regex picture(R"(picture (\d+,\d+ \d+x\d+))");
  for (auto it = std::sregex_iterator(result.output.begin(), result.output.end(), picture);
       it != std::sregex_iterator(); ++it)
    pictures.push_back((*it)[1]);
  ASSERT_EQ(pictures.size(), 2u) << result.output;
  EXPECT_EQ(pictures[0], "0,0 1280x720");
  EXPECT_NE(pictures[1], "0,0 1280x720") << "F5 again did not dock the panel";
  const Image shown = shot("present.png");
  ASSERT_TRUE(test::runIllum(
                  {"render", "--model", "gouraud", "--size", "1280x720", "--out", at("headless")})
                  .exitCode == 0);
  const auto rendered = test::readPng(scratch_ / "headless" / "gouraud-0000.png");
  ASSERT_TRUE(rendered);
  std::size_t differ = 0, caption = 0, bar = 0;
  for (int y = 0; y < 720; ++y)
    for (int x = 0; x < 1280; ++x) {
      const unsigned char *a = pixel(shown, x, y), *b = pixel(*rendered, x, y);
      const bool same =
          std::abs(a[0] - b[0]) <= 1 && std::abs(a[1] - b[1]) <= 1 && std::abs(a[2] - b[2]) <= 1;
      if (y >= 60) differ += !same;
      if (y < 60 && x < 300) caption += a[0] > 240 && a[1] > 240 && a[2] > 240;
      if (y < 60 && x >= 800) bar += !same;
    }
  EXPECT_EQ(differ, 0u) << "below the captions, the picture is not illum render's frame";
  EXPECT_GT(caption, 100u) << "the program is not named on the picture";
  EXPECT_GT(bar, 2000u) << "no folded panel at the top right";
  // While a recording runs, the floating panel is left out of the picture: the window is then
  // illum render's frame at the top right too.
  if (test::runCommand("command -v ffmpeg").exitCode != 0)
    GTEST_SKIP() << "ffmpeg is not installed (scripts/setup --tests installs it)";
  const auto recording =
      view("1280x720", "key L; key 1; key F5; record " + at("present.mp4") +
                           "; wait 3; screenshot " + at("recording.png") + "; record stop; quit");
  ASSERT_EQ(recording.exitCode, 0) << recording.output;
  const Image recorded = shot("recording.png");
  std::size_t panel = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 800; x < 1280; ++x) {
      const unsigned char *a = pixel(recorded, x, y), *b = pixel(*rendered, x, y);
      panel += std::abs(a[0] - b[0]) > 1 || std::abs(a[1] - b[1]) > 1 || std::abs(a[2] - b[2]) > 1;
    }
  EXPECT_EQ(panel, 0u) << "the floating panel is in the recorded picture";
}

// Which program each pane of the split shows is a lecturer's choice: Blinn in the first pane
// measures as Blinn does in the third.
TEST_F(Lesson, EachPaneOfTheSplitShowsTheProgramItWasGiven) {
  const auto result = view("640x360",
                           "panel off; key S; key S; pane 0 program blinn; set pane-errors 1; "
                           "wait 2; report; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  std::smatch errors;
  ASSERT_TRUE(std::regex_search(result.output, errors,
                                std::regex(R"(pane RMSE vs Phong ([\d.]+) ([\d.]+) ([\d.]+))")))
      << result.output;
  // Within 0.1%: the rows' heights differ by a pixel where the window does not divide by 3.
  EXPECT_NEAR(std::stod(errors[1]), std::stod(errors[3]), 1e-3 * std::stod(errors[3]))
      << "pane 0 and pane 2 both show Blinn";
  EXPECT_GT(std::stod(errors[1]), 1.0) << "Blinn differs from Phong";
  EXPECT_EQ(std::stod(errors[2]), 0.0) << "pane 1 is Phong";
}

TEST_F(Lesson, TheLobePlotDrawsBothLobesInThePanel) {
  const auto result = view(
      "1280x720", "tab lobe; set incidence 30; wait 2; screenshot " + at("lobe.png") + "; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const Image lobe = shot("lobe.png");
  std::size_t orange = 0, cyan = 0;
  for (int y = 0; y < 720; ++y)
    for (int x = 0; x < 440; ++x) {
      const unsigned char* p = pixel(lobe, x, y);
      orange += p[0] > 230 && p[1] > 130 && p[1] < 170 && p[2] < 90;  // Phong's curve
      cyan += p[0] < 110 && p[1] > 180 && p[2] > 230;                 // Blinn's curve
    }
  EXPECT_GT(orange, 100u);
  EXPECT_GT(cyan, 100u);
}

TEST_F(Lesson, LightsOutOfViewGetEdgeMarkersAndFFramesTightly) {
  const auto result =
      view("320x180", "panel off; wait 2; screenshot " + at("markers.png") +
                          "; key L; wait 1; screenshot " + at("none.png") +
                          "; key F; wait 1; screenshot " + at("framed.png") + "; report; quit");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const Image markers = shot("markers.png"), none = shot("none.png"), framed = shot("framed.png");
  // Both default lights are out of view: their arrows and labels are near the frame's edge,
  // none in its middle third.
  std::size_t nearEdge = 0, inside = 0;
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 320; ++x) {
      const bool differs = std::memcmp(pixel(markers, x, y), pixel(none, x, y), 3) != 0;
      const bool edge = x < 107 || x >= 213 || y < 60 || y >= 120;
      (edge ? nearEdge : inside) += differs;
    }
  EXPECT_GT(nearEdge, 40u);
  EXPECT_EQ(inside, 0u);
  // F: the bounding box fills the view: what is drawn spans nearly its width or its height.
  int left = 320, right = -1, top = 180, bottom = -1;
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 320; ++x)
      if (!isBackground(pixel(framed, x, y)))
        left = std::min(left, x), right = std::max(right, x), top = std::min(top, y),
        bottom = std::max(bottom, y);
  EXPECT_TRUE(right - left >= 272 || bottom - top >= 153)
      << left << ".." << right << " x " << top << ".." << bottom;
  // The frame rate: fps and ms a frame by wall clock, and the scene pass's timing.
  EXPECT_NE(result.output.find(" fps, "), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("scene pass "), std::string::npos) << result.output;
}

TEST_F(Lesson, RecordingWritesAnMp4OrSaysFfmpegIsMissing) {
  const auto missing = view("160x90", "record " + at("none.mp4") + "; wait 3; quit",
                            "timeout 60 env PATH=/nonexistent");
  EXPECT_EQ(missing.exitCode, 3) << missing.output;
  EXPECT_NE(missing.output.find("needs the ffmpeg program, which is not on PATH"),
            std::string::npos)
      << missing.output;
  EXPECT_FALSE(std::filesystem::exists(scratch_ / "none.mp4"));
  const auto headless = test::runIllum({"render", "--model", "phong", "--size", "64x36", "--video",
                                        at("none2.mp4"), "--out", at("none-out")},
                                       "env PATH=/nonexistent");
  EXPECT_EQ(headless.exitCode, 3) << headless.output;
  EXPECT_NE(headless.output.find("illum: error: " + at("none2.mp4") +
                                 ": an MP4 needs the ffmpeg program, which is not on PATH"),
            std::string::npos)
      << headless.output;
  EXPECT_FALSE(std::filesystem::exists(scratch_ / "none2.mp4"));
  EXPECT_FALSE(std::filesystem::exists(scratch_ / "none-out"));
  if (test::runCommand("command -v ffmpeg").exitCode != 0)
    GTEST_SKIP() << "ffmpeg is not installed (scripts/setup --tests installs it)";
  const auto recorded = view("320x180", "orbit-lights; record " + at("orbit.mp4") +
                                            "; wait 12; record stop; report; quit");
  ASSERT_EQ(recorded.exitCode, 0) << recorded.output;
  EXPECT_NE(recorded.output.find("recorded "), std::string::npos) << recorded.output;
  const auto probe = test::runCommand(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" +
      at("orbit.mp4") + "'");
  EXPECT_EQ(probe.exitCode, 0) << probe.output;
  EXPECT_EQ(probe.output.rfind("h264,", 0), 0u) << probe.output;
  // The picture only, not the docked panel (an odd side padded to even for H.264).
  std::smatch picture;
  ASSERT_TRUE(
      std::regex_search(recorded.output, picture, std::regex(R"(picture \d+,\d+ (\d+)x(\d+))")));
  const int width = std::stoi(picture[1]);
  EXPECT_LT(width, 320);
  EXPECT_EQ(probe.output.rfind("h264," + std::to_string((width + 1) / 2 * 2) + ",180,", 0), 0u)
      << probe.output;
  const auto render =
      test::runIllum({"render", "--model", "phong", "--size", "96x54", "--frames", "6", "--fps",
                      "12", "--video", at("render.mp4"), "--out", at("out")});
  EXPECT_EQ(render.exitCode, 0) << render.output;
  // Six frames at 12 a second: half a second.
  const auto frames = test::runCommand(
      "ffprobe -v error -count_frames -show_entries stream=nb_read_frames,r_frame_rate -of "
      "csv=p=0 '" +
      at("render.mp4") + "'");
  EXPECT_EQ(frames.output, "12/1,6\n") << frames.output;
  // Tagged with the frames' transfer: linear here (no --srgb), sRGB for the viewer's recording.
  const auto stream = [&](const std::string& file, const std::string& entries) {
    return test::runCommand("ffprobe -v error -count_frames -show_entries stream=" + entries +
                            " -of csv=p=0 '" + at(file) + "'")
        .output;
  };
  EXPECT_EQ(stream("render.mp4", "color_transfer,color_primaries"), "linear,bt709\n");
  // Every program in one video: each segment is captioned with its program's name, top left
  // (a one-program video, as render.mp4, is not). Measured as the caption's extent: the
  // rightmost near-white pixel in the band, in a frame of the first and of the last program.
  ASSERT_EQ(test::runIllum({"render", "--size", "320x180", "--frames", "2", "--video",
                            at("all.mp4"), "--out", at("out")})
                .exitCode,
            0);
  const auto captionExtent = [&](const std::string& video, int frame) {
    const std::string png = at(video + "-" + std::to_string(frame) + ".png");
    const auto extracted =
        test::runCommand("ffmpeg -v error -i '" + at(video) + "' -vf 'select=eq(n\\," +
                         std::to_string(frame) + ")' -frames:v 1 '" + png + "'");
    EXPECT_EQ(extracted.exitCode, 0) << extracted.output;
    const auto image = test::readPng(png);
    if (!image) return -2;
    int extent = -1;
    for (int y = 0; y < std::max(12, image->height / 14); ++y)
      for (int x = 0; x < image->width / 2; ++x)
        if (pixel(*image, x, y)[0] > 200 && pixel(*image, x, y)[1] > 200 &&
            pixel(*image, x, y)[2] > 200)
          extent = std::max(extent, x);
    return extent;
  };
  const int gouraud = captionExtent("all.mp4", 0), last = captionExtent("all.mp4", 9);
  EXPECT_GT(gouraud, 20) << "the first segment has no caption";
  EXPECT_GT(last, gouraud + 40) << "'phong-unnormalized' is not wider than 'gouraud'";
  EXPECT_EQ(captionExtent("render.mp4", 0), -1) << "a one-program video was captioned";
  EXPECT_EQ(stream("orbit.mp4", "color_transfer,color_primaries"), "iec61966-2-1,bt709\n");
  // --seconds: the same half second as a length.
  const auto timed =
      test::runIllum({"render", "--model", "phong", "--size", "96x54", "--seconds", "0.5", "--fps",
                      "12", "--video", at("timed.mp4"), "--out", at("out")});
  EXPECT_EQ(timed.exitCode, 0) << timed.output;
  EXPECT_EQ(stream("timed.mp4", "nb_read_frames,r_frame_rate"), "12/1,6\n");
  const auto refuses = [&](const std::vector<std::string>& arguments, const std::string& line) {
    const auto result = test::runIllum(arguments);
    EXPECT_EQ(result.exitCode, 2) << result.output;
    EXPECT_NE(result.output.find("illum: error: " + line), std::string::npos) << result.output;
  };
  refuses(
      {"render", "--frames", "6", "--seconds", "1", "--video", at("both.mp4"), "--out", at("out")},
      "--seconds: sets the number of frames; give --frames or --seconds");
  refuses({"render", "--seconds", "2", "--out", at("no-video")},
          "--seconds: is the --video's length; give --video FILE.mp4 too");
  refuses({"render", "--seconds", "0.01", "--video", at("short.mp4")},
          "--seconds: expected a number of seconds from 0.1 to 3600, got '0.01'");
  const auto alone = test::runIllum({"render", "--fps", "12", "--out", at("no-video")});
  EXPECT_EQ(alone.exitCode, 2);
  EXPECT_NE(alone.output.find("illum: error: --fps: is the --video's frame rate; give --video "
                              "FILE.mp4 too"),
            std::string::npos)
      << alone.output;
}

}  // namespace
}  // namespace illum
