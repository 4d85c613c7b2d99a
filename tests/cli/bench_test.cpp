// SPDX-License-Identifier: MIT
// `illum bench --quick` as CI runs it: the CSV is complete and its figures make sense. No
// timing is asserted: speed is what the bench reports, not what a test holds.
#include "generated_docs.h"
#include "lighting/shading_model.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace illum {
namespace {

using Row = std::map<std::string, std::string>;
using test::readCsv;

double number(const Row& row, const std::string& column) {
  return std::stod(row.at(column));
}

class Bench : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
#if defined(ILLUM_SANITIZED)
    GTEST_SKIP() << "timings mean nothing under AddressSanitizer; the release run checks them";
#endif
    scratch_ = new test::ScratchDir;
    result_ = new test::ProcessResult(
        test::runIllum({"bench", "--quick", "--out", scratch_->path().string()}, "timeout 280"));
  }
  static void TearDownTestSuite() {
    delete scratch_;
    delete result_;
  }
  void SetUp() override {
#if defined(ILLUM_SANITIZED)
    GTEST_SKIP() << "timings mean nothing under AddressSanitizer; the release run checks them";
#endif
    ASSERT_EQ(result_->exitCode, 0) << result_->output;
  }
  static test::ScratchDir* scratch_;
  static test::ProcessResult* result_;
};

constexpr std::size_t kCells = (kPrograms.size() + 1) * 4 * 4 * 1;

test::ScratchDir* Bench::scratch_ = nullptr;
test::ProcessResult* Bench::result_ = nullptr;

TEST_F(Bench, CsvHasEveryCellAndColumn) {
  const auto rows = readCsv(scratch_->path() / "bench.csv");
  // (the programs and the flat floor) x tessellations x light counts x sizes
  EXPECT_EQ(rows.size(), kCells);
  for (const Row& row : rows) {
    for (const char* column : {"program", "triangles", "lights", "width", "height", "ms_median",
                               "ratio_to_flat", "rmse", "max_error", "p99_error", "bad_pixel_share",
                               "highlight_kept", "renderer", "mesa_version", "cpu", "threads"})
      EXPECT_FALSE(row.at(column).empty()) << column;
    for (const char* column : {"ms_median", "ratio_to_flat", "rmse", "max_error", "p99_error"})
      EXPECT_TRUE(std::isfinite(number(row, column)) && number(row, column) >= 0.0) << column;
  }
  const std::string last = std::to_string(kCells) + "/" + std::to_string(kCells);
  EXPECT_NE(result_->output.find("bench: [" + last + "]"), std::string::npos)
      << "no progress shown";
}

TEST_F(Bench, GouraudErrorFallsAsTessellationRises) {
  std::map<std::pair<int, std::string>, std::vector<std::pair<int, double>>> series;
  for (const Row& row : readCsv(scratch_->path() / "bench.csv"))
    if (row.at("program") == "gouraud" || row.at("program") == "gouraud-blinn")
      series[{int(number(row, "lights")), row.at("program")}].push_back(
          {int(number(row, "triangles")), number(row, "rmse")});
  ASSERT_EQ(series.size(), 8u);
  for (auto& [key, points] : series) {
    std::sort(points.begin(), points.end());
    for (std::size_t i = 1; i < points.size(); ++i)
      EXPECT_LT(points[i].second, points[i - 1].second)
          << key.second << ", " << key.first << " lights: " << points[i].first << " triangles";
  }
}

TEST_F(Bench, PerPixelErrorNeverExceedsGouraudsAtEqualTessellation) {
  std::map<std::tuple<std::string, int, int>, double> rmse;
  for (const Row& row : readCsv(scratch_->path() / "bench.csv"))
    rmse[{row.at("program"), int(number(row, "triangles")), int(number(row, "lights"))}] =
        number(row, "rmse");
  std::size_t compared = 0;
  for (const auto& [key, value] : rmse) {
    const auto& [program, triangles, lights] = key;
    if (program == "phong") {
      EXPECT_LE(value, rmse.at({"gouraud", triangles, lights})) << triangles;
    }
    if (program == "blinn") {
      EXPECT_LE(value, rmse.at({"gouraud-blinn", triangles, lights})) << triangles;
    }
    compared += program == "phong" || program == "blinn";
  }
  EXPECT_EQ(compared, 32u);
}

TEST_F(Bench, TheSweptHighlightShowsWhatOnePositionHides) {
  // docs/stability.md (F13): swept across a cell, Gouraud's worst case at k = 64, n = 512
  // keeps almost nothing of the highlight where one position said 38%; per pixel keeps it all.
  std::size_t rows = 0;
  for (const Row& row : readCsv(scratch_->path() / "highlight.csv")) {
    const double mean = number(row, "kept_mean"), worst = number(row, "kept_worst");
    EXPECT_LE(worst, mean);
    EXPECT_GE(number(row, "lost_levels_worst"), 0.0);
    if (row.at("program") == "phong") {
      EXPECT_GT(worst, 0.99) << row.at("segments") << ", n " << row.at("shininess");
    } else if (number(row, "segments") == 64.0 && number(row, "shininess") == 128.0) {
      EXPECT_NEAR(mean, 0.52, 0.03);  // README.md: 52% on average, 12% at worst
      EXPECT_NEAR(worst, 0.12, 0.03);
    } else if (number(row, "segments") == 64.0 && number(row, "shininess") == 512.0) {
      EXPECT_NEAR(number(row, "highlight_kept"), 0.38, 0.03);
      EXPECT_LT(worst, 0.01);
      EXPECT_NEAR(mean, 0.18, 0.03);
    }
    ++rows;
  }
  EXPECT_EQ(rows, 40u);
}

