// SPDX-License-Identifier: MIT
//
// Every JSON document illum reads (a glTF file's JSON, the goldens' manifest) is parsed here,
// so that nothing the parser can throw (a syntax error, a number beyond double such as 1e400,
// a type error) escapes as an abort: each becomes one Error naming the file.
#pragma once

#include "core/error.h"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace illum {

// The document, or an Error of `kind` naming `name`: "not valid JSON: syntax error while
// parsing value - invalid literal; last read: 'x'", "holds a number beyond the range of a
// double (number overflow parsing '1e400')".
Expected<nlohmann::json> parseJsonText(std::string_view text, const std::string& name,
                                       ErrorKind kind);

}  // namespace illum
