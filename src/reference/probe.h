// SPDX-License-Identifier: MIT
//
// One pixel's lighting, term by term: the viewer's pixel probe. It runs the CPU reference's
// own steps (reference_renderer.h) for that pixel and breaks illuminate() into the numbers a
// lecture talks about, so what the panel prints is what the reference computes.
#pragma once

#include "lighting/shading_model.h"

#include <glm/vec3.hpp>

#include <cstdint>

#include <array>
#include <string>
#include <vector>

namespace illum {
struct Scene;
struct Camera;
}  // namespace illum

namespace illum::reference {

struct ProbeLight {
  glm::dvec3 L{0.0}, R{0.0}, H{0.0};  // unit vectors to the light, mirrored, halfway (H: 0 if none)
  double NoL = 0.0, RoV = 0.0, NoH = 0.0;
  double arriving = 1.0;     // the share of I_in that reaches the point, (14)-(16)
  glm::dvec3 diffuse{0.0};   // I_in k_d C max(N.L, 0)
  glm::dvec3 specular{0.0};  // I_in k_s S
};

struct ProbeVertex {
  std::uint32_t index = 0;
  double weight = 0.0;  // its barycentric weight at the pixel
  glm::dvec3 color{0.0};
};

struct Probe {
  int x = 0, y = 0, width = 0, height = 0;  // the pixel, from the top left of its pane
  ShadingModel model = ShadingModel::Phong;
  bool hit = false;  // false: the background
  int draw = -1;
  std::size_t triangle = 0;
  bool front = true;
  glm::dvec3 position{0.0}, N{0.0}, V{0.0};  // view space; N as the program shades with it
  glm::dvec3 ambient{0.0};                   // I_a k_a C
  std::vector<ProbeLight> lights;            // the terms at this point, evaluated per pixel
  glm::dvec3 perPixel{0.0};                  // illuminate() at this point
  bool perVertex = false;                    // Gouraud: value interpolates vertices
  std::array<ProbeVertex, 3> vertices{};
  glm::dvec3 value{0.0};       // what the program outputs here, before the clamp
  std::array<int, 3> bytes{};  // after it: round(255 clamp(value)), what a PNG stores
};

// The pixel (x, y), from the top left, of a width x height frame of scene (meshes
// included) seen by camera with model, as reference::render computes it.
Probe probePixel(const Scene& scene, const Camera& camera, ShadingModel model, int width,
                 int height, int x, int y);

// The probe as the viewer prints and shows it: one "name value" line each, 4 decimals.
std::vector<std::string> probeLines(const Probe& probe);

}  // namespace illum::reference
