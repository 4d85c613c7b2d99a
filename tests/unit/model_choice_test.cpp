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
  CostModel model;
  model.perTriangle = 1e-4, model.perVertexLight = 1e-5, model.perPixel = 1e-6;
  model.perPixelLight = 1e-7;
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

TEST(ModelChoice, CostsWithinTheTieGoToTheSmallerError) {
  // The dense plane of the issue: Gouraud predicted 1% cheaper than Phong, both within 2%.
  const std::vector<Candidate> close = {candidate(ShadingModel::Gouraud, 1, 7.63, 3.0, 0.015),
                                        candidate(ShadingModel::Phong, 1, 7.70, 0.2, 0.002)};
  const Choice tie = choose(close, 0.02, 0.05);
  ASSERT_TRUE(tie.picked);
  EXPECT_EQ(tie.picked->model, ShadingModel::Phong);
  EXPECT_NE(tie.explanation.find("ties with gouraud: 7.63 ms"), std::string::npos)
      << tie.explanation;
  // Beyond the tie the cheaper one wins, whatever its error.
  EXPECT_EQ(choose(close, 0.02, 0.005).picked->model, ShadingModel::Gouraud);
  // Either order of the list gives the same pick.
  EXPECT_EQ(choose({close[1], close[0]}, 0.02, 0.05).picked->model, ShadingModel::Phong);
  // A candidate over the bound never wins a tie, however small its error elsewhere.
  const std::vector<Candidate> over = {candidate(ShadingModel::Gouraud, 1, 7.63, 3.0, 0.015),
                                       candidate(ShadingModel::Phong, 1, 7.70, 9.0, 0.001)};
  EXPECT_EQ(choose(over, 0.02, 0.05).picked->model, ShadingModel::Gouraud);
}

TEST(ModelChoice, TheTieIsTheModelsSpreadFromFiveToTenPercent) {
  CostModel model;
  EXPECT_DOUBLE_EQ(tieFraction(model), 0.05);
  model.spread = 0.07;
  EXPECT_DOUBLE_EQ(tieFraction(model), 0.07);
  // A model measured among other jobs: its ties stay at 10%, or every candidate would tie.
  model.spread = 1.0;
  EXPECT_DOUBLE_EQ(tieFraction(model), 0.1);
}

CostRatios ratios(double fineUnlit, double fineGouraud, double gouraudLights, double coarsePhong,
                  double phongLights) {
  CostRatios r;
  r.coarse = {288, 156, 30000, 1};
  r.fine = {32768, 16512, 31000, 1};
  r.floorMs = 0.8;
  r.fineUnlit = {fineUnlit, 0.02};
  r.fineGouraud = {fineGouraud, 0.02};
  r.fineGouraudLights = {gouraudLights, 0.02};
  r.coarsePhong = {coarsePhong, 0.02};
  r.coarsePhongLights = {phongLights, 0.03};
  return r;
}

TEST(ModelChoice, EachCoefficientFollowsItsOwnRatio) {
  const CostModel model = costModelFrom(ratios(2.3, 2.4, 1.55, 1.35, 4.0));
  // 1.3 floor frames over 32480 more triangles, at 0.8 ms a floor frame.
  EXPECT_NEAR(model.perTriangle, 1.3 / 32480.0 * 0.8, 1e-12);
  EXPECT_NEAR(model.perPixel, (1.0 - 288.0 * 1.3 / 32480.0) / 30000.0 * 0.8, 1e-12);
  EXPECT_NEAR(model.perVertexLight, 2.4 * 0.55 / (15.0 * 16512.0) * 0.8, 1e-12);
  EXPECT_NEAR(model.perPixelLight, 1.35 * 3.0 / (15.0 * 30000.0) * 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(model.spread, 0.03);
  EXPECT_DOUBLE_EQ(model.floorMs, 0.8);
}

TEST(ModelChoice, NoCoefficientIsEverZeroOrNegative) {
  // Differences the measurement cannot resolve, or noise below them: each coefficient is the
  // resolution, positive, never the difference.
  for (const CostRatios& r : {ratios(1.0, 1.0, 1.0, 1.0, 1.0), ratios(0.9, 0.8, 0.7, 0.9, 0.5),
                              ratios(60000.0, 1.0, 1.0, 1.0, 1.0)}) {
    const CostModel model = costModelFrom(r);
    EXPECT_GT(model.perTriangle, 0.0);
    EXPECT_GT(model.perPixel, 0.0);
    EXPECT_GT(model.perVertexLight, 0.0);
    EXPECT_GT(model.perPixelLight, 0.0);
  }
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
