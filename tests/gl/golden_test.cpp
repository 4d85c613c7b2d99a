// SPDX-License-Identifier: MIT
// Golden frames of the default scene, one per program. Thresholds are data, in
// tests/golden/thresholds.txt. scripts/update-goldens rewrites the frames on purpose.
#include "gl_support.h"
#include "test_scenes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>

namespace illum {

bool gUpdateGoldens = false;  // set by --update-goldens, see gl_main.cpp

namespace {

struct Thresholds {
  int maxLevels = -1;
  double meanLevels = -1.0;
};

Thresholds readThresholds() {
  Thresholds thresholds;
  std::ifstream file(test::sourceDir() / "tests/golden/thresholds.txt");
  for (std::string key; file >> key;) {
    if (key == "max_levels")
      file >> thresholds.maxLevels;
    else if (key == "mean_levels")
      file >> thresholds.meanLevels;
    else
      std::getline(file, key);  // a comment
  }
  return thresholds;
}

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
  if (test::glDescription().find("llvmpipe") == std::string::npos)
    GTEST_SKIP() << "the goldens are llvmpipe's; this is " << test::glDescription();
  const Thresholds thresholds = readThresholds();
  ASSERT_GE(thresholds.maxLevels, 0) << "tests/golden/thresholds.txt lacks max_levels";
  ASSERT_GE(thresholds.meanLevels, 0.0) << "tests/golden/thresholds.txt lacks mean_levels";
  const auto golden = test::readPng(path);
  ASSERT_TRUE(golden) << path << " is missing or unreadable; scripts/update-goldens makes it";
  ASSERT_EQ(golden->width, frame.width);
  ASSERT_EQ(golden->height, frame.height);

  int maxLevels = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < frame.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const int difference = std::abs(int(frame.rgba[i]) - int(golden->rgba[i]));
    maxLevels = std::max(maxLevels, difference);
    sum += difference;
  }
  const double meanLevels = sum / (3.0 * frame.width * frame.height);
  if (maxLevels > thresholds.maxLevels || meanLevels > thresholds.meanLevels) {
    const std::string stem = "golden-" + std::string(nameOf(model));
    const auto folder = test::outputDir();
    (void)writePng(folder / (stem + "-actual.png"), frame, false);
    (void)writePng(folder / (stem + "-difference.png"), test::differenceImage(frame, *golden, 32),
                   false);
    ADD_FAILURE() << nameOf(model) << " differs from " << path << " on " << test::glDescription()
                  << ": max " << maxLevels << " levels (limit " << thresholds.maxLevels
                  << "), mean " << meanLevels << " (limit " << thresholds.meanLevels
                  << "); actual and difference frames in " << folder;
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
