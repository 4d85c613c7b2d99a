// SPDX-License-Identifier: MIT
//
// Where things go in the viewer's window: the docked panel, the scene area beside it, and
// each program's pane inside that area. Pure arithmetic on sizes, tested without a window.
#pragma once

#include "render/renderer.h"
#include "ui/settings.h"

#include <vector>

namespace illum {

// What a pane shows: its program's picture, that picture's difference from per-pixel Phong
// as a heat map, or the lobe plot (drawn by the overlay; the scene pass leaves it empty).
enum class PaneShows { Picture, Difference, LobePlot };

struct Pane {
  ShadingModel model;
  Viewport viewport;  // framebuffer pixels from the bottom left
  PaneShows shows = PaneShows::Picture;
};

// The window split between the panel and the scene, which never overlap but when presenting
// (the panel floats over the whole picture).
struct WindowLayout {
  // The panel's rectangle in ImGui's units (window coordinates from the top left); empty
  // when hidden.
  float panelX = 0.0f, panelY = 0.0f, panelWidth = 0.0f, panelHeight = 0.0f;
  Viewport scene;  // the rest, in framebuffer pixels from the bottom left
};

// The panel is `panelWidth` wide at the left (at most 45% of the window), or a bar
// `barHeight` tall across the top, or hidden, or floating over the whole picture (the
// rectangle is where it first appears). Window and framebuffer sizes differ on
// high-density screens; the scene's pixels are the framebuffer's.
WindowLayout windowLayout(PanelMode mode, float windowWidth, float windowHeight,
                          int framebufferWidth, int framebufferHeight, float panelWidth,
                          float barHeight);

// What a scene camera frames: the box, in the camera's image plane (x and y over -z for a
// perspective camera, x and y for an orthographic one), around the scene's content as it falls
// inside the 16:9 frame. Invalid where nothing lies in front of the camera or the content
// reaches behind it (inside a room): panes then keep the camera's own framing.
struct Framing {
  bool valid = false;
  double centreX = 0.0, centreY = 0.0, halfWidth = 0.0, halfHeight = 0.0;
  double aspect() const { return valid && halfHeight > 0.0 ? halfWidth / halfHeight : 16.0 / 9.0; }
};
Framing framingOf(const Camera& camera, const std::vector<glm::dvec3>& contentPoints);

// The corners of each draw's box in world space: what framingOf needs, found once per scene.
std::vector<glm::dvec3> contentCorners(const Scene& scene);

// The first pane that shows a difference heat map, or null.
const Pane* differencePane(const std::vector<Pane>& panes);

// The panes of `layout` inside `area`, the current program being `current`. A layout of more
// than one pane takes the arrangement (columns by rows) that shows content of `contentAspect`
// largest; together the panes tile the area, pixel for pixel (a short last row is centred,
// its cells as wide as the others).
std::vector<Pane> panesFor(Layout layout, ShadingModel current, const Viewport& area,
                           double contentAspect = 16.0 / 9.0,
                           const std::array<ShadingModel, 3>& sideBySide = kSideBySideModels);
inline std::vector<Pane> panesFor(Layout layout, ShadingModel current, int width, int height) {
  return panesFor(layout, current, Viewport{0, 0, width, height});
}

// `count` panes in rows of `columns` (0: as square a grid as the count allows, 2 x 2 for 4,
// 3 + 2 for 5), filled left to right and top to bottom, a short last row centred.
std::vector<Viewport> gridViewports(int count, int width, int height, int columns = 0);

// The aspect scene cameras are made for: `illum render`'s default frame, 1280x720.
inline constexpr double kDesignAspect = 16.0 / 9.0;

// The camera a pane of `aspect` (width over height) draws with. Without a framing: narrower
// than 16:9, the vertical field widens so the horizontal one stays, and the pane shows the
// whole of what the scene's camera frames; at 16:9 or wider it is the camera itself. With
// one, the camera keeps its eye, turns to the content's centre and narrows its field until the
// content fills the pane, never wider than that whole view.
Camera paneCamera(const Camera& camera, double aspect, const Framing& framing = Framing());

// The RMSE in levels of 255 between two RGBA float frames (row 0 at the top, framebuffer
// size width x height) over the pane's pixels, each value clamped to 0..1 as shown.
double paneRmseLevels(const std::vector<float>& frame, const std::vector<float>& reference,
                      int width, int height, const Viewport& pane);

// The pane under the framebuffer pixel (x, y from the top left), or -1.
int paneAt(const std::vector<Pane>& panes, int framebufferHeight, int x, int y);

}  // namespace illum
