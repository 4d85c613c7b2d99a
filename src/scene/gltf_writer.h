// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"
#include "scene/scene.h"

#include <filesystem>
#include <string>

namespace illum {

// The scene as a self-contained glTF 2.0 file (one base64 buffer), with illum's constants in
// extras.illum and the lights as KHR_lights_punctual. The text depends only on the scene, so
// regenerating a file reproduces it byte for byte; numbers are written so that they read
// back exactly.
std::string gltfText(const Scene& scene, const std::string& generator);

Status writeGltfScene(const std::filesystem::path& path, const Scene& scene,
                      const std::string& generator);

}  // namespace illum
