// SPDX-License-Identifier: MIT
#include "render/shader_library.h"

#include "render/playcanvas_form.h"
#include "render/shader_interface.h"

#include "core/file_read.h"
#include "scene/limits.h"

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
      // Precision changes nothing in 450, but glslc -Werror wants it said.
      return "#version 450\nprecision highp float;\nprecision highp int;\n";
    case GlslTarget::Three:
      // three.js puts its own #version 300 es first (glslVersion: THREE.GLSL3); a
      // RawShaderMaterial gets no precision from it.
      return "precision highp float;\nprecision highp int;\n";
    case GlslTarget::PlayCanvas:
      return "";  // PlayCanvas writes the version and precision itself
    case GlslTarget::Es300:
      break;
  }
  // mediump breaks the specular lobe (docs/stability.md F12: 12-39% error at n = 128..512), so
  // everything the lobe is built from is highp.
  return "#version 300 es\nprecision highp float;\nprecision highp int;\n";
}

// A switch is 0 or 1, tested with #if. Defined with no value (glslc -DILLUM_X) it is on, as a C
// compiler's -D makes it, where #if would otherwise see no expression: 0 - X - 1 is 1 only then.
std::string switchDefine(const std::string& name, bool on, const std::string& meaning) {
  return "#ifndef " + name + "\n#define " + name + (on ? " 1" : " 0") + "  // " + meaning +
         "\n#elif (0 - " + name + " - 1) == 1  // defined with no value: on\n#undef " + name +
         "\n#define " + name + " 1\n#endif\n";
}

// The switches one stage reads, and only those: a file lists what changes it.
std::string variantConstants(const ProgramVariant& variant, GlslTarget target, bool fragment) {
  std::string out;
  if (variant.uniformLightLoop)
    out +=
        "uniform int illumLightCount;\n#define ILLUM_LIGHT_COUNT illumLightCount\n"
        "#define ILLUM_LIGHT_ARRAY_SIZE " +
        std::to_string(kMaxLights) + "\n";
  else
    out += guardedDefine("ILLUM_LIGHT_COUNT", std::to_string(variant.lightCount),
                         "point lights, compiled in: the size of illumLights");
  // PlayCanvas reads an array's size only as a number, and compares numbers in #if as text.
  if (target == GlslTarget::PlayCanvas)
    out += guardedDefine("ILLUM_LIGHT_ARRAY_SIZE", std::to_string(std::max(variant.lightCount, 1)),
                         "ILLUM_LIGHT_COUNT, or 1 for none: set both");
  const ProgramInfo& info = programInfo(variant.model);
  const bool lit = (info.evaluation == Evaluation::PerVertex) != fragment;
  if (lit)
    out += guardedDefine("ILLUM_LOBE", std::to_string(int(info.lobe)),
                         "the specular lobe: ILLUM_LOBE_PHONG 0, ILLUM_LOBE_BLINN 1");
  if (lit) {
    out += switchDefine("ILLUM_BLINN_FACTOR_EXACT", variant.form.exactBlinnFactor,
                        "Blinn's factor: 0 (n+8)/(8 pi), 1 the exact one (10e)");
    out += switchDefine("ILLUM_SPECULAR_TIMES_NOL", variant.form.specularTimesNoL,
                        "0: S as (4), 1: S times N.L (4b)");
    out += switchDefine("ILLUM_SHAPED_LIGHTS", variant.shapedLights,
                        "1: glTF's lights, illumLightShapes (falloff, spot, directional)");
  }
  if (lit && info.evaluation == Evaluation::PerPixel)
    out += switchDefine("ILLUM_UNIT_NORMAL", info.unitNormal,
                        "1: renormalize the interpolated normal");
  out += switchDefine("ILLUM_BASE_COLOR_INPUTS", variant.baseColorInputs,
                      "1: C times COLOR_0 and illumBaseColorMap (glTF's base colour)");
  // Gouraud lights both sides at the vertices and picks one per fragment: set it alike in both.
  if (lit || info.evaluation == Evaluation::PerVertex)
    out += switchDefine("ILLUM_DOUBLE_SIDED", variant.doubleSided, "1: back faces lit with -N");
  return out;
}

// The output encoding. Linear everywhere but three.js. There, a ShaderMaterial's fragment stage
// (the one whose prefix defines textureCube) finishes with three's own linearToOutputTexel(),
// so it follows renderer.outputColorSpace, render targets and EffectComposer as three's own
// materials do; a RawShaderMaterial gets nothing from three and writes sRGB for a canvas unless
// the host defines ILLUM_OUTPUT_SRGB 0.
std::string outputEncoding(GlslTarget target) {
  if (target != GlslTarget::Three)
    return switchDefine("ILLUM_OUTPUT_SRGB", false, "0: write linear values, 1: sRGB-encoded (13)");
  return "#if defined(textureCube) && !defined(ILLUM_OUTPUT_SRGB) && "
         "!defined(ILLUM_OUTPUT_FUNCTION)\n"
         "#define ILLUM_OUTPUT_FUNCTION linearToOutputTexel  // three encodes for its target\n"
         "#endif\n" +
         switchDefine("ILLUM_OUTPUT_SRGB", true,
                      "RawShaderMaterial: sRGB for a canvas, 0 for a linear target");
}

}  // namespace

bool ProgramVariant::operator<(const ProgramVariant& other) const {
  return std::tie(model, lightCount, doubleSided, form.exactBlinnFactor, form.specularTimesNoL,
                  shapedLights, baseColorInputs, uniformLightLoop) <
         std::tie(other.model, other.lightCount, other.doubleSided, other.form.exactBlinnFactor,
                  other.form.specularTimesNoL, other.shapedLights, other.baseColorInputs,
                  other.uniformLightLoop);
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

  // Part 1 is lighting.glsl, part 3 encoding.glsl and part 2 the entry file;
  // describeCompileLog maps them back. Only the fragment stage encodes, so only it has part 3:
  // a host's ILLUM_OUTPUT_FUNCTION, set for both stages, then need not exist in the vertex one.
  const auto part = [lineDirectives](int index, const std::string& text) {
    return (lineDirectives ? partLineDirective(index) : std::string("\n")) + text;
  };
  const Evaluation evaluation = programInfo(variant.model).evaluation;
  const auto stage = [&](bool isFragment, const ShaderFile& entry) {
    return header(target) + variantConstants(variant, target, isFragment) +
           (isFragment ? outputEncoding(target) : std::string()) + part(1, library->text) +
           (isFragment ? part(3, encoding->text) : std::string()) +
           interfaceDeclarations(evaluation, isFragment, target) + part(2, entry.text);
  };
  if (target == GlslTarget::PlayCanvas)
    return ProgramSource{inPlayCanvasForm(stage(false, *vertex)),
                         inPlayCanvasForm(stage(true, *fragment))};
  return ProgramSource{stage(false, *vertex), stage(true, *fragment)};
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
