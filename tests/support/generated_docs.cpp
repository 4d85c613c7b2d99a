// SPDX-License-Identifier: MIT
#include "generated_docs.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace illum::test {
namespace {

const std::string kBegin = "<!-- generated: ";
const std::string kEnd = "<!-- end generated -->";

struct Block {
  std::string key;
  std::size_t bodyBegin, bodyEnd;
};

std::vector<Block> generatedBlocks(const std::string& text) {
  std::vector<Block> blocks;
  for (std::size_t at = text.find(kBegin); at != std::string::npos;
       at = text.find(kBegin, at + 1)) {
    const std::size_t keyEnd = text.find(" -->\n", at);
    const std::size_t end = text.find(kEnd, at);
    if (keyEnd == std::string::npos || end == std::string::npos) break;
    blocks.push_back(
        {text.substr(at + kBegin.size(), keyEnd - at - kBegin.size()), keyEnd + 5, end});
  }
  return blocks;
}

std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

}  // namespace

std::set<std::string> checkGeneratedBlocks(
    const std::filesystem::path& file,
    const std::function<std::string(const std::string&)>& generate) {
  const bool update = std::getenv("ILLUM_UPDATE_GENERATED") != nullptr;
  const std::string text = fileBytes(file);
  std::string rewritten = text;
  std::set<std::string> keys;
  const auto blocks = generatedBlocks(text);
  for (auto block = blocks.rbegin(); block != blocks.rend(); ++block) {
    keys.insert(block->key);
    const std::string expected = generate(block->key);
    EXPECT_FALSE(expected.empty()) << file << ": unknown generated block '" << block->key << "'";
    if (expected.empty()) continue;
    if (update) {
      rewritten.replace(block->bodyBegin, block->bodyEnd - block->bodyBegin, expected);
      continue;
    }
    EXPECT_EQ(text.substr(block->bodyBegin, block->bodyEnd - block->bodyBegin), expected)
        << file << "'s block '" << block->key
        << "' is not what its data says (ILLUM_UPDATE_GENERATED=1 rewrites it)";
  }
  if (update && rewritten != text) std::ofstream(file, std::ios::binary) << rewritten;
  return keys;
}

std::vector<std::map<std::string, std::string>> readCsv(const std::filesystem::path& file) {
  std::istringstream in(fileBytes(file));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = csvFields(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = csvFields(line);
    EXPECT_EQ(fields.size(), names.size()) << file << ": " << line;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < names.size() && i < fields.size(); ++i) row[names[i]] = fields[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace illum::test
