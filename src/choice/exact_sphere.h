// SPDX-License-Identifier: MIT
//
// The exact answer the benchmark measures against: an analytic sphere (exact normals, exact
// silhouette) lit by the same lights, evaluated per pixel in double precision.
#pragma once

#include "lighting/lighting.h"
#include "scene/scene.h"

#include <vector>

namespace illum::choice {

struct ExactFrame {
  int width = 0;
  int height = 0;
  std::vector<glm::dvec3> color;  // unclamped I_out where covered, row 0 at the top
  std::vector<bool> covered;      // the pixel centre's ray hits the sphere
  std::vector<bool> interior;     // covered, and more than 1.5 pixels inside the silhouette
};

// The sphere of `radius` about the origin with `material`, seen by camera.
ExactFrame exactSphere(double radius, const lighting::MaterialConstants& material,
                       const Scene& lightsAndAmbient, const Camera& camera, int width, int height,
                       lighting::Lobe lobe);

}  // namespace illum::choice
