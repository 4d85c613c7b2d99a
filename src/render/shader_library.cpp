// SPDX-License-Identifier: MIT
#include "render/shader_library.h"

#include "scene/scene.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <tuple>

namespace illum {
namespace {

constexpr const char* kLibraryFile = "lighting.glsl";

const ShaderFile* find(const std::vector<ShaderFile>& files, const std::string& name) {
  for (const ShaderFile& file : files)
    if (file.name == name) return &file;
  return nullptr;
}

std::string header(GlslTarget target) {
  if (target == GlslTarget::Glsl330) return "#version 330 core\n";
  // mediump breaks the specular lobe (STABILITY F12: 12-39% error at n = 128..512), so
  // everything the lobe is built from is highp.
  return "#version 300 es\nprecision highp float;\nprecision highp int;\n";
}

std::string variantConstants(const ProgramVariant& variant) {
  std::ostringstream out;
  if (variant.uniformLightLoop)
    out << "uniform int lightCount;\n#define LIGHT_COUNT lightCount\n#define LIGHT_ARRAY_SIZE "
        << kMaxLights << "\n";
  else
    out << "#define LIGHT_COUNT " << variant.lightCount << "\n"
        << "#define LIGHT_ARRAY_SIZE " << std::max(variant.lightCount, 1) << "\n";
  out << "#define LOBE " << int(programInfo(variant.model).lobe) << "  // an ILLUM_LOBE_* value\n"
      << "#define UNIT_NORMAL " << (programInfo(variant.model).unitNormal ? "true" : "false")
      << "\n"
      << "#define DOUBLE_SIDED " << (variant.doubleSided ? "true" : "false") << "\n";
  return out.str();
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
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{ErrorKind::FileNotFound, path.string(), "cannot be read"};
    std::ostringstream text;
    text << in.rdbuf();
    files.push_back({embedded.name, text.str()});
  }
  return files;
}

Expected<ProgramSource> assembleProgram(const std::vector<ShaderFile>& files,
                                        const ProgramVariant& variant, GlslTarget target,
                                        bool lineDirectives) {
  const std::string stem(programInfo(variant.model).entryStem);
  const ShaderFile* library = find(files, kLibraryFile);
  const ShaderFile* vertex = find(files, stem + ".vert");
  const ShaderFile* fragment = find(files, stem + ".frag");
  for (auto [file, name] : {std::pair{library, std::string(kLibraryFile)},
                            {vertex, stem + ".vert"},
                            {fragment, stem + ".frag"}})
    if (file == nullptr) return Error{ErrorKind::FileNotFound, name, "shader file missing"};

  const std::string prefix = header(target) + "// illum " + std::string(nameOf(variant.model)) +
                             " program. Set LIGHT_COUNT to the number of point lights.\n" +
                             variantConstants(variant);
  // Part 1 is lighting.glsl and part 2 the entry file; describeCompileLog maps them back.
  const auto part = [lineDirectives](int index, const std::string& text) {
    return (lineDirectives ? "#line 1 " + std::to_string(index) + "\n" : std::string("\n")) + text;
  };
  const std::string common = prefix + part(1, library->text);
  return ProgramSource{common + part(2, vertex->text), common + part(2, fragment->text)};
}

Expected<ProgramSource> assembleUtilityProgram(const std::vector<ShaderFile>& files,
                                               const std::string& name) {
  const ShaderFile* vertex = find(files, name + ".vert");
  const ShaderFile* fragment = find(files, name + ".frag");
  if (vertex == nullptr)
    return Error{ErrorKind::FileNotFound, name + ".vert", "shader file missing"};
  if (fragment == nullptr)
    return Error{ErrorKind::FileNotFound, name + ".frag", "shader file missing"};
  const std::string prefix = header(GlslTarget::Glsl330) + "#line 1 2\n";
  return ProgramSource{prefix + vertex->text, prefix + fragment->text};
}

std::string describeCompileLog(const std::string& log, const std::string& stageFile) {
  // Mesa writes "1:42(7): error: ...", other drivers "ERROR: 1:42: ...".
  static const std::regex location(R"((^|[^0-9])([0-9]+):([0-9]+))");
  std::string result;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    std::smatch match;
    if (std::regex_search(line, match, location)) {
      const std::string part = match[2];
      const std::string file = part == "1" ? kLibraryFile : part == "2" ? stageFile : "<prefix>";
      line = std::string(match.prefix()) + std::string(match[1]) + file + ":" +
             std::string(match[3]) + std::string(match.suffix());
    }
    result += (result.empty() ? "" : "\n") + line;
  }
  return result;
}

}  // namespace illum
