// SPDX-License-Identifier: MIT
#include "viewer/orbit_camera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace illum {
namespace {

constexpr double kMaxPitch = 1.55;  // just short of straight up or down, where lookAt fails

}  // namespace

OrbitCamera::OrbitCamera(const Camera& camera, glm::dvec3 pivot) : lens_(camera) {
  const glm::dvec3 eye(camera.worldFromCamera[3]);
  const glm::dvec3 forward = -glm::normalize(glm::dvec3(camera.worldFromCamera[2]));
  distance_ = std::max(glm::dot(pivot - eye, forward), 1e-3);
  target_ = eye + distance_ * forward;
  yaw_ = std::atan2(-forward.x, -forward.z);
  pitch_ = std::clamp(std::asin(std::clamp(-forward.y, -1.0, 1.0)), -kMaxPitch, kMaxPitch);
}

Camera OrbitCamera::camera() const {
  Camera camera = lens_;
  const glm::dvec3 offset(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_),
                          std::cos(pitch_) * std::cos(yaw_));
  camera.worldFromCamera =
      glm::inverse(glm::lookAt(target_ + distance_ * offset, target_, glm::dvec3(0.0, 1.0, 0.0)));
  if (camera.projection == Camera::Projection::Perspective) {
    // Keep the clip planes around the target as the camera moves in and out.
    camera.znear = std::max(1e-3, std::min(lens_.znear, 0.05 * distance_));
  }
  return camera;
}

void OrbitCamera::orbit(double yawRadians, double pitchRadians) {
  yaw_ += yawRadians;
  pitch_ = std::clamp(pitch_ + pitchRadians, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(double dx, double dy) {
  const Camera current = camera();
  const double height = lens_.projection == Camera::Projection::Perspective
                            ? 2.0 * distance_ * std::tan(0.5 * lens_.yfov)
                            : 2.0 * lens_.ymag;
  const glm::dvec3 right(current.worldFromCamera[0]), up(current.worldFromCamera[1]);
  target_ -= height * (dx * right + dy * up);
}

void OrbitCamera::zoom(double steps) {
  if (lens_.projection == Camera::Projection::Orthographic)
    lens_.ymag = std::max(1e-4, lens_.ymag * std::pow(0.9, steps));
  else
    distance_ = std::max(1e-3, distance_ * std::pow(0.9, steps));
}

void OrbitCamera::frame(const Bounds& bounds, double aspect) {
  if (bounds.empty()) return;
  target_ = bounds.center();
  const Camera current = camera();
  const glm::dvec3 right(current.worldFromCamera[0]), up(current.worldFromCamera[1]),
      back(current.worldFromCamera[2]);
  // Every corner of the box inside the frustum, with a 4% margin: the objects fill the view
  // (a bounding sphere would leave a quarter of the frame for a flat floor under spheres).
  const double tanY = std::tan(0.5 * lens_.yfov) * 0.96, tanX = tanY * aspect;
  double distance = 1e-3, halfX = 0.0, halfY = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p(corner & 1 ? bounds.max.x : bounds.min.x,
                       corner & 2 ? bounds.max.y : bounds.min.y,
                       corner & 4 ? bounds.max.z : bounds.min.z);
    const glm::dvec3 d = p - target_;
    const double x = std::abs(glm::dot(d, right)), y = std::abs(glm::dot(d, up)),
                 z = glm::dot(d, back);  // towards the eye
    distance = std::max({distance, z + x / tanX, z + y / tanY});
    halfX = std::max(halfX, x), halfY = std::max(halfY, y);
  }
  distance_ = distance;
  if (lens_.projection == Camera::Projection::Orthographic)
    lens_.ymag = std::max(halfY, halfX / aspect) / 0.96;
  const double radius = 0.5 * glm::length(bounds.max - bounds.min);
  if (lens_.zfar) lens_.zfar = std::max(*lens_.zfar, distance_ + 2.0 * radius);
}

}  // namespace illum
