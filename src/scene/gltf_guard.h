// SPDX-License-Identifier: MIT
//
// Checks made on a glTF file's raw bytes before tinygltf parses them. tinygltf 2.7 trusts
// what it should not: it reads a GLB's BIN chunk up to 8 bytes past the end of the input,
// recurses once per JSON nesting level (a 40 KB file overflows the stack), silently replaces
// core properties of the wrong JSON type by defaults, and ignores extensionsRequired.
#pragma once

#include "core/error.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace illum {

// Deeper JSON is refused before any parser sees it; glTF itself needs 7 levels.
inline constexpr int kMaxJsonDepth = 64;

// The JSON chunk of a .glb, after checking the header (magic, version 2, a total length equal
// to the file's size) and that every chunk's length is a multiple of 4 and ends inside the
// file. The Error names the length that is wrong.
Expected<std::string_view> glbJsonChunk(std::string_view bytes);

// The first place where JSON text nests deeper than maxDepth or a string holds a NUL (\u0000),
// as an error message; empty when there is none. Linear, with strings and escapes understood,
// and no recursion.
std::string jsonTextFault(std::string_view json, int maxDepth = kMaxJsonDepth);

// A file URI decoded as RFC 3986 says: "%XX" is the byte XX and '+' is a plus. nullopt, with
// the reason in `fault`, for a '%' without two hex digits or one that decodes to a NUL.
std::optional<std::string> decodeFileUri(std::string_view uri, std::string& fault);

// What tinygltf 2.7 makes of the same URI before it asks for the file: '+' becomes a space.
std::string tinygltfDecodedUri(std::string_view uri);

// Why a data URI's base64 payload is not all base64 (a byte outside its alphabet, or after its
// '=' padding), or "" when it is, or when the URI is not base64 at all.
std::string base64Fault(const std::string& uri);

// The whole pre-check: container (for GLB), nesting, the JSON syntax, the JSON types and
// ranges of the core properties illum reads (an element named in every message), file URIs
// well formed, and that extensionsRequired names only extensions illum implements. name is the
// Error's subject. fileUris, when given, receives every buffer and image URI that names a
// file.
Status checkGltfBytes(std::string_view bytes, const std::string& name,
                      std::vector<std::string>* fileUris = nullptr);

}  // namespace illum
