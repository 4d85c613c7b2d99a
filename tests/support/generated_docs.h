// SPDX-License-Identifier: MIT
//
// Blocks of the docs written from data (`<!-- generated: KEY -->` ... `<!-- end generated -->`),
// and the CSV files some of them are written from.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace illum::test {

// Expects each generated block of `file` to read what generate(KEY) returns (an empty answer:
// an unknown key); with ILLUM_UPDATE_GENERATED set, rewrites the blocks instead. The keys found.
std::set<std::string> checkGeneratedBlocks(
    const std::filesystem::path& file,
    const std::function<std::string(const std::string&)>& generate);

// A CSV file's rows as column name -> text; quoted fields may hold commas.
std::vector<std::map<std::string, std::string>> readCsv(const std::filesystem::path& file);

}  // namespace illum::test
