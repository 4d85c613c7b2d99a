// SPDX-License-Identifier: MIT
// The viewer's `F`: the camera framed on a box sees every corner of it, whichever axis the box
// is long along, and the box fills the view rather than a corner of it.
#include "viewer/orbit_camera.h"

#include <gtest/gtest.h>

#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace illum {
namespace {

TEST(OrbitCamera, FramingSeesEveryCornerOfTheBoxAlongEachAxis) {
  Camera lens;
  lens.yfov = 0.8;
  lens.znear = 0.01;
  lens.zfar = 1000.0;
  // Looking down -Z from +Z, a little from above and the side, so every axis is in depth too.
  OrbitCamera orbit(lens, glm::dvec3(0.0));
  orbit.orbit(0.4, 0.3);
  for (int axis = 0; axis < 3; ++axis) {
    Bounds box;
    glm::dvec3 half(0.5);
    half[axis] = 6.0;  // a long box
    box.add(-half + glm::dvec3(1.0, 2.0, 3.0));
    box.add(half + glm::dvec3(1.0, 2.0, 3.0));
    const double aspect = 16.0 / 9.0;
    orbit.frame(box, aspect);
    const Camera camera = orbit.camera();
    const glm::dmat4 clip = clipFromView(camera, aspect) * viewFromWorld(camera);
    double reach = 0.0;  // the farthest corner from the centre of the view, in NDC
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p(corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
                         corner & 4 ? box.max.z : box.min.z);
      const glm::dvec4 c = clip * glm::dvec4(p, 1.0);
      ASSERT_GT(c.w, 0.0) << "axis " << axis << ": a corner behind the eye";
      const double x = c.x / c.w, y = c.y / c.w;
      EXPECT_LE(std::abs(x), 1.0) << "axis " << axis << " corner " << corner;
      EXPECT_LE(std::abs(y), 1.0) << "axis " << axis << " corner " << corner;
      reach = std::max({reach, std::abs(x), std::abs(y)});
    }
    EXPECT_GT(reach, 0.9) << "axis " << axis << ": the box does not fill the view";
  }
}

}  // namespace
}  // namespace illum
