// SPDX-License-Identifier: MIT
#include "option_values.h"

#include "core/decimal.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace illum {

std::optional<int> wholeIn(const std::string& text, int min, int max) {
  return wholeNumberIn(text, min, max);
}

Expected<int> wholeNumber(const std::string& option, const std::string& text, int min, int max) {
  if (const auto value = wholeIn(text, min, max)) return *value;
  return badOption(option, "expected a whole number from " + std::to_string(min) + " to " +
                               std::to_string(max) + ", got '" + text + "'");
}

// A finite number in [min, max].
Expected<double> number(const std::string& option, const std::string& text, double min, double max,
                        const std::string& expected) {
  const auto value = decimalNumber(text);
  if (!value || *value < min || *value > max)
    return badOption(option, "expected " + expected + ", got '" + text + "'");
  return *value;
}

Expected<std::filesystem::path> nonEmpty(const std::string& option, const std::string& text,
                                         const std::string& what) {
  if (text.empty()) return badOption(option, "expected " + what + ", got ''");
  return std::filesystem::path(text);
}

Expected<std::filesystem::path> existingFolder(const std::string& option, const std::string& text) {
  if (!std::filesystem::is_directory(text))
    return badOption(option, "'" + text + "' is not a folder");
  return std::filesystem::path(text);
}

// "all", one program, or several separated by commas ("phong,blinn"), each once.
Expected<std::vector<ShadingModel>> parseModels(const std::string& text) {
  if (text == "all")
    return std::vector<ShadingModel>(kAllShadingModels.begin(), kAllShadingModels.end());
  std::vector<ShadingModel> models;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, comma - start);
    const auto model = shadingModelNamed(name);
    if (!model)
      return badOption("--model", "unknown model '" + name + "' (expected " +
                                      programNameList(", ") + " or all, or a list: phong,blinn)");
    if (std::find(models.begin(), models.end(), *model) != models.end())
      return badOption("--model", "'" + name + "' is listed twice");
    models.push_back(*model);
    start = comma + 1;
  }
  return models;
}

GoldenCheck& checkOf(CommandLine& line) {
  if (!line.render.check) line.render.check.emplace();
  return *line.render.check;
}

Error badOption(const std::string& option, const std::string& message) {
  return Error{ErrorKind::BadOption, option, message};
}

Expected<std::pair<int, int>> parseSize(const std::string& text) {
  if (const auto x = text.find('x'); x != std::string::npos) {
    const auto width = wholeIn(text.substr(0, x), 1, kMaxFrameSide);
    const auto height = wholeIn(text.substr(x + 1), 1, kMaxFrameSide);
    if (width && height) return std::pair{*width, *height};
  }
  return badOption("--size", "expected WxH with each side from 1 to " +
                                 std::to_string(kMaxFrameSide) + ", got '" + text + "'");
}

Expected<Shard> parseShard(const std::string& text) {
  if (const auto slash = text.find('/'); slash != std::string::npos) {
    const auto count = wholeIn(text.substr(slash + 1), 1, kMaxShards);
    const auto index = count ? wholeIn(text.substr(0, slash), 1, *count) : std::nullopt;
    if (index) return Shard{*index, *count};
  }
  return badOption("--shard", "expected I/N with 1 <= I <= N <= " + std::to_string(kMaxShards) +
                                  " (I counts from 1, as a CI matrix lists it), got '" + text +
                                  "'");
}

// The five thresholds, for `illum compare` and for `illum render --check` alike.
std::vector<OptionRow> thresholdRows(const std::string& scope,
                                     CompareThresholds& (*thresholdsOf)(CommandLine&)) {
  struct Figure {
    const char* name;
    const char* value;
    const char* meaning;
    std::optional<double> CompareThresholds::*field;
    bool levels;
  };
  const CompareThresholds defaults = defaultThresholds();
  const auto defaultOf = [&](std::optional<double> CompareThresholds::*field) -> std::string {
    if (!(defaults.*field)) return "";
    char text[32];
    std::snprintf(text, sizeof text, "%g", *(defaults.*field));
    return text;
  };
  std::vector<OptionRow> rows;
  for (const Figure& figure : {
           Figure{"--max", "M", "the largest difference allowed, in levels 0 to 255",
                  &CompareThresholds::max, true},
           Figure{"--mean", "M", "the mean difference allowed, in levels", &CompareThresholds::mean,
                  true},
           Figure{"--p99", "M", "the 99th-percentile difference allowed, in levels",
                  &CompareThresholds::p99, true},
           Figure{"--bad-share", "S", "the share of pixels more than 2 levels off allowed, 0 to 1",
                  &CompareThresholds::badShare, false},
           Figure{"--flip", "F", "the mean LDR-FLIP error allowed, 0 to 1",
                  &CompareThresholds::flipMean, false},
       }) {
    const std::string name = figure.name;
    const auto field = figure.field;
    const bool levels = figure.levels;
    rows.push_back({name, figure.value, scope + figure.meaning, defaultOf(field),
                    [=](CommandLine& line, const std::string& text) {
                      return store(levels ? number(name, text, 0.0, 255.0, "levels from 0 to 255")
                                          : number(name, text, 0.0, 1.0, "a fraction from 0 to 1"),
                                   [&](double value) { thresholdsOf(line).*field = value; });
                    }});
  }
  return rows;
}

}  // namespace illum
