// SPDX-License-Identifier: MIT
#include "ui/ui_scale.h"

#include <imgui.h>

#include <algorithm>

namespace illum {

float automaticUiScale(float windowWidth, float windowHeight, float contentScale,
                       float presentationScale) {
  const float window =
      std::clamp(std::min(windowWidth / 1280.0f, windowHeight / 720.0f), 0.6f, 3.0f);
  return std::clamp(1.5f * window * contentScale * presentationScale, 0.75f, 6.0f);
}

void applyUiScale(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig font;
  font.SizePixels = 13.0f * scale;
  io.Fonts->AddFontDefault(&font);
  io.Fonts->Build();
  ImGuiStyle style;  // the defaults, scaled afresh each time (ScaleAllSizes compounds)
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 0.0f;  // a docked panel has square corners
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
}

float dockedPanelWidth() {
  return 23.0f * ImGui::GetFontSize();
}

float panelBarHeight() {
  const ImGuiStyle& style = ImGui::GetStyle();
  return ImGui::GetFrameHeight() + 2.0f * style.WindowPadding.y;
}

}  // namespace illum
