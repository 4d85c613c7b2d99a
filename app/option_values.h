// SPDX-License-Identifier: MIT
//
// Parsing one option's value, for the rows of the option table: whole numbers, decimals,
// names and folders, each failing with a BadOption that names the option.
#pragma once

#include "option_table.h"
#include "options.h"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace illum {

// All of text as a whole number in [min, max], or nothing.
std::optional<int> wholeIn(const std::string& text, int min, int max);
Expected<int> wholeNumber(const std::string& option, const std::string& text, int min, int max);
inline constexpr int kMaxShards = 100000;
// A finite decimal number in [min, max]; `expected` says what in the message.
Expected<double> number(const std::string& option, const std::string& text, double min, double max,
                        const std::string& expected);
Expected<std::filesystem::path> nonEmpty(const std::string& option, const std::string& text,
                                         const std::string& what);
Expected<std::filesystem::path> existingFolder(const std::string& option, const std::string& text);
// "all", one program, or several separated by commas ("phong,blinn"), each once.
Expected<std::vector<ShadingModel>> parseModels(const std::string& text);
// The render command's --check options, made on first use.
GoldenCheck& checkOf(CommandLine& line);

// The five thresholds, for `illum compare` and for `illum render --check` alike: their rows,
// each option's description starting with `scope`.
std::vector<OptionRow> thresholdRows(const std::string& scope,
                                     CompareThresholds& (*thresholdsOf)(CommandLine&));

// Stores a parsed value, or passes its error on.
template <typename T, typename Store>
Status store(Expected<T> parsed, Store&& into) {
  if (!parsed) return parsed.error();
  into(std::move(parsed.value()));
  return success();
}

}  // namespace illum
