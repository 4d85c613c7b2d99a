// SPDX-License-Identifier: MIT
//
// Where things go in the viewer's window: the docked panel, the scene area beside it, and
// each program's pane inside that area. Pure arithmetic on sizes, tested without a window.
#pragma once

#include "render/renderer.h"
#include "ui/settings.h"

#include <vector>

namespace illum {

struct Pane {
  ShadingModel model;
  Viewport viewport;  // framebuffer pixels from the bottom left
};

// The window split between the panel and the scene, which never overlap.
struct WindowLayout {
  // The panel's rectangle in ImGui's units (window coordinates from the top left); empty
  // when hidden.
  float panelX = 0.0f, panelY = 0.0f, panelWidth = 0.0f, panelHeight = 0.0f;
  Viewport scene;  // the rest, in framebuffer pixels from the bottom left
};

// The panel is `panelWidth` wide at the left (at most 45% of the window), or a bar
// `barHeight` tall across the top, or hidden. Window and framebuffer sizes differ on
// high-density screens; the scene's pixels are the framebuffer's.
WindowLayout windowLayout(PanelMode mode, float windowWidth, float windowHeight,
                          int framebufferWidth, int framebufferHeight, float panelWidth,
                          float barHeight);

// The panes of `layout` inside `area`, the current program being `current`. Each pane
// renders the whole scene with its own aspect; together they tile the area, pixel for pixel
// (the grid's short last row is centred, its cells as wide as the others).
std::vector<Pane> panesFor(Layout layout, ShadingModel current, const Viewport& area);
inline std::vector<Pane> panesFor(Layout layout, ShadingModel current, int width, int height) {
  return panesFor(layout, current, Viewport{0, 0, width, height});
}

// `count` panes in rows of equal panes, as square a grid as the count allows (2 x 2 for 4,
// 3 + 2 for 5), filled left to right and top to bottom, a short last row centred.
std::vector<Viewport> gridViewports(int count, int width, int height);

// The aspect scene cameras are made for: `illum render`'s default frame, 1280x720.
inline constexpr double kDesignAspect = 16.0 / 9.0;

// The camera a pane of `aspect` (width over height) draws with. Narrower than 16:9, the
// vertical field widens so the horizontal one stays: the pane shows the whole of what the
// scene's camera frames, not a slice of it. At 16:9 or wider it is the camera itself.
Camera paneCamera(const Camera& camera, double aspect);

// The RMSE in levels of 255 between two RGBA float frames (row 0 at the top, framebuffer
// size width x height) over the pane's pixels, each value clamped to 0..1 as shown.
double paneRmseLevels(const std::vector<float>& frame, const std::vector<float>& reference,
                      int width, int height, const Viewport& pane);

// The pane under the framebuffer pixel (x, y from the top left), or -1.
int paneAt(const std::vector<Pane>& panes, int framebufferHeight, int x, int y);

}  // namespace illum
