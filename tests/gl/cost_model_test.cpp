// SPDX-License-Identifier: MIT
//
// The cost model on the machine at hand: every coefficient positive, a cached model kept beside
// a busy CPU (so the pick does not change), one that does not describe the machine replaced.
#include "choice/cost_model.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace illum {
namespace {

namespace fs = std::filesystem;

// Every core kept busy while it lives, as another job on the machine would.
class CpuLoad {
 public:
  CpuLoad() {
    for (unsigned i = 0; i < std::max(1u, std::thread::hardware_concurrency()); ++i)
      spinners_.emplace_back([this] {
        volatile unsigned long spins = 0;
        while (!stop_.load(std::memory_order_relaxed)) spins = spins + 1;
      });
  }
  ~CpuLoad() {
    stop_ = true;
    for (std::thread& spinner : spinners_) spinner.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> spinners_;
};

std::vector<std::string> rows(const fs::path& file) {
  std::vector<std::string> lines;
  std::istringstream in(test::fileBytes(file));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(CostModel, EveryCoefficientIsPositiveWithItsSpread) {
  test::ScratchDir cache;
  auto model = choice::measureCostModel(cache / "choice.csv");
  ASSERT_TRUE(model) << model.error().line();
  EXPECT_FALSE(model->fromCache);
  EXPECT_GT(model->perTriangle, 0.0);
  EXPECT_GT(model->perPixel, 0.0);
  EXPECT_GT(model->perVertexLight, 0.0);
  EXPECT_GT(model->perPixelLight, 0.0);
  EXPECT_GT(model->floorMs, 0.0);
  EXPECT_GT(model->spread, 0.0);
  EXPECT_LE(model->spread, 1.0);
  EXPECT_GE(choice::tieFraction(*model), 0.05);
  EXPECT_LE(choice::tieFraction(*model), 0.1);
  EXPECT_EQ(rows(cache / "cost-model.csv").size(), 1u);
}

TEST(CostModel, ACachedModelIsKeptBesideABusyCpu) {
#if defined(ILLUM_SANITIZED)
  GTEST_SKIP() << "timings mean nothing under AddressSanitizer; the release run checks them";
#endif
  test::ScratchDir cache;
  auto quiet = choice::measureCostModel(cache / "choice.csv");
  ASSERT_TRUE(quiet) << quiet.error().line();
  const CpuLoad load;
  auto busy = choice::measureCostModel(cache / "choice.csv");
  ASSERT_TRUE(busy) << busy.error().line();
  EXPECT_TRUE(busy->fromCache) << busy->note;
  EXPECT_EQ(busy->note, "");
  // The same model, so the same predictions and the same pick.
  const choice::Work work{10000, 5000, 60000, 4};
  for (ShadingModel program : {ShadingModel::Gouraud, ShadingModel::Phong})
    EXPECT_NEAR(choice::predictedMs(*busy, work, program),
                choice::predictedMs(*quiet, work, program),
                1e-6 * choice::predictedMs(*quiet, work, program));
}

// The cached row (key, date, per-triangle, per-vertex-light, per-pixel, per-pixel-light, floor,
// spread) with one field times `factor`.
std::string scaledRow(const std::string& row, std::size_t field, double factor) {
  std::vector<std::string> fields;
  std::istringstream cells(row);
  for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
  EXPECT_EQ(fields.size(), 8u) << row;
  char scaled[32];
  std::snprintf(scaled, sizeof scaled, "%.9g", std::stod(fields.at(field)) * factor);
  fields.at(field) = scaled;
  std::string text;
  for (const std::string& cell : fields) text += (text.empty() ? "" : ",") + cell;
  return text;
}

TEST(CostModel, AModelThatDoesNotDescribeTheMachineIsMeasuredAgain) {
  test::ScratchDir cache;
  ASSERT_TRUE(choice::measureCostModel(cache / "choice.csv"));
  const std::vector<std::string> before = rows(cache / "cost-model.csv");
  ASSERT_EQ(before.size(), 1u);
  // The same key and date, a per-vertex light priced a thousand times too high: its check (16
  // lights at each vertex against one) is then predicted far slower than the machine draws it.
  const std::string wrong = scaledRow(before[0], 3, 1000.0);
  std::ofstream(cache / "cost-model.csv") << wrong << "\n";

  auto model = choice::measureCostModel(cache / "choice.csv");
  ASSERT_TRUE(model) << model.error().line();
  EXPECT_FALSE(model->fromCache);
  EXPECT_NE(model->note.find("the cached model put a check frame (gouraud, 16 lights against 1)"),
            std::string::npos)
      << model->note;
  const std::vector<std::string> after = rows(cache / "cost-model.csv");
  ASSERT_EQ(after.size(), 1u) << "the wrong row is still there beside the new one";
  EXPECT_NE(after[0], wrong);
}

// The per-pixel light's coefficient has a check frame of its own (Phong, 16 lights): priced a
// hundred times too high or too low, the model is measured again.
TEST(CostModel, APerPixelLightPricedWronglyIsMeasuredAgain) {
  test::ScratchDir cache;
  ASSERT_TRUE(choice::measureCostModel(cache / "choice.csv"));
  const std::string row = rows(cache / "cost-model.csv").at(0);
  for (double factor : {100.0, 0.01}) {
    std::ofstream(cache / "cost-model.csv") << scaledRow(row, 5, factor) << "\n";
    auto model = choice::measureCostModel(cache / "choice.csv");
    ASSERT_TRUE(model) << model.error().line();
    EXPECT_FALSE(model->fromCache) << "per-pixel light x" << factor;
    EXPECT_NE(model->note.find("(phong, 16 lights against 1)"), std::string::npos) << model->note;
  }
}

}  // namespace
}  // namespace illum
