// SPDX-License-Identifier: MIT
//
// GLSL 450 to SPIR-V for `illum export-shaders --target vulkan`, through Khronos' glslang
// library (Debian's glslang-dev), linked in: no external compiler at run time.
#pragma once

#include "core/error.h"

#include <cstdint>
#include <string>
#include <vector>

namespace illum {

enum class ShaderStage { Vertex, Fragment };

// Whether this build has glslang; without it, compileToSpirv reports that and fails.
bool haveSpirvCompiler();

// SPIR-V 1.0 for Vulkan 1.0 of one stage's complete source. `name` names the source in the
// error, which carries glslang's log (the first lines of it).
Expected<std::vector<std::uint32_t>> compileToSpirv(const std::string& source, ShaderStage stage,
                                                    const std::string& name);

}  // namespace illum
