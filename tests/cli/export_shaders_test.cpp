// SPDX-License-Identifier: MIT
// Every exported source is valid GLSL for its target, as glslangValidator (Khronos' reference
// front end) sees it: the programs of every target (three.js's as three.js assembles them,
// Vulkan's also as SPIR-V through spirv-val), and the library part pasted into a host's own
// shader beside host code that uses the names illum used to take (PI, Material, position...).
#include "lighting/shading_model.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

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
// built-in declarations and `#define attribute in`.
std::string threePrefix(bool raw, bool fragment) {
  std::string prefix = "#version 300 es\n#define SHADER_TYPE ShaderMaterial\n";
  if (raw) return prefix;
  if (fragment)
    return prefix +
           "#define varying in\nprecision highp float;\nprecision highp int;\n"
           "uniform mat4 viewMatrix;\nuniform vec3 cameraPosition;\n"
           "uniform bool isOrthographic;\n";
  return prefix +
         "#define attribute in\n#define varying out\nprecision highp float;\n"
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
      const auto check = validate(path, target == "vulkan" ? "-V -o /dev/null" : "");
      EXPECT_EQ(check.exitCode, 0) << path << " with " << lights << " lights:\n" << check.output;
    }
    EXPECT_EQ(files, (target == "vulkan" ? 4 : 2) * kPrograms.size());
  }
  const std::string text = test::fileBytes(scratch / "1" / "phong.frag");
  const std::string first = target == "es300"    ? "#version 300 es\n"
                            : target == "vulkan" ? "#version 450\n"
                            : target == "three"  ? "// illum's phong program"
                                                 : "#version 330 core\n";
  EXPECT_EQ(text.rfind(first, 0), 0u) << text.substr(0, 200);
  // The header: what it is, which illum, what to set, where to read.
  EXPECT_NE(text.find("illum's phong program (Phong), fragment stage."), std::string::npos);
  EXPECT_NE(text.find("Made by illum " ILLUM_VERSION), std::string::npos);
  EXPECT_NE(text.find("// Set: "), std::string::npos);
  EXPECT_NE(text.find("\"Use the shaders in your app\""), std::string::npos);
  EXPECT_NE(text.find("float illumPhongLobe(vec3 N, vec3 L, vec3 V, float n)"), std::string::npos);
  // Comments point only at what the reader has.
  EXPECT_EQ(text.find("src/"), std::string::npos);
  EXPECT_EQ(text.find("no #version, no uniforms, no in/out"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(EveryTarget, ExportShaders,
                         ::testing::Values("glsl330", "es300", "three", "vulkan"));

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

TEST(ExportShaders, AnUnknownPartIsRefused) {
  const auto result = test::runIllum({"export-shaders", "--part", "everything"});
  EXPECT_EQ(result.exitCode, 2);
  EXPECT_NE(result.output.find("--part: unknown part 'everything'"), std::string::npos)
      << result.output;
}

}  // namespace
}  // namespace illum
