// SPDX-License-Identifier: MIT
//
// The lecture scenes in assets/, built from code so that `illum make-assets` regenerates
// them byte for byte.
#pragma once

#include "scene/scene.h"

#include <string>
#include <vector>

namespace illum {

struct LectureAsset {
  std::string fileName;  // e.g. "coarse-sphere.gltf"
  std::string lesson;    // one sentence: what the scene shows
  Scene scene;
};

std::vector<LectureAsset> lectureAssets();

// assets/README.md: what each scene shows, from the lessons above.
std::string lectureAssetsReadme();

}  // namespace illum
