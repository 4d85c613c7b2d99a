// SPDX-License-Identifier: MIT
// The accuracy proof: every program, through the real renderer, against the CPU reference
// of the same algorithm, pixel by pixel.
//
// Tolerances: test::tolerances(), by renderer (a textured scene's mean: 0.1, below). On llvmpipe,
// interior pixels within 1 level per channel and a mean within 0.002 levels (observed: 1 and 8e-5;
// fp32 against float64 rounds a value at the .5 boundary the other way); other renderers within 2
// and 0.5. Silhouette and occlusion-edge pixels are excluded by reference::interiorPixels: a pixel
// counts only where it and its 8 neighbours see the same draw, since coverage at an edge depends on
// rasterization rules, not on the lighting.
#include "gl_support.h"
#include "test_scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace illum {
namespace {

class ExactFrames : public ::testing::TestWithParam<std::tuple<int, ShadingModel>> {};

TEST_P(ExactFrames, MatchTheCpuReference) {
  const auto [sceneIndex, model] = GetParam();
  const test::TestScene test = test::exactScenes()[std::size_t(sceneIndex)];
  const Image frame = test::renderRgba8(test.scene, test.camera, model, test.width, test.height);
  const auto expected = reference::render(test.scene, test.camera, model, test.width, test.height);
  const auto interior = reference::interiorPixels(expected);
  const test::Difference difference = test::compare(frame, expected, interior);

  // The comparison must cover the picture, not a corner of it.
  EXPECT_GT(difference.pixels, std::size_t(test.width * test.height) / 5);
  const test::Tolerances& tolerance = test::tolerances();
  EXPECT_LE(difference.maxLevels, tolerance.frameMaxLevels) << tolerance.profile << " profile";
  // A base colour texture's sRGB texels, decoded by the GL, land a level the other way on 5 to 8%
  // of the pixels on llvmpipe (mean 0.045 to 0.077; the scene without its texture matches
  // like the others, and NEAREST filtering changes nothing): there the mean may be 0.1.
  const bool textured = !test.scene.textures.empty();
  EXPECT_LE(difference.meanLevels,
            textured ? std::max(0.1, tolerance.frameMeanLevels) : tolerance.frameMeanLevels)
      << tolerance.profile << " profile";
  if (HasFailure()) {
    Image reference{test.width, test.height, {}};
    for (std::size_t i = 0; i < expected.color.size(); ++i)
      for (int c = 0; c < 4; ++c)
        reference.rgba.push_back(c == 3 ? 255 : reference::toByte(expected.color[i][c]));
    const std::string stem = test.name + "-" + std::string(nameOf(model));
    const auto folder = test::outputDir();
    (void)writePng(folder / (stem + "-actual.png"), frame, false);
    (void)writePng(folder / (stem + "-expected.png"), reference, false);
    (void)writePng(folder / (stem + "-difference.png"), test::differenceImage(frame, reference, 32),
                   false);
    ADD_FAILURE() << test.name << " / " << nameOf(model) << " on " << test::glDescription()
                  << ": max " << difference.maxLevels << " levels, mean " << difference.meanLevels
                  << " over " << difference.pixels << " pixels; frames written to " << folder;
  }
}

std::string caseName(const ::testing::TestParamInfo<ExactFrames::ParamType>& info) {
  std::string name = test::exactScenes()[std::size_t(std::get<0>(info.param))].name + "_" +
                     std::string(nameOf(std::get<1>(info.param)));
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryProgram, ExactFrames,
                         ::testing::Combine(::testing::Range(0, int(test::exactScenes().size())),
                                            ::testing::ValuesIn(kAllShadingModels)),
                         caseName);

TEST(ExactFrames, GouraudAndPhongReallyDiffer) {
  // Guards the comparison above against a renderer that ignores the program: on the coarse
  // sphere the two must differ by far more than the tolerance.
  const test::TestScene test = test::coarseSphere();
  const Image gouraud =
      test::renderRgba8(test.scene, test.camera, ShadingModel::Gouraud, test.width, test.height);
  const auto phong =
      reference::render(test.scene, test.camera, ShadingModel::Phong, test.width, test.height);
  EXPECT_GT(test::compare(gouraud, phong, reference::interiorPixels(phong)).maxLevels, 40);
}

}  // namespace
}  // namespace illum
