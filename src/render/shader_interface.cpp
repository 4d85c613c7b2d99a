// SPDX-License-Identifier: MIT
#include "render/shader_interface.h"

#include "core/version.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <sstream>

namespace illum {
namespace {

using Kind = InterfaceVariable::Kind;

const std::string kShapedLights = "ILLUM_SHAPED_LIGHTS";
const std::string kBaseColorInputs = "ILLUM_BASE_COLOR_INPUTS";

// The structs of lighting.glsl, member by member (ShaderInterface.StructsMatchTheLibrary holds
// the two to each other).
const std::map<std::string, std::vector<std::pair<std::string, std::string>>>& structs() {
  static const std::map<std::string, std::vector<std::pair<std::string, std::string>>> table = {
      {"IllumMaterial",
       {{"vec3", "baseColor"},
        {"float", "kAmbient"},
        {"float", "kDiffuse"},
        {"float", "kSpecular"},
        {"float", "shininess"},
        {"bool", "normalized"}}},
      {"IllumPointLight", {{"vec3", "position"}, {"vec3", "intensity"}}},
      {"IllumLightShape",
       {{"int", "type"},
        {"bool", "inverseSquare"},
        {"vec3", "direction"},
        {"float", "range"},
        {"float", "coneScale"},
        {"float", "coneOffset"}}},
  };
  return table;
}

std::vector<InterfaceVariable> commonVertexInputs() {
  return {
      {Kind::Attribute, "vec3", "illumPosition", false, "vertex position, local (object) space",
       true, false},
      {Kind::Attribute, "vec3", "illumNormal", false, "vertex normal, local space, any length",
       true, false},
      {Kind::Attribute, "vec4", "illumColor", false, "COLOR_0, linear RGBA (white without one)",
       true, false, kBaseColorInputs},
      {Kind::Attribute, "vec2", "illumTexCoord", false,
       "the base colour texture's coordinates, (0, 0) at the image's top left", true, false,
       kBaseColorInputs},
      {Kind::Uniform, "mat4", "illumClipFromLocal", false, "P * V * M: local space to clip space",
       true, false},
      {Kind::Uniform, "mat4", "illumViewFromLocal", false,
       "V * M: local space to view space (eye at the origin)", true, false},
      {Kind::Uniform, "mat3", "illumNormalViewFromLocal", false,
       "inverse transpose of V * M's 3x3: right under any scale", true, false},
  };
}

std::vector<InterfaceVariable> lightingUniforms(bool inVertex) {
  return {
      {Kind::Uniform, "vec3", "illumAmbientIntensity", false, "I_a, linear RGB", inVertex,
       !inVertex},
      {Kind::Uniform, "IllumMaterial", "illumMaterial", false, "see IllumMaterial", inVertex,
       !inVertex},
      {Kind::Uniform, "IllumPointLight", "illumLights", true, "positions in view space", inVertex,
       !inVertex},
      {Kind::Uniform, "IllumLightShape", "illumLightShapes", true,
       "directions in view space, all zero: no falloff", inVertex, !inVertex, kShapedLights},
  };
}

std::vector<InterfaceVariable> build(Evaluation evaluation) {
  std::vector<InterfaceVariable> variables = commonVertexInputs();
  const bool perVertex = evaluation == Evaluation::PerVertex;
  for (InterfaceVariable& uniform : lightingUniforms(perVertex)) variables.push_back(uniform);
  // The base colour texture is sampled per pixel in every program.
  variables.push_back({Kind::Uniform, "sampler2D", "illumBaseColorMap", false,
                       "sRGB, times C (white where the material has none)", false, true,
                       kBaseColorInputs});
  if (perVertex) {
    variables.push_back({Kind::Varying, "vec3", "illumColorFront", false,
                         "linear and unclamped, so clamping happens once, at output", true, true});
    variables.push_back({Kind::Varying, "vec3", "illumColorBack", false,
                         "lit with -N, for the back faces of double-sided materials", true, true});
    variables.push_back({Kind::Varying, "vec3", "illumSpecularFront", false,
                         "the specular part, which the texture does not tint", true, true,
                         kBaseColorInputs});
    variables.push_back({Kind::Varying, "vec3", "illumSpecularBack", false,
                         "the same for the back faces", true, true, kBaseColorInputs});
  } else {
    variables.push_back(
        {Kind::Varying, "vec3", "illumPositionView", false, "view space", true, true});
    variables.push_back({Kind::Varying, "vec3", "illumNormalView", false,
                         "view space: unit length at the vertices, shorter between", true, true});
    variables.push_back({Kind::Varying, "vec4", "illumVertexColor", false, "COLOR_0", true, true,
                         kBaseColorInputs});
  }
  variables.push_back({Kind::Varying, "vec2", "illumUv", false, "the texture's coordinates", true,
                       true, kBaseColorInputs});
  variables.push_back({Kind::Output, "vec4", "illumFragColor", false,
                       "linear, or as ILLUM_OUTPUT_SRGB or ILLUM_OUTPUT_FUNCTION says", false,
                       true});
  return variables;
}

// What three.js supplies for every mesh it draws, under illum's names.
bool threeSupplies(const InterfaceVariable& variable) {
  return variable.kind == Kind::Attribute || variable.type == "mat4" || variable.type == "mat3";
}

constexpr const char* kThreeVertexInterface =
    R"(// three.js supplies these for every mesh it draws. A ShaderMaterial declares them, a
// RawShaderMaterial, which declares nothing, gets them from here.
#ifndef attribute
in vec3 position;             // local (object) space
in vec3 normal;               // local space, any length
uniform mat4 modelViewMatrix;   // V * M: local space to view space (eye at the origin)
uniform mat4 projectionMatrix;  // P: view space to clip space
uniform mat3 normalMatrix;      // inverse transpose of modelViewMatrix's 3x3
#endif
// illum's names for them, each overridable (a host whose attribute is aPosition defines
// illumPosition aPosition first).
#ifndef illumPosition
#define illumPosition position
#endif
#ifndef illumNormal
#define illumNormal normal
#endif
#ifndef illumViewFromLocal
#define illumViewFromLocal modelViewMatrix
#endif
#ifndef illumNormalViewFromLocal
#define illumNormalViewFromLocal normalMatrix
#endif
#ifndef illumClipFromLocal
#define illumClipFromLocal (projectionMatrix * modelViewMatrix)
#endif
)";

// illumTexCoord: ILLUM_TEX_COORD_LOCATION, a name an engine defines to place the attribute.
std::string locationMacro(const std::string& name) {
  std::string macro = "ILLUM";
  for (char c : name.substr(5)) {
    if (std::isupper(static_cast<unsigned char>(c))) macro += '_';
    macro += char(std::toupper(static_cast<unsigned char>(c)));
  }
  return macro + "_LOCATION";
}

std::string declaration(const InterfaceVariable& variable) {
  return variable.type + " " + variable.name +
         (variable.lightArray ? "[ILLUM_LIGHT_ARRAY_SIZE]" : "");
}

std::string line(const std::string& code, const std::string& comment) {
  std::string text = code;
  text.resize(std::max<std::size_t>(text.size() + 2, 48), ' ');
  return text + "// " + comment + "\n";
}

// std140: a scalar is 4 bytes, a vec3 12 aligned to 16, a matN N columns of 16 bytes, a struct
// aligned to 16 and padded to a multiple of it.
std::size_t roundUp(std::size_t value, std::size_t to) {
  return (value + to - 1) / to * to;
}
std::pair<std::size_t, std::size_t> sizeAndAlignment(const std::string& type) {
  if (type == "float" || type == "bool" || type == "int") return {4, 4};
  if (type == "vec3") return {12, 16};
  if (type == "vec4") return {16, 16};
  if (type == "mat3") return {48, 16};
  if (type == "mat4") return {64, 16};
  std::size_t size = 0;
  for (const auto& [memberType, name] : structs().at(type)) {
    const auto [memberSize, alignment] = sizeAndAlignment(memberType);
    size = roundUp(size, alignment) + memberSize;
  }
  return {roundUp(size, 16), 16};
}

BlockLayout buildLayout() {
  BlockLayout layout;
  std::size_t offset = 0;
  // The block holds every uniform of either program, in the order of the per-vertex interface.
  for (const InterfaceVariable& variable : programInterface(Evaluation::PerVertex)) {
    if (variable.kind != Kind::Uniform || !variable.condition.empty()) continue;
    const auto [size, alignment] = sizeAndAlignment(variable.type);
    offset = roundUp(offset, alignment);
    const std::string name = variable.name + (variable.lightArray ? "[0]" : "");
    if (structs().count(variable.type)) {
      std::size_t member = 0;
      for (const auto& [memberType, memberName] : structs().at(variable.type)) {
        const auto [memberSize, memberAlignment] = sizeAndAlignment(memberType);
        member = roundUp(member, memberAlignment);
        layout.members.push_back({name + "." + memberName, offset + member, memberSize});
        member += memberSize;
      }
    } else {
      layout.members.push_back({name, offset, size});
    }
    if (variable.lightArray) {
      layout.lightsOffset = offset;
      layout.lightStride = size;  // a struct's size is already a multiple of 16
    }
    offset += size;
  }
  return layout;
}

// The block's comment: where each member is.
std::string offsetsComment() {
  const BlockLayout& layout = uniformBlockLayout();
  std::ostringstream out;
  out << "// One uniform buffer, std140, at set 0, binding 0 (ILLUM_UNIFORM_SET and _BINDING),\n"
         "// read by both stages. Byte offsets (illum_uniforms.h, written beside these files, is\n"
         "// the same as a C struct):\n";
  for (const BlockMember& member : layout.members) {
    std::string name = member.name;
    if (const auto at = name.find("[0]"); at != std::string::npos)
      name = name.substr(0, at) + "[j]" + name.substr(at + 3);
    out << "//   "
        << (member.offset >= layout.lightsOffset && layout.lightStride
                ? std::to_string(member.offset) + " + " + std::to_string(layout.lightStride) + " j"
                : std::to_string(member.offset))
        << "  " << name << "\n";
  }
  return out.str();
}

std::string cName(const std::string& glslName) {
  std::string name = glslName.rfind("illum", 0) == 0 ? glslName.substr(5) : glslName;
  if (!name.empty()) name[0] = char(std::tolower(static_cast<unsigned char>(name[0])));
  return name;
}

// One C member (or several, with padding) for a GLSL type at std140.
std::string cMember(const std::string& type, const std::string& name) {
  if (type == "mat4") return "float " + name + "[16];";
  if (type == "mat3") return "float " + name + "[12];";  // three columns of 16 bytes
  if (type == "vec3") return "float " + name + "[3];";
  if (type == "vec4") return "float " + name + "[4];";
  if (type == "bool") return "uint32_t " + name + ";";  // a GLSL bool is 4 bytes
  if (type == "float") return "float " + name + ";";
  return type + "Std140 " + name + ";";
}

// A C struct's members with explicit padding, as std140 lays them out.
std::string cMembers(const std::vector<std::pair<std::string, std::string>>& members,
                     const std::string& indent, std::size_t totalSize = 0) {
  std::string out;
  std::size_t offset = 0;
  int pad = 0;
  for (const auto& [type, name] : members) {
    const auto [size, alignment] = sizeAndAlignment(type);
    const std::size_t at = roundUp(offset, alignment);
    if (at > offset)
      out += indent + "float pad" + std::to_string(pad++) + "[" +
             std::to_string((at - offset) / 4) + "];\n";
    out += indent + cMember(type, name) + "  /* offset " + std::to_string(at) + " */\n";
    offset = at + size;
  }
  if (totalSize > offset)  // a struct's std140 size, which an array of them strides by
    out += indent + "float pad" + std::to_string(pad) + "[" +
           std::to_string((totalSize - offset) / 4) + "];\n";
  return out;
}

}  // namespace

