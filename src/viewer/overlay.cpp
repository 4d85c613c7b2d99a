// SPDX-License-Identifier: MIT
#include "viewer/overlay.h"

#include "scene/scene.h"

#include "ui/panel.h"
#include "ui/ui_scale.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace illum {

float drawCaption(ImDrawList* draw, const PaneRect& pane, const std::string& caption,
                  float roomLeft) {
  // One size for every caption, in every view: the font rasterized at it. A caption wider than
  // its room wraps onto more lines, between words, rather than shrinking.
  ImFont* font = captionFont();
  const float size = font->FontSize, padding = 0.4f * ImGui::GetFontSize();
  // Beside the pane where the room there holds the caption's longest word and a few letters.
  const float besideWidth = roomLeft - 4.0f * padding;
  const WrappedWords besideText = wrapWords(font, size, caption, besideWidth);
  const bool beside = besideWidth >= std::max(besideText.longestWord, 4.0f * size);
  const std::string text =
      beside ? besideText.text
             : wrapWords(font, size, caption, std::max(pane.width - 4.0f * padding, size)).text;
  const ImVec2 extent = font->CalcTextSizeA(size, FLT_MAX, 0.0f, text.c_str());
  // At the top left: the panes frame their content centred, so a corner hides least of it.
  // Beside the pane, against its left edge.
  const ImVec2 at(beside ? pane.x - 2.0f * padding - extent.x : pane.x + 2.0f * padding,
                  pane.y + padding);
  draw->AddRectFilled({at.x - padding, pane.y},
                      {at.x + extent.x + padding, at.y + extent.y + padding},
                      IM_COL32(0, 0, 0, 170));
  draw->AddText(font, size, at, IM_COL32(255, 255, 255, 255), text.c_str());
  return beside ? 0.0f : extent.y + 2.0f * padding;
}

void drawBanner(ImDrawList* draw, const PaneRect& picture, const std::string& text) {
  ImFont* font = captionFont();
  const float size = font->FontSize, padding = 0.5f * ImGui::GetFontSize();
  const std::string lines = wrapWords(font, size, text, picture.width - 2.0f * padding).text;
  const ImVec2 extent = font->CalcTextSizeA(size, FLT_MAX, 0.0f, lines.c_str());
  const float top = picture.y + picture.height - extent.y - 2.0f * padding;
  draw->AddRectFilled({picture.x, top}, {picture.x + picture.width, picture.y + picture.height},
                      IM_COL32(150, 20, 20, 230));
  draw->AddText(font, size, {picture.x + padding, top + padding}, IM_COL32(255, 255, 255, 255),
                lines.c_str());
}

std::optional<glm::vec2> edgeMarkerPosition(const PaneRect& pane, const glm::dvec4& clip,
                                            float inset) {
  // In view: in front of the eye and inside the frustum's sides.
  if (clip.w > 0.0 && std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w) return std::nullopt;
  // The direction from the pane's centre, in NDC; behind the eye the projection flips it.
  double dx = clip.x, dy = clip.y;
  if (clip.w < 0.0) dx = -dx, dy = -dy;
  if (std::abs(dx) < 1e-12 && std::abs(dy) < 1e-12) dy = -1.0;
  const double halfWidth = 0.5 * pane.width - inset, halfHeight = 0.5 * pane.height - inset;
  // Scale the direction (in pixels, y down) until it meets the inset rectangle.
  const double px = dx * 0.5 * pane.width, py = -dy * 0.5 * pane.height;
  const double scale = std::min(halfWidth / std::max(std::abs(px), 1e-12),
                                halfHeight / std::max(std::abs(py), 1e-12));
  return glm::vec2(float(pane.x + 0.5 * pane.width + px * scale),
                   float(pane.y + 0.5 * pane.height + py * scale));
}

