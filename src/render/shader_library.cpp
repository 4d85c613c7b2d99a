// SPDX-License-Identifier: MIT
#include "render/shader_library.h"

#include "core/file_read.h"
#include "scene/scene.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string>
#include <tuple>

namespace illum {
namespace {

constexpr const char* kLibraryFile = "lighting.glsl";
constexpr const char* kEncodingFile = "encoding.glsl";

const ShaderFile* find(const std::vector<ShaderFile>& files, const std::string& name) {
  for (const ShaderFile& file : files)
    if (file.name == name) return &file;
  return nullptr;
}

std::string header(GlslTarget target) {
  switch (target) {
    case GlslTarget::Glsl330:
      return "#version 330 core\n";
    case GlslTarget::Vulkan:
      return "#version 450\n";
    case GlslTarget::Three:
      // three.js puts its own #version 300 es first (glslVersion: THREE.GLSL3); a
      // RawShaderMaterial gets no precision from it.
      return "precision highp float;\nprecision highp int;\n";
    case GlslTarget::Es300:
      break;
  }
  // mediump breaks the specular lobe (docs/stability.md F12: 12-39% error at n = 128..512), so
  // everything the lobe is built from is highp.
  return "#version 300 es\nprecision highp float;\nprecision highp int;\n";
}

// Every switch is guarded, so an engine that sets defines from outside (three.js's `defines`,
// Babylon's, a `#define` before the file) overrides it instead of redefining it.
std::string guardedDefine(const std::string& name, const std::string& value,
                          const std::string& meaning) {
  return "#ifndef " + name + "\n#define " + name + " " + value + "  // " + meaning + "\n#endif\n";
}

std::string variantConstants(const ProgramVariant& variant) {
  std::string out;
  if (variant.uniformLightLoop)
    out +=
        "uniform int illumLightCount;\n#define ILLUM_LIGHT_COUNT illumLightCount\n"
        "#define ILLUM_LIGHT_ARRAY_SIZE " +
        std::to_string(kMaxLights) + "\n";
  else
    out += guardedDefine("ILLUM_LIGHT_COUNT", std::to_string(variant.lightCount),
                         "point lights, compiled in: the size of illumLights");
  const ProgramInfo& info = programInfo(variant.model);
  return out +
         guardedDefine("ILLUM_LOBE", std::to_string(int(info.lobe)),
                       "the specular lobe: ILLUM_LOBE_PHONG 0, ILLUM_LOBE_BLINN 1") +
         guardedDefine("ILLUM_UNIT_NORMAL", info.unitNormal ? "true" : "false",
                       "renormalize the interpolated normal") +
         guardedDefine("ILLUM_DOUBLE_SIDED", variant.doubleSided ? "true" : "false",
                       "back faces lit with -N");
}

// The output encoding. Linear everywhere but three.js. There, a ShaderMaterial's fragment stage
// (the one whose prefix defines textureCube) finishes with three's own linearToOutputTexel(),
// so it follows renderer.outputColorSpace, render targets and EffectComposer as three's own
// materials do; a RawShaderMaterial gets nothing from three and writes sRGB for a canvas unless
// the host defines ILLUM_OUTPUT_SRGB 0.
std::string outputEncoding(GlslTarget target) {
  if (target != GlslTarget::Three)
    return guardedDefine("ILLUM_OUTPUT_SRGB", "0", "0: write linear values, 1: sRGB-encoded (13)");
  return "#if defined(textureCube) && !defined(ILLUM_OUTPUT_SRGB) && "
         "!defined(ILLUM_OUTPUT_FUNCTION)\n"
         "#define ILLUM_OUTPUT_FUNCTION linearToOutputTexel  // three encodes for its target\n"
         "#endif\n" +
         guardedDefine("ILLUM_OUTPUT_SRGB", "1",
                       "RawShaderMaterial: sRGB for a canvas, 0 for a linear target");
}

bool startsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

// The declarations that three.js makes for every mesh, and the illum names they stand for.
// ShaderMaterial declares them itself (and defines `attribute` as `in`); RawShaderMaterial
// declares nothing, so the block is compiled only where `attribute` is not a macro.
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

// Vulkan has no loose uniforms: every program's uniforms are one std140 block at set 0,
// binding 0, the same in both stages, whose members keep their GLSL names.
constexpr const char* kVulkanUniformBlock =
    R"(// One uniform buffer, std140, at set 0, binding 0, read by both stages. Byte offsets:
// 0 illumClipFromLocal, 64 illumViewFromLocal, 128 illumNormalViewFromLocal (3 columns of
// 16 bytes), 176 illumAmbientIntensity, 192 illumMaterial (baseColor 192, kAmbient 204,
// kDiffuse 208, kSpecular 212, shininess 216, normalized 220 as a 4-byte bool),
// 224 + 32 j illumLights[j] (position, then intensity at +16).
layout(std140, set = 0, binding = 0) uniform IllumUniforms {
  mat4 illumClipFromLocal;        // P * V * M, P in Vulkan's clip space (depth 0..1)
  mat4 illumViewFromLocal;        // V * M: local space to view space (eye at the origin)
  mat3 illumNormalViewFromLocal;  // inverse transpose of V * M's 3x3
  vec3 illumAmbientIntensity;     // I_a, linear RGB
  IllumMaterial illumMaterial;    // see IllumMaterial
  IllumPointLight illumLights[ILLUM_LIGHT_ARRAY_SIZE];  // positions in view space
};
)";

std::string declaredName(std::string_view line) {
  const std::size_t end = line.find_first_of("[;");
  if (end == std::string_view::npos) return {};
  std::size_t start = end;
  while (start > 0 &&
         (std::isalnum(static_cast<unsigned char>(line[start - 1])) || line[start - 1] == '_'))
    --start;
  return std::string(line.substr(start, end - start));
}

// An entry file declares its interface one declaration a line, as GLSL 330 wants it. Other
// hosts want it otherwise: three.js's own names for the attributes and matrices; Vulkan a
// uniform block and a location on every stage input and output.
std::string adaptEntry(const std::string& text, GlslTarget target) {
  if (target == GlslTarget::Glsl330 || target == GlslTarget::Es300) return text;
  std::istringstream lines(text);
  std::string out;
  bool interfaceWritten = false;
  int inputs = 0, outputs = 0;
  for (std::string line; std::getline(lines, line);) {
    const std::string name = declaredName(line);
    if (target == GlslTarget::Three) {
      const bool threeOwns = name == "illumPosition" || name == "illumNormal" ||
                             name == "illumClipFromLocal" || name == "illumViewFromLocal" ||
                             name == "illumNormalViewFromLocal";
      if (threeOwns && (startsWith(line, "layout(location") || startsWith(line, "uniform "))) {
        if (!interfaceWritten) out += kThreeVertexInterface;
        interfaceWritten = true;
        continue;
      }
    } else {  // Vulkan
      if (startsWith(line, "uniform ")) {
        if (!interfaceWritten) out += kVulkanUniformBlock;
        interfaceWritten = true;
        continue;
      }
      if (startsWith(line, "in "))
        line = "layout(location = " + std::to_string(inputs++) + ") " + line;
      if (startsWith(line, "out "))
        line = "layout(location = " + std::to_string(outputs++) + ") " + line;
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace

bool ProgramVariant::operator<(const ProgramVariant& other) const {
  return std::tie(model, lightCount, doubleSided, uniformLightLoop) <
         std::tie(other.model, other.lightCount, other.doubleSided, other.uniformLightLoop);
}

Expected<std::vector<ShaderFile>> loadShaderFiles(const std::filesystem::path& folder) {
  std::vector<ShaderFile> files;
  for (const ShaderFile& embedded : embeddedShaderFiles()) {
    const std::filesystem::path path = folder / embedded.name;
    auto text = readRegularFile(path, kMaxShaderFileBytes);
    if (!text) return text.error();
    if (text->find_first_not_of(" \t\r\n") == std::string::npos)
      return Error{ErrorKind::FileUnreadable, path.string(), "is empty"};
    files.push_back({embedded.name, std::move(text.value())});
  }
  return files;
}

namespace {

// Mesa reports some errors (an undeclared name, a type mismatch) at source string 0 whatever
// "#line" said, but keeps the line counting: so each part also starts at its own million, and
// the line number alone names the part.
constexpr long kPartLines = 1000000;

std::string partLineDirective(int part) {
  return "#line " + std::to_string(part * kPartLines + 1) + " " + std::to_string(part) + "\n";
}

}  // namespace

Expected<ProgramSource> assembleProgram(const std::vector<ShaderFile>& files,
                                        const ProgramVariant& variant, GlslTarget target,
                                        bool lineDirectives) {
  const std::string stem(programInfo(variant.model).entryStem);
  const ShaderFile* library = find(files, kLibraryFile);
  const ShaderFile* encoding = find(files, kEncodingFile);
  const ShaderFile* vertex = find(files, stem + ".vert");
  const ShaderFile* fragment = find(files, stem + ".frag");
  for (auto [file, name] : {std::pair{library, std::string(kLibraryFile)},
                            {encoding, std::string(kEncodingFile)},
                            {vertex, stem + ".vert"},
                            {fragment, stem + ".frag"}})
    if (file == nullptr) return Error{ErrorKind::FileNotFound, name, "shader file missing"};

  const std::string prefix = header(target) + variantConstants(variant) + outputEncoding(target);
  // Part 1 is lighting.glsl, part 3 encoding.glsl and part 2 the entry file;
  // describeCompileLog maps them back.
  const auto part = [lineDirectives](int index, const std::string& text) {
    return (lineDirectives ? partLineDirective(index) : std::string("\n")) + text;
  };
  const std::string common = prefix + part(1, library->text) + part(3, encoding->text);
  return ProgramSource{common + part(2, adaptEntry(vertex->text, target)),
                       common + part(2, adaptEntry(fragment->text, target))};
}

Expected<ProgramSource> assembleUtilityProgram(const std::vector<ShaderFile>& files,
                                               const std::string& name) {
  const ShaderFile* vertex = find(files, name + ".vert");
  const ShaderFile* fragment = find(files, name + ".frag");
  if (vertex == nullptr)
    return Error{ErrorKind::FileNotFound, name + ".vert", "shader file missing"};
  if (fragment == nullptr)
    return Error{ErrorKind::FileNotFound, name + ".frag", "shader file missing"};
  const std::string prefix = header(GlslTarget::Glsl330) + partLineDirective(2);
  return ProgramSource{prefix + vertex->text, prefix + fragment->text};
}

namespace {

// Where a driver's log line names a location, "2:42" of "2:42(7): error" or "ERROR: 2:42:": the
// first run of digits, not preceded by a digit, followed by ':' and a digit. Linear in the
// line's length, whatever the line holds.
struct Location {
  std::size_t begin, colon, end;  // part number at [begin, colon), line number to end
};
std::optional<Location> findLocation(std::string_view line) {
  const auto isDigit = [](char c) { return c >= '0' && c <= '9'; };
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (!isDigit(line[i]) || (i > 0 && isDigit(line[i - 1]))) continue;
    std::size_t colon = i;
    while (colon < line.size() && isDigit(line[colon])) ++colon;
    if (colon + 1 < line.size() && line[colon] == ':' && isDigit(line[colon + 1])) {
      std::size_t end = colon + 1;
      while (end < line.size() && isDigit(line[end])) ++end;
      return Location{i, colon, end};
    }
    i = colon;
  }
  return std::nullopt;
}

}  // namespace

std::string describeCompileLog(const std::string& log, const std::string& stageFile) {
  std::string result;
  std::size_t lines = 0;
  for (std::size_t start = 0; start < log.size() && lines < kMaxCompileLogLines; ++lines) {
    std::size_t stop = log.find('\n', start);
    if (stop == std::string::npos) stop = log.size();
    std::string_view line(log.data() + start, stop - start);
    start = stop + 1;
    if (line.size() > kMaxCompileLogLineLength) line = line.substr(0, kMaxCompileLogLineLength);
    std::string described;
    if (const auto at = findLocation(line)) {
      std::string part(line.substr(at->begin, at->colon - at->begin));
      std::string_view lineNumber = line.substr(at->colon + 1, at->end - at->colon - 1);
      std::string withinPart(lineNumber);
      if (lineNumber.size() >= 7 && lineNumber.size() <= 9) {  // a part's million
        const long number = std::stol(std::string(lineNumber));
        part = std::to_string(number / kPartLines);
        withinPart = std::to_string(number % kPartLines);
      }
      const std::string file = part == "1"   ? kLibraryFile
                               : part == "2" ? stageFile
                               : part == "3" ? kEncodingFile
                                             : "<prefix>";
      described = std::string(line.substr(0, at->begin)) + file + ":" + withinPart +
                  std::string(line.substr(at->end));
    } else {
      // A message without a location ("error: fragment shader lacks `main'") is about the
      // stage's own file.
      if (line.rfind("error: ", 0) == 0) line.remove_prefix(7);
      described = stageFile + ": " + std::string(line);
    }
    if (described.size() > kMaxCompileLogLineLength)
      described = described.substr(0, kMaxCompileLogLineLength) + "...";
    result += (result.empty() ? "" : "\n") + described;
  }
  return result;
}

}  // namespace illum
