// SPDX-License-Identifier: MIT
// Faults: no EGL, no GL at all, outputs that cannot be written, signals in the middle of a
// long run, shaders that do not compile.
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <csignal>
#include <fstream>
#include <functional>
#include <iterator>

namespace illum {
namespace {

// Makes libglvnd's EGL find no driver at all.
const std::string kNoEgl = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/vendor.json";

TEST(Faults, NoUsableEglFallsBackToOsMesaWithOneLine) {
#ifndef ILLUM_HAVE_OSMESA
  GTEST_SKIP() << "built without OSMesa";
#endif
  test::ScratchDir out;
  const auto result = test::runIllum(
      {"render", "--model", "phong", "--size", "32x32", "--out", out.path().string()}, kNoEgl);
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_NE(
      result.output.find("illum: EGL surfaceless unavailable (no EGL_MESA_platform_surfaceless); "
                         "falling back to OSMesa\n"),
      std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("illum: OSMesa: "), std::string::npos) << result.output;
  EXPECT_TRUE(test::readPng(out / "phong-0000.png"));
}

TEST(Faults, NoBackendAtAllExitsWithThreeAndNamesWhatWasTried) {
  test::ScratchDir out;
  const auto result =
      test::runIllum({"render", "--backend", "egl", "--out", (out / "o").string()}, kNoEgl);
  EXPECT_EQ(result.exitCode, 3) << result.output;
  EXPECT_NE(
      result.output.find("illum: error: --backend: no OpenGL 3.3 context could be created (EGL "
                         "device: no EGL_EXT_platform_device; EGL surfaceless: no "
                         "EGL_MESA_platform_surfaceless)"),
      std::string::npos)
      << result.output;
  EXPECT_FALSE(std::filesystem::exists(out / "o"));
}

TEST(Faults, OutputFolderThatCannotBeCreated) {
  const auto result = test::runIllum({"render", "--size", "16x16", "--out", "/proc/illum-out"});
  EXPECT_EQ(result.exitCode, 3) << result.output;
  EXPECT_NE(
      result.output.find("\nillum: error: /proc/illum-out: cannot create the output folder ("),
      std::string::npos)
      << result.output;
}

TEST(Faults, FullDiskLeavesNoPartialFile) {
  // The frame's name points at /dev/full, which refuses every byte with ENOSPC.
  test::ScratchDir out;
  std::filesystem::create_symlink("/dev/full", out / "phong-0000.png");
  const auto result = test::runIllum(
      {"render", "--model", "phong", "--size", "64x64", "--out", out.path().string()});
  EXPECT_EQ(result.exitCode, 3) << result.output;
  EXPECT_NE(result.output.find("phong-0000.png: No space left on device"), std::string::npos)
      << result.output;
  EXPECT_EQ(test::entryCount(out.path()), 1u);  // only the link: no temporary left behind
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full"));
}

class Interrupt : public ::testing::TestWithParam<int> {};

TEST_P(Interrupt, StopsAtAFrameBoundaryWithOnlyWholeFrames) {
  const int signal = GetParam();
  test::ScratchDir out;
  // Interrupt once a few frames are out, so the stop lands mid-run.
  const int status = test::interruptIllumAfter(
      {"render", "--frames", "5000", "--size", "320x180", "--out", out.path().string()},
      "of 5000 frames", 1, signal);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping";
  EXPECT_EQ(WEXITSTATUS(status), 128 + signal);
  std::size_t frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out.path())) {
    EXPECT_EQ(entry.path().extension(), ".png") << entry.path() << " left behind";
    EXPECT_TRUE(test::readPng(entry.path())) << entry.path() << " is not a whole PNG";
    ++frames;
  }
  EXPECT_GE(frames, 5u);
  EXPECT_LT(frames, 5u * 5000u) << "not stopped: every frame of the five programs was written";
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupt, ::testing::Values(SIGINT, SIGTERM, SIGHUP),
                         [](const auto& testInfo) {
                           return std::string(testInfo.param == SIGINT    ? "SIGINT"
                                              : testInfo.param == SIGTERM ? "SIGTERM"
                                                                          : "SIGHUP");
                         });

// A copy of the shaders with per_pixel.frag broken at the first line holding `anchor`
// (edit(text, offset of the anchor)); renders Phong from it and expects exit 2 and an error
// naming per_pixel.frag at that line. Returns the output.
std::string renderWithABrokenFragmentShader(
    const std::string& anchor, const std::function<void(std::string&, std::size_t)>& edit) {
  test::ScratchDir scratch;
  std::filesystem::create_directories(scratch / "shaders");
  for (const auto& entry : std::filesystem::directory_iterator(test::sourceDir() / "shaders"))
    std::filesystem::copy_file(entry.path(), scratch / "shaders" / entry.path().filename());
  std::string text = test::fileBytes(scratch / "shaders" / "per_pixel.frag");
  const auto at = text.find(anchor);
  EXPECT_NE(at, std::string::npos) << anchor;
  if (at == std::string::npos) return {};
  const int line = int(std::count(text.begin(), text.begin() + long(at), '\n')) + 1;
  edit(text, at);
  std::ofstream(scratch / "shaders" / "per_pixel.frag") << text;
  const auto result =
      test::runIllum({"render", "--model", "phong", "--shader-dir", (scratch / "shaders").string(),
                      "--out", (scratch / "out").string()});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("illum: error: per_pixel.frag:" + std::to_string(line) + "("),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(std::filesystem::exists(scratch / "out")) << "a frame was written with a bad shader";
  return result.output;
}

TEST(Faults, ShaderThatDoesNotCompileExitsWithTwoAndItsLine) {
  // A vec4 from a vec3 function: a type error.
  renderWithABrokenFragmentShader(
      "vec3 N = illumShadingNormal(illumNormalView, V)",
      [](std::string& text, std::size_t at) { text.replace(at, 3, "vec4"); });
}

// Mesa reports an undeclared name at source string 0, whatever "#line" said: the file must
// still be named, with the line inside it.
TEST(Faults, AnUndeclaredNameNamesTheShaderFile) {
  const std::string output = renderWithABrokenFragmentShader(
      "void main() {",
      [](std::string& text, std::size_t at) { text.insert(at + 13, " undeclaredThing = 1.0;"); });
  EXPECT_EQ(output.find("<prefix>"), std::string::npos) << output;
}

}  // namespace
}  // namespace illum