void drawLightMarker(ImDrawList* draw, const PaneRect& pane, const glm::dmat4& clipFromWorld,
                     const Light& light, bool enabled, int index, TakenRects& taken) {
  const float size = ImGui::GetFontSize();
  const glm::dvec4 clip = clipFromWorld * glm::dvec4(light.positionWorld, 1.0);
  const auto at = edgeMarkerPosition(pane, clip, 1.2f * size);
  const std::string label = "light " + std::to_string(index) + (enabled ? "" : " (off)");
  const glm::dvec3 color = enabled ? glm::clamp(light.color, 0.0, 1.0) : glm::dvec3(0.25);
  const ImU32 fill = IM_COL32(int(255 * color.r), int(255 * color.g), int(255 * color.b), 255);
  // White on a dark band, whatever the light's colour (a blue one would not read on the dark
  // background), after a square of that colour; kept inside the pane and clear of the others.
  const ImVec2 textSize = ImGui::CalcTextSize(label.c_str());
  const float swatch = 0.7f * textSize.y, pad = 3.0f;
  const glm::vec2 box(swatch + 2.0f * pad + textSize.x + pad, textSize.y + 2.0f * pad);
  const auto drawLabel = [&](glm::vec2 wanted, glm::vec2 step) {
    wanted = glm::clamp(wanted, glm::vec2(pane.x, pane.y),
                        glm::vec2(pane.x + pane.width - box.x, pane.y + pane.height - box.y));
    const glm::vec2 corner = taken.place(wanted, box, step);
    draw->AddRectFilled({corner.x, corner.y}, {corner.x + box.x, corner.y + box.y},
                        IM_COL32(0, 0, 0, 190));
    const float swatchY = corner.y + 0.5f * (box.y - swatch);
    draw->AddRectFilled({corner.x + pad, swatchY}, {corner.x + pad + swatch, swatchY + swatch},
                        fill);
    draw->AddText({corner.x + 2.0f * pad + swatch, corner.y + pad}, IM_COL32(255, 255, 255, 255),
                  label.c_str());
  };
  if (!at) {
    // In view: the scene draws the light's disc; its name goes beside it.
    const glm::vec2 onScreen(float(pane.x + (0.5 + 0.5 * clip.x / clip.w) * pane.width),
                             float(pane.y + (0.5 - 0.5 * clip.y / clip.w) * pane.height));
    drawLabel(onScreen + glm::vec2(0.8f * size, -1.4f * size), {0.0f, box.y + 2.0f});
    return;
  }
  const glm::vec2 center(pane.x + 0.5f * pane.width, pane.y + 0.5f * pane.height);
  glm::vec2 direction = *at - center;
  const float length = std::max(std::hypot(direction.x, direction.y), 1e-3f);
  direction /= length;
  const glm::vec2 side(-direction.y, direction.x);
  const glm::vec2 tip = *at + direction * (0.9f * size);
  const glm::vec2 left = *at + side * (0.6f * size), right = *at - side * (0.6f * size);
  draw->AddTriangleFilled({tip.x, tip.y}, {left.x, left.y}, {right.x, right.y}, fill);
  draw->AddTriangle({tip.x, tip.y}, {left.x, left.y}, {right.x, right.y}, IM_COL32(0, 0, 0, 255),
                    2.0f);
  // Inwards of the arrow's base, clear of it by half the label's extent along the direction,
  // then along the edge away from a label already there.
  const float clearance =
      0.2f * size + 0.5f * (std::abs(direction.x) * box.x + std::abs(direction.y) * box.y);
  const glm::vec2 labelCentre = *at - direction * clearance;
  drawLabel(labelCentre - 0.5f * box, std::abs(direction.x) > std::abs(direction.y)
                                          ? glm::vec2(0.0f, box.y + 2.0f)
                                          : glm::vec2(box.x + 8.0f, 0.0f));
}

void drawProbeMark(ImDrawList* draw, glm::vec2 at) {
  const float radius = 0.7f * ImGui::GetFontSize();
  const ImVec2 center(at.x + 0.5f, at.y + 0.5f);
  draw->AddCircle(center, radius, IM_COL32(0, 0, 0, 255), 32, 5.0f);
  draw->AddCircle(center, radius, IM_COL32(120, 255, 120, 255), 32, 2.5f);
  for (const ImVec2 direction : {ImVec2(1, 0), ImVec2(-1, 0), ImVec2(0, 1), ImVec2(0, -1)})
    draw->AddLine({center.x + direction.x * radius, center.y + direction.y * radius},
                  {center.x + direction.x * 1.8f * radius, center.y + direction.y * 1.8f * radius},
                  IM_COL32(120, 255, 120, 255), 2.5f);
}

}  // namespace illum
