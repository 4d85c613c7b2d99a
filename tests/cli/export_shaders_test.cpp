// SPDX-License-Identifier: MIT
// Every exported source is valid GLSL for its target, as glslangValidator (Khronos' reference
// front end) sees it.
#include "lighting/shading_model.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace illum {
namespace {

class ExportShaders : public ::testing::TestWithParam<std::string> {};

TEST_P(ExportShaders, EveryFileValidatesWithGlslang) {
  const std::string target = GetParam();
  test::ScratchDir scratch;
  for (const char* lights : {"1", "16"}) {
    const auto result = test::runIllum({"export-shaders", "--target", target, "--lights", lights,
                                        "--out", scratch.path().string()});
    ASSERT_EQ(result.exitCode, 0) << result.output;
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(scratch.path())) {
      const auto check =
          test::runCommand(ILLUM_GLSLANG_VALIDATOR " '" + entry.path().string() + "'");
      EXPECT_EQ(check.exitCode, 0) << entry.path() << " with " << lights << " lights:\n"
                                   << check.output;
      ++files;
    }
    EXPECT_EQ(files, 2 * kPrograms.size());
  }
  std::ifstream phong(scratch / "phong.frag");
  const std::string text{std::istreambuf_iterator<char>(phong), {}};
  EXPECT_EQ(
      text.rfind(
          target == "es300" ? "#version 300 es\nprecision highp float;" : "#version 330 core\n", 0),
      0u);
  EXPECT_NE(text.find("float phongLobe(vec3 N, vec3 L, vec3 V, float n)"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(BothTargets, ExportShaders, ::testing::Values("glsl330", "es300"));

}  // namespace
}  // namespace illum
