// SPDX-License-Identifier: MIT
// `illum render` end to end: file names, orbits, determinism, and the two backends agreeing.
#include "lighting/shading_model.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace illum {
namespace {

TEST(Render, WritesOneFramePerModelAndFrame) {
  test::ScratchDir scratch;
  const auto result = test::runIllum(
      {"render", "--size", "64x48", "--frames", "3", "--out", scratch.path().string()});
  ASSERT_EQ(result.exitCode, 0) << result.output;
  for (const ProgramInfo& program : kPrograms)
    for (const char* frame : {"0000", "0001", "0002"}) {
      const std::string model(program.name);
      const auto image = test::readPng(scratch / (model + "-" + frame + ".png"));
      ASSERT_TRUE(image) << model << " " << frame;
      EXPECT_EQ(image->width, 64);
      EXPECT_EQ(image->height, 48);
    }
  // and nothing else (no temporaries)
  EXPECT_EQ(test::entryCount(scratch.path()), 3 * kPrograms.size());
  // The orbit moves the camera: frames differ.
  EXPECT_NE(test::fileBytes(scratch / "phong-0000.png"),
            test::fileBytes(scratch / "phong-0001.png"));
  EXPECT_NE(result.output.find("illum: EGL"), std::string::npos) << "renderer not logged";
}

TEST(Render, IsDeterministicAcrossRunsAndThreadCounts) {
  test::ScratchDir a, b, c;
  const std::vector<std::string> common = {"render", "--size", "160x90", "--frames", "2"};
  auto arguments = [&](const test::ScratchDir& dir) {
    auto all = common;
    all.insert(all.end(), {"--out", dir.path().string()});
    return all;
  };
  ASSERT_EQ(test::runIllum(arguments(a)).exitCode, 0);
  ASSERT_EQ(test::runIllum(arguments(b)).exitCode, 0);
  ASSERT_EQ(test::runIllum(arguments(c), "LP_NUM_THREADS=1").exitCode, 0);
  std::size_t compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(a.path())) {
    const auto name = entry.path().filename().string();
    EXPECT_EQ(test::fileBytes(entry.path()), test::fileBytes(b / name))
        << name << " differs between runs";
    EXPECT_EQ(test::fileBytes(entry.path()), test::fileBytes(c / name))
        << name << " differs with one thread";
    ++compared;
  }
  EXPECT_EQ(compared, 2 * kPrograms.size());  // two frames of every program
}

TEST(Render, EglAndOsMesaProduceTheSameFrame) {
#ifndef ILLUM_HAVE_OSMESA
  GTEST_SKIP() << "built without OSMesa";
#endif
  test::ScratchDir egl, osmesa;
  for (auto [backend, dir] : {std::pair{"egl", &egl}, {"osmesa", &osmesa}}) {
    const auto result = test::runIllum(
        {"render", "--size", "160x90", "--backend", backend, "--out", dir->path().string()});
    ASSERT_EQ(result.exitCode, 0) << result.output;
  }
  for (const ProgramInfo& program : kPrograms) {
    const std::string name = std::string(program.name) + "-0000.png";
    const auto a = test::readPng(egl / name), b = test::readPng(osmesa / name);
    ASSERT_TRUE(a && b) << name;
    int maxLevels = 0;
    for (std::size_t i = 0; i < a->rgba.size(); ++i)
      maxLevels = std::max(maxLevels, std::abs(int(a->rgba[i]) - int(b->rgba[i])));
    EXPECT_LE(maxLevels, 1) << name;
  }
}

TEST(Render, SrgbEncodesTheFrame) {
  test::ScratchDir linear, srgb;
  ASSERT_EQ(test::runIllum(
                {"render", "--model", "phong", "--size", "64x48", "--out", linear.path().string()})
                .exitCode,
            0);
  ASSERT_EQ(test::runIllum({"render", "--model", "phong", "--size", "64x48", "--srgb", "--out",
                            srgb.path().string()})
                .exitCode,
            0);
  const auto a = test::readPng(linear / "phong-0000.png"),
             b = test::readPng(srgb / "phong-0000.png");
  ASSERT_TRUE(a && b);
  // sRGB lifts the dark background (about 0.09 linear, 20/255) to about 84/255.
  EXPECT_LT(a->rgba[0], 30);
  EXPECT_GT(b->rgba[0], 70);
}

TEST(Render, BackendLoggedAndSceneWarningsShown) {
  test::ScratchDir scratch;
  std::ofstream(scratch / "s.gltf")
      << R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}]})";
  const auto result = test::runIllum({"render", (scratch / "s.gltf").string(), "--model", "phong",
                                      "--size", "16x16", "--out", (scratch / "out").string()});
  ASSERT_EQ(result.exitCode, 0) << result.output;
  EXPECT_NE(result.output.find("warning: " + (scratch / "s.gltf").string() +
                               ": the scene has no triangles to draw"),
            std::string::npos)
      << result.output;
}

}  // namespace
}  // namespace illum
