// SPDX-License-Identifier: MIT
#include "core/decimal.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace illum {

std::optional<double> decimalNumber(std::string_view text) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (text.empty() || error != std::errc() || at != end || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::optional<int> wholeNumberIn(std::string_view text, int min, int max) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || at != end || value < min || value > max)
    return std::nullopt;
  return value;
}

std::string decimalText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace illum
