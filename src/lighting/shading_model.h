// SPDX-License-Identifier: MIT
#pragma once

#include "lighting/lighting.h"

#include <array>
#include <optional>
#include <string_view>

namespace illum {

// The four programs: where the model is evaluated, and with which specular lobe.
enum class ShadingModel { Gouraud, GouraudBlinn, Phong, Blinn };

inline constexpr std::array<ShadingModel, 4> kAllShadingModels = {
    ShadingModel::Gouraud, ShadingModel::Phong, ShadingModel::Blinn, ShadingModel::GouraudBlinn};

constexpr bool isPerVertex(ShadingModel model) {
  return model == ShadingModel::Gouraud || model == ShadingModel::GouraudBlinn;
}

constexpr lighting::Lobe lobeOf(ShadingModel model) {
  return model == ShadingModel::Blinn || model == ShadingModel::GouraudBlinn
             ? lighting::Lobe::Blinn
             : lighting::Lobe::Phong;
}

// The command-line and file names: gouraud, gouraud-blinn, phong, blinn.
std::string_view nameOf(ShadingModel model);
std::optional<ShadingModel> shadingModelNamed(std::string_view name);

}  // namespace illum
