// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"
#include "render/shader_library.h"

#include <filesystem>

namespace illum {

struct ExportJob {
  GlslTarget target = GlslTarget::Glsl330;
  std::filesystem::path out = "out/shaders";
  int lightCount = 4;
};

// Writes DIR/<program>.vert and DIR/<program>.frag for each program of kPrograms: complete,
// self-contained sources with no illum-specific #line directives. Needs no GL context.
Status exportShaders(const ExportJob& job, const std::vector<ShaderFile>& files);

}  // namespace illum
