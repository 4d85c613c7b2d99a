// SPDX-License-Identifier: MIT
//
// The renderer's algorithm run on the CPU in double precision: rasterization by ray casting
// through pixel centres, perspective-correct barycentrics (the exact point on the triangle),
// back-face culling and depth order as OpenGL does them, and the lighting of src/lighting.
// It is the exact answer for what each program should draw, pixel by pixel.
#pragma once

#include "lighting/lighting.h"
#include "lighting/shading_model.h"
#include "scene/scene.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <limits>
#include <vector>

namespace illum::reference {

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<glm::dvec3> color;  // unclamped I_out (background where nothing is hit), row 0 top
  std::vector<int> draw;          // index of the Draw seen at each pixel, -1 for background

  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
};

// The pieces render() is made of, shared with the viewer's pixel probe (probe.h), so the
// probe's numbers are the reference's own.

// One draw's vertices in view space, with what each program needs per vertex.
struct ViewSpaceDraw {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;      // unit, as the vertex stage leaves them
  std::vector<glm::dvec3> colorsFront;  // per-vertex lighting (Gouraud)
  std::vector<glm::dvec3> colorsBack;   // the same lit with -N (double-sided)
  // glTF's base colour inputs, when the draw has them (ILLUM_BASE_COLOR_INPUTS): COLOR_0's RGB
  // and the texture coordinates (z 0) per vertex, and for Gouraud the colours above lit
  // without the highlight, which these hold.
  std::vector<glm::dvec3> vertexColors, texCoords;
  std::vector<glm::dvec3> specularFront, specularBack;
};

struct ViewSpace {
  std::vector<ViewSpaceDraw> draws;
  std::vector<lighting::PointLight> lights;
  std::vector<lighting::LightShape> shapes;  // one per light
  glm::dmat4 projection{1.0}, unproject{1.0};
  bool perspective = true;
  int width = 0, height = 0;
};

// What a pixel's ray hits first.
struct Hit {
  double t = std::numeric_limits<double>::infinity();
  int draw = -1;
  std::size_t triangle = 0;
  double u = 0.0, v = 0.0;  // barycentric weights of the triangle's second and third vertex
  bool front = true;
};

ViewSpace toViewSpace(const Scene& scene, const Camera& camera, ShadingModel model, int width,
                      int height);

// The hits of the pixels from (left, top) to (right, bottom) inclusive, row by row.
std::vector<Hit> castRays(const Scene& scene, const ViewSpace& space, int left, int top, int right,
                          int bottom);

Frame render(const Scene& scene, const Camera& camera, ShadingModel model, int width, int height);

// Whether a draw's base colour has glTF's inputs: COLOR_0 or a texture (the programs'
// ILLUM_BASE_COLOR_INPUTS).
bool hasBaseColorInputs(const Scene& scene, const Draw& draw);

// The base colour C at a hit, per pixel: the factor times COLOR_0 times the texture.
glm::dvec3 baseColorAt(const Scene& scene, const ViewSpace& space, const Hit& hit);

// A per-vertex program's value at a hit: the interpolated colour and, where the draw has
// glTF's base colour inputs, times the texture plus the interpolated highlight (per_vertex.frag).
glm::dvec3 perVertexColorAt(const Scene& scene, const ViewSpace& space, const Hit& hit);

// True where a pixel and its eight neighbours all see the same draw. Pixels on a silhouette
// or an occlusion edge depend on coverage rules and sub-pixel snapping, not on the lighting
// model, so comparisons leave them out; the frame border counts as an edge.
std::vector<bool> interiorPixels(const Frame& frame);

// round(255 * clamp(x, 0, 1)): what an 8-bit framebuffer stores (docs/model.md (12)).
std::uint8_t toByte(double value);

}  // namespace illum::reference
