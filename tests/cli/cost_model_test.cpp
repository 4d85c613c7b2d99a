// SPDX-License-Identifier: MIT
//
// The --max-error cache as a user meets it: an edited scene is measured again, never answered
// from its old losses, and `illum bench SCENE` prints the costs the pick used.
#include "cli_support.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace illum {
namespace {

namespace fs = std::filesystem;
using test::contains;

class CostCache : public ::testing::Test {
 protected:
  test::ProcessResult pick(const fs::path& scene, const char* size = "64x48") {
    return test::runIllum({"render", scene.string(), "--max-error", "0.02", "--size", size, "--out",
                           (scratch_ / "out").string()},
                          "XDG_CACHE_HOME='" + (scratch_ / "cache").string() + "'");
  }
  fs::path copied(const char* name) {
    const fs::path to = scratch_ / name;
    fs::copy_file(test::sourceDir() / "tests/data/three" / name, to);
    return to;
  }
  // Replaces the one occurrence of `from` in the file.
  static void edit(const fs::path& file, const std::string& from, const std::string& to) {
    std::string text = test::fileBytes(file);
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    ASSERT_EQ(text.find(from, at + 1), std::string::npos) << from << " is there twice";
    std::ofstream(file, std::ios::binary) << text.replace(at, from.size(), to);
  }
  test::ScratchDir scratch_;
};

TEST_F(CostCache, EachEditOfALightIsMeasuredAgainNeverReadFromTheCache) {
  const fs::path scene = copied("spot.gltf");
  ASSERT_TRUE(contains(pick(scene).output, "illum:   measured "));
  ASSERT_TRUE(contains(pick(scene).output, "losses read from the cache")) << "nothing to miss";
  const std::vector<std::pair<std::string, std::string>> edits = {
      {R"("lights": "gltf")", R"("lights": "lecture")"},
      {R"("innerConeAngle": 0.42)", R"("innerConeAngle": 0.3)"},
      {R"("outerConeAngle": 0.5)", R"("outerConeAngle": 0.6)"},
      {R"("type": "spot")", R"("type": "point")"},
  };
  for (const auto& [from, to] : edits) {
    edit(scene, from, to);
    const auto result = pick(scene);
    EXPECT_EQ(result.exitCode, 0) << result.output;
    EXPECT_TRUE(contains(result.output, "illum:   measured ")) << to << "\n" << result.output;
    EXPECT_FALSE(contains(result.output, "losses read from the cache")) << to;
  }
}

TEST_F(CostCache, ALightsRangeIsMeasuredAgain) {
  const fs::path scene = copied("point-range.gltf");
  ASSERT_TRUE(contains(pick(scene).output, "illum:   measured "));
  edit(scene, R"("range": 3.5)", R"("range": 2.5)");
  const auto result = pick(scene);
  EXPECT_TRUE(contains(result.output, "illum:   measured ")) << result.output;
}

// program -> predicted ms, from render's candidate lines ("illum:   phong: 1.23 ms, ...").
std::map<std::string, std::string> predictedByRender(const std::string& output) {
  std::map<std::string, std::string> costs;
  const std::regex line(R"(illum:   ([a-z-]+): ([0-9.]+) ms, RMSE)");
  for (std::sregex_iterator it(output.begin(), output.end(), line), end; it != end; ++it)
    costs[(*it)[1]] = (*it)[2];
  return costs;
}

TEST_F(CostCache, TheBenchPredictsWhatThePickUsed) {
  const fs::path scene = copied("point.gltf");
  const auto render = pick(scene, "160x90");
  ASSERT_EQ(render.exitCode, 0) << render.output;
  const auto bench = test::runIllum(
      {"bench", scene.string(), "--size", "160x90", "--out", (scratch_ / "bench").string()},
      "XDG_CACHE_HOME='" + (scratch_ / "cache").string() + "'");
  ASSERT_EQ(bench.exitCode, 0) << bench.output;
  const std::map<std::string, std::string> rendered = predictedByRender(render.output);
  ASSERT_EQ(rendered.size(), 4u) << render.output;
  std::istringstream csv(test::fileBytes(scratch_ / "bench" / "point.csv"));
  std::string row;
  std::getline(csv, row);
  ASSERT_EQ(row.rfind("program,tessellation,triangles,vertices,pixels,lights,predicted_ms,", 0),
            0u);
  std::size_t compared = 0;
  while (std::getline(csv, row)) {
    std::vector<std::string> fields;
    std::istringstream cells(row);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    ASSERT_GT(fields.size(), 6u) << row;
    const auto it = rendered.find(fields[0]);
    if (it == rendered.end()) continue;
    char twoDecimals[32];
    std::snprintf(twoDecimals, sizeof twoDecimals, "%.2f", std::stod(fields[6]));
    EXPECT_EQ(twoDecimals, it->second) << fields[0] << ": the bench predicts " << fields[6];
    ++compared;
  }
  EXPECT_EQ(compared, 4u);
}

}  // namespace
}  // namespace illum
