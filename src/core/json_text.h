// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace illum {

// text as a JSON string literal, quotes included: valid JSON and valid JavaScript. text must
// be UTF-8 (JSON holds Unicode text only); control characters are escaped.
std::string jsonQuoted(const std::string& text);

}  // namespace illum
