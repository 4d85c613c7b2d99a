// SPDX-License-Identifier: MIT
// No label of the panel is clipped at the lecture sizes, proven with ImGui's own
// measurements in a headless frame (no window, no GL): every labelled item notes the width
// its text needs, the width it got, and where it ends against the window's visible region.
// In the first tab (the main controls) nothing may end below the window either: at 1280x720
// every main control is reachable without scrolling.
#include "reference/probe.h"
#include "scene/default_scene.h"
#include "ui/label_fit.h"
#include "ui/panel.h"
#include "ui/ui_scale.h"
#include "viewer/overlay.h"
#include "viewer/panes.h"

#include <gtest/gtest.h>

#include <imgui.h>
#include <algorithm>
#include <cfloat>

namespace illum {
namespace {

struct Size {
  int width, height;
};

class PanelFit : public ::testing::TestWithParam<Size> {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    const Size size = GetParam();
    ImGui::GetIO().DisplaySize = {float(size.width), float(size.height)};
    applyUiScale(automaticUiScale(float(size.width), float(size.height), 1.0f, 1.0f));
    settings_.lights.resize(scene_.lights.size());
    settings_.material = int(scene_.materials.size()) - 1;
    info_.canTessellate = true;
    info_.frameRate = "1000 fps, 16.7 ms";
    info_.frameTime = "scene pass 12.34 ms wall; the GL timer query reads 0.000 ms, not believed";
    info_.renderer = "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6";
    info_.status = "captured illum-capture-0.png";
  }
  void TearDown() override { ImGui::DestroyContext(); }

  // Draws the panel twice (the first frame lays tabs out) and returns the second's notes.
  std::vector<LabelFit> draw() {
    std::vector<LabelFit> notes;
    const Size size = GetParam();
    for (int frame = 0; frame < 3; ++frame) {
      ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
      ImGui::NewFrame();
      recordLabelFits(frame == 2 ? &notes : nullptr);
      const WindowLayout layout =
          windowLayout(settings_.panel, float(size.width), float(size.height), size.width,
                       size.height, dockedPanelWidth(), panelBarHeight());
      const std::optional<PanelTab> tab = settings_.selectTab;
      // Presenting, the panel appears folded: the tests unfold it, as a click on its arrow would.
      if (frame > 0) ImGui::SetWindowCollapsed("###illum floating", false);
      drawPanel(settings_, scene_, info_, layout.panelX, layout.panelY, layout.panelWidth,
                layout.panelHeight);
      settings_.selectTab = tab;  // held until the notes are taken
      recordLabelFits(nullptr);
      ImGui::Render();
    }
    EXPECT_FALSE(notes.empty());
    return notes;
  }

  void expectAllFit(const std::vector<LabelFit>& notes, bool withinHeight,
                    const std::string& what) {
    for (const LabelFit& fit : notes) {
      LabelFit checked = fit;
      if (!withinHeight) checked.clipMaxY = 1e9f;
      EXPECT_TRUE(checked.fits()) << what << ": '" << fit.label << "' in tab '" << fit.tab
                                  << "' needs " << fit.textWidth << " of " << fit.roomWidth
                                  << ", ends at (" << fit.itemMaxX << ", " << fit.itemMaxY
                                  << ") past (" << fit.clipMaxX << ", " << fit.clipMaxY << ")";
    }
  }

