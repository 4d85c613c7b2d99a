// SPDX-License-Identifier: MIT
// libFuzzer entry point for the glTF scene loader: any bytes must give a Scene or an Error,
// never a crash, a leak or a hang. Run with scripts/fuzz.
#include "scene/gltf_loader.h"

#include <cstdint>
#include <filesystem>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // External references resolve in an empty folder, so inputs cannot reach real files.
  static const std::filesystem::path folder = [] {
    const auto path = std::filesystem::temp_directory_path() / "illum-fuzz-empty";
    std::filesystem::create_directories(path);
    return path;
  }();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  auto scene = illum::parseGltfScene(bytes, folder, "fuzz.gltf");
  if (scene) {
    // Touch what the renderer would read, so a half-valid Scene shows up under ASan.
    for (const illum::Draw& draw : scene->draws) {
      const illum::Mesh& mesh = scene->meshes.at(draw.mesh);
      for (std::uint32_t index : mesh.indices)
        if (index >= mesh.positions.size() || mesh.normals.size() != mesh.positions.size())
          __builtin_trap();
      (void)scene->materials.at(draw.material);
    }
  }
  return 0;
}