std::string guardedDefine(const std::string& name, const std::string& value,
                          const std::string& meaning) {
  return "#ifndef " + name + "\n#define " + name + " " + value +
         (meaning.empty() ? "" : "  // " + meaning) + "\n#endif\n";
}

const std::vector<InterfaceVariable>& programInterface(Evaluation evaluation) {
  static const std::vector<InterfaceVariable> perVertex = build(Evaluation::PerVertex);
  static const std::vector<InterfaceVariable> perPixel = build(Evaluation::PerPixel);
  return evaluation == Evaluation::PerVertex ? perVertex : perPixel;
}

const BlockLayout& uniformBlockLayout() {
  static const BlockLayout layout = buildLayout();
  return layout;
}

std::string interfaceDeclarations(Evaluation evaluation, bool fragment, GlslTarget target) {
  const auto& variables = programInterface(evaluation);
  std::string out = "\n";
  bool threeBlock = false;
  int location = 0;
  bool anyUniform = false;
  std::set<std::string> refused;  // each switch a target lacks is refused once
  for (const InterfaceVariable& variable : variables) {
    const bool here = fragment ? variable.inFragment : variable.inVertex;
    if (!here) continue;
    if (!variable.condition.empty() && target != GlslTarget::Glsl330 &&
        target != GlslTarget::Es300) {
      const char* host = target == GlslTarget::Vulkan  ? "Vulkan"
                         : target == GlslTarget::Three ? "three.js"
                                                       : "PlayCanvas";
      if (refused.insert(variable.condition).second)
        out += "#if " + variable.condition + "\n#error \"illum: the " + host + " target has no " +
               variable.condition +
               (target == GlslTarget::PlayCanvas ? ": leave it undefined" : ": define it 0") +
               "\"\n#endif\n";
      continue;
    }
    anyUniform |= variable.kind == Kind::Uniform;
    if (target == GlslTarget::Three && !fragment && threeSupplies(variable)) {
      if (!threeBlock) out += kThreeVertexInterface;
      threeBlock = true;
      continue;
    }
    std::string declared;
    switch (variable.kind) {
      case Kind::Attribute: {
        if (target == GlslTarget::PlayCanvas) {  // PlayCanvas places them by semantic
          declared = line("in " + declaration(variable) + ";", variable.comment);
          break;
        }
        const std::string macro = locationMacro(variable.name);
        declared = guardedDefine(macro, std::to_string(&variable - &variables[0])) +
                   line("layout(location = " + macro + ") in " + declaration(variable) + ";",
                        variable.comment);
        break;
      }
      case Kind::Uniform:
        if (target != GlslTarget::Vulkan)
          declared = line("uniform " + declaration(variable) + ";", variable.comment);
        break;
      case Kind::Varying: {
        // One list for both stages, so an output and the input it feeds share a location.
        const std::string layout = target == GlslTarget::Vulkan
                                       ? "layout(location = " + std::to_string(location) + ") "
                                       : "";
        declared = line(layout + (fragment ? "in " : "out ") + declaration(variable) + ";",
                        variable.comment);
        ++location;
        break;
      }
      case Kind::Output:
        // PlayCanvas declares its own output, as three.js does for a ShaderMaterial.
        declared =
            target == GlslTarget::PlayCanvas
                ? line("#define " + variable.name + " pcFragColor0", variable.comment)
                : line("layout(location = 0) out " + declaration(variable) + ";", variable.comment);
        break;
    }
    out += variable.condition.empty() ? declared
                                      : "#if " + variable.condition + "\n" + declared + "#endif\n";
  }
  if (target == GlslTarget::Vulkan && anyUniform) {
    out += offsetsComment() + guardedDefine("ILLUM_UNIFORM_SET", "0") +
           guardedDefine("ILLUM_UNIFORM_BINDING", "0") +
           "layout(std140, set = ILLUM_UNIFORM_SET, binding = ILLUM_UNIFORM_BINDING) uniform "
           "IllumUniforms {\n";
    for (const InterfaceVariable& variable : programInterface(Evaluation::PerVertex))
      if (variable.kind == Kind::Uniform && variable.condition.empty())
        out += line("  " + declaration(variable) + ";",
                    variable.name == "illumClipFromLocal"
                        ? "P * V * M, P in Vulkan's clip space (depth 0..1)"
                        : variable.comment);
    out += "};\n";
  }
  return out + "\n";
}

