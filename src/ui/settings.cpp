// SPDX-License-Identifier: MIT
#include "ui/settings.h"

#include "scene/scene.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace illum {

std::string paneState(const Scene& scene, const ViewerSettings& settings, ShadingModel model) {
  std::vector<std::string> parts;
  if (!scene.materials.empty()) {
    const auto& c = scene
                        .materials[std::size_t(
                            std::clamp(settings.material, 0, int(scene.materials.size()) - 1))]
                        .constants;
    const bool quadrupled = settings.matchPhong && programInfo(model).lobe == lighting::Lobe::Blinn;
    if (quadrupled) {
      char exponent[64];
      std::snprintf(exponent, sizeof exponent, "n = %g (4n)", 4.0 * c.shininess);
      parts.emplace_back(exponent);
    }
    if (!c.normalized) parts.emplace_back("not normalized");
  }
  static const char* const kTerms[] = {"", "ambient only", "diffuse only", "specular only"};
  if (settings.term != Term::All) parts.emplace_back(kTerms[int(settings.term)]);
  if (settings.exposureStops != 0.0f) {
    char exposure[48];
    std::snprintf(exposure, sizeof exposure, "exposure %+g stops", double(settings.exposureStops));
    parts.emplace_back(exposure);
  }
  if (settings.markOverOne) parts.emplace_back("cyan: above 1");
  std::string state;
  for (const std::string& part : parts) state += (state.empty() ? "" : ", ") + part;
  return state;
}

Scene sceneToDraw(const Scene& scene, const ViewerSettings& settings, ShadingModel model) {
  Scene drawn;  // without meshes and textures: the renderer draws the uploaded ones
  drawn.materials = scene.materials;
  drawn.draws = scene.draws;
  drawn.camera = scene.camera;
  drawn.ambient = scene.ambient;
  drawn.background = scene.background;
  drawn.lightFalloff = scene.lightFalloff;
  for (std::size_t j = 0; j < scene.lights.size(); ++j)
    if (j >= settings.lights.size() || settings.lights[j].enabled)
      drawn.lights.push_back(scene.lights[j]);
  for (Material& material : drawn.materials) {
    lighting::MaterialConstants& c = material.constants;
    if (settings.matchPhong && programInfo(model).lobe == lighting::Lobe::Blinn) c.shininess *= 4.0;
    switch (settings.term) {
      case Term::All:
        break;
      case Term::Ambient:
        c.kDiffuse = c.kSpecular = 0.0;
        break;
      case Term::Diffuse:
        c.kAmbient = c.kSpecular = 0.0;
        break;
      case Term::Specular:
        c.kAmbient = c.kDiffuse = 0.0;
        break;
    }
  }
  return drawn;
}

void keepWithinConstraint(lighting::MaterialConstants& constants, bool diffuseEdited) {
  double& other = diffuseEdited ? constants.kSpecular : constants.kDiffuse;
  const double edited = diffuseEdited ? constants.kDiffuse : constants.kSpecular;
  other = std::clamp(other, 0.0, std::max(0.0, 1.0 - edited));
  constants.kAmbient = std::min(constants.kAmbient, 1.0);
}

}  // namespace illum
