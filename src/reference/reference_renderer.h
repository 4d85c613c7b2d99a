// SPDX-License-Identifier: MIT
//
// The renderer's algorithm run on the CPU in double precision: rasterization by ray casting
// through pixel centres, perspective-correct barycentrics (the exact point on the triangle),
// back-face culling and depth order as OpenGL does them, and the lighting of src/lighting.
// It is the exact answer for what each program should draw, pixel by pixel.
#pragma once

#include "lighting/shading_model.h"
#include "scene/scene.h"

#include <cstdint>
#include <vector>

namespace illum::reference {

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<glm::dvec3> color;  // unclamped I_out (background where nothing is hit), row 0 top
  std::vector<int> draw;          // index of the Draw seen at each pixel, -1 for background

  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
};

Frame render(const Scene& scene, const Camera& camera, ShadingModel model, int width, int height);

// True where a pixel and its eight neighbours all see the same draw. Pixels on a silhouette
// or an occlusion edge depend on coverage rules and sub-pixel snapping, not on the lighting
// model, so comparisons leave them out; the frame border counts as an edge.
std::vector<bool> interiorPixels(const Frame& frame);

// round(255 * clamp(x, 0, 1)): what an 8-bit framebuffer stores (docs/model.md (12)).
std::uint8_t toByte(double value);

}  // namespace illum::reference
