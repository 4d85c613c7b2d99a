// SPDX-License-Identifier: MIT
#include "lighting/shading_model.h"

namespace illum {

std::string_view nameOf(ShadingModel model) {
  return programInfo(model).name;
}

std::optional<ShadingModel> shadingModelNamed(std::string_view name) {
  for (const ProgramInfo& program : kPrograms)
    if (program.name == name) return program.model;
  return std::nullopt;
}

std::string programNameList(std::string_view lastSeparator) {
  std::string list;
  for (std::size_t i = 0; i < kPrograms.size(); ++i) {
    if (i > 0) list += i + 1 == kPrograms.size() ? lastSeparator : ", ";
    list += kPrograms[i].name;
  }
  return list;
}

}  // namespace illum
