// SPDX-License-Identifier: MIT
//
// Scenes whose exact image the CPU reference computes, shared by the exact-frame and
// stability suites.
#pragma once

#include "scene/scene.h"

#include <string>
#include <vector>

namespace illum::test {

// A perspective camera at `eye` looking at `center`, field `yfov` (radians), near 0.1, far 50.
Camera lookingAt(glm::dvec3 eye, glm::dvec3 center, glm::dvec3 up = {0, 1, 0}, double yfov = 0.8);

struct TestScene {
  std::string name;
  Scene scene;
  Camera camera;
  int width = 160;
  int height = 120;
};

// A flat grid under a perspective camera and two lights: per-pixel lighting is exact there,
// and Gouraud is the barycentric interpolation of the vertex values.
TestScene flatGrid();
// A coarse sphere, where Gouraud and per-pixel differ most.
TestScene coarseSphere();
// A grid rotated and stretched: right only with the inverse-transpose normal matrix.
TestScene stretchedGrid();
// A double-sided quad seen from behind, lit from behind (docs/stability.md F7).
TestScene backFacingQuad();
// The flat grid through an orthographic camera.
TestScene orthographicGrid();
// The embedded default scene.
TestScene defaultFrame();

// glTF's lights with their falloff: a point with a range, a spot and a directional light.
TestScene gltfLights();
// glTF's base colour inputs: a floor under a magnified base colour texture, a ball with COLOR_0.
TestScene baseColorInputs();
std::vector<TestScene> exactScenes();

}  // namespace illum::test
