// SPDX-License-Identifier: MIT
//
// The glTF reader's parts, shared by its files: gltf_reader.cpp (the node tree, meshes, lights
// and camera) and gltf_materials.cpp (materials, textures and samplers). Not for use outside.
#pragma once

#include "scene/gltf_accessors.h"
#include "scene/scene.h"

#include <tiny_gltf.h>

#include <glm/glm.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace illum::gltf_reading {

using tinygltf::Model;
using tinygltf::Value;

// One line per kind of problem, however often it occurs: a file with ten thousand lights
// gets one warning about the skipped ones, not ten thousand.
class Notes {
 public:
  void add(const std::string& kind, std::string text) {
    for (Entry& entry : entries_)
      if (entry.kind == kind) {
        ++entry.more;
        return;
      }
    entries_.push_back({kind, std::move(text), 0});
  }
  void appendTo(std::vector<std::string>& warnings) const {
    for (const Entry& entry : entries_)
      warnings.push_back(
          entry.text +
          (entry.more == 0 ? "" : " (and " + std::to_string(entry.more) + " more like it)"));
  }

 private:
  struct Entry {
    std::string kind;
    std::string text;
    std::size_t more;
  };
  std::vector<Entry> entries_;
};

class Reader {
 public:
  Reader(const Model& model, Scene& scene) : model_(model), accessors_(model), scene_(scene) {}

  Status read();

 private:
  Status readMaterials();
  void keepWhatTheGpuResolves();
  Status readNodes(const std::vector<int>& roots);
  Status readNode(int index, const glm::dmat4& world);
  Status readPrimitive(int meshIndex, int primitiveIndex, const glm::dmat4& world);
  Status readNormals(const tinygltf::Primitive& primitive, const std::string& where, Mesh& mesh);
  Status readLight(int nodeIndex, const glm::dmat4& world);
  Status readCamera(int cameraIndex, const glm::dmat4& world);
  Status readTexture(int textureIndex, const std::string& where, std::size_t& out);
  Status readBaseColorInputs(const tinygltf::Primitive& primitive, std::size_t material,
                             const std::string& where, Mesh& mesh);
  std::size_t defaultMaterial();
  void note(const std::string& kind, const std::string& text) { notes_.add(kind, text); }

  const Model& model_;
  AccessorReader accessors_;
  Scene& scene_;
  Notes notes_;
  std::optional<std::size_t> defaultMaterial_;
  // Scene-wide budgets, checked before each allocation: many primitives sharing one large
  // accessor must not multiply past them.
  std::size_t vertexTotal_ = 0;
  std::size_t indexTotal_ = 0;
  std::size_t texelTotal_ = 0;
  std::map<int, std::size_t> textureOf_;  // glTF texture index to scene.textures
  std::vector<int> texCoordOf_;           // per material: the TEXCOORD_n its texture reads, or -1
};

}  // namespace illum::gltf_reading
