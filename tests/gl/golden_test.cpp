// SPDX-License-Identifier: MIT
// Golden frames of the default scene, one per program. Thresholds are data, in
// tests/golden/thresholds.txt. scripts/update-goldens rewrites the frames on purpose, through
// `illum render --check tests/golden --update`.
#include "gl_support.h"
#include "image/compare.h"
#include "test_scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>

namespace illum {

bool gUpdateGoldens = false;  // set by --update-goldens, see gl_main.cpp

namespace {

class Golden : public ::testing::TestWithParam<ShadingModel> {};

TEST_P(Golden, DefaultSceneMatchesItsGolden) {
  const ShadingModel model = GetParam();
  const test::TestScene test = test::defaultFrame();
  const Image frame = test::renderRgba8(test.scene, test.camera, model, test.width, test.height);
  const auto path = test::sourceDir() / "tests/golden" / (std::string(nameOf(model)) + ".png");
  if (gUpdateGoldens) {
    ASSERT_TRUE(writePng(path, frame, false));
    std::printf("updated %s\n", path.c_str());
    return;
  }
  if (std::string(test::tolerances().profile) != "llvmpipe")
    GTEST_SKIP() << "the goldens are Mesa 22.3 llvmpipe's; this is " << test::glDescription();
  const CompareThresholds limits = test::goldenThresholds();
  ASSERT_TRUE(limits.max && limits.mean) << "tests/golden/thresholds.txt lacks a threshold";
  const auto golden = test::readPng(path);
  ASSERT_TRUE(golden) << path << " is missing or unreadable; scripts/update-goldens makes it";
  ASSERT_EQ(golden->width, frame.width);
  ASSERT_EQ(golden->height, frame.height);

  // The figures of `illum compare` and `illum render --check` (tests/cli/batch_test.cpp runs
  // the same goldens through the command line).
  const ImageComparison comparison = compareImages(*golden, frame, 67.0);
  const std::vector<ThresholdFailure> failures = checkThresholds(comparison.figures, limits);
  if (!failures.empty()) {
    const std::string stem = "golden-" + std::string(nameOf(model));
    const auto folder = test::outputDir();
    (void)writePng(folder / (stem + "-actual.png"), frame, false);
    (void)writeDiffImages(folder, stem + ".png", comparison, {*golden, frame, "golden", "new"});
    std::string over;
    for (const ThresholdFailure& failure : failures) over += " " + failure.describe() + ";";
    ADD_FAILURE() << nameOf(model) << " differs from " << path << " on " << test::glDescription()
                  << ":" << over << " actual frame and diff images in " << folder;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryProgram, Golden, ::testing::ValuesIn(kAllShadingModels),
                         [](const auto& testInfo) {
                           std::string name(nameOf(testInfo.param));
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace illum
