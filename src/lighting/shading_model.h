// SPDX-License-Identifier: MIT
//
// The table of programs. Everything that lists, names, keys or builds the programs (the CLI,
// the viewer's panel, keys and grid, the bench, export-shaders, the tests, scripts/render-docs
// through `illum render`) reads kPrograms, so adding a program is an enumerator and a row.
#pragma once

#include "lighting/lighting.h"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace illum {

// In the order of kPrograms, which is also the order of the viewer's number keys.
enum class ShadingModel { Gouraud, Phong, Blinn, GouraudBlinn, PhongUnnormalized };

// Where a program evaluates the model: at each vertex, the colour then interpolated, or at
// each pixel, with the interpolated normal.
enum class Evaluation { PerVertex, PerPixel };

struct ProgramInfo {
  ShadingModel model;
  std::string_view name;   // on the command line and in file names
  std::string_view label;  // in the viewer's panel
  Evaluation evaluation;
  lighting::Lobe lobe;
  std::string_view entryStem;  // shaders/<entryStem>.vert and .frag: chosen here and only here
  // Whether the normal the model sees is unit length: the vertex normal (per vertex) or the
  // interpolated one renormalized (per pixel). False uses the interpolated normal as it is,
  // shortened between the vertices: the F5 mistake, in the lecture as a program of its own.
  bool unitNormal;
  // A candidate of --max-error and the viewer's "auto": false for a program that exists to
  // show a mistake, which must never be picked however cheap it measures.
  bool choosable;
};

inline constexpr std::array<ProgramInfo, 5> kPrograms = {{
    {ShadingModel::Gouraud, "gouraud", "Gouraud", Evaluation::PerVertex, lighting::Lobe::Phong,
     "per_vertex", true, true},
    {ShadingModel::Phong, "phong", "Phong", Evaluation::PerPixel, lighting::Lobe::Phong,
     "per_pixel", true, true},
    {ShadingModel::Blinn, "blinn", "Blinn", Evaluation::PerPixel, lighting::Lobe::Blinn,
     "per_pixel", true, true},
    {ShadingModel::GouraudBlinn, "gouraud-blinn", "Gouraud-Blinn", Evaluation::PerVertex,
     lighting::Lobe::Blinn, "per_vertex", true, true},
    {ShadingModel::PhongUnnormalized, "phong-unnormalized", "Phong, normal not renormalized",
     Evaluation::PerPixel, lighting::Lobe::Phong, "per_pixel", false, false},
}};

constexpr bool inEnumerationOrder() {
  for (std::size_t i = 0; i < kPrograms.size(); ++i)
    if (std::size_t(kPrograms[i].model) != i) return false;
  return true;
}
static_assert(inEnumerationOrder(), "kPrograms must list the programs in ShadingModel's order");

inline constexpr std::array<ShadingModel, kPrograms.size()> kAllShadingModels = [] {
  std::array<ShadingModel, kPrograms.size()> models{};
  for (std::size_t i = 0; i < kPrograms.size(); ++i) models[i] = kPrograms[i].model;
  return models;
}();

constexpr const ProgramInfo& programInfo(ShadingModel model) {
  return kPrograms[std::size_t(model)];
}

constexpr bool isPerVertex(ShadingModel model) {
  return programInfo(model).evaluation == Evaluation::PerVertex;
}

// The command-line and file name, e.g. "gouraud-blinn".
std::string_view nameOf(ShadingModel model);
std::optional<ShadingModel> shadingModelNamed(std::string_view name);
// "gouraud, phong, blinn or gouraud-blinn", for messages and usage text.
std::string programNameList(std::string_view lastSeparator);

}  // namespace illum
