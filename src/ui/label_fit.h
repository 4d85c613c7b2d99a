// SPDX-License-Identifier: MIT
//
// Proof that no label of the panel is clipped: each labelled item is noted, with ImGui's own
// measurements, right after it is laid out; a test draws the panel headless at lecture sizes
// and checks every note.
#pragma once

#include <string>
#include <vector>

namespace illum {

struct LabelFit {
  std::string label;                       // the text shown
  std::string tab;                         // the panel tab it is in ("" for the bar)
  float textWidth = 0.0f;                  // what the text needs
  float roomWidth = 0.0f;                  // what the item gives it
  float itemMaxX = 0.0f, itemMaxY = 0.0f;  // the item's far corner
  float clipMaxX = 0.0f, clipMaxY = 0.0f;  // the window's visible region's far corner
  bool fits() const {
    return textWidth <= roomWidth + 0.5f && itemMaxX <= clipMaxX + 0.5f &&
           itemMaxY <= clipMaxY + 0.5f;
  }
};

// While set, the panel records every labelled item into `notes` (null stops it).
void recordLabelFits(std::vector<LabelFit>* notes);
// Which tab the next notes belong to.
void labelFitTab(const std::string& tab);

// Notes the last item. Without textWidth, the label's (up to "##") and the item's width,
// less `reserved` (a check box's square, a combo's arrow), are compared.
void noteItem(const char* label, float reserved = 0.0f);
// Notes text of textWidth shown in roomWidth, such as a combo's preview.
void noteText(const char* text, float textWidth, float roomWidth);

}  // namespace illum
