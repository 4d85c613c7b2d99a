// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"
#include "render/shader_library.h"

#include <filesystem>

namespace illum {

// What `illum export-shaders` writes: every program's complete stages, or the lighting
// library alone (one file, no #version, for a host that writes its own main()).
enum class ExportPart { Programs, Library };

struct ExportJob {
  GlslTarget target = GlslTarget::Glsl330;
  ExportPart part = ExportPart::Programs;
  std::filesystem::path out = "out/shaders";
  int lightCount = 4;
  bool npmPackage = false;  // --target npm: every target, as an npm package (export_package.h)
};

// The target's name on the command line: glsl330, es300, three, vulkan.
std::string_view targetName(GlslTarget target);

// The file name of the library part.
inline constexpr const char* kExportedLibraryFile = "illum_lighting.glsl";
// Written beside the vulkan target's programs: the uniform block as a C struct.
inline constexpr const char* kUniformBlockHeader = "illum_uniforms.h";

// One exported file's text: the header comment (what it is, which illum made it, what to set,
// where to read more) and the source. For the library part `model` and `stage` are ignored.
Expected<std::string> exportedSource(const std::vector<ShaderFile>& files, const ExportJob& job,
                                     ShadingModel model, bool fragment);

// Programs: DIR/<program>.vert and DIR/<program>.frag for each program of kPrograms, complete
// and self-contained, with no illum-specific #line directives; for vulkan also
// DIR/<program>.vert.spv and .frag.spv, compiled with glslang. Library: DIR/illum_lighting.glsl.
// Needs no GL context.
Status exportShaders(const ExportJob& job, const std::vector<ShaderFile>& files);

}  // namespace illum
