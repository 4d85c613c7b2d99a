// SPDX-License-Identifier: MIT
// The mutant generator of scripts/mutate --generated: each operator where it applies, and
// nowhere else (comments, strings, preprocessor lines, repeated lines).
#include "mutant_generator.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace illum::mutation {
namespace {

std::vector<std::string> mutatedLines(const std::string& text, const std::string& op) {
  std::vector<std::string> lines;
  for (const Mutant& mutant : mutantsOf("x.cpp", text))
    if (mutant.op == op) lines.push_back(mutant.mutated);
  return lines;
}

bool has(const std::vector<std::string>& lines, const std::string& line) {
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

TEST(MutantGenerator, EachOperatorWhereItApplies) {
  const std::string code =
      "int f(int a, int b) {\n"
      "  if (a < b && !done) return a + b * 2;\n"
      "  total = std::clamp(a, 0, 255);\n"
      "  draw(first, second);\n"
      "  x = a == b || a >= 7;\n"
      "  y = glm::dot(n, l);\n"
      "    {9, 7, 32},      {10, 8, 34},\n"
      "}\n";
  EXPECT_TRUE(has(mutatedLines(code, "relational"), "  if (a <= b && !done) return a + b * 2;"));
  EXPECT_TRUE(has(mutatedLines(code, "relational"), "  x = a != b || a >= 7;"));
  EXPECT_TRUE(has(mutatedLines(code, "relational"), "  x = a == b || a > 7;"));
  EXPECT_TRUE(has(mutatedLines(code, "logical"), "  if (a < b || !done) return a + b * 2;"));
  EXPECT_TRUE(
      has(mutatedLines(code, "negation-dropped"), "  if (a < b && done) return a + b * 2;"));
  EXPECT_TRUE(has(mutatedLines(code, "arithmetic"), "  if (a < b && !done) return a - b * 2;"));
  EXPECT_TRUE(has(mutatedLines(code, "arithmetic"), "  if (a < b && !done) return a + b / 2;"));
  EXPECT_TRUE(has(mutatedLines(code, "constant-plus-one"), "  x = a == b || a >= 8;"));
  EXPECT_TRUE(has(mutatedLines(code, "constant-plus-one"), "  total = std::clamp(a, 0, 256);"));
  EXPECT_TRUE(has(mutatedLines(code, "return-branch-deleted"), "  if (false) return a + b * 2;"));
  EXPECT_TRUE(has(mutatedLines(code, "bound-removed"), "  total = (a);"));
  EXPECT_TRUE(has(mutatedLines(code, "arguments-swapped"), "  draw(second, first);"));
  EXPECT_TRUE(has(mutatedLines(code, "statement-deleted"), "  ;"));
  // dot() is commutative, and a table's numbers are data.
  EXPECT_FALSE(has(mutatedLines(code, "arguments-swapped"), "  y = glm::dot(l, n);"));
  for (const Mutant& mutant : mutantsOf("x.cpp", code))
    EXPECT_NE(mutant.original, "    {9, 7, 32},      {10, 8, 34},") << mutant.mutated;
}

TEST(MutantGenerator, CommentsStringsDirectivesAndRepeatedLinesAreLeftAlone) {
  const std::string code =
      "// if (a < b) return 1 + 2;\n"
      "#define LIMIT 16\n"
      "/* a < b\n"
      "   c > d */\n"
      "const char* s = \"a < b && c\";  // 3 + 4\n"
      "const char* raw = R\"(x < y\n"
      "z > w)\";\n"
      "  return;\n"
      "  return;\n";
  for (const Mutant& mutant : mutantsOf("x.cpp", code)) {
    EXPECT_NE(mutant.line, 1) << mutant.mutated;
    EXPECT_NE(mutant.line, 2) << mutant.mutated;
    EXPECT_NE(mutant.line, 3) << mutant.mutated;
    EXPECT_NE(mutant.line, 4) << mutant.mutated;
    EXPECT_NE(mutant.line, 7) << mutant.mutated;
    EXPECT_NE(mutant.line, 8) << mutant.mutated;
    if (mutant.line == 5) {
      EXPECT_EQ(mutant.op, "statement-deleted") << mutant.mutated;
    }
  }
}

TEST(MutantGenerator, ASampleIsFixedBySeedAndInFileOrder) {
  std::string code;
  for (int i = 0; i < 50; ++i) code += "  x" + std::to_string(i) + " = a < b;\n";
  const auto all = mutantsOf("x.cpp", code);
  ASSERT_GE(all.size(), 50u);
  const auto first = sample(all, 10, 7);
  const auto again = sample(all, 10, 7);
  const auto other = sample(all, 10, 8);
  ASSERT_EQ(first.size(), 10u);
  std::vector<int> lines, linesAgain, linesOther;
  for (const auto& m : first) lines.push_back(m.line);
  for (const auto& m : again) linesAgain.push_back(m.line);
  for (const auto& m : other) linesOther.push_back(m.line);
  EXPECT_EQ(lines, linesAgain);
  EXPECT_NE(lines, linesOther);
  EXPECT_TRUE(std::is_sorted(lines.begin(), lines.end()));
  EXPECT_EQ(sample(all, all.size() + 5, 1).size(), all.size());
}

}  // namespace
}  // namespace illum::mutation