// Every cell was timed against the floor: a positive, finite ratio and median. No ordering is
// asserted: how fast one program is against another is what the bench reports, not a test.
TEST_F(Bench, EveryCellIsTimedAgainstTheFloor) {
  std::map<std::string, int> cells;
  for (const Row& row : readCsv(scratch_->path() / "bench.csv")) {
    ++cells[row.at("program")];
    for (const char* column : {"ratio_to_flat", "ms_median", "ms_p10", "ms_p90"}) {
      const double value = number(row, column);
      EXPECT_TRUE(std::isfinite(value) && value > 0.0)
          << row.at("program") << " " << row.at("triangles") << " " << column << " = " << value;
    }
    EXPECT_LE(number(row, "ms_p10"), number(row, "ms_median"));
    EXPECT_LE(number(row, "ms_median"), number(row, "ms_p90"));
  }
  ASSERT_EQ(cells.size(), kPrograms.size() + 1);  // and the flat floor
  for (const auto& [program, count] : cells) EXPECT_EQ(count, cells.at("flat")) << program;
}

TEST_F(Bench, TheModelStudiesMatchStability) {
  // docs/stability.md: with m = 4 the Blinn lobe is off by 11% at 60 degrees, 27% at 90 and
  // 82% at 160; the specular albedo of (4) at 80 degrees for n = 32 is 1.08.
  for (const Row& row : readCsv(scratch_->path() / "blinn_rule.csv")) {
    if (number(row, "psi_degrees") == 60.0) {
      EXPECT_NEAR(number(row, "error_m4"), 0.11, 0.02);
    }
    if (number(row, "psi_degrees") == 90.0) {
      EXPECT_NEAR(number(row, "error_m4"), 0.27, 0.03);
    }
    if (number(row, "psi_degrees") == 160.0) {
      EXPECT_NEAR(number(row, "error_m4"), 0.82, 0.02);
    }
    if (number(row, "psi_degrees") == 0.0) {
      EXPECT_NEAR(number(row, "best_m"), 4.0, 0.1);
    }
  }
  const std::vector<Row> albedo = readCsv(scratch_->path() / "albedo.csv");
  ASSERT_EQ(albedo.size(), 45u);  // 0 to 88 degrees in steps of 2
  for (const Row& row : albedo) {
    const double degrees = number(row, "incidence_degrees");
    if (degrees == 0.0) {
      EXPECT_NEAR(number(row, "specular_n32"), 1.0, 0.01);
      // (10) rounds the factor up: 4.6% too much light at n = 32; (10e) is exact.
      EXPECT_NEAR(number(row, "blinn_n32"), 1.046, 0.005);
      EXPECT_NEAR(number(row, "blinn_exact_n32"), 1.0, 0.005);
      // Without f(n) a lobe reflects 2 pi / (n + 2) of Phong's.
      EXPECT_NEAR(number(row, "unnormalized_phong_n32"), 2.0 * 3.14159265 / 34.0, 0.002);
    }
    if (degrees == 60.0) {
      EXPECT_NEAR(number(row, "phong_nol_n32"), 0.5, 0.01);  // (4b): cos of the incidence
    }
    if (degrees == 80.0) {
      EXPECT_NEAR(number(row, "specular_n32"), 1.08, 0.02);
    }
    if (degrees == 88.0) {
      EXPECT_NEAR(number(row, "specular_n32"), 2.5, 0.1);
      EXPECT_NEAR(number(row, "blinn_exact_n32"), 1.12, 0.02);
    }
    // (4b) never gives back more than arrives.
    EXPECT_LE(number(row, "phong_nol_n32"), 1.0 + 1e-3) << degrees;
    EXPECT_LE(number(row, "blinn_exact_nol_n32"), 1.0 + 1e-3) << degrees;
    EXPECT_NEAR(number(row, "diffuse_kd1"), 3.14159, 1e-4);
  }
  EXPECT_EQ(readCsv(scratch_->path() / "highlight.csv").size(), 40u);
  EXPECT_EQ(readCsv(scratch_->path() / "targets.csv").size(), 11u);
}

