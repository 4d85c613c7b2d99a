// SPDX-License-Identifier: MIT
#include "scene/json_text.h"

#include <cstring>

namespace illum {

Expected<nlohmann::json> parseJsonText(std::string_view text, const std::string& name,
                                       ErrorKind kind) {
  // "[json.exception.parse_error.101] parse error at line 1, ...": the part after the tag.
  const auto told = [](const nlohmann::json::exception& error) {
    const char* what = std::strchr(error.what(), ']');
    return std::string(what ? what + 2 : error.what());
  };
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::out_of_range& error) {  // a number beyond double
    return Error{kind, name, "holds a number beyond the range of a double (" + told(error) + ")"};
  } catch (const nlohmann::json::exception& error) {
    return Error{kind, name, "not valid JSON: " + told(error)};
  }
}

}  // namespace illum
