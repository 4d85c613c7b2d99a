// SPDX-License-Identifier: MIT
#include "viewer/view_model.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace illum {

ViewModel::ViewModel(Scene sceneIn)
    : scene(std::move(sceneIn)),
      bounds(worldBounds(scene)),
      sceneView(sceneCamera(scene)),
      framing(framingOf(sceneView, contentCorners(scene))) {
  settings.lights.resize(scene.lights.size());
  // The last material is the interesting one in the built-in scene (the floor comes first).
  settings.material = std::max(0, int(scene.materials.size()) - 1);
}

OrbitCamera& ViewModel::orbit() {
  if (!orbitCamera) orbitCamera.emplace(sceneView, center());
  return *orbitCamera;
}

Camera ViewModel::paneView(const Viewport& pane) const {
  const bool oneProgram =
      settings.layout == Layout::Single || settings.layout == Layout::Difference;
  return paneCamera(camera(), double(pane.width) / std::max(pane.height, 1),
                    oneProgram ? Framing() : framing);
}

void ViewModel::animateLights(double seconds) {
  const glm::dvec3 pivot = center();
  for (std::size_t j = 0; j < scene.lights.size(); ++j) {
    if (!settings.lights[j].orbiting) continue;
    const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), settings.lights[j].orbitSpeed * seconds,
                                        glm::dvec3(0.0, 1.0, 0.0));
    glm::dvec3& p = scene.lights[j].positionWorld;
    p = pivot + glm::dvec3(turn * glm::dvec4(p - pivot, 0.0));
  }
}

void ViewModel::replaceMeshes(std::vector<Mesh> meshes) {
  scene.meshes = std::move(meshes);
  bounds = worldBounds(scene);
  framing = framingOf(sceneView, contentCorners(scene));
}

}  // namespace illum
