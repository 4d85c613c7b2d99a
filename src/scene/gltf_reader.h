// SPDX-License-Identifier: MIT
// Internal to the glTF reader: a model tinygltf has parsed, read into a Scene.
#pragma once

#include "core/error.h"
#include "scene/scene.h"

namespace tinygltf {
class Model;
}

namespace illum {

// Errors name the element ("nodes[2]: has more than one parent") and leave the subject empty.
Status readGltfModel(const tinygltf::Model& model, Scene& scene);

}  // namespace illum
