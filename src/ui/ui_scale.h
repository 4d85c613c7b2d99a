// SPDX-License-Identifier: MIT
//
// How big the panel is drawn: ImGui's font and sizes scaled for a room, following the
// window, the monitor's content scale and the lecturer's presentation scale. No GL: the
// viewer uploads the rebuilt font atlas itself.
#pragma once

struct ImFont;

namespace illum {

// 1.5 at 1280x720 (ImGui's 13 px font at 19.5 px), growing with the window's smaller
// proportion to 1280x720 (2.25 at 1920x1080), at least the monitor's content scale in window
// units (GLFW's content scale over the framebuffer's scale), times the presentation scale.
float automaticUiScale(float windowWidth, float windowHeight, float contentScale,
                       float presentationScale);

// Debian's DejaVu Sans (fonts-dejavu-core), the panel's and the captions' font; without it,
// ImGui's built-in one.
extern const char* const kPanelFont;

// Rebuilds ImGui's font atlas and sets the style's sizes to the defaults times scale. Needs an
// ImGui context; the caller re-uploads the atlas. The panel's font is 13 * scale pixels; the
// text on the picture (captions, light labels, the heat legend, the lobe plot's pane) follows
// pictureScale instead, the window's automatic scale without the lecturer's presentation
// factor: a larger --ui-scale grows the panel, not the text over the scene. Without it, the
// picture follows scale too.
void applyUiScale(float scale, float pictureScale = 0.0f);

// The captions are this many times the picture's text, in a font of their own.
inline constexpr float kCaptionScale = 1.5f;
ImFont* captionFont();
// The picture's other text.
ImFont* pictureFont();

// The docked panel's width in ImGui units for the current font.
float dockedPanelWidth();
// The bar's height: one row of widgets and the window padding.
float panelBarHeight();

}  // namespace illum