std::string uniformBlockHeader() {
  std::ostringstream out;
  out << "/* illum's uniform block IllumUniforms (the Vulkan target's GLSL 450, std140, set 0,\n"
         " * binding 0) as a C struct of the same layout. Made by illum "
      << illumVersion()
      << ". C11 or C++11.\n"
         " * Define ILLUM_LIGHT_COUNT, as the shaders have it (export-shaders --lights), before\n"
         " * including it. A matN is N columns of 16 bytes: the floats of column c start at 4 c. "
         "*/\n"
         "#ifndef ILLUM_UNIFORMS_H\n#define ILLUM_UNIFORMS_H\n\n#include <stddef.h>\n"
         "#include <stdint.h>\n\n#ifndef ILLUM_LIGHT_COUNT\n"
         "#error \"define ILLUM_LIGHT_COUNT (export-shaders --lights) before illum_uniforms.h\"\n"
         "#endif\n/* GLSL has no empty arrays: with no lights the block still holds one. */\n"
         "#define ILLUM_LIGHT_ARRAY_SIZE (ILLUM_LIGHT_COUNT > 0 ? ILLUM_LIGHT_COUNT : 1)\n"
         "#ifdef __cplusplus\n#define ILLUM_STATIC_ASSERT static_assert\n#else\n"
         "#define ILLUM_STATIC_ASSERT _Static_assert\n#endif\n\n";
  for (const auto& [name, members] : structs())
    if (name != "IllumLightShape")  // not in the block
      out << "typedef struct {\n"
          << cMembers(members, "  ", sizeAndAlignment(name).first) << "} " << name << "Std140;\n\n";
  std::vector<std::pair<std::string, std::string>> block;
  for (const InterfaceVariable& variable : programInterface(Evaluation::PerVertex))
    if (variable.kind == Kind::Uniform && variable.condition.empty())
      block.push_back({variable.type, cName(variable.name) +
                                          (variable.lightArray ? "[ILLUM_LIGHT_ARRAY_SIZE]" : "")});
  out << "typedef struct {\n" << cMembers(block, "  ") << "} IllumUniforms;\n\n";
  const BlockLayout& layout = uniformBlockLayout();
  for (const BlockMember& member : layout.members) {
    // illumMaterial.kDiffuse: ILLUM_OFFSET_MATERIAL_K_DIFFUSE; illumLights[0].position:
    // ILLUM_OFFSET_LIGHTS_POSITION, the first light's.
    std::string name = cName(member.name);
    if (const auto at = name.find("[0]"); at != std::string::npos) name.erase(at, 3);
    std::string macro = "ILLUM_OFFSET_";
    for (char c : name) {
      if (std::isupper(static_cast<unsigned char>(c))) macro += '_';
      macro += std::isalnum(static_cast<unsigned char>(c)) ? char(std::toupper(c)) : '_';
    }
    out << "#define " << macro << " " << member.offset << "\n";
  }
  out << "#define ILLUM_LIGHT_STRIDE " << layout.lightStride << "\n"
      << "#define ILLUM_UNIFORMS_SIZE (" << layout.lightsOffset << " + " << layout.lightStride
      << " * ILLUM_LIGHT_ARRAY_SIZE)\n\n"
      << "ILLUM_STATIC_ASSERT(sizeof(IllumUniforms) == ILLUM_UNIFORMS_SIZE, \"std140 layout\");\n"
      << "ILLUM_STATIC_ASSERT(offsetof(IllumUniforms, lights) == " << layout.lightsOffset
      << ", \"std140 layout\");\n\n#endif\n";
  return out.str();
}

}  // namespace illum
