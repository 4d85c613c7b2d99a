// SPDX-License-Identifier: MIT
#include "lighting/shading_model.h"

namespace illum {

std::string_view nameOf(ShadingModel model) {
  switch (model) {
    case ShadingModel::Gouraud:
      return "gouraud";
    case ShadingModel::GouraudBlinn:
      return "gouraud-blinn";
    case ShadingModel::Phong:
      return "phong";
    case ShadingModel::Blinn:
      return "blinn";
  }
  return "?";
}

std::optional<ShadingModel> shadingModelNamed(std::string_view name) {
  for (ShadingModel model : kAllShadingModels)
    if (nameOf(model) == name) return model;
  return std::nullopt;
}

}  // namespace illum