TEST(MaxError, PicksOneProgramSaysWhyAndCachesTheLosses) {
  test::ScratchDir scratch;
  const std::string environment = "XDG_CACHE_HOME='" + (scratch / "cache").string() + "'";
  const std::vector<std::string> arguments = {
      "render", "--max-error", "0.02", "--size", "160x90", "--out", (scratch / "out").string()};
  const auto first = test::runIllum(arguments, environment);
  ASSERT_EQ(first.exitCode, 0) << first.output;
  EXPECT_NE(first.output.find("illum:   measured "), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("illum: --max-error 0.02: picked "), std::string::npos)
      << first.output;
  EXPECT_EQ(test::entryCount(scratch / "out"), 1u);  // one program, the one picked
  // The built-in scene's candidates: the four choosable programs at each tessellation, and
  // never the program that shows a mistake.
  for (const char* tessellation : {" x1:", " x2:", " x4:", " x8:"})
    for (const char* program : {"gouraud", "phong", "blinn", "gouraud-blinn"})
      EXPECT_NE(first.output.find("illum:   " + std::string(program) + tessellation),
                std::string::npos)
          << program << tessellation << "\n"
          << first.output;
  EXPECT_EQ(first.output.find("phong-unnormalized x"), std::string::npos) << first.output;
  const auto second = test::runIllum(arguments, environment);
  ASSERT_EQ(second.exitCode, 0) << second.output;
  EXPECT_NE(second.output.find("illum:   losses read from the cache (measured "), std::string::npos)
      << second.output;
  EXPECT_NE(second.output.find("illum:   cost model read from the cache (measured "),
            std::string::npos)
      << second.output;
  // The same scene, size and budget: the same pick, whatever the machine's load.
  const auto picked = [](const std::string& output) {
    return output.substr(output.find("picked "),
                         output.find(':', output.find("picked ")) - output.find("picked "));
  };
  EXPECT_EQ(picked(first.output), picked(second.output));
}

TEST(MaxError, PicksTheProgramItselfSoModelIsAConflict) {
  const auto result = test::runIllum({"render", "--max-error", "0.02", "--model", "gouraud"});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_EQ(result.output, "illum: error: --max-error: picks the program itself; drop --model\n");
}

TEST(MaxError, BadBoundsAreBadOptions) {
  for (const char* bound : {"0", "-0.1", "1.5", "much", ""}) {
    const auto result = test::runIllum({"render", "--max-error", bound});
    EXPECT_EQ(result.exitCode, 2) << bound << ": " << result.output;
    EXPECT_EQ(result.output.rfind("illum: error: --max-error: expected a fraction in (0, 1]", 0),
              0u)
        << result.output;
  }
}

TEST(SceneBench, ChartsEveryProgramOnTheUsersScene) {
  test::ScratchDir scratch;
  const auto result =
      test::runIllum({"bench", (test::sourceDir() / "assets/torus.gltf").string(), "--size",
                      "160x90", "--srgb", "--out", scratch.path().string()},
                     "XDG_CACHE_HOME='" + (scratch / "cache").string() + "'");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  const auto rows = readCsv(scratch / "torus.csv");
  ASSERT_EQ(rows.size(), kPrograms.size());
  std::ifstream chartFile(scratch / "torus-error-vs-cost.svg");
  const std::string chart((std::istreambuf_iterator<char>(chartFile)), {});
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& row = rows[i];
    EXPECT_EQ(row.at("program"), kPrograms[i].name);
    EXPECT_EQ(row.at("encoding"), "srgb");
    EXPECT_GT(number(row, "interior_pixels"), 1000);
    EXPECT_GT(number(row, "ms_median"), 0.0);
    EXPECT_GT(number(row, "predicted_ms"), 0.0);
    // Each point is labelled with its program and its triangle count.
    EXPECT_NE(chart.find(">" + row.at("program") + ", " +
                         std::to_string((std::stoul(row.at("triangles")) + 500) / 1000) +
                         "k tris</text>"),
              std::string::npos)
        << row.at("program");
  }
  // The reference of the torus's materials is Phong, per pixel: Phong is exact and Blinn not.
  EXPECT_LT(number(rows[1], "rmse_levels"), 0.01);
  EXPECT_GT(number(rows[2], "rmse_levels"), 0.5);
  EXPECT_NE(chart.find("RMSE, 8-bit sRGB levels"), std::string::npos);
  EXPECT_NE(chart.find("frame time, ms"), std::string::npos);
}

TEST(SceneBench, AMissingSceneOrTwoScenesAreBadInput) {
  test::ScratchDir scratch;
  const auto missing =
      test::runIllum({"bench", (scratch / "none.gltf").string(), "--out", scratch.path().string()});
  EXPECT_EQ(missing.exitCode, 2) << missing.output;
  EXPECT_NE(missing.output.find("none.gltf"), std::string::npos) << missing.output;
  EXPECT_EQ(test::entryCount(scratch.path()), 0u);
  const auto both = test::runIllum({"bench", "a.gltf", "--built-in"});
  EXPECT_EQ(both.exitCode, 2) << both.output;
  EXPECT_EQ(both.output,
            "illum: error: --built-in: charts the built-in scene; give it or a SCENE, not both\n");
}

}  // namespace
}  // namespace illum
