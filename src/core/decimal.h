// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace illum {

// All of `text` as a finite number written in decimal, as people write one: "0.5", "-2",
// "+4", "1e-3". Not what strtod takes besides: hexadecimal ("0x10"), "inf", "nan", leading
// spaces. One parser for every number of the command line and of --actions.
std::optional<double> decimalNumber(std::string_view text);

// A number for a message: six significant digits, as %g writes them ("1e-08", "0.5").
std::string decimalText(double value);

// All of `text` as a whole decimal number from min to max, or nothing.
std::optional<int> wholeNumberIn(std::string_view text, int min, int max);

}  // namespace illum
