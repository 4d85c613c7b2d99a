// SPDX-License-Identifier: MIT
//
// The figures docs/accuracy.md quotes from the benchmarks' CSV files: generated from them, and
// the sentences around them checked against them, so neither can drift from the data. No speed
// is asserted: the tables show what was measured.
#include "generated_docs.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace illum {
namespace {

using Row = std::map<std::string, std::string>;

const std::filesystem::path kBench = test::sourceDir() / "docs/bench";

double number(const Row& row, const char* column) {
  return std::stod(row.at(column));
}

std::string fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

const std::vector<std::string> kPickCases = {"built-in, nothing cached", "built-in, all cached",
                                             "file, nothing cached", "file, cost model cached"};

std::vector<double> pickColumn(const std::string& pickCase, const char* column) {
  std::vector<double> values;
  for (const Row& row : test::readCsv(kBench / "pick.csv"))
    if (row.at("case") == pickCase) values.push_back(number(row, column));
  return values;
}

std::string pickTable() {
  const auto rows = test::readCsv(kBench / "pick.csv");
  if (rows.empty()) return "";
  std::string md =
      "| 1280x720, `--max-error 0.01` | whole run, median | slowest | the pick alone, median |\n"
      "|---|---|---|---|\n";
  for (const std::string& pickCase : kPickCases) {
    const std::vector<double> wall = pickColumn(pickCase, "wall_ms");
    if (wall.empty()) return "";
    md += "| " + pickCase + " | " + fixed(median(wall) / 1e3, 2) + " s | " +
          fixed(*std::max_element(wall.begin(), wall.end()) / 1e3, 2) + " s | " +
          fixed(median(pickColumn(pickCase, "pick_ms")) / 1e3, 2) + " s |\n";
  }
  return md + "\n`scripts/bench-pick`, " +
         std::to_string(pickColumn(kPickCases[0], "wall_ms").size()) +
         " runs of each; the file is `tests/data/three/spot.gltf`; " + rows[0].at("renderer") +
         ", 2 cores (`docs/bench/pick.csv`).\n";
}

// The bench row of a program at a size, triangle count and light count.
struct Cell {
  const char* file;
  const char* program;
  int width, triangles, lights;
};
std::optional<Row> rowOf(const Cell& cell) {
  for (const Row& row : test::readCsv(kBench / cell.file))
    if (row.at("program") == cell.program && std::stoi(row.at("width")) == cell.width &&
        std::stoi(row.at("triangles")) == cell.triangles &&
        std::stoi(row.at("lights")) == cell.lights && row.at("shininess") == "32")
      return row;
  return std::nullopt;
}

const Cell kGouraud10kSmall{"bench.csv", "gouraud", 640, 9800, 4};
const Cell kPhong1kSmall{"bench.csv", "phong", 640, 960, 4};
const Cell kGouraud99kHd{"full/bench.csv", "gouraud", 1920, 99224, 4};
const Cell kPhong1kHd{"full/bench.csv", "phong", 1920, 960, 4};
const Cell kPhong99kHd{"full/bench.csv", "phong", 1920, 99224, 4};
const Cell kGouraud1mHd{"full/bench.csv", "gouraud", 1920, 998000, 4};

std::string tradeTable() {
  std::string md =
      "| frame | program | triangles | ms, median | RMSE, levels | from "
      "|\n|---|---|---|---|---|---|\n";
  for (const Cell& cell :
       {kGouraud10kSmall, kPhong1kSmall, kGouraud99kHd, kPhong1kHd, kPhong99kHd, kGouraud1mHd}) {
    const auto row = rowOf(cell);
    if (!row) return "";
    md += "| " + row->at("width") + "x" + row->at("height") + ", 4 lights | " + cell.program +
          " | " + row->at("triangles") + " | " + fixed(number(*row, "ms_median"), 2) + " | " +
          fixed(number(*row, "rmse"), 3) + " | `docs/bench/" + cell.file + "` |\n";
  }
  return md;
}

std::string generated(const std::string& key) {
  if (key == "pick times") return pickTable();
  if (key == "cost against error") return tradeTable();
  return "";
}

TEST(DocsFigures, TheAccuracyGuidesTablesAreTheirCsvFiles) {
  const auto keys = test::checkGeneratedBlocks(test::sourceDir() / "docs/accuracy.md", generated);
  EXPECT_EQ(keys.count("pick times"), 1u);
  EXPECT_EQ(keys.count("cost against error"), 1u);
}

// What docs/accuracy.md says of the rows: each sentence as the numbers.
TEST(DocsFigures, TheTradeTheGuideDescribesIsInTheData) {
  const auto at = [](const Cell& cell, const char* column) {
    const auto row = rowOf(cell);
    EXPECT_TRUE(row) << cell.file << " " << cell.program << " " << cell.triangles;
    return row ? number(*row, column) : 0.0;
  };
  // "Gouraud at 10k triangles is cheaper than Phong at 1k, at twice its error."
  EXPECT_LT(at(kGouraud10kSmall, "ms_median"), at(kPhong1kSmall, "ms_median"));
  EXPECT_GT(at(kGouraud10kSmall, "rmse"), at(kPhong1kSmall, "rmse"));
  // "For about the same frame time, Gouraud at 99k has a quarter of Phong at 1k's error."
  EXPECT_NEAR(at(kGouraud99kHd, "ms_median") / at(kPhong1kHd, "ms_median"), 1.0, 0.25);
  EXPECT_LT(at(kGouraud99kHd, "rmse"), 0.25 * at(kPhong1kHd, "rmse"));
  // "To reach about 0.01 levels, Phong at 99k costs half of Gouraud at 1M, which is still
  // further off."
  EXPECT_LT(at(kPhong99kHd, "rmse"), 0.0125);
  EXPECT_LT(at(kPhong99kHd, "ms_median"), 0.5 * at(kGouraud1mHd, "ms_median"));
  EXPECT_GT(at(kGouraud1mHd, "rmse"), at(kPhong99kHd, "rmse"));
}

}  // namespace
}  // namespace illum
