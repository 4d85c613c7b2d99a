// SPDX-License-Identifier: MIT
// LDR-FLIP against NVIDIA's reference tool (tests/data/flip/expected.csv), and its parts.
#include "image/flip.h"
#include "image/flip_filters.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

namespace illum {
namespace {

const std::filesystem::path kData = test::sourceDir() / "tests" / "data" / "flip";

struct Expected {
  std::string reference, test;
  double ppd, mean, weightedMedian, weightedFirstQuartile, weightedThirdQuartile, min, max;
};

std::vector<Expected> expectedRows() {
  std::ifstream csv(kData / "expected.csv");
  std::string line;
  std::getline(csv, line);  // the header
  std::vector<Expected> rows;
  while (std::getline(csv, line)) {
    std::istringstream fields(line);
    Expected row;
    std::string cell;
    std::getline(fields, row.reference, ',');
    std::getline(fields, row.test, ',');
    for (double* value : {&row.ppd, &row.mean, &row.weightedMedian, &row.weightedFirstQuartile,
                          &row.weightedThirdQuartile, &row.min, &row.max}) {
      std::getline(fields, cell, ',');
      *value = std::stod(cell);
    }
    rows.push_back(row);
  }
  return rows;
}

TEST(Flip, MatchesTheReferenceToolOnEveryPair) {
  const std::vector<Expected> rows = expectedRows();
  ASSERT_EQ(rows.size(), 12u);
  for (const Expected& row : rows) {
    SCOPED_TRACE(row.reference + " vs " + row.test + " at " + std::to_string(row.ppd) + " ppd");
    auto reference = readPng(kData / row.reference);
    auto test = readPng(kData / row.test);
    ASSERT_TRUE(reference && test);
    const FlipResult result = computeFlip(*reference, *test, row.ppd);
    // Tolerances at 2 to 3 times what this implementation shows against the tool over the 12
    // pairs (mean 1.1e-6, quartiles 3.6e-5, max 1.4e-5): a filter constant 9% off moves the
    // mean by 4.6e-5 and fails here.
    EXPECT_NEAR(result.mean, row.mean, 3e-6);
    EXPECT_NEAR(result.weightedMedian, row.weightedMedian, 5e-5);
    EXPECT_NEAR(result.weightedFirstQuartile, row.weightedFirstQuartile, 5e-5);
    EXPECT_NEAR(result.weightedThirdQuartile, row.weightedThirdQuartile, 8e-5);
    EXPECT_NEAR(result.max, row.max, 3e-5);
    for (float error : result.errorMap) ASSERT_TRUE(error >= 0.0f && error <= 1.0f) << error;
  }
}

TEST(Flip, SeesNoDifferenceBetweenEqualImagesAndSomeInAnyOther) {
  Image gray{16, 16, std::vector<std::uint8_t>(16 * 16 * 4, 128)};
  EXPECT_EQ(computeFlip(gray, gray, 67.0).mean, 0.0);
  Image brighter = gray;
  brighter.rgba[4 * (8 * 16 + 8)] = 255;  // one red pixel
  const FlipResult result = computeFlip(gray, brighter, 67.0);
  EXPECT_GT(result.mean, 0.0);
  EXPECT_GT(result.max, result.errorMap[0]);
  EXPECT_EQ(result.max, result.errorMap[8 * 16 + 8]);  // worst where the change is
}

TEST(Flip, WeightedPercentileIsTheToolsDefinition) {
  // Sorted 1, 2, 3, 4 sum to 10: the running sum passes 5 at 3 (1+2+3 = 6), 2.5 at 2 (3),
  // 7.5 at 4 (10).
  std::vector<float> values = {4, 1, 3, 2, 0, 0};
  EXPECT_EQ(weightedPercentile(values, 0.5), 3.0);
  EXPECT_EQ(weightedPercentile(values, 0.25), 2.0);
  EXPECT_EQ(weightedPercentile(values, 0.75), 4.0);
  std::vector<float> zeros = {0, 0};
  EXPECT_EQ(weightedPercentile(zeros, 0.5), 0.0);
  // Large enough for the partitioning path: 1..1000 sum to 500500, and the running sum first
  // passes half of it at 707 (707 * 708 / 2 = 250278 > 250250).
  std::vector<float> many(1000);
  std::iota(many.begin(), many.end(), 1.0f);
  std::reverse(many.begin(), many.end());
  EXPECT_EQ(weightedPercentile(many, 0.5), 707.0);
}

TEST(Flip, KernelsAreNormalizedAsThePaperSays) {
  const flip::FlipKernels kernels = flip::makeFlipKernels(67.0f);
  const auto sum = [](const flip::Kernel& kernel) {
    return std::accumulate(kernel.weights.begin(), kernel.weights.end(), 0.0);
  };
  for (const flip::Kernel* kernel :
       {&kernels.achromatic, &kernels.redGreen, &kernels.blueYellowWide, &kernels.blueYellowNarrow,
        &kernels.gaussian})
    EXPECT_NEAR(sum(*kernel), 1.0, 1e-6);
  EXPECT_NEAR(kernels.blueYellowWideShare + kernels.blueYellowNarrowShare, 1.0, 1e-6);
  for (const flip::Kernel* kernel : {&kernels.firstDerivative, &kernels.secondDerivative}) {
    double positive = 0.0;
    for (float weight : kernel->weights) positive += std::max(0.0f, weight);
    EXPECT_NEAR(positive, 1.0, 1e-6);
    EXPECT_NEAR(sum(*kernel), 0.0, 1e-6);
  }
  // Three standard deviations of the widest CSF Gaussian at 67 ppd, and of sigma = 0.041 deg.
  EXPECT_EQ(kernels.blueYellowWide.radius, 10);
  EXPECT_EQ(kernels.gaussian.radius, 9);
}

}  // namespace
}  // namespace illum
