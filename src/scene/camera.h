// SPDX-License-Identifier: MIT
// A scene's camera and bounding box, apart from the scene: the viewer's camera code and the
// overlays need these and nothing else of scene.h.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <optional>

namespace illum {

struct Camera {
  enum class Projection { Perspective, Orthographic };

  glm::dmat4 worldFromCamera{1.0};  // the camera looks down its local -Z, +Y up (glTF)
  Projection projection = Projection::Perspective;
  double yfov = 0.7;  // radians, perspective
  double ymag = 1.0;  // half height, orthographic
  double znear = 0.05;
  std::optional<double> zfar;  // none: infinite perspective (glTF)
};

struct Bounds {
  glm::dvec3 min{1e300};
  glm::dvec3 max{-1e300};

  bool empty() const { return min.x > max.x; }
  glm::dvec3 center() const { return 0.5 * (min + max); }
  void add(glm::dvec3 point);
};

// The camera turned about centre, around world +Y, by angleRadians (right-handed).
Camera orbited(const Camera& camera, glm::dvec3 center, double angleRadians);

glm::dmat4 viewFromWorld(const Camera& camera);
// OpenGL clip space, depth -1..1; aspect = width / height of the viewport.
glm::dmat4 clipFromView(const Camera& camera, double aspect);

}  // namespace illum
