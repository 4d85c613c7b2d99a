// SPDX-License-Identifier: MIT
//
// The difference view's heat ramp, for its legends: black, red, yellow, white as t goes 0 to 1,
// the same ramp as shaders/present.frag (tests/gl/heat_ramp_test.cpp holds them equal).
#pragma once

#include <glm/vec3.hpp>

namespace illum {

glm::vec3 heatColor(float t);

}  // namespace illum