  Scene scene_ = defaultScene();
  ViewerSettings settings_;
  PanelInfo info_;
};

TEST_P(PanelFit, TheMainTabFitsWithoutScrollingInEveryView) {
  for (int layout = 0; layout < kLayoutCount; ++layout) {
    settings_.layout = Layout(layout);
    settings_.selectTab = PanelTab::Scene;
    expectAllFit(draw(), true, "view " + std::to_string(layout));
  }
  // The warning for constants beyond the lecture notes' advice, too.
  scene_.materials.back().constants.kDiffuse = 0.9;
  settings_.matchPhong = true;
  expectAllFit(draw(), true, "k_d + k_s > 1");
  scene_.materials.back().constants.kAmbient = 1.5;  // both over: the longest warning
  expectAllFit(draw(), true, "k_d + k_s > 1 and k_a > 1");
}

// The three-way split's panes each show the program the panel says, the one `pane I program`
// or the panel's pane controls set.
TEST_P(PanelFit, TheSplitsPaneControlsShowEachPanesProgram) {
  settings_.layout = Layout::SideBySide;
  settings_.sideBySide[1] = ShadingModel::PhongUnnormalized;
  settings_.splitPane = 1;
  settings_.selectTab = PanelTab::Scene;
  const std::vector<LabelFit> notes = draw();
  const auto shown = [&](const std::string& label) {
    return std::any_of(notes.begin(), notes.end(),
                       [&](const LabelFit& fit) { return fit.label == label; });
  };
  EXPECT_TRUE(shown("pane 1"));
  EXPECT_TRUE(shown(std::string(programInfo(ShadingModel::PhongUnnormalized).label)));
  // Larger text: the program's short name where its label no longer fits the line.
  const Size size = GetParam();
  const float doubled = automaticUiScale(float(size.width), float(size.height), 1.0f, 2.0f);
  applyUiScale(doubled, automaticUiScale(float(size.width), float(size.height), 1.0f, 1.0f));
  settings_.selectTab = PanelTab::Scene;
  const std::vector<LabelFit> larger = draw();
  EXPECT_TRUE(std::any_of(larger.begin(), larger.end(),
                          [](const LabelFit& fit) { return fit.label == "phong-unnormalized"; }));
}

// The plot follows a probe: the incidence from its N and L, its V projected into the cut, in
// the plane from N (the mirror side positive) and across it from R (towards N x L positive).
TEST(LobePlotProbe, VIsProjectedIntoEitherCut) {
  const double degrees = lighting::kPi / 180.0, incidence = 40.0 * degrees;
  const glm::dvec3 N(0.0, 0.0, 1.0), L(-std::sin(incidence), 0.0, std::cos(incidence));
  const glm::dvec3 R(std::sin(incidence), 0.0, std::cos(incidence));
  const glm::dvec3 across = glm::normalize(glm::cross(N, L));
  PanelInfo info;
  info.probe.emplace();
  info.probe->hit = true;
  info.probe->N = N;
  info.probe->lights.push_back({L, R, glm::normalize(L + R), std::cos(incidence)});
  ViewerSettings settings;
  settings.lobeFromProbe = true;
  const Scene scene = defaultScene();
  // 10 degrees past R in the plane: 50 from N.
  info.probe->V = glm::dvec3(std::sin(50.0 * degrees), 0.0, std::cos(50.0 * degrees));
  LobePlotInput input = lobePlotFollowingProbe(settings, scene, info);
  EXPECT_NEAR(settings.incidenceDegrees, 40.0, 1e-4);
  ASSERT_TRUE(input.viewRadians);
  EXPECT_NEAR(*input.viewRadians, 50.0 * degrees, 1e-9);
  // 10 degrees from R towards N x L: +10 across.
  settings.lobeAcross = true;
  info.probe->V = std::cos(10.0 * degrees) * R + std::sin(10.0 * degrees) * across;
  input = lobePlotFollowingProbe(settings, scene, info);
  ASSERT_TRUE(input.viewRadians);
  EXPECT_NEAR(*input.viewRadians, 10.0 * degrees, 1e-9);
  EXPECT_EQ(input.cut, LobeCut::Across);
  // More than 90 degrees from R: off the half disc, so no V.
  info.probe->V = glm::normalize(-R + 0.1 * N);
  EXPECT_FALSE(lobePlotFollowingProbe(settings, scene, info).viewRadians);
  settings.lobeFromProbe = false;  // the slider took it off the probe
  settings.incidenceDegrees = 20.0f;
  EXPECT_NEAR(lobePlotFollowingProbe(settings, scene, info).incidenceRadians, 20.0 * degrees, 1e-6);
}

// The energy line names what is over 1: k_a alone is as much "more out than in" as the sum.
TEST_P(PanelFit, TheEnergyLineNamesWhatIsOverOne) {
  lighting::MaterialConstants& c = scene_.materials.back().constants;
  const auto says = [&](const std::string& line) {
    settings_.selectTab = PanelTab::Scene;
    const std::vector<LabelFit> notes = draw();
    return std::any_of(notes.begin(), notes.end(),
                       [&](const LabelFit& fit) { return fit.label == line; });
  };
  EXPECT_TRUE(says("k_d + k_s = 0.90 <= 1, k_a <= 1"));
  c.kAmbient = 1.5;
  EXPECT_TRUE(says("k_a = 1.50: more out than in"));
  c.kDiffuse = 0.8;
  EXPECT_TRUE(says("k_d + k_s = 1.10, k_a = 1.50 > 1"));
  c.kAmbient = 0.2;
  EXPECT_TRUE(says("k_d + k_s = 1.10: more out than in"));
}

TEST_P(PanelFit, NoLabelIsClippedInAnyTabOrTheBar) {
  info_.probe =
      reference::probePixel(scene_, sceneCamera(scene_), ShadingModel::Gouraud, 640, 360, 320, 170);
  ASSERT_TRUE(info_.probe->hit);
  settings_.lights[1].orbiting = true;
  for (PanelTab tab : {PanelTab::Lights, PanelTab::Lobe, PanelTab::Probe, PanelTab::Frame}) {
    settings_.selectTab = tab;
    expectAllFit(draw(), false, "tab " + std::to_string(int(tab)));
  }
  settings_.panel = PanelMode::Bar;
  expectAllFit(draw(), true, "the bar");
  settings_.panel = PanelMode::Floating;  // presenting, unfolded
  for (PanelTab tab : {PanelTab::Scene, PanelTab::Lights, PanelTab::Lobe, PanelTab::Probe}) {
    settings_.selectTab = tab;
    expectAllFit(draw(), false, "floating, tab " + std::to_string(int(tab)));
  }
}

// A lecturer's larger text (--ui-scale 1.25 to 2) scrolls the panel and cuts no label short,
// in any tab or view: lines wrap, a long check box's label wraps beside its box, a combo too
// narrow for its longest item takes the panel's width under its label, and the probe's table
// keeps the lights' columns that fit.
TEST_P(PanelFit, LargerTextCutsNoLabelInAnyTab) {
  info_.probe =
      reference::probePixel(scene_, sceneCamera(scene_), ShadingModel::Gouraud, 640, 360, 320, 170);
  scene_.materials.back().constants.kAmbient = 1.5;  // the longest warning
  scene_.materials.back().constants.kDiffuse = 0.9;
  for (float presentation : {1.25f, 1.5f, 1.75f, 2.0f}) {
    const Size size = GetParam();
    applyUiScale(automaticUiScale(float(size.width), float(size.height), 1.0f, presentation),
                 automaticUiScale(float(size.width), float(size.height), 1.0f, 1.0f));
    const std::string scale = "scale " + std::to_string(presentation);
    for (int layout = 0; layout < kLayoutCount; ++layout) {
      settings_.layout = Layout(layout);
      settings_.selectTab = PanelTab::Scene;
      expectAllFit(draw(), false, scale + ", view " + std::to_string(layout));
    }
    settings_.lobeFixedScale = true;  // its slider too
    settings_.layout = Layout::Single;
    for (PanelTab tab : {PanelTab::Lights, PanelTab::Lobe, PanelTab::Probe, PanelTab::Frame}) {
      settings_.selectTab = tab;
      expectAllFit(draw(), false, scale + ", tab " + std::to_string(int(tab)));
    }
  }
}

// The back row reads it: DejaVu Sans rasterized at its size (not ImGui's bitmap font scaled),
// at least a 45th of the window's height at the default scale.
TEST_P(PanelFit, TheTextIsARealFontAtLeastAFortyFifthOfTheWindowTall) {
  ImGui::NewFrame();
  const ImFont* font = ImGui::GetFont();
  ASSERT_NE(font, nullptr);
  ASSERT_NE(font->ConfigData, nullptr);
  EXPECT_NE(std::string(font->ConfigData->Name).find("DejaVuSans.ttf"), std::string::npos)
      << font->ConfigData->Name << ": fonts-dejavu-core is in scripts/setup's run set";
  EXPECT_GE(ImGui::GetFontSize(), float(GetParam().height) / 45.0f);
  ImGui::EndFrame();
}

// One caption size in every view, in a font rasterized at that size: a short pane's caption is
// as tall as a full window's, and a caption too wide for its pane wraps instead of shrinking.
TEST_P(PanelFit, EveryCaptionIsOneSizeAndWrapsRatherThanShrinks) {
  ImGui::NewFrame();
  const ImFont* font = captionFont();
  EXPECT_NEAR(font->FontSize, kCaptionScale * ImGui::GetFontSize(), 0.01f)
      << "at the default scale";
  ASSERT_NE(font->ConfigData, nullptr);
  EXPECT_FLOAT_EQ(font->ConfigData->SizePixels, font->FontSize) << "a scaled font";
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float height = float(GetParam().height);
  const float full = drawCaption(draw, {0, 0, height * 16 / 9, height}, "Gouraud");
  EXPECT_FLOAT_EQ(drawCaption(draw, {0, 0, height * 8 / 9, height / 3}, "Gouraud"), full);
  EXPECT_GE(
      drawCaption(draw, {0, 0, 6 * font->FontSize, height / 3}, "Phong, normal not renormalized"),
      full + 1.9f * font->FontSize)
      << "not wrapped onto three lines or more";
  EXPECT_EQ(drawCaption(draw, {400, 0, 600, height / 3}, "Phong, normal not renormalized", 400),
            0.0f)
      << "not beside a pane with room to its left";
  ImGui::EndFrame();
  // A lecturer's larger text grows the panel, not the text over the scene.
  const float panelText = ImGui::GetFontSize();
  const float automatic = automaticUiScale(height * 16 / 9, height, 1.0f, 1.0f);
  applyUiScale(2.0f * automatic, automatic);
  ImGui::NewFrame();
  EXPECT_FLOAT_EQ(ImGui::GetFontSize(), 2.0f * panelText);
  EXPECT_FLOAT_EQ(captionFont()->FontSize, kCaptionScale * panelText);
  EXPECT_FLOAT_EQ(pictureFont()->FontSize, panelText);
  ImGui::EndFrame();
}

// Wrapping breaks lines between words only, never after a "." inside a number as ImGui's own
// does, and cuts a word only when it alone is wider than the line.
TEST_P(PanelFit, LinesWrapBetweenWords) {
  ImGui::NewFrame();
  const ImFont* font = ImGui::GetFont();
  const float size = ImGui::GetFontSize();
  const float width = font->CalcTextSizeA(size, FLT_MAX, 0.0f, "Blinn 3.6 ms RMSE").x + 1.0f;
  const WrappedWords wrapped = wrapWords(font, size, "Blinn 3.6 ms RMSE 7.50", width);
  EXPECT_EQ(wrapped.text, "Blinn 3.6 ms RMSE\n7.50");
  EXPECT_EQ(wrapWords(font, size, "  .31 x .69", 1e6f).text, "  .31 x .69") << "an indent kept";
  const std::string path = "/a/very/long/path/without/any/spaces/in/it.png";
  const WrappedWords cut = wrapWords(font, size, path, 4.0f * size);
  EXPECT_GT(std::count(cut.text.begin(), cut.text.end(), '\n'), 0);
  std::string rejoined = cut.text;
  rejoined.erase(std::remove(rejoined.begin(), rejoined.end(), '\n'), rejoined.end());
  EXPECT_EQ(rejoined, path) << "nothing lost";
  EXPECT_GT(cut.longestWord, 4.0f * size) << "the cut word is reported, for the fit notes";
  ImGui::EndFrame();
}

TEST_P(PanelFit, ThePanelLeavesTheSceneMostOfTheWindow) {
  const Size size = GetParam();
  const WindowLayout layout =
      windowLayout(PanelMode::Docked, float(size.width), float(size.height), size.width,
                   size.height, dockedPanelWidth(), panelBarHeight());
  EXPECT_EQ(layout.scene.x + layout.scene.width, size.width);
  EXPECT_EQ(float(layout.scene.x), layout.panelWidth) << "the panel and the scene overlap";
  EXPECT_LE(layout.panelWidth, 0.4f * float(size.width));
}

INSTANTIATE_TEST_SUITE_P(LectureSizes, PanelFit,
                         ::testing::Values(Size{1280, 720}, Size{1920, 1080}),
                         [](const ::testing::TestParamInfo<Size>& size) {
                           return std::to_string(size.param.width) + "x" +
                                  std::to_string(size.param.height);
                         });

}  // namespace
}  // namespace illum
