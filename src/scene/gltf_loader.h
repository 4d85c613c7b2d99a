// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"
#include "scene/scene.h"

#include <filesystem>
#include <vector>

namespace illum {

// Limits that keep a hostile file from exhausting memory before it is refused.
inline constexpr std::uintmax_t kMaxSceneFileBytes = 512ull << 20;
inline constexpr std::size_t kMaxSceneVertices = 16u << 20;
inline constexpr std::size_t kMaxSceneIndices = 3u * (16u << 20);

// Reads a glTF 2.0 scene (.gltf with embedded or external buffers, or .glb). Everything is
// validated before it is used; an Error names the file and the element at fault.
Expected<Scene> loadGltfScene(const std::filesystem::path& path);

// The same from bytes already in memory; external files resolve inside folder, and name is
// the subject of any Error. (The fuzzer's entry point.)
Expected<Scene> parseGltfScene(const std::string& bytes, const std::filesystem::path& folder,
                               const std::string& name);

// The files beside it that a scene would read (its buffers' and images' URIs, decoded as RFC
// 3986 says), found by the pre-check alone, so that an output plan knows them before anything
// is written. A file the pre-check refuses lists none: loading it fails before reading any.
std::vector<std::filesystem::path> gltfExternalFiles(const std::filesystem::path& path);

}  // namespace illum
