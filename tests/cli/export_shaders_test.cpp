// SPDX-License-Identifier: MIT
// Every exported source is valid GLSL for its target, as glslangValidator (Khronos' reference
// front end) sees it: the programs of every target (three.js's as three.js assembles them,
// Vulkan's also as SPIR-V through spirv-val), and the library part pasted into a host's own
// shader beside host code that uses the names illum used to take (PI, Material, position...).
#include "core/version.h"
#include "lighting/shading_model.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace illum {
namespace {

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

test::ProcessResult validate(const std::filesystem::path& file, const std::string& flags = "") {
  return test::runCommand(ILLUM_GLSLANG_VALIDATOR " " + flags + " '" + file.string() + "'");
}

// What three.js r187 puts before a material's source (WebGLProgram.js), in brief: a
// RawShaderMaterial gets the version line and its defines; a ShaderMaterial also gets its
// built-in declarations, `#define attribute in`, the texture macros and, in the fragment stage,
// linearToOutputTexel() for the renderer's output colour space.
std::string threePrefix(bool raw, bool fragment) {
  std::string prefix = "#version 300 es\n#define SHADER_TYPE ShaderMaterial\n";
  if (raw) return prefix;
  if (fragment)
    return prefix +
           "#define varying in\n#define texture2D texture\n#define textureCube texture\n"
           "precision highp float;\nprecision highp int;\n"
           "uniform mat4 viewMatrix;\nuniform vec3 cameraPosition;\n"
           "uniform bool isOrthographic;\n"
           "vec4 sRGBTransferOETF(in vec4 value) {\n"
           "  return vec4(mix(pow(value.rgb, vec3(0.41666)) * 1.055 - vec3(0.055),\n"
           "                  value.rgb * 12.92, vec3(lessThanEqual(value.rgb, "
           "vec3(0.0031308)))),\n"
           "              value.a);\n}\n"
           "vec4 linearToOutputTexel(vec4 value) { return sRGBTransferOETF(value); }\n";
  return prefix +
         "#define attribute in\n#define varying out\n#define texture2D texture\n"
         "precision highp float;\n"
         "precision highp int;\nuniform mat4 modelMatrix;\nuniform mat4 modelViewMatrix;\n"
         "uniform mat4 projectionMatrix;\nuniform mat4 viewMatrix;\n"
         "uniform mat3 normalMatrix;\nuniform vec3 cameraPosition;\n"
         "uniform bool isOrthographic;\nattribute vec3 position;\n"
         "attribute vec3 normal;\nattribute vec2 uv;\n";
}

class ExportShaders : public ::testing::TestWithParam<std::string> {};

TEST_P(ExportShaders, EveryFileValidatesWithGlslang) {
  const std::string target = GetParam();
  test::ScratchDir scratch;
  for (const char* lights : {"1", "16"}) {
    const std::filesystem::path out = scratch / lights;
    const auto result = test::runIllum(
        {"export-shaders", "--target", target, "--lights", lights, "--out", out.string()});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(out)) {
      const std::filesystem::path path = entry.path();
      ++files;
      if (path.filename() == "illum_uniforms.h") {  // the block's C struct, for a C host
        // C and C++ hosts alike, 0 lights included (GLSL's block still holds one then).
        for (const char* language : {"c -std=c11", "c++ -std=c++17"})
          for (const std::string& count : {std::string(lights), std::string("0")}) {
            const auto check = test::runCommand(
                std::string(language[1] == ' ' ? "cc" : "c++") +
                " -fsyntax-only -Wall -Wextra -pedantic -Werror -DILLUM_LIGHT_COUNT=" + count +
                " -x " + language + " '" + path.string() + "'");
            EXPECT_EQ(check.exitCode, 0)
                << path << " as " << language << ", " << count << " lights:\n"
                << check.output;
          }
        continue;
      }
      if (path.extension() == ".spv") {
        const auto check =
            test::runCommand(ILLUM_SPIRV_VAL " --target-env vulkan1.0 '" + path.string() + "'");
        EXPECT_EQ(check.exitCode, 0) << path << ":\n" << check.output;
        continue;
      }
      if (target == "three") {
        for (bool raw : {true, false}) {  // RawShaderMaterial and ShaderMaterial
          const std::filesystem::path assembled =
              scratch / ((raw ? "raw-" : "shader-") + path.filename().string());
          writeText(assembled,
                    threePrefix(raw, path.extension() == ".frag") + test::fileBytes(path));
          const auto check = validate(assembled);
          EXPECT_EQ(check.exitCode, 0)
              << path << (raw ? " as RawShaderMaterial" : " as ShaderMaterial") << ":\n"
              << check.output;
        }
        continue;
      }
      if (target == "playcanvas") {  // what PlayCanvas writes first, its output included
        const std::filesystem::path assembled = scratch / ("pc-" + path.filename().string());
        writeText(assembled,
                  "#version 300 es\nprecision highp float;\nprecision highp int;\n" +
                      std::string(path.extension() == ".frag"
                                      ? "layout(location = 0) out highp vec4 pcFragColor0;\n"
                                      : "") +
                      test::fileBytes(path));
        const auto check = validate(assembled);
        EXPECT_EQ(check.exitCode, 0) << path << " after PlayCanvas's prefix:\n" << check.output;
        continue;
      }
      const auto check = validate(path, target == "vulkan" ? "-V -o /dev/null" : "");
      EXPECT_EQ(check.exitCode, 0) << path << " with " << lights << " lights:\n" << check.output;
    }
    EXPECT_EQ(files, target == "vulkan" ? 4 * kPrograms.size() + 1 : 2 * kPrograms.size());
  }
  const std::string text = test::fileBytes(scratch / "1" / "phong.frag");
  const std::string first = target == "es300"    ? "#version 300 es\n"
                            : target == "vulkan" ? "#version 450\n"
                            : target == "three" || target == "playcanvas"
                                ? "// illum's phong program"
                                : "#version 330 core\n";
  EXPECT_EQ(text.rfind(first, 0), 0u) << text.substr(0, 200);
  // The header: what it is, which illum, what to set, where to read.
  EXPECT_NE(text.find("illum's phong program (Phong), fragment stage."), std::string::npos);
  EXPECT_NE(text.find(std::string("Made by illum ") + illumVersion()), std::string::npos);
  EXPECT_NE(text.find("// Set: "), std::string::npos);
  EXPECT_NE(text.find("docs/shaders.md, \"The shaders in your app\""), std::string::npos);
  EXPECT_NE(text.find("highp float illumPhongLobe(highp vec3 N, highp vec3 L, highp vec3 V, "
                      "highp float n)"),
            std::string::npos);
  // Comments point only at what the reader has.
  EXPECT_EQ(text.find("src/"), std::string::npos);
  EXPECT_EQ(text.find("no #version, no uniforms, no in/out"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(EveryTarget, ExportShaders,
                         ::testing::Values("glsl330", "es300", "three", "vulkan", "playcanvas"));

// The library part, pasted as it is after host code that defines the names a host is likely
// to have (and illum's own used to be), compiles for every GLSL dialect; so does a three.js
// ShaderMaterial that pastes it into its own main.
TEST(ExportShaders, TheLibraryPastesBesideHostCode) {
  test::ScratchDir scratch;
  const auto result = test::runIllum({"export-shaders", "--part", "library", "--target", "three",
                                      "--lights", "2", "--out", scratch.path().string()});
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const std::string library = test::fileBytes(scratch / "illum_lighting.glsl");
  ASSERT_FALSE(library.empty());
  EXPECT_EQ(library.find("\n#version"), std::string::npos);
  EXPECT_EQ(library.find("\nuniform "), std::string::npos);
  const std::string host =
      "#define PI 3.14159\n#define LIGHT_COUNT 8\nstruct Material { vec3 albedo; };\n"
      "struct PointLight { vec3 where; };\nconst float MIN_HALFWAY_LENGTH2 = 0.5;\n"
      "float phongLobe(float x) { return x; }\nvec3 illuminate(vec3 c) { return c; }\n";
  const std::string use =
      "\nvoid main() {\n"
      "  IllumMaterial m = IllumMaterial(vec3(0.8), 0.1, 0.6, 0.3, 32.0, true);\n"
      "  IllumPointLight lights[ILLUM_LIGHT_ARRAY_SIZE];\n"
      "  for (int j = 0; j < ILLUM_LIGHT_COUNT; ++j) lights[j] = IllumPointLight(vec3(1.0), "
      "vec3(1.0));\n"
      "  vec3 p = vec3(0.0, 0.0, -2.0);\n"
      "  vec3 color = illumIlluminate(m, vec3(1.0), lights, vec3(0.0, 0.0, 1.0), "
      "illumViewDirection(p), p, ILLUM_LOBE_BLINN);\n"
      "  illumOut = vec4(illumLinearToSrgb(illuminate(color)), phongLobe(PI));\n}\n";
  const struct {
    const char* name;
    std::string before;
    const char* flags;
  } dialects[] = {
      {"glsl330.frag", "#version 330 core\n", ""},
      {"es300.frag", "#version 300 es\nprecision highp float;\n", ""},
      {"vulkan.frag", "#version 450\n", "-V -o /dev/null"},
      {"three.frag", threePrefix(false, true), ""},
  };
  for (const auto& dialect : dialects) {
    const std::filesystem::path file = scratch / dialect.name;
    const std::string out = std::string(dialect.name) == "vulkan.frag"
                                ? "layout(location = 0) out vec4 illumOut;\n"
                                : "out vec4 illumOut;\n";
    writeText(file, dialect.before + host + out + library + use);
    const auto check = validate(file, dialect.flags);
    EXPECT_EQ(check.exitCode, 0) << dialect.name << ":\n" << check.output;
  }
  // Without ILLUM_LIGHT_COUNT from the file's default, the library says what it needs.
  const std::filesystem::path bare = scratch / "bare.frag";
  writeText(bare, "#version 330 core\n" +
                      test::fileBytes(test::sourceDir() / "shaders/lighting.glsl") +
                      "\nvoid main() {}\n");
  const auto check = validate(bare);
  EXPECT_NE(check.exitCode, 0);
  EXPECT_NE(check.output.find("define ILLUM_LIGHT_COUNT"), std::string::npos) << check.output;
}

// The exported files of a target (GLSL only), with the three target's as three.js assembles a
// ShaderMaterial.
std::vector<std::pair<std::filesystem::path, std::string>> exportedFiles(
    const std::string& target, const std::filesystem::path& out, const std::string& part) {
  const auto result = test::runIllum({"export-shaders", "--target", target, "--part", part,
                                      "--lights", "2", "--out", out.string()});
  EXPECT_EQ(result.exitCode, 0) << result.output;
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  for (const auto& entry : std::filesystem::directory_iterator(out))
    if (entry.path().extension() != ".spv" && entry.path().extension() != ".h")
      files.push_back({entry.path(), test::fileBytes(entry.path())});
  std::sort(files.begin(), files.end());
  return files;
}

// Where an engine puts its defines: after the version line (and precision), before the source.
std::string withDefine(const std::string& target, const std::string& file, bool fragment,
                       const std::string& define) {
  if (target == "three") return threePrefix(false, fragment) + define + file;
  if (file.rfind("#version", 0) != 0)  // the library: pasted after the host's own lines
    return "#version 330 core\n" + define + file + "\nout vec4 o;\nvoid main() {}\n";
  const std::size_t line = file.find('\n') + 1;
  return file.substr(0, line) + define + file.substr(line);
}

// A light count beyond what the programs take is an #error naming the limit, not a program that
// compiles in silence and reads past what illum ever sets.
TEST(ExportShaders, ALightCountOutsideTheLimitIsAnError) {
  test::ScratchDir scratch;
  int tried = 0;
  for (const auto& [path, text] : exportedFiles("es300", scratch / "out", "programs")) {
    if (path.filename() != "phong.frag") continue;
    for (const char* count : {"17", "-1"}) {
      ++tried;
      const std::filesystem::path assembled = scratch / (std::string("count") + count + ".frag");
      writeText(assembled, withDefine("es300", text, true,
                                      std::string("#define ILLUM_LIGHT_COUNT ") + count + "\n"));
      const auto check = validate(assembled);
      EXPECT_NE(check.exitCode, 0) << count;
      EXPECT_NE(check.output.find("ILLUM_LIGHT_COUNT must be 0..16"), std::string::npos)
          << count << ":\n"
          << check.output;
    }
  }
  EXPECT_EQ(tried, 2);
}

class Defines : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

// Every #define of every exported file is guarded, its banner lists it, and each compiles when
// an engine sets it first (three.js's `defines`, Babylon's, a line before the file).
TEST_P(Defines, EveryDefineIsGuardedListedAndOverridable) {
  const auto& [target, part] = GetParam();
  test::ScratchDir scratch;
  const std::map<std::string, std::string> outside = {
      {"ILLUM_LIGHT_COUNT", "1"},
      {"ILLUM_LIGHT_ARRAY_SIZE", "8"},
      {"ILLUM_LOBE", "1"},
      {"ILLUM_UNIT_NORMAL", "0"},
      {"ILLUM_DOUBLE_SIDED", "1"},
      {"ILLUM_POSITION_LOCATION", "5"},
      {"ILLUM_NORMAL_LOCATION", "6"},
      {"ILLUM_COLOR_LOCATION", "7"},
      {"ILLUM_TEX_COORD_LOCATION", "8"},
      {"ILLUM_UNIFORM_SET", "2"},
      {"ILLUM_UNIFORM_BINDING", "3"},
      {"ILLUM_OUTPUT_SRGB", "1"},
      {"ILLUM_OUTPUT_FUNCTION", "vec4"},  // vec4(vec4(c, 1.0)) is an encoding too
      {"ILLUM_BLINN_FACTOR_EXACT", "1"},
      {"ILLUM_SPECULAR_TIMES_NOL", "1"},
      // The Vulkan and three.js targets have neither (their #error says so).
      {"ILLUM_SHAPED_LIGHTS", target == "vulkan" || target == "three" ? "0" : "1"},
      {"ILLUM_BASE_COLOR_INPUTS", target == "vulkan" || target == "three" ? "0" : "1"}};
  for (const auto& [path, text] : exportedFiles(target, scratch / "out", part)) {
    const bool fragment = path.extension() == ".frag";
    std::set<std::string> guarded;
    std::istringstream lines(text);
    std::vector<std::string> conditions;  // the #if lines around this one
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("#if", 0) == 0) conditions.push_back(line);
      if (line.rfind("#endif", 0) == 0 && !conditions.empty()) conditions.pop_back();
      if (line.rfind("#define ", 0) != 0) continue;
      std::istringstream words(line.substr(8));
      std::string name;
      words >> name;
      const bool isGuarded =
          std::any_of(conditions.begin(), conditions.end(), [&](const std::string& condition) {
            return condition == "#ifndef " + name ||
                   condition.find("!defined(" + name + ")") != std::string::npos;
          });
      EXPECT_TRUE(isGuarded) << path.filename() << ": '" << line << "' is not guarded";
      if (name.rfind("ILLUM_", 0) == 0) guarded.insert(name);
    }
    const std::size_t banner = text.find("// Defines, each overridable");
    ASSERT_NE(banner, std::string::npos) << path.filename();
    std::string listed = text.substr(banner, text.find(".\n", banner) - banner);
    listed = std::regex_replace(listed, std::regex("\n// "), " ");
    for (const std::string& name : guarded)
      EXPECT_NE(listed.find(name), std::string::npos)
          << path.filename() << ": the banner does not list " << name;
    for (const std::string& name : guarded) {
      const auto value = outside.find(name);
      ASSERT_NE(value, outside.end()) << path.filename() << ": no test value for " << name;
      // glslang takes the stage from the extension: the library is tried in a fragment shader.
      const std::filesystem::path assembled =
          scratch /
          (name + "-" + path.filename().string() + (path.extension() == ".glsl" ? ".frag" : ""));
      writeText(assembled,
                withDefine(target, text, fragment, "#define " + name + " " + value->second + "\n"));
      const auto check = validate(assembled, target == "vulkan" ? "-V -o /dev/null" : "");
      EXPECT_EQ(check.exitCode, 0) << path.filename() << " with " << name << " set first:\n"
                                   << check.output;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryTargetAndPart, Defines,
    ::testing::Values(std::pair{"glsl330", "programs"}, std::pair{"es300", "programs"},
                      std::pair{"three", "programs"}, std::pair{"vulkan", "programs"},
                      std::pair{"es300", "library"}),
    [](const auto& test) { return test.param.first + "_" + test.param.second; });

// Every text file export-shaders writes, for every target and part: GLSL, and the Vulkan
// target's C header of the uniform block.
struct ExportedText {
  std::string where;  // "es300 phong.frag"
  std::filesystem::path path;
  std::string text;
};
std::vector<ExportedText> everyExportedText(const std::filesystem::path& scratch) {
  std::vector<ExportedText> all;
  for (const char* target : {"glsl330", "es300", "three", "vulkan", "playcanvas"})
    for (const char* part : {"programs", "library"}) {
      const auto out = scratch / (std::string(target) + part);
      for (const auto& [path, text] : exportedFiles(target, out, part))
        all.push_back({std::string(target) + " " + path.filename().string(), path, text});
      if (std::filesystem::exists(out / "illum_uniforms.h"))
        all.push_back({std::string(target) + " illum_uniforms.h", out / "illum_uniforms.h",
                       test::fileBytes(out / "illum_uniforms.h")});
    }
  return all;
}

// Engines that split a GLSL 1.00-style source at ';' (Babylon.js's preprocessor does, even
// inside a comment) see every exported file whole: no comment holds one.
TEST(ExportShaders, NoCommentHoldsASemicolon) {
  test::ScratchDir scratch;
  for (const ExportedText& file : everyExportedText(scratch.path())) {
    if (file.path.extension() == ".h") continue;  // C, not GLSL
    std::istringstream lines(file.text);
    int number = 0;
    for (std::string line; std::getline(lines, line);) {
      ++number;
      const std::size_t comment = line.find("//");
      if (comment == std::string::npos) continue;
      EXPECT_EQ(line.find(';', comment), std::string::npos)
          << file.where << ":" << number << ": " << line;
    }
  }
}

// The usual way to embed GLSL in JavaScript is a template literal: a backtick ends it and `${`
// opens an expression, so neither is anywhere in an exported file, and each GLSL file says so.
TEST(ExportShaders, EveryFileEmbedsInATemplateLiteral) {
  test::ScratchDir scratch;
  const std::vector<ExportedText> all = everyExportedText(scratch.path());
  ASSERT_GT(all.size(), 40u);
  for (const ExportedText& file : all) {
    EXPECT_EQ(file.text.find('`'), std::string::npos) << file.where;
    EXPECT_EQ(file.text.find("${"), std::string::npos) << file.where;
    const bool glsl = file.path.extension() != ".h";
    EXPECT_TRUE(!glsl || file.text.find("no backtick and no dollar-brace") != std::string::npos)
        << file.where << " does not say it embeds as it is";
  }
}

// Inside a host's `precision mediump float` shader (common on mobile), where a lobe of n = 256
// would keep 0.88 of its peak one fp16 step below R.V = 1, every float operation of the
// library is highp: glslang's intermediate tree gives each node's precision.
TEST(ExportShaders, TheLibraryStaysHighpInsideAMediumpShader) {
  test::ScratchDir scratch;
  const auto files = exportedFiles("es300", scratch / "out", "library");
  ASSERT_EQ(files.size(), 1u);
  const std::string use =
      "uniform IllumPointLight hostLights[ILLUM_LIGHT_ARRAY_SIZE];\nout vec4 hostColor;\n"
      "void main() {\n  vec3 V = illumViewDirection(hostPosition);\n"
      "  vec3 c = illumIlluminate(hostMaterial, vec3(0.1), hostLights,\n"
      "                           illumShadingNormal(hostNormal, V), V, hostPosition, 1);\n"
      "  hostColor = illumEncodeOutput(c);\n}\n";
  // The struct must exist before the host's uniform of its type.
  std::string library = files[0].second;
  const std::filesystem::path shader = scratch / "mediump.frag";
  writeText(shader,
            "#version 300 es\nprecision mediump float;\nin vec3 hostNormal;\n"
            "in vec3 hostPosition;\n" +
                library + "\nuniform IllumMaterial hostMaterial;\n" + use);
  const auto tree = validate(shader, "-i");
  ASSERT_EQ(tree.exitCode, 0) << tree.output;
  // Each function definition of the library, from its line to the next definition.
  std::size_t functions = 0;
  std::string current;
  std::istringstream lines(tree.output);
  for (std::string line; std::getline(lines, line);) {
    if (const auto at = line.find("Function Definition: "); at != std::string::npos) {
      current = line.substr(at + 21, line.find('(', at) - at - 21);
      functions += current.rfind("illum", 0) == 0 ? 1 : 0;
      continue;
    }
    if (current.rfind("illum", 0) != 0) continue;
    // Integers (a loop counter, the lobe's number) are exact at mediump; floats are not.
    const bool lowFloat =
        (line.find("mediump") != std::string::npos || line.find("lowp") != std::string::npos) &&
        line.find("float") != std::string::npos;
    EXPECT_FALSE(lowFloat) << current << ": " << line;
  }
  EXPECT_GE(functions, 12u) << tree.output.substr(0, 2000);
}

// Each program file's header says what the file holds: every uniform it declares (or its
// block) is named under "Set:", every name there is declared (three's, which three sets, aside),
// and byte offsets are promised only where the block that has them is.
TEST(ExportShaders, EachHeaderNamesWhatItsFileDeclares) {
  test::ScratchDir scratch;
  for (const char* target : {"glsl330", "es300", "three", "vulkan", "playcanvas"})
    for (const auto& [path, text] : exportedFiles(target, scratch / target, "programs")) {
      const std::string name = std::string(target) + " " + path.filename().string();
      std::string set;
      std::istringstream lines(text);
      for (std::string line; std::getline(lines, line);)
        if (line.rfind("// Set: ", 0) == 0 || (!set.empty() && line.rfind("//      ", 0) == 0))
          set += line + "\n";
        else if (!set.empty())
          break;
      ASSERT_FALSE(set.empty()) << name;
      const std::string code = std::regex_replace(text, std::regex("//[^\n]*"), "");
      std::set<std::string> declared;
      const std::regex uniform(R"(uniform\s+\w+\s+(\w+))");
      const std::regex uniformBlock(R"(uniform\s+(\w+)\s*\{)");
      for (const std::regex* pattern : {&uniform, &uniformBlock})
        for (auto it = std::sregex_iterator(code.begin(), code.end(), *pattern);
             it != std::sregex_iterator(); ++it)
          declared.insert((*it)[1]);
      const bool block = declared.count("IllumUniforms") > 0;
      for (const std::string& uniformName : declared) {
        if (block && uniformName != "IllumUniforms") continue;  // the block's members
        if (std::string(target) == "three" && uniformName.rfind("illum", 0) != 0) continue;
        EXPECT_NE(set.find(uniformName), std::string::npos)
            << name << " declares " << uniformName << " but its header does not say to set it:\n"
            << set;
      }
      for (const char* mentioned : {"illumMaterial", "illumAmbientIntensity", "illumLights",
                                    "illumClipFromLocal", "IllumUniforms"})
        if (set.find(mentioned) != std::string::npos) {
          EXPECT_TRUE(declared.count(mentioned) > 0 ||
                      (block && std::regex_search(code, std::regex(std::string("\\b") + mentioned +
                                                                   "\\s*[;\\[]"))))
              << name << "'s header names " << mentioned << ", which the file does not declare";
        }
      EXPECT_EQ(set.find("byte offsets below") != std::string::npos,
                text.find("Byte offsets") != std::string::npos)
          << name << ": the header and the file disagree about byte offsets";
    }
}

TEST(ExportShaders, AnUnknownPartIsRefused) {
  const auto result = test::runIllum({"export-shaders", "--part", "everything"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.output.find("--part: unknown part 'everything'"), std::string::npos)
      << result.output;
}

}  // namespace
}  // namespace illum
