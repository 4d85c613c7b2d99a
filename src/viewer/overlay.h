// SPDX-License-Identifier: MIT
//
// What ImGui draws over the picture: a pane's caption, and an arrow at the pane's edge for a
// light out of view. Only draw-list calls: no GL, no state.
#pragma once

#include "scene/camera.h"
#include "ui/panel.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <string>
#include <vector>

struct ImDrawList;

namespace illum {

struct Light;

// A pane in ImGui's units, from the window's top left.
struct PaneRect {
  float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
};

// The caption at the pane's top left, in the captions' font (kCaptionScale times the panel's)
// and wrapped to the pane's width, on a dark band so it reads over any picture. Returns the
// band's height. Where the picture leaves `roomLeft` empty beside the pane (a short last row,
// centred), wide enough for the caption's longest word, the caption goes there instead, off
// the scene, and it returns 0.
float drawCaption(ImDrawList* draw, const PaneRect& pane, const std::string& caption,
                  float roomLeft = 0.0f);

// A red band across the bottom of `picture` holding `text`, wrapped to its width, in the
// captions' size: for what the room must see (a shader that does not compile).
void drawBanner(ImDrawList* draw, const PaneRect& picture, const std::string& text);

// Where on the pane's edge (inset by `inset`) the arrow to a point at clip-space position
// `clip` goes, or nothing when the point is in view. Pure, for the tests.
std::optional<glm::vec2> edgeMarkerPosition(const PaneRect& pane, const glm::dvec4& clip,
                                            float inset);

// A light's name beside it when it is in view (the scene draws its disc), or an arrow at the
// edge pointing at it, labelled with its index, when it is out of view; "(off)" and grey when
// it is switched off. The label keeps clear of what `taken` holds (the caption, the other
// lights' labels) and inside the pane.
void drawLightMarker(ImDrawList* draw, const PaneRect& pane, const glm::dmat4& clipFromWorld,
                     const Light& light, bool enabled, int index, TakenRects& taken);

// A ring around the probed pixel, so the room sees which point the numbers are for.
void drawProbeMark(ImDrawList* draw, glm::vec2 at);

}  // namespace illum
