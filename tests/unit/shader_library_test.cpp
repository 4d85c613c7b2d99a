// SPDX-License-Identifier: MIT
#include "render/shader_library.h"
#include "render/shader_interface.h"

#include <gtest/gtest.h>

#include <sstream>

namespace illum {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ShaderLibrary, EmbedsEveryShaderFile) {
  std::vector<std::string> names;
  for (const ShaderFile& file : embeddedShaderFiles()) names.push_back(file.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"encoding.glsl", "flat.frag", "flat.vert", "lighting.glsl",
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
  EXPECT_TRUE(contains(gouraud->vertex, "#define ILLUM_LIGHT_COUNT 3  //"));
  EXPECT_TRUE(contains(gouraud->vertex, "#define ILLUM_LOBE 0  //"));
  EXPECT_TRUE(contains(gouraud->vertex, "illumColorFront = illumLit("));
  EXPECT_TRUE(contains(gouraud->vertex, "#define ILLUM_SHAPED_LIGHTS 0  //"));
  EXPECT_TRUE(contains(blinn->fragment, "#define ILLUM_LIGHT_COUNT 0  //"));
  const std::string prefix = blinn->fragment.substr(0, blinn->fragment.find("// SPDX"));
  EXPECT_FALSE(contains(prefix, "ILLUM_LIGHT_ARRAY_SIZE"))
      << "the library derives the array size; one define is the whole contract";
  EXPECT_TRUE(contains(blinn->fragment, "#define ILLUM_LOBE 1  //"));
  EXPECT_TRUE(contains(blinn->fragment, "#define ILLUM_DOUBLE_SIDED 1  //"));
  EXPECT_TRUE(contains(blinn->fragment, "#define ILLUM_UNIT_NORMAL 1  //"));
  EXPECT_TRUE(contains(blinn->fragment, "#define ILLUM_OUTPUT_SRGB 0  //"));
  EXPECT_TRUE(
      contains(blinn->fragment,
               "#if ILLUM_UNIT_NORMAL\n  vec3 N = illumShadingNormal(illumNormalView, V);"));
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
  EXPECT_TRUE(contains(source->fragment, "#line 1000001 1\n// SPDX"));
  EXPECT_TRUE(contains(source->fragment, "#line 2000001 2\n"));
  EXPECT_EQ(
      describeCompileLog("1:42(7): error: `foo' undeclared\n2:3(1): error: x", "per_pixel.frag"),
      "lighting.glsl:42(7): error: `foo' undeclared\nper_pixel.frag:3(1): error: x");
}

TEST(ShaderLibrary, MissingFileIsReported) {
  std::vector<ShaderFile> files = embeddedShaderFiles();
  files.erase(files.begin() + 3);  // lighting.glsl
  auto source = assembleProgram(files, {ShadingModel::Phong, 1, false}, GlslTarget::Glsl330, true);
  ASSERT_FALSE(source);
  EXPECT_EQ(source.error().subject, "lighting.glsl");
}

// The three.js sources use three's names for what three supplies, declared only for a
// RawShaderMaterial (ShaderMaterial defines `attribute` and declares them itself), and no
// #version line, which three writes.
TEST(ShaderLibrary, ThreeSourcesUseThreesNames) {
  auto three = assembleProgram(embeddedShaderFiles(), {ShadingModel::Gouraud, 2, false},
                               GlslTarget::Three, false);
  ASSERT_TRUE(three);
  EXPECT_EQ(three->vertex.find("\n#version"), std::string::npos);
  EXPECT_NE(three->vertex.rfind("#version", 0), 0u);
  EXPECT_TRUE(contains(three->vertex, "#ifndef attribute\nin vec3 position;"));
  EXPECT_TRUE(
      contains(three->vertex, "#define illumClipFromLocal (projectionMatrix * modelViewMatrix)"));
  EXPECT_FALSE(contains(three->vertex, "uniform mat4 illumClipFromLocal;"));
  EXPECT_FALSE(contains(three->vertex, "in vec3 illumPosition;"));
  EXPECT_TRUE(contains(three->vertex, "uniform IllumMaterial illumMaterial;"));
  EXPECT_TRUE(contains(three->fragment, "#ifndef ILLUM_OUTPUT_SRGB\n#define ILLUM_OUTPUT_SRGB 1"));
}

// Vulkan: one uniform block, and a location on every stage input and output.
TEST(ShaderLibrary, VulkanSourcesHaveExplicitLayout) {
  auto vulkan = assembleProgram(embeddedShaderFiles(), {ShadingModel::Phong, 4, false},
                                GlslTarget::Vulkan, false);
  ASSERT_TRUE(vulkan);
  for (const std::string* source : {&vulkan->vertex, &vulkan->fragment}) {
    EXPECT_EQ(source->rfind("#version 450\n", 0), 0u);
    EXPECT_TRUE(
        contains(*source,
                 "layout(std140, set = ILLUM_UNIFORM_SET, binding = ILLUM_UNIFORM_BINDING) uniform "
                 "IllumUniforms {"));
    EXPECT_FALSE(contains(*source, "\nuniform "));
  }
  EXPECT_TRUE(contains(vulkan->vertex, "layout(location = 1) out vec3 illumNormalView;"));
  EXPECT_TRUE(contains(vulkan->fragment, "layout(location = 1) in vec3 illumNormalView;"));
  EXPECT_TRUE(contains(vulkan->fragment, "layout(location = 0) out vec4 illumFragColor;"));
}

}  // namespace
}  // namespace illum

