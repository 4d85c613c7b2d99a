// SPDX-License-Identifier: MIT
#include "ui/label_fit.h"

#include <imgui.h>
#include <imgui_internal.h>

namespace illum {
namespace {

std::vector<LabelFit>* gNotes = nullptr;
std::string gTab;

void note(const char* text, float textWidth, float roomWidth) {
  const ImGuiWindow* window = ImGui::GetCurrentWindow();
  LabelFit fit;
  fit.label = text;
  fit.tab = gTab;
  fit.textWidth = textWidth;
  fit.roomWidth = roomWidth;
  fit.itemMaxX = ImGui::GetItemRectMax().x;
  fit.itemMaxY = ImGui::GetItemRectMax().y;
  fit.clipMaxX = window->InnerClipRect.Max.x;
  fit.clipMaxY = window->InnerClipRect.Max.y;
  gNotes->push_back(fit);
}

}  // namespace

void recordLabelFits(std::vector<LabelFit>* notes) {
  gNotes = notes;
}

void labelFitTab(const std::string& tab) {
  gTab = tab;
}

void noteItem(const char* label, float reserved) {
  if (!gNotes) return;
  const char* end = ImGui::FindRenderedTextEnd(label);
  const std::string shown(label, end);
  note(shown.c_str(), ImGui::CalcTextSize(shown.c_str()).x, ImGui::GetItemRectSize().x - reserved);
}

void noteText(const char* text, float textWidth, float roomWidth) {
  if (gNotes) note(text, textWidth, roomWidth);
}

}  // namespace illum
