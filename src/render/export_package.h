// SPDX-License-Identifier: MIT
#pragma once

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/export_shaders.h"

#include <vector>

namespace illum {

// `illum export-shaders --target npm`: an npm package folder of ES modules, one per target
// (glsl330.js, es300.js, three.js, playcanvas.js, vulkan.js), each exporting every program's
// vertex and fragment text as exported for that target and the lighting library; index.js
// gathers them, index.d.ts types them, package.json names the package illum-shaders.
Expected<std::vector<NamedFile>> npmPackageFiles(const std::vector<ShaderFile>& files,
                                                 int lightCount);

}  // namespace illum
