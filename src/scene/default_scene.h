// SPDX-License-Identifier: MIT
#pragma once

#include "scene/scene.h"

namespace illum {

// The scene `illum` shows and renders without a file: the same shiny material on a coarse, a
// medium and a fine sphere over a coarse floor, under a white and a warm light. Gouraud's
// highlight shrinks and breaks up as the tessellation drops; per-pixel Phong and Blinn keep it.
// tessellation multiplies every sphere's segment count (the viewer's slider).
Scene defaultScene(double tessellation = 1.0);

}  // namespace illum
