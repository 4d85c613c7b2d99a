// SPDX-License-Identifier: MIT
#include "render/shader_library.h"

#include "core/file_read.h"
#include "scene/scene.h"

#include <algorithm>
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
  // mediump breaks the specular lobe (docs/stability.md F12: 12-39% error at n = 128..512), so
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
    auto text = readRegularFile(path, kMaxShaderFileBytes);
    if (!text) return text.error();
    if (text->find_first_not_of(" \t\r\n") == std::string::npos)
      return Error{ErrorKind::FileUnreadable, path.string(), "is empty"};
    files.push_back({embedded.name, std::move(text.value())});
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
      const std::string_view part = line.substr(at->begin, at->colon - at->begin);
      const std::string file = part == "1" ? kLibraryFile : part == "2" ? stageFile : "<prefix>";
      described =
          std::string(line.substr(0, at->begin)) + file + std::string(line.substr(at->colon));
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
