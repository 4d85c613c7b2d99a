// SPDX-License-Identifier: MIT
#include "ui/ui_scale.h"

#include <imgui.h>

#include <algorithm>
#include <filesystem>

namespace illum {

float automaticUiScale(float windowWidth, float windowHeight, float contentScale,
                       float presentationScale) {
  const float window =
      std::clamp(std::min(windowWidth / 1280.0f, windowHeight / 720.0f), 0.6f, 3.0f);
  return std::clamp(1.5f * window * contentScale * presentationScale, 0.75f, 6.0f);
}

const char* const kPanelFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

void applyUiScale(float scale, float pictureScale) {
  if (pictureScale <= 0.0f) pictureScale = scale;
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  // A real outline font rasterized at the size shown: ImGui's built-in bitmap font, scaled up,
  // draws strokes one or two pixels wide that the back of a room cannot read.
  ImFontConfig font;
  font.OversampleH = 2;
  const auto add = [&](float size) {
    font.SizePixels = size;
    if (!std::filesystem::exists(kPanelFont) ||
        !io.Fonts->AddFontFromFileTTF(kPanelFont, font.SizePixels, &font))
      io.Fonts->AddFontDefault(&font);
  };
  add(13.0f * scale);
  // The picture's sizes rasterized too, not the panel's glyphs stretched.
  add(kCaptionScale * 13.0f * pictureScale);
  add(13.0f * pictureScale);
  io.Fonts->Build();
  ImGuiStyle style;  // the defaults, scaled afresh each time (ScaleAllSizes compounds)
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 0.0f;  // a docked panel has square corners
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
}

namespace {

// The atlas's font size: the size of the next frame, also before it starts (the layout is
// needed by scripted clicks and keys, which run between frames).
float nextFontSize() {
  const ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  return atlas->Fonts.empty() ? ImGui::GetFontSize() : atlas->Fonts[0]->FontSize;
}

}  // namespace

ImFont* captionFont() {
  const ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  return atlas->Fonts.Size > 1 ? atlas->Fonts[1] : ImGui::GetFont();
}

ImFont* pictureFont() {
  const ImFontAtlas* atlas = ImGui::GetIO().Fonts;
  return atlas->Fonts.Size > 2 ? atlas->Fonts[2] : ImGui::GetFont();
}

float dockedPanelWidth() {
  return 23.0f * nextFontSize();
}

float panelBarHeight() {
  const ImGuiStyle& style = ImGui::GetStyle();
  return nextFontSize() + 2.0f * style.FramePadding.y + 2.0f * style.WindowPadding.y;
}

}  // namespace illum
