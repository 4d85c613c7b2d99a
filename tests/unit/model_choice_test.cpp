// SPDX-License-Identifier: MIT
#include "choice/model_choice.h"

#include <gtest/gtest.h>

namespace illum::choice {
namespace {

// cost, RMSE (levels), highlight kept
const std::vector<Candidate> kCandidates = {
    {ShadingModel::Gouraud, 24, 0.9, 18.0, 0.57},
    {ShadingModel::Gouraud, 96, 1.0, 1.9, 0.985},
    {ShadingModel::GouraudBlinn, 96, 1.05, 1.8, 0.993},
    {ShadingModel::Phong, 24, 2.2, 1.0, 0.999},
    {ShadingModel::Phong, 96, 2.6, 0.1, 1.0},
};

TEST(ModelChoice, PicksTheCheapestWithinBothBounds) {
  // 1%: Gouraud at 96 keeps the RMSE (1.9 <= 2.55) but loses 1.5% of the highlight.
  const Choice choice = choose(kCandidates, 0.01, std::nullopt);
  ASSERT_TRUE(choice.picked);
  EXPECT_EQ(choice.picked->model, ShadingModel::GouraudBlinn);
  EXPECT_EQ(choice.picked->segments, 96);
  EXPECT_NE(choice.explanation.find("picked gouraud-blinn at 96 segments"), std::string::npos);
  EXPECT_NE(choice.explanation.find("the cheaper gouraud at 24 segments (0.90x) misses it"),
            std::string::npos)
      << choice.explanation;
  // 2%: now Gouraud at 96 is good enough and cheaper.
  EXPECT_EQ(choose(kCandidates, 0.02, std::nullopt).picked->model, ShadingModel::Gouraud);
}

TEST(ModelChoice, AFixedTessellationLimitsTheChoiceToPrograms) {
  const Choice choice = choose(kCandidates, 0.01, 24);
  ASSERT_TRUE(choice.picked);
  EXPECT_EQ(choice.picked->model, ShadingModel::Phong);
  EXPECT_EQ(choice.picked->segments, 24);
}

TEST(ModelChoice, NothingWithinTheBoundIsSaid) {
  const Choice choice = choose(kCandidates, 0.0001, std::nullopt);
  EXPECT_FALSE(choice.picked);
  EXPECT_EQ(choice.explanation,
            "no program at any tessellation keeps RMSE within 0.03 levels and highlight loss "
            "within 0.0%");
}

}  // namespace
}  // namespace illum::choice
