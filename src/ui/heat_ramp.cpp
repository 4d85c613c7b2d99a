// SPDX-License-Identifier: MIT
#include "ui/heat_ramp.h"

#include <glm/common.hpp>

namespace illum {

glm::vec3 heatColor(float t) {
  return glm::clamp(glm::vec3(3.0f * t, 3.0f * t - 1.0f, 3.0f * t - 2.0f), 0.0f, 1.0f);
}

}  // namespace illum
