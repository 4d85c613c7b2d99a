// SPDX-License-Identifier: MIT
//
// docs/testing.md's scores of generated mutants: the table is docs/bench/mutation.csv, the
// summary scripts/mutate --generated writes (BUILD/mutation.csv), so it cannot drift from the
// run it reports.
#include "generated_docs.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace illum {
namespace {

std::string mutationTable() {
  const auto rows = test::readCsv(test::sourceDir() / "docs/bench/mutation.csv");
  if (rows.empty()) return "";
  std::string md =
      "| folder | drawn | killed | timed out | survived | equivalent | did not build | score | "
      "minutes |\n|---|---|---|---|---|---|---|---|---|\n";
  int seconds = 0;
  for (const auto& row : rows) {
    const int killed = std::stoi(row.at("killed")) + std::stoi(row.at("timeout"));
    const int survived = std::stoi(row.at("survived"));
    const std::string score =
        killed + survived
            ? std::to_string(int(std::lround(100.0 * killed / (killed + survived)))) + "%"
            : "no score";
    seconds += std::stoi(row.at("seconds"));
    md += "| `" + row.at("folder") + "` | " + row.at("drawn") + " | " + std::to_string(killed) +
          " | " + row.at("timeout") + " | " + row.at("survived") + " | " + row.at("equivalent") +
          " | " + row.at("broken") + " | " + score + " | " +
          std::to_string(int(std::lround(std::stoi(row.at("seconds")) / 60.0))) + " |\n";
  }
  return md + "\nSeed " + rows[0].at("seed") + ", " + std::to_string(seconds / 60) +
         " minutes in all on this 2-core machine (`docs/bench/mutation.csv`).\n";
}

TEST(DocsFigures, TheGeneratedMutantsScoresAreTheirCsv) {
  const auto keys = test::checkGeneratedBlocks(
      test::sourceDir() / "docs/testing.md",
      [](const std::string& key) { return key == "generated mutants" ? mutationTable() : ""; });
  EXPECT_EQ(keys.count("generated mutants"), 1u);
}

}  // namespace
}  // namespace illum
