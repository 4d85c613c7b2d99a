// SPDX-License-Identifier: MIT
// A structure-aware mutator for the scene loader's fuzzer. libFuzzer's byte mutations alone
// take days to build a JSON value nested 20,000 deep or a GLB whose chunk lengths disagree by
// exactly its header; these mutations make each class of hostile input one step away:
// - replace a JSON value by one nested hundreds or thousands deep;
// - replace a number by one at an edge (2^32 - 1, 2^24 + 1, -1, 1e308, 3e38, ...);
// - replace a value by one of another JSON type (a string, null, an array of two, ...);
// - wrap a JSON file into a GLB, or move one of a GLB's length fields by a chunk header.
// Otherwise it hands over to libFuzzer's own mutations (LLVMFuzzerMutate).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize);

namespace {

bool isTokenChar(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E' ||
         (c >= 'a' && c <= 'z');
}

// [begin, end) of the JSON value after a ':' or '[' at or after `from`; npos when none.
std::pair<std::size_t, std::size_t> valueAfter(const std::string& text, std::size_t from) {
  std::size_t i = text.find_first_of(":[", from);
  if (i == std::string::npos) return {std::string::npos, 0};
  ++i;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\n')) ++i;
  if (i >= text.size()) return {std::string::npos, 0};
  std::size_t end = i;
  if (text[i] == '"') {
    for (end = i + 1; end < text.size() && text[end] != '"'; ++end)
      if (text[end] == '\\') ++end;
    return {i, std::min(end + 1, text.size())};
  }
  if (text[i] == '[' || text[i] == '{') {
    int depth = 0;
    bool inString = false;
    for (end = i; end < text.size(); ++end) {
      const char c = text[end];
      if (inString) {
        if (c == '\\')
          ++end;
        else if (c == '"')
          inString = false;
      } else if (c == '"') {
        inString = true;
      } else if (c == '[' || c == '{') {
        ++depth;
      } else if ((c == ']' || c == '}') && --depth == 0) {
        return {i, end + 1};
      }
    }
    return {std::string::npos, 0};
  }
  while (end < text.size() && isTokenChar(text[end])) ++end;
  return end > i ? std::make_pair(i, end) : std::make_pair(std::string::npos, std::size_t(0));
}

void putU32(std::string& bytes, std::size_t offset, std::uint32_t value) {
  for (int b = 0; b < 4; ++b) bytes[offset + b] = char((value >> (8 * b)) & 0xFF);
}

std::uint32_t getU32(const std::string& bytes, std::size_t offset) {
  std::uint32_t value = 0;
  for (int b = 0; b < 4; ++b) value |= std::uint32_t(std::uint8_t(bytes[offset + b])) << (8 * b);
  return value;
}

std::string asGlb(std::string json, std::mt19937& random) {
  while (json.size() % 4) json += ' ';
  std::string bin(4 * (random() % 64), '\0');
  for (char& c : bin) c = char(random());
  std::string glb =
      "glTF" + std::string(8, '\0') + std::string(8, '\0') + json + std::string(8, '\0') + bin;
  putU32(glb, 4, 2);
  putU32(glb, 8, std::uint32_t(glb.size()));
  putU32(glb, 12, std::uint32_t(json.size()));
  putU32(glb, 16, 0x4E4F534A);
  putU32(glb, 20 + json.size(), std::uint32_t(bin.size()));
  putU32(glb, 24 + json.size(), 0x004E4942);
  return glb;
}

std::string mutated(std::string text, std::mt19937& random) {
  const bool isGlb = text.size() >= 20 && text.compare(0, 4, "glTF") == 0;
  const auto target = valueAfter(text, text.empty() ? 0 : random() % text.size());
  switch (random() % 5) {
    case 0: {  // deep nesting
      if (target.first == std::string::npos) break;
      static const int kDepths[] = {63, 64, 65, 200, 5000, 20000};
      const int depth = kDepths[random() % 6];
      const bool objects = random() % 2;
      std::string nested;
      for (int d = 0; d < depth; ++d) nested += objects ? "{\"a\":" : "[";
      nested += "0";
      for (int d = 0; d < depth; ++d) nested += objects ? "}" : "]";
      text.replace(target.first, target.second - target.first, nested);
      break;
    }
    case 1: {  // a number at an edge
      if (target.first == std::string::npos) break;
      static const char* kEdges[] = {"0",          "-1",       "1",        "4294967295",
                                     "4294967296", "16777217", "50331649", "2147483648",
                                     "1e308",      "-1e308",   "3e38",     "1e-45",
                                     "0.5",        "-0",       "65535",    "18446744073709551615"};
      text.replace(target.first, target.second - target.first, kEdges[random() % 16]);
      break;
    }
    case 2: {  // a value of another JSON type
      if (target.first == std::string::npos) break;
      static const char* kValues[] = {"\"x\"", "null", "[1,1]", "{}", "true", "[]", "[null]"};
      text.replace(target.first, target.second - target.first, kValues[random() % 7]);
      break;
    }
    case 3:  // the container
      if (!isGlb) return asGlb(text, random);
      [[fallthrough]];
    default: {
      if (!isGlb) break;
      const std::uint32_t jsonLength = getU32(text, 12);
      std::size_t field = 8;
      const int which = random() % 3;
      if (which == 1) field = 12;
      if (which == 2 && 20 + std::size_t(jsonLength) + 4 <= text.size()) field = 20 + jsonLength;
      static const int kDeltas[] = {-8, -4, -1, 1, 4, 8};
      std::uint32_t value = getU32(text, field) + std::uint32_t(kDeltas[random() % 6]);
      if (random() % 8 == 0) value = 0xFFFFFFFFu;
      putU32(text, field, value);
      break;
    }
  }
  return text;
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t maxSize, unsigned seed) {
  std::mt19937 random(seed);
  if (random() % 3 != 0) return LLVMFuzzerMutate(data, size, maxSize);
  const std::string result = mutated(std::string(reinterpret_cast<char*>(data), size), random);
  if (result.size() > maxSize) return LLVMFuzzerMutate(data, size, maxSize);
  std::memcpy(data, result.data(), result.size());
  return result.size();
}