namespace illum {
namespace {

// The block layout's structs are the library's: the same members in the same order (their
// types are checked where it counts, by the Vulkan host that fills the block from them).
TEST(ShaderInterface, StructsMatchTheLibrary) {
  std::string library;
  for (const ShaderFile& file : embeddedShaderFiles())
    if (file.name == "lighting.glsl") library = file.text;
  const auto membersOf = [&](const std::string& structName) {
    std::vector<std::string> names;
    const std::size_t open = library.find("struct " + structName + " {");
    const std::size_t close = library.find("};", open);
    std::istringstream body(library.substr(open, close - open));
    std::string line;
    std::getline(body, line);
    while (std::getline(body, line)) {
      const std::size_t semicolon = line.find(';');
      if (semicolon == std::string::npos) continue;
      std::size_t start = line.rfind(' ', semicolon) + 1;
      names.push_back(line.substr(start, semicolon - start));
    }
    return names;
  };
  const auto inBlock = [](const std::string& prefix) {
    std::vector<std::string> names;
    for (const BlockMember& member : uniformBlockLayout().members)
      if (member.name.rfind(prefix, 0) == 0) names.push_back(member.name.substr(prefix.size()));
    return names;
  };
  EXPECT_EQ(inBlock("illumMaterial."), membersOf("IllumMaterial"));
  EXPECT_EQ(inBlock("illumLights[0]."), membersOf("IllumPointLight"));
  EXPECT_EQ(uniformBlockLayout().lightsOffset, 224u);
  EXPECT_EQ(uniformBlockLayout().lightStride, 32u);
}

// Each stage's outputs and the next stage's inputs come from one list, so they agree in name,
// type and (for Vulkan) location whatever the entry files say.
TEST(ShaderInterface, VaryingsMatchAcrossStages) {
  for (Evaluation evaluation : {Evaluation::PerVertex, Evaluation::PerPixel}) {
    const std::string vertex = interfaceDeclarations(evaluation, false, GlslTarget::Vulkan);
    const std::string fragment = interfaceDeclarations(evaluation, true, GlslTarget::Vulkan);
    for (const InterfaceVariable& variable : programInterface(evaluation)) {
      // The switched varyings are not in the Vulkan target (its #error refuses the switch).
      if (variable.kind != InterfaceVariable::Kind::Varying || !variable.condition.empty())
        continue;
      const std::size_t out = vertex.find(") out vec3 " + variable.name + ";");
      const std::size_t in = fragment.find(") in vec3 " + variable.name + ";");
      ASSERT_NE(out, std::string::npos) << variable.name;
      ASSERT_NE(in, std::string::npos) << variable.name;
      const auto locationBefore = [](const std::string& text, std::size_t at) {
        const std::size_t start = text.rfind("location = ", at) + 11;
        return text.substr(start, text.find(')', start) - start);
      };
      EXPECT_EQ(locationBefore(vertex, out), locationBefore(fragment, in)) << variable.name;
    }
  }
}

}  // namespace
}  // namespace illum
