// SPDX-License-Identifier: MIT
//
// Numbers a file may hold that the GPU cannot: the loader changes them with a note, so the frame
// is what the CPU reference draws, never geometry lost in silence.
#include "cli_support.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>

namespace illum {
namespace {

namespace fs = std::filesystem;
using test::contains;

class GpuLimits : public ::testing::Test {
 protected:
  // tests/data/three/point.gltf with `from` replaced by `to` (after `after`, when given).
  fs::path scene(const std::string& name, const std::string& from, const std::string& to,
                 const std::string& after = "") {
    std::string text = test::fileBytes(test::sourceDir() / "tests/data/three/point.gltf");
    const std::size_t at = text.find(from, after.empty() ? 0 : text.find(after));
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const fs::path file = scratch_ / (name + ".gltf");
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  test::ProcessResult render(const fs::path& file) {
    return test::runIllum(
        {"render", file.string(), "--size", "160x90", "--out", (scratch_ / file.stem()).string()});
  }
  std::optional<Image> frame(const fs::path& file) {
    return test::readPng(scratch_ / file.stem() / "phong-0000.png");
  }
  test::ScratchDir scratch_;
};

// The share of pixels that are the background colour.
double backgroundShare(const Image& image) {
  std::size_t background = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4)
    background += image.rgba[i] == image.rgba[0] && image.rgba[i + 1] == image.rgba[1] &&
                  image.rgba[i + 2] == image.rgba[2];
  return double(background) / double(image.rgba.size() / 4);
}

TEST_F(GpuLimits, AZnearTooSmallForTheDepthBufferIsRaisedWithANote) {
  const fs::path usual = scene("usual", R"("znear": 0.1)", R"("znear": 0.1)");
  ASSERT_EQ(render(usual).exitCode, 0);
  const auto expected = frame(usual);
  ASSERT_TRUE(expected);
  for (const char* znear : {"1e-8", "1e-7"}) {
    const fs::path file =
        scene(std::string("near") + znear, R"("znear": 0.1)", std::string(R"("znear": )") + znear);
    const auto result = render(file);
    EXPECT_EQ(result.exitCode, 0) << result.output;
    EXPECT_TRUE(contains(result.output,
                         "is too small for a 24-bit depth buffer at the scene's "
                         "distance"))
        << result.output;
    const auto got = frame(file);
    ASSERT_TRUE(got);
    // The floor and the ball are all there: what the usual znear shows.
    EXPECT_NEAR(backgroundShare(*got), backgroundShare(*expected), 0.01) << znear;
  }
}

// n below FLT_MIN is raised to it: the lobe's limit as n falls to 0 (1 where R.V > 0, 0
// elsewhere), which the CPU reference draws for the tiny n too, not the 0 the GPU would read.
TEST_F(GpuLimits, AShininessBelowTheSmallestFloatIsTheSmallestFloat) {
  const std::string specular = R"("k_specular": 0)";
  const auto withShininess = [&](const std::string& name, const std::string& n) {
    return scene(name, specular, R"("k_specular": 0.5, "shininess": )" + n, "ball");
  };
  const fs::path tiny = withShininess("tiny", "1e-40"),
                 smallest = withShininess("least", "1.2e-38"), zero = withShininess("zero", "0");
  const auto result = render(tiny);
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "shininess 1e-40 is below the smallest normal float"))
      << result.output;
  ASSERT_EQ(render(smallest).exitCode, 0);
  ASSERT_EQ(render(zero).exitCode, 0);
  const auto a = frame(tiny), b = frame(smallest), c = frame(zero);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->rgba, b->rgba) << "n = 1e-40 is drawn as something other than n = 1.2e-38";
  EXPECT_NE(a->rgba, c->rgba) << "n = 1e-40 is drawn as n = 0, another lobe";
}

}  // namespace
}  // namespace illum
