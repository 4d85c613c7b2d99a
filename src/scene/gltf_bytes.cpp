// SPDX-License-Identifier: MIT
//
// The bytes around a glTF file's JSON, checked before tinygltf sees them: the GLB container and
// its chunks, file URIs (RFC 3986 percent-decoding) and data URIs' base64.
#include "scene/gltf_guard.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace illum {
namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::uint32_t kChunkBin = 0x004E4942;

// GLB is little-endian whatever the host.
std::uint32_t readU32(std::string_view bytes, std::size_t offset) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + offset);
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

Error badGlb(std::string message) {
  return Error{ErrorKind::BadScene, "", "GLB: " + std::move(message)};
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::optional<std::string> decodeFileUri(std::string_view uri, std::string& fault) {
  std::string decoded;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') {
      decoded += uri[i];
      continue;
    }
    const int high = i + 2 < uri.size() ? hexDigit(uri[i + 1]) : -1;
    const int low = i + 2 < uri.size() ? hexDigit(uri[i + 2]) : -1;
    if (high < 0 || low < 0) {
      fault = "'%' at character " + std::to_string(i) + " is not followed by two hex digits";
      return std::nullopt;
    }
    if (high == 0 && low == 0) {
      fault =
          "'%00' at character " + std::to_string(i) + " decodes to a NUL, which no file name holds";
      return std::nullopt;
    }
    decoded += char(high * 16 + low);
    i += 2;
  }
  return decoded;
}

std::string tinygltfDecodedUri(std::string_view uri) {
  std::string decoded;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+') {
      decoded += ' ';
    } else if (uri[i] == '%' && uri.size() > i + 2) {
      const int high = std::max(hexDigit(uri[i + 1]), 0), low = std::max(hexDigit(uri[i + 2]), 0);
      decoded += char(high * 16 + low);
      i += 2;
    } else {
      decoded += uri[i];
    }
  }
  return decoded;
}

Expected<std::string_view> glbJsonChunk(std::string_view bytes) {
  const auto fileSize = std::to_string(bytes.size());
  if (bytes.size() < 20)
    return badGlb("the file has " + fileSize + " bytes, fewer than a header and one chunk");
  if (readU32(bytes, 0) != kGlbMagic) return badGlb("the magic is not 'glTF'");
  if (const std::uint32_t version = readU32(bytes, 4); version != 2)
    return badGlb("version is " + std::to_string(version) + ", illum reads version 2");
  if (const std::uint32_t length = readU32(bytes, 8); length != bytes.size())
    return badGlb("the header's length is " + std::to_string(length) + " bytes, the file has " +
                  fileSize);
  std::string_view json;
  int index = 0;
  for (std::size_t offset = 12; offset < bytes.size(); ++index) {
    const std::string chunk = "chunk " + std::to_string(index);
    if (bytes.size() - offset < 8)
      return badGlb(chunk + " at byte " + std::to_string(offset) + ": its 8-byte header ends " +
                    "past the end of the file (" + fileSize + " bytes)");
    const std::uint64_t length = readU32(bytes, offset);
    const std::uint32_t type = readU32(bytes, offset + 4);
    if (length % 4 != 0)
      return badGlb(chunk + ": length " + std::to_string(length) + " is not a multiple of 4");
    if (length > bytes.size() - offset - 8)
      return badGlb(chunk + ": length " + std::to_string(length) + " runs " +
                    std::to_string(length - (bytes.size() - offset - 8)) +
                    " bytes past the end of the file (" + fileSize + " bytes)");
    if (index == 0 && type != kChunkJson) return badGlb("chunk 0 is not the JSON chunk");
    if (index == 0) json = bytes.substr(offset + 8, std::size_t(length));
    if (index > 0 && type == kChunkJson) return badGlb(chunk + " is a second JSON chunk");
    if (index > 1 && type == kChunkBin) return badGlb(chunk + ": the BIN chunk must be chunk 1");
    offset += 8 + std::size_t(length);
  }
  if (json.empty()) return badGlb("the JSON chunk is empty");
  return json;
}

// A data URI's payload: tinygltf's decoder stops at the first byte that is not base64 and
// keeps what came before, so "AAAA!junk" would load as a shorter buffer without a word.
std::string base64Fault(const std::string& uri) {
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos || uri.compare(comma - std::min<std::size_t>(comma, 7),
                                                std::min<std::size_t>(comma, 7), ";base64") != 0)
    return "";  // not base64: tinygltf refuses it by itself
  std::size_t padding = 0;
  for (std::size_t at = comma + 1; at < uri.size(); ++at) {
    const unsigned char c = static_cast<unsigned char>(uri[at]);
    const bool letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                        (c >= '0' && c <= '9') || c == '+' || c == '/';
    if (c == '=' && ++padding <= 2) continue;
    if (letter && padding == 0) continue;
    return "the base64 data has a byte that is not base64 (or follows its '=' padding) at byte " +
           std::to_string(at - comma - 1) + " of the data";
  }
  return "";
}

}  // namespace illum
