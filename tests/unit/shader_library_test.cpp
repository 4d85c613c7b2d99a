// SPDX-License-Identifier: MIT
#include "render/shader_library.h"

#include <gtest/gtest.h>

namespace illum {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ShaderLibrary, EmbedsEveryShaderFile) {
  std::vector<std::string> names;
  for (const ShaderFile& file : embeddedShaderFiles()) names.push_back(file.name);
  EXPECT_EQ(names, (std::vector<std::string>{"flat.frag", "flat.vert", "lighting.glsl",
                                             "per_pixel.frag", "per_pixel.vert", "per_vertex.frag",
                                             "per_vertex.vert", "present.frag", "present.vert"}));
}

TEST(ShaderLibrary, ProgramsDifferInWhereAndWhichLobe) {
  const auto& files = embeddedShaderFiles();
  auto gouraud =
      assembleProgram(files, {ShadingModel::Gouraud, 3, false}, GlslTarget::Glsl330, false);
  auto blinn = assembleProgram(files, {ShadingModel::Blinn, 0, true}, GlslTarget::Glsl330, false);
  ASSERT_TRUE(gouraud && blinn);
  EXPECT_EQ(gouraud->vertex.rfind("#version 330 core\n", 0), 0u);
  EXPECT_TRUE(contains(gouraud->vertex, "#define LIGHT_COUNT 3\n"));
  EXPECT_TRUE(contains(gouraud->vertex, "#define LOBE 0  // an ILLUM_LOBE_* value\n"));
  EXPECT_TRUE(contains(gouraud->vertex, "colorFront = illuminate("));
  EXPECT_TRUE(contains(blinn->fragment, "#define LIGHT_COUNT 0\n#define LIGHT_ARRAY_SIZE 1\n"));
  EXPECT_TRUE(contains(blinn->fragment, "#define LOBE 1  // an ILLUM_LOBE_* value\n"));
  EXPECT_TRUE(contains(blinn->fragment, "#define DOUBLE_SIDED true\n"));
  EXPECT_TRUE(contains(blinn->fragment, "#define UNIT_NORMAL true\n"));
  EXPECT_TRUE(contains(blinn->fragment, "vec3 N = UNIT_NORMAL ? shadingNormal(normalView, V)"));
  EXPECT_FALSE(contains(blinn->fragment, "#line"));
}

TEST(ShaderLibrary, EsSourcesAreHighp) {
  auto es = assembleProgram(embeddedShaderFiles(), {ShadingModel::Phong, 1, false},
                            GlslTarget::Es300, false);
  ASSERT_TRUE(es);
  for (const std::string* source : {&es->vertex, &es->fragment})
    EXPECT_EQ(source->rfind("#version 300 es\nprecision highp float;\n", 0), 0u);
}

TEST(ShaderLibrary, LineDirectivesMapBackToFiles) {
  auto source = assembleProgram(embeddedShaderFiles(), {ShadingModel::Phong, 1, false},
                                GlslTarget::Glsl330, true);
  ASSERT_TRUE(source);
  EXPECT_TRUE(contains(source->fragment, "#line 1 1\n// SPDX"));
  EXPECT_TRUE(contains(source->fragment, "#line 1 2\n"));
  EXPECT_EQ(
      describeCompileLog("1:42(7): error: `foo' undeclared\n2:3(1): error: x", "per_pixel.frag"),
      "lighting.glsl:42(7): error: `foo' undeclared\nper_pixel.frag:3(1): error: x");
}

TEST(ShaderLibrary, MissingFileIsReported) {
  std::vector<ShaderFile> files = embeddedShaderFiles();
  files.erase(files.begin() + 2);  // lighting.glsl
  auto source = assembleProgram(files, {ShadingModel::Phong, 1, false}, GlslTarget::Glsl330, true);
  ASSERT_FALSE(source);
  EXPECT_EQ(source.error().subject, "lighting.glsl");
}

}  // namespace
}  // namespace illum
