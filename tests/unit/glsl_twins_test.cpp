// SPDX-License-Identifier: MIT
// The GLSL library and its C++ twin, held to each other without GL: every constant of the
// embedded lighting.glsl equals its C++ value, and every function exists on both sides with
// the same parameters in the same order (the GLSL's illum prefix dropped: illumPhongLobe is
// lighting::phongLobe). The negative tests feed the checker altered copies
// of the GLSL and assert it reports exactly the alteration.
#include "glsl_signatures.h"
#include "lighting/lighting.h"
#include "render/shader_library.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace illum {
namespace {

std::string embeddedLibrary() {
  for (const ShaderFile& file : embeddedShaderFiles())
    if (file.name == "lighting.glsl") return file.text;
  return {};
}

std::string cppHeader() {
  std::ifstream in(test::sourceDir() / "src/lighting/lighting.h");
  return {std::istreambuf_iterator<char>(in), {}};
}

// Each GLSL constant's C++ twin, by the GLSL's name.
const std::map<std::string, double> kCppConstants = {
    {"ILLUM_PI", lighting::kPi},
    {"ILLUM_MIN_DIRECTION_LENGTH2", lighting::kMinDirectionLength2},
    {"ILLUM_MIN_HALFWAY_LENGTH2", lighting::kMinHalfwayLength2},
    {"ILLUM_LOBE_PHONG", double(lighting::Lobe::Phong)},
    {"ILLUM_LOBE_BLINN", double(lighting::Lobe::Blinn)},
    {"ILLUM_LIGHT_POINT", double(lighting::LightType::Point)},
    {"ILLUM_LIGHT_SPOT", double(lighting::LightType::Spot)},
    {"ILLUM_LIGHT_DIRECTIONAL", double(lighting::LightType::Directional)},
    {"ILLUM_MIN_FALLOFF_DISTANCE2", lighting::kMinFalloffDistance2}};

std::string replacedOnce(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(GlslTwins, EveryConstantAndFunctionHasItsCppTwin) {
  const std::string glsl = embeddedLibrary();
  ASSERT_FALSE(glsl.empty());
  const std::string header = cppHeader();
  ASSERT_FALSE(header.empty());
  // The reader sees the whole library: a parser that found nothing would agree with anything.
  EXPECT_EQ(test::readSignatures(glsl, 0).size(), 17u);
  EXPECT_EQ(test::readSignatures(header, 1).size(), 17u);
  EXPECT_EQ(test::readGlslConstants(glsl).size(), kCppConstants.size());
  EXPECT_EQ(test::twinDifferences(glsl, header, kCppConstants), std::vector<std::string>{});
}

TEST(GlslTwins, ReadsParametersWithTheirQualifiersAndArrays) {
  const auto signatures = test::readSignatures(embeddedLibrary(), 0);
  const auto find = [&](const std::string& name) {
    for (const auto& s : signatures)
      if (s.name == name) return s;
    return test::Signature{};
  };
  const test::Signature lobe = find("illumSpecularLobe");
  ASSERT_EQ(lobe.parameters.size(), 6u);
  EXPECT_EQ(lobe.parameters[0].type + " " + lobe.parameters[0].name, "int lobe");
  EXPECT_EQ(lobe.parameters[5].type + " " + lobe.parameters[5].name, "out float factor");
  const test::Signature sum = find("illumIlluminate");
  ASSERT_EQ(sum.parameters.size(), 7u);
  EXPECT_EQ(sum.parameters[2].type + " " + sum.parameters[2].name, "IllumPointLight[] lights");
}

TEST(GlslTwins, AChangedConstantIsReportedByName) {
  const std::string glsl =
      replacedOnce(embeddedLibrary(), "const highp float ILLUM_MIN_HALFWAY_LENGTH2 = 1e-6;",
                   "const highp float ILLUM_MIN_HALFWAY_LENGTH2 = 1e-5;");
  EXPECT_EQ(test::twinDifferences(glsl, cppHeader(), kCppConstants),
            std::vector<std::string>{
                "constant ILLUM_MIN_HALFWAY_LENGTH2: 1e-5 in GLSL, 9.9999999999999995e-07 in C++"});
}

TEST(GlslTwins, SwappedParametersAreReportedWithTheirPosition) {
  const std::string glsl =
      replacedOnce(embeddedLibrary(), "illumPhongLobe(highp vec3 N, highp vec3 L, highp vec3 V,",
                   "illumPhongLobe(highp vec3 N, highp vec3 V, highp vec3 L,");
  EXPECT_EQ(test::twinDifferences(glsl, cppHeader(), kCppConstants),
            (std::vector<std::string>{"illumPhongLobe: parameter 2 is V in GLSL, L in C++",
                                      "illumPhongLobe: parameter 3 is L in GLSL, V in C++"}));
}

TEST(GlslTwins, AChangedTypeAMissingTwinAndANewLobeAreReported) {
  std::string glsl =
      replacedOnce(embeddedLibrary(), "illumPowGuarded(highp float x, highp float n)",
                   "illumPowGuarded(highp float x, int n)");
  glsl = replacedOnce(glsl, "vec3 illumSafeNormalize(", "vec3 illumSafeNormalise(");
  glsl = replacedOnce(glsl, "const int ILLUM_LOBE_BLINN = 1;",
                      "const int ILLUM_LOBE_BLINN = 1;\nconst int ILLUM_LOBE_WARD = 2;");
  EXPECT_EQ(
      test::twinDifferences(glsl, cppHeader(), kCppConstants),
      (std::vector<std::string>{"constant ILLUM_LOBE_WARD: no C++ twin",
                                "illumPowGuarded: parameter 2 is int n in GLSL, double n in C++",
                                "illumSafeNormalise: no C++ twin",
                                "safeNormalize: in C++, not in the GLSL (as illumSafeNormalize)"}));
}

// Every global the library declares carries the prefix, so that it pastes beside host code.
TEST(GlslTwins, EveryGlobalOfTheLibraryIsPrefixed) {
  const std::string glsl = embeddedLibrary();
  for (const auto& signature : test::readSignatures(glsl, 0))
    EXPECT_EQ(signature.name.rfind("illum", 0), 0u) << signature.name;
  for (const auto& [name, literal] : test::readGlslConstants(glsl))
    EXPECT_EQ(name.rfind("ILLUM_", 0), 0u) << name;
  for (const char* structName : {"struct IllumMaterial {", "struct IllumPointLight {"})
    EXPECT_NE(glsl.find(structName), std::string::npos) << structName;
  EXPECT_EQ(test::cppNameOf("illumPhongLobe"), "phongLobe");
  EXPECT_EQ(test::cppNameOf("illuminate"), "illuminate");  // no prefix: no twin found
}

}  // namespace
}  // namespace illum
