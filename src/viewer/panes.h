// SPDX-License-Identifier: MIT
//
// Where each program is drawn in the viewer's layouts: pure arithmetic on the frame size,
// so it is tested without a window.
#pragma once

#include "render/renderer.h"
#include "ui/settings.h"

#include <vector>

namespace illum {

struct Pane {
  ShadingModel model;
  Viewport viewport;
};

// The panes of `layout` for a frame of width x height, the current program being `current`.
std::vector<Pane> panesFor(Layout layout, ShadingModel current, int width, int height);

// `count` panes in rows of equal panes, as square a grid as the count allows (2 x 2 for 4,
// 3 + 2 for 5), filled left to right and top to bottom, a short last row centred.
std::vector<Viewport> gridViewports(int count, int width, int height);

}  // namespace illum
