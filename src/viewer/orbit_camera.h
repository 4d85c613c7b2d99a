// SPDX-License-Identifier: MIT
#pragma once

#include "scene/camera.h"

namespace illum {

// The viewer's camera: orbits a target point, pans in the view plane, zooms along the view.
// The lens (projection, field of view, clip planes) is the scene camera's.
class OrbitCamera {
 public:
  // Starts from camera's pose, orbiting the point of its view ray nearest to pivot.
  OrbitCamera(const Camera& camera, glm::dvec3 pivot);

  Camera camera() const;
  void orbit(double yawRadians, double pitchRadians);
  // Moves target and eye by a fraction of the visible height (dx right, dy up).
  void pan(double dx, double dy);
  // Positive steps move closer; each step is 10%.
  void zoom(double steps);
  // Keeps the direction and fits the bounding box's corners tightly into a view of `aspect`
  // (width over height).
  void frame(const Bounds& bounds, double aspect);

 private:
  Camera lens_;
  glm::dvec3 target_{0.0};
  double distance_ = 1.0;
  double yaw_ = 0.0;
  double pitch_ = 0.0;
};

}  // namespace illum
