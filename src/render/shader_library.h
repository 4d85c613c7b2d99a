// SPDX-License-Identifier: MIT
//
// Turns the files in shaders/ into complete program sources for one variant.
#pragma once

#include "core/error.h"
#include "lighting/lighting.h"
#include "lighting/shading_model.h"

#include <filesystem>
#include <string>
#include <vector>

namespace illum {

struct ShaderFile {
  std::string name;  // file name in shaders/, e.g. "lighting.glsl"
  std::string text;
};

// The shaders compiled into the binary.
const std::vector<ShaderFile>& embeddedShaderFiles();

// The same files read from a folder (hot reload, --shader-dir).
Expected<std::vector<ShaderFile>> loadShaderFiles(const std::filesystem::path& folder);

// Who compiles the sources: desktop GL 3.3 core (illum itself), WebGL2 / GLES 3.0, three.js
// (ES 3.00 without the #version line, three's attribute and matrix names), Vulkan (GLSL 450
// with explicit set, binding and location, for SPIR-V) or PlayCanvas (ES 3.00 in the form its
// own preprocessor reads: no #version, no output declaration, switches defined or not).
enum class GlslTarget { Glsl330, Es300, Three, Vulkan, PlayCanvas };

// The on/off switches of the programs, each 0 or 1 (in the PlayCanvas target: defined or not).
inline constexpr const char* kProgramSwitches[] = {
    "ILLUM_BLINN_FACTOR_EXACT", "ILLUM_SPECULAR_TIMES_NOL", "ILLUM_SHAPED_LIGHTS",
    "ILLUM_UNIT_NORMAL",        "ILLUM_BASE_COLOR_INPUTS",  "ILLUM_DOUBLE_SIDED",
    "ILLUM_OUTPUT_SRGB"};

// What a compiled program is specialised on. The light count is compiled in: on llvmpipe a
// loop bounded by a uniform costs as much as its maximum, whatever the scene holds.
struct ProgramVariant {
  ShadingModel model = ShadingModel::Phong;
  int lightCount = 1;  // 0..kMaxLights
  bool doubleSided = false;
  lighting::ModelForm form = {};
  // glTF's lights: illumIlluminateShaped() with illumLightShapes (falloff, spots, directional).
  // False for the lecture notes' point lights, which need neither.
  bool shapedLights = false;
  // glTF's base colour inputs: COLOR_0 and the base colour texture times C. False where a
  // draw has neither.
  bool baseColorInputs = false;
  // The alternative the light count replaces: arrays of kMaxLights and a loop bounded by the
  // uniform illumLightCount. Kept only so the benchmark can show what compiling the count saves.
  bool uniformLightLoop = false;

  bool operator<(const ProgramVariant& other) const;
};

struct ProgramSource {
  std::string vertex;
  std::string fragment;
};

// Complete sources: version line, precision, the variant's constants, lighting.glsl,
// encoding.glsl, then the entry file, its interface adapted to the target. With lineDirectives,
// each part starts with "#line 1 <part>" so a driver's message can be traced back to a file (see
// describeCompileLog).
Expected<ProgramSource> assembleProgram(const std::vector<ShaderFile>& files,
                                        const ProgramVariant& variant, GlslTarget target,
                                        bool lineDirectives);

// The sources of a program that does not light: "flat" or "present" (shaders/<name>.vert and
// .frag, with the version header only).
Expected<ProgramSource> assembleUtilityProgram(const std::vector<ShaderFile>& files,
                                               const std::string& name);

// A shader file of --shader-dir larger than this is refused unread.
inline constexpr std::uintmax_t kMaxShaderFileBytes = 1u << 20;
// A driver's log is untrusted text (it quotes the source): at most this many lines of it,
// each cut at this length, are reported.
inline constexpr std::size_t kMaxCompileLogLines = 20;
inline constexpr std::size_t kMaxCompileLogLineLength = 400;

// Rewrites the "<part>:<line>" prefixes of a driver's compile log to "<file>:<line>", and
// names stageFile on lines that name no location. Bounded and linear, whatever the log holds.
std::string describeCompileLog(const std::string& log, const std::string& stageFile);

}  // namespace illum
