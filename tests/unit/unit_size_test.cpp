// SPDX-License-Identifier: MIT
//
// Small units: no source file of src/ or app/ over 500 lines, no function over 100 (a table is
// data, not a function). The function check reads braces the way the code is formatted
// (.clang-format): a definition at namespace level opens on the line of its signature.
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

namespace illum {
namespace {

namespace fs = std::filesystem;

// The line without comments, string and character literals, whose braces are not code.
std::string codeOf(const std::string& line) {
  static const std::regex comment(R"(//.*)"), text(R"("(\\.|[^"\\])*")"),
      character(R"('(\\.|[^'\\])')");
  return std::regex_replace(std::regex_replace(std::regex_replace(line, comment, ""), text, "\"\""),
                            character, "''");
}

struct LongFunction {
  std::string where;
  std::size_t lines;
};

std::vector<LongFunction> longFunctions(const fs::path& file) {
  static const std::regex opens(R"(\)\s*(const)?\s*(noexcept)?\s*(->\s*[\w:<>]+)?\s*\{\s*$)"),
      control(R"(^\s*(if|for|while|switch|else|do)\b)");
  std::vector<LongFunction> found;
  std::istringstream in(test::fileBytes(file));
  int depth = 0, startDepth = 0;
  std::size_t number = 0, start = 0;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string code = codeOf(line);
    if (code.rfind("namespace", 0) == 0 || code.rfind("}  // namespace", 0) == 0) continue;
    if (!inside && std::regex_search(code, opens) && !std::regex_search(code, control) &&
        code.rfind("      ", 0) != 0) {
      inside = true, start = number, startDepth = depth;
    }
    for (char c : code) depth += c == '{' ? 1 : c == '}' ? -1 : 0;
    if (inside && depth <= startDepth) {
      if (number - start + 1 > 100)
        found.push_back({file.string() + ":" + std::to_string(start), number - start + 1});
      inside = false;
    }
  }
  return found;
}

std::vector<fs::path> sources() {
  std::vector<fs::path> files;
  for (const char* folder : {"src", "app"})
    for (const auto& entry : fs::recursive_directory_iterator(test::sourceDir() / folder)) {
      const std::string extension = entry.path().extension().string();
      if (entry.is_regular_file() && (extension == ".cpp" || extension == ".h"))
        files.push_back(entry.path());
    }
  return files;
}

TEST(UnitSize, NoSourceFileIsOver500Lines) {
  const std::vector<fs::path> files = sources();
  ASSERT_GT(files.size(), 50u);
  for (const fs::path& file : files) {
    const std::string text = test::fileBytes(file);
    EXPECT_LE(std::count(text.begin(), text.end(), '\n'), 500) << file;
  }
}

TEST(UnitSize, NoFunctionIsOver100Lines) {
  for (const fs::path& file : sources())
    for (const LongFunction& function : longFunctions(file))
      ADD_FAILURE() << function.where << ": a function of " << function.lines << " lines";
}

// The check itself finds a long function, so that its silence above means something.
TEST(UnitSize, TheCheckFindsALongFunction) {
  test::ScratchDir scratch;
  std::string text = "namespace illum {\n\nint longOne(int x) {\n";
  for (int i = 0; i < 101; ++i) text += "  x += 1;  // {\n";
  text += "  return x;\n}\n\nint shortOne() {\n  return 0;\n}\n\n}  // namespace illum\n";
  std::ofstream(scratch / "long.cpp") << text;
  const auto found = longFunctions(scratch / "long.cpp");
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].lines, 104u);
}

}  // namespace
}  // namespace illum
