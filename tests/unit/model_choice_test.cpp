// SPDX-License-Identifier: MIT
#include "choice/model_choice.h"

#include <gtest/gtest.h>

namespace illum::choice {
namespace {

Candidate candidate(ShadingModel model, double tessellation, double cost, double rmseLevels,
                    double relative) {
  Candidate c;
  c.model = model;
  c.tessellation = tessellation;
  c.cost = cost;
  c.loss = {rmseLevels, 2.0 * rmseLevels, relative, 90000, std::nullopt};
  return c;
}

// cost (ms), RMSE (levels), unclamped error
const std::vector<Candidate> kCandidates = {
    candidate(ShadingModel::Gouraud, 1, 0.11, 18.0, 0.2),
    candidate(ShadingModel::Gouraud, 8, 0.28, 1.9, 0.015),
    candidate(ShadingModel::GouraudBlinn, 8, 0.28, 1.8, 0.008),
    candidate(ShadingModel::Phong, 1, 0.4, 1.0, 0.004),
    candidate(ShadingModel::Blinn, 1, 0.4, 1.0, 0.15),
};

TEST(ModelChoice, TheCostModelPricesLightsWhereEachProgramEvaluatesThem) {
  const CostModel model{1e-4, 1e-5, 1e-6, 1e-7, "", false};
  const Work work{2000, 1000, 50000, 3};
  EXPECT_DOUBLE_EQ(predictedMs(model, work, ShadingModel::Gouraud), 0.2 + 0.05 + 0.03);
  EXPECT_DOUBLE_EQ(predictedMs(model, work, ShadingModel::Phong), 0.2 + 0.05 + 0.015);
  EXPECT_DOUBLE_EQ(predictedMs(model, {2000, 1000, 50000, 0}, ShadingModel::Blinn), 0.25);
}

TEST(ModelChoice, PicksTheLeastWorkWithinBothBounds) {
  // 1%: Gouraud x8 keeps the RMSE (1.9 <= 2.55) but its unclamped error is 1.5%.
  const Choice choice = choose(kCandidates, 0.01);
  ASSERT_TRUE(choice.picked);
  EXPECT_EQ(choice.picked->model, ShadingModel::GouraudBlinn);
  EXPECT_EQ(choice.explanation,
            "picked gouraud-blinn x8: 0.28 ms, RMSE 1.80 levels, unclamped 0.80%; the cheaper "
            "gouraud x1: 0.11 ms, RMSE 18.00 levels, unclamped 20.00% misses it");
  // 2%: both per-vertex candidates at x8 qualify at equal cost; the smaller error wins.
  EXPECT_EQ(choose(kCandidates, 0.02).picked->model, ShadingModel::GouraudBlinn);
  // 30%: the coarse Gouraud.
  EXPECT_EQ(choose(kCandidates, 0.3).picked->tessellation, 1.0);
}

TEST(ModelChoice, ALobeSwapIsAnErrorLikeAnyOther) {
  // Blinn costs what Phong costs; it loses 15% against a Phong material and is never picked
  // below that.
  const std::vector<Candidate> perPixel = {kCandidates[3], kCandidates[4]};
  EXPECT_EQ(choose(perPixel, 0.1).picked->model, ShadingModel::Phong);
  EXPECT_EQ(choose({kCandidates[4]}, 0.1).picked, std::nullopt);
}

TEST(ModelChoice, NothingWithinTheBoundIsSaid) {
  const Choice choice = choose(kCandidates, 0.0001);
  EXPECT_FALSE(choice.picked);
  EXPECT_EQ(choice.explanation,
            "no program at any tessellation keeps RMSE within 0.0255 levels and the unclamped "
            "error within 0.01%");
}

}  // namespace
}  // namespace illum::choice
