// SPDX-License-Identifier: MIT
//
// Each program's interface, declared once: its attributes, uniforms, the values its vertex
// stage hands the fragment stage, and its output. Every target's declarations are generated
// from it (GLSL 330 and ES 300 as they are, three.js's names for what three supplies, Vulkan's
// locations and std140 block), and so is the block's layout for a host (illum_uniforms.h), so
// an entry file holds only main() and nothing can drift between a target and its host.
#pragma once

#include "lighting/shading_model.h"
#include "render/shader_library.h"

#include <string>
#include <vector>

namespace illum {

struct InterfaceVariable {
  enum class Kind { Attribute, Uniform, Varying, Output };
  Kind kind;
  std::string type;  // a GLSL type: vec3, mat4, IllumMaterial, ...
  std::string name;
  bool lightArray = false;  // [ILLUM_LIGHT_ARRAY_SIZE]
  std::string comment;
  bool inVertex = false;    // a uniform's stages; a varying is the vertex stage's out
  bool inFragment = false;  // and the fragment stage's in
  // Declared only where this switch is 1 (ILLUM_SHAPED_LIGHTS: glTF's lights,
  // ILLUM_BASE_COLOR_INPUTS: COLOR_0 and the base colour texture); empty: always. The Vulkan
  // and three.js targets have none of these.
  std::string condition = {};
};

// The interface of the per-vertex or the per-pixel programs.
const std::vector<InterfaceVariable>& programInterface(Evaluation evaluation);

// The declarations one stage's source gets before its main().
std::string interfaceDeclarations(Evaluation evaluation, bool fragment, GlslTarget target);

// `#define name value` behind `#ifndef name`, so an engine that sets defines from outside
// (three.js's `defines`, Babylon's, a `#define` before the file) overrides it instead of
// redefining it; `meaning`, when given, as its comment.
std::string guardedDefine(const std::string& name, const std::string& value,
                          const std::string& meaning = "");

// One member of the Vulkan target's uniform block, std140.
struct BlockMember {
  std::string name;  // illumMaterial.kDiffuse, illumLights[j].position
  std::size_t offset = 0;
  std::size_t size = 0;
};
// The block's members for lightCount lights (the array's members at j = 0 and its stride
// described by the last two fields).
struct BlockLayout {
  std::vector<BlockMember> members;  // lights: illumLights[0].position and .intensity
  std::size_t lightsOffset = 0;
  std::size_t lightStride = 0;
  std::size_t size(int lightCount) const { return lightsOffset + lightStride * lightCount; }
};
const BlockLayout& uniformBlockLayout();

// A C header with the block as a struct of the same layout and each offset as a macro, for a
// Vulkan host (examples/vulkan includes it).
std::string uniformBlockHeader();

}  // namespace illum
