// SPDX-License-Identifier: MIT
#include "scene/gltf_guard.h"

#include "scene/json_text.h"
#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

namespace illum {
namespace {

using Json = nlohmann::json;

// What one core property must be. Paths use "[]" for every element of an array and "*" for
// every member of an object; extras and unknown extensions are never walked.
enum class Kind {
  Index,
  Integer,
  Number,
  PositiveNumber,
  Bool,
  String,
  NumberArray,
  Object,
  Array,
  Colour
};
struct Rule {
  const char* path;
  Kind kind;
  double min = -HUGE_VAL;  // for numbers, and for every element of a NumberArray
  double max = HUGE_VAL;
  std::size_t length = 0;  // NumberArray: required length
};

const std::array kRules = {
    Rule{"asset", Kind::Object},
    Rule{"asset.version", Kind::String},
    Rule{"extensionsUsed[]", Kind::String},
    Rule{"extensionsRequired[]", Kind::String},
    Rule{"scene", Kind::Index},
    Rule{"scenes[].nodes[]", Kind::Index},
    Rule{"nodes[].children[]", Kind::Index},
    Rule{"nodes[].mesh", Kind::Index},
    Rule{"nodes[].camera", Kind::Index},
    Rule{"nodes[].matrix", Kind::NumberArray, -HUGE_VAL, HUGE_VAL, 16},
    Rule{"nodes[].translation", Kind::NumberArray, -HUGE_VAL, HUGE_VAL, 3},
    Rule{"nodes[].rotation", Kind::NumberArray, -1.0, 1.0, 4},
    Rule{"nodes[].scale", Kind::NumberArray, -HUGE_VAL, HUGE_VAL, 3},
    Rule{"nodes[].extensions.KHR_lights_punctual.light", Kind::Index},
    Rule{"meshes[].primitives", Kind::Array},
    Rule{"meshes[].primitives[].attributes", Kind::Object},
    Rule{"meshes[].primitives[].attributes.*", Kind::Index},
    Rule{"meshes[].primitives[].indices", Kind::Index},
    Rule{"meshes[].primitives[].material", Kind::Index},
    Rule{"meshes[].primitives[].mode", Kind::Integer, 0, 6},
    Rule{"accessors[].bufferView", Kind::Index},
    Rule{"accessors[].byteOffset", Kind::Integer, 0},
    Rule{"accessors[].componentType", Kind::Integer},
    Rule{"accessors[].normalized", Kind::Bool},
    Rule{"accessors[].count", Kind::Integer, 1},
    Rule{"accessors[].type", Kind::String},
    Rule{"accessors[].sparse.count", Kind::Integer, 1},
    Rule{"accessors[].sparse.indices.bufferView", Kind::Index},
    Rule{"accessors[].sparse.indices.byteOffset", Kind::Integer, 0},
    Rule{"accessors[].sparse.indices.componentType", Kind::Integer},
    Rule{"accessors[].sparse.values.bufferView", Kind::Index},
    Rule{"accessors[].sparse.values.byteOffset", Kind::Integer, 0},
    Rule{"bufferViews[].buffer", Kind::Index},
    Rule{"bufferViews[].byteOffset", Kind::Integer, 0},
    Rule{"bufferViews[].byteLength", Kind::Integer, 1},
    Rule{"bufferViews[].byteStride", Kind::Integer, 4, 252},
    Rule{"buffers[].byteLength", Kind::Integer, 1},
    Rule{"buffers[].uri", Kind::String},
    Rule{"materials[].doubleSided", Kind::Bool},
    Rule{"materials[].pbrMetallicRoughness.baseColorFactor", Kind::NumberArray, 0, 1, 4},
    Rule{"materials[].pbrMetallicRoughness.metallicFactor", Kind::Number, 0, 1},
    Rule{"materials[].pbrMetallicRoughness.roughnessFactor", Kind::Number, 0, 1},
    Rule{"materials[].pbrMetallicRoughness.baseColorTexture", Kind::Object},
    Rule{"materials[].pbrMetallicRoughness.baseColorTexture.index", Kind::Index},
    Rule{"materials[].pbrMetallicRoughness.baseColorTexture.texCoord", Kind::Index},
    Rule{"textures[].source", Kind::Index},
    Rule{"textures[].sampler", Kind::Index},
    Rule{"samplers[].magFilter", Kind::Integer},
    Rule{"samplers[].minFilter", Kind::Integer},
    Rule{"samplers[].wrapS", Kind::Integer},
    Rule{"samplers[].wrapT", Kind::Integer},
    Rule{"images[].uri", Kind::String},
    Rule{"images[].bufferView", Kind::Index},
    Rule{"images[].mimeType", Kind::String},
    Rule{"cameras[].type", Kind::String},
    Rule{"cameras[].perspective.yfov", Kind::Number},
    Rule{"cameras[].perspective.znear", Kind::Number},
    Rule{"cameras[].perspective.zfar", Kind::Number},
    Rule{"cameras[].orthographic.ymag", Kind::Number},
    Rule{"cameras[].orthographic.znear", Kind::Number},
    Rule{"cameras[].orthographic.zfar", Kind::Number},
    Rule{"extensions.KHR_lights_punctual.lights[].type", Kind::String},
    Rule{"extensions.KHR_lights_punctual.lights[].color", Kind::NumberArray, 0, HUGE_VAL, 3},
    Rule{"extensions.KHR_lights_punctual.lights[].intensity", Kind::Number, 0},
    // glTF: range > 0 (tinygltf reads an absent one as 0).
    Rule{"extensions.KHR_lights_punctual.lights[].range", Kind::PositiveNumber},
    Rule{"extensions.KHR_lights_punctual.lights[].spot", Kind::Object},
    Rule{"extensions.KHR_lights_punctual.lights[].spot.innerConeAngle", Kind::Number, 0,
         1.5707963267948966},
    Rule{"extensions.KHR_lights_punctual.lights[].spot.outerConeAngle", Kind::Number, 0,
         1.5707963267948966},
    // illum's own extras. A null is refused, not read as "absent": it is no default. The
    // reader refuses negative values (a BadValue, not a schema fault).
    Rule{"materials[].extras.illum", Kind::Object},
    Rule{"materials[].extras.illum.k_ambient", Kind::Number, -HUGE_VAL, kMaxShadingValue},
    Rule{"materials[].extras.illum.k_diffuse", Kind::Number, -HUGE_VAL, kMaxShadingValue},
    Rule{"materials[].extras.illum.k_specular", Kind::Number, -HUGE_VAL, kMaxShadingValue},
    Rule{"materials[].extras.illum.shininess", Kind::Number, -HUGE_VAL, kMaxShadingValue},
    Rule{"materials[].extras.illum.normalize", Kind::Bool},
    Rule{"materials[].extras.illum.reference", Kind::String},
    Rule{"materials[].extras.illum.blinn_factor", Kind::String},
    Rule{"materials[].extras.illum.specular_form", Kind::String},
    Rule{"scenes[].extras.illum", Kind::Object},
    Rule{"scenes[].extras.illum.ambient", Kind::Colour, -HUGE_VAL, kMaxShadingValue},
    Rule{"scenes[].extras.illum.lights", Kind::String},
};

// Extensions whose absence from illum would change what a file means. KHR_lights_punctual is
// read; KHR_mesh_quantization only allows the integer attribute types the reader handles.
constexpr std::array<const char*, 2> kImplementedExtensions = {"KHR_lights_punctual",
                                                               "KHR_mesh_quantization"};

const char* kindName(Kind kind) {
  switch (kind) {
    case Kind::Index:
      return "an index (an integer from 0 to 2147483647)";
    case Kind::Integer:
      return "an integer";
    case Kind::Number:
      return "a number";
    case Kind::PositiveNumber:
      return "a number > 0";
    case Kind::Bool:
      return "true or false";
    case Kind::String:
      return "a string";
    case Kind::NumberArray:
      return "an array of numbers";
    case Kind::Object:
      return "an object";
    case Kind::Array:
      return "an array";
    case Kind::Colour:
      return "a number or an array of 3 numbers";
  }
  return "";
}

std::string describe(const Json& value) {
  if (value.is_null()) return "null";
  if (value.is_string()) return "a string";
  if (value.is_boolean()) return "a boolean";
  if (value.is_array()) return "an array of " + std::to_string(value.size());
  if (value.is_object()) return "an object";
  return value.dump();  // a number: short
}

std::string numberText(double x) {
  if (std::floor(x) == x && std::abs(x) < 1e15) return std::to_string(static_cast<long long>(x));
  return Json(x).dump();
}

std::string rangeText(const Rule& rule) {
  std::string text;
  if (rule.min != -HUGE_VAL) text += " >= " + numberText(rule.min);
  if (rule.max != HUGE_VAL) text += (text.empty() ? " <= " : " and <= ") + numberText(rule.max);
  return text;
}

// tinygltf keeps indices and most integers in an int, and takes a number written 1.0 for an
// absent one: an integer here is a JSON integer that fits in 32 bits.
constexpr double kMaxGltfInteger = 2147483647.0;

bool isGltfInteger(const Json& value) {
  return value.is_number_integer() && value.get<double>() >= -kMaxGltfInteger &&
         value.get<double>() <= kMaxGltfInteger;
}

std::optional<std::string> checkValue(const Json& value, const Rule& rule,
                                      const std::string& where) {
  const auto inRange = [&](double x) { return x >= rule.min && x <= rule.max; };
  const auto wrong = [&](const std::string& expected) {
    return where + ": expected " + expected + ", got " + describe(value);
  };
  if ((rule.kind == Kind::Index || rule.kind == Kind::Integer) && value.is_number_integer() &&
      !isGltfInteger(value))
    return where + ": " + value.dump() + " is beyond the 32-bit integers glTF readers use";
  switch (rule.kind) {
    case Kind::Index:
      if (!isGltfInteger(value) || value.get<double>() < 0.0) return wrong(kindName(rule.kind));
      return std::nullopt;
    case Kind::Integer:
      if (!isGltfInteger(value) || !inRange(value.get<double>()))
        return wrong(std::string(kindName(rule.kind)) + rangeText(rule));
      return std::nullopt;
    case Kind::Number:
      if (!value.is_number() || !inRange(value.get<double>()))
        return wrong(std::string(kindName(rule.kind)) + rangeText(rule));
      return std::nullopt;
    case Kind::PositiveNumber:
      if (!value.is_number() || !(value.get<double>() > 0.0)) return wrong(kindName(rule.kind));
      return std::nullopt;
    case Kind::Bool:
      if (!value.is_boolean()) return wrong(kindName(rule.kind));
      return std::nullopt;
    case Kind::String:
      if (!value.is_string()) return wrong(kindName(rule.kind));
      return std::nullopt;
    case Kind::Object:
      if (!value.is_object()) return wrong(kindName(rule.kind));
      return std::nullopt;
    case Kind::Array:
      if (!value.is_array()) return wrong(kindName(rule.kind));
      return std::nullopt;
    case Kind::Colour: {
      const bool triple = value.is_array() && value.size() == 3 &&
                          std::all_of(value.begin(), value.end(), [&](const Json& x) {
                            return x.is_number() && inRange(x.get<double>());
                          });
      if (!triple && !(value.is_number() && inRange(value.get<double>())))
        return wrong(std::string(kindName(rule.kind)) + ", each" + rangeText(rule));
      return std::nullopt;
    }
    case Kind::NumberArray: {
      const std::string expected = "an array of " + std::to_string(rule.length) + " numbers" +
                                   (rangeText(rule).empty() ? "" : ", each" + rangeText(rule));
      if (!value.is_array() || value.size() != rule.length) return wrong(expected);
      for (std::size_t i = 0; i < value.size(); ++i)
        if (!value[i].is_number() || !inRange(value[i].get<double>()))
          return where + "[" + std::to_string(i) + "]: expected a number" + rangeText(rule) +
                 ", got " + describe(value[i]);
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::vector<std::string> split(const char* path) {
  std::vector<std::string> segments;
  std::string current;
  for (const char* p = path; *p; ++p) {
    if (*p == '.') {
      segments.push_back(current);
      current.clear();
    } else if (*p == '[') {
      segments.push_back(current);
      current = "[]";
      ++p;  // the ']'
    } else {
      current += *p;
    }
  }
  segments.push_back(current);
  std::vector<std::string> nonEmpty;
  for (std::string& segment : segments)
    if (!segment.empty()) nonEmpty.push_back(std::move(segment));
  return nonEmpty;
}

// Recursion here is bounded by the rule's path (at most 7 segments), not by the file.
std::optional<std::string> checkPath(const Json& node, const std::vector<std::string>& segments,
                                     std::size_t next, const Rule& rule, const std::string& where) {
  if (next == segments.size()) return checkValue(node, rule, where);
  const std::string& segment = segments[next];
  if (segment == "[]") {
    if (!node.is_array()) return where + ": expected an array, got " + describe(node);
    for (std::size_t i = 0; i < node.size(); ++i)
      if (auto fault =
              checkPath(node[i], segments, next + 1, rule, where + "[" + std::to_string(i) + "]"))
        return fault;
    return std::nullopt;
  }
  if (!node.is_object()) {
    // extras may be any JSON value (glTF 2.0, 3.12); only an object can hold illum's.
    if (next > 0 && segments[next - 1] == "extras") return std::nullopt;
    return where + ": expected an object, got " + describe(node);
  }
  const auto join = [&](const std::string& key) { return where.empty() ? key : where + "." + key; };
  if (segment == "*") {
    for (const auto& [key, value] : node.items())
      if (auto fault = checkPath(value, segments, next + 1, rule, join(key))) return fault;
    return std::nullopt;
  }
  const auto member = node.find(segment);
  if (member == node.end()) return std::nullopt;  // optional unless glTF says otherwise
  return checkPath(*member, segments, next + 1, rule, join(segment));
}

// accessors[].min and .max hold one number per component of the accessor's type.
std::optional<std::string> accessorBoundsFault(const Json& document) {
  const auto accessors = document.find("accessors");
  if (accessors == document.end() || !accessors->is_array()) return std::nullopt;
  static const std::array<std::pair<const char*, std::size_t>, 7> kComponents = {{{"SCALAR", 1},
                                                                                  {"VEC2", 2},
                                                                                  {"VEC3", 3},
                                                                                  {"VEC4", 4},
                                                                                  {"MAT2", 4},
                                                                                  {"MAT3", 9},
                                                                                  {"MAT4", 16}}};
  for (std::size_t i = 0; i < accessors->size(); ++i) {
    const Json& accessor = (*accessors)[i];
    const auto type = accessor.find("type");
    if (type == accessor.end() || !type->is_string()) continue;
    std::size_t components = 0;
    for (const auto& [name, count] : kComponents)
      if (*type == name) components = count;
    if (components == 0)
      return "accessors[" + std::to_string(i) + "].type: '" + type->get<std::string>() +
             "' is not a glTF accessor type";
    for (const char* bound : {"min", "max"}) {
      const auto values = accessor.find(bound);
      if (values == accessor.end()) continue;
      const std::string where = "accessors[" + std::to_string(i) + "]." + bound;
      if (!values->is_array() || values->size() != components)
        return where + ": expected an array of " + std::to_string(components) + " numbers for a " +
               type->get<std::string>() + ", got " + describe(*values);
      for (std::size_t c = 0; c < components; ++c)
        if (!(*values)[c].is_number())
          return where + "[" + std::to_string(c) + "]: expected a number, got " +
                 describe((*values)[c]);
    }
  }
  return std::nullopt;
}

}  // namespace

std::string jsonTextFault(std::string_view json, int maxDepth) {
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (inString) {
      if (c == '\\') {
        // tinygltf keeps strings as C strings: a NUL would cut a file name or a message.
        if (json.compare(i + 1, 5, "u0000") == 0)
          return "a JSON string holds a NUL character (\\u0000, at byte " + std::to_string(i) +
                 "), which no name or URI may";
        ++i;  // whatever is escaped cannot close the string
      } else if (c == '"') {
        inString = false;
      }
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > maxDepth)
        return "JSON nested deeper than illum's limit of " + std::to_string(maxDepth) +
               " levels (at byte " + std::to_string(i) + ")";
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return {};
}

// Members glTF requires of lights and images, which tinygltf would otherwise report in its own
// words, naming no element ("Spot light description not found.").
std::optional<std::string> requiredMembersFault(const Json& document) {
  const auto each = [&](const Json* list, const std::string& where,
                        auto check) -> std::optional<std::string> {
    if (list == nullptr || !list->is_array()) return std::nullopt;
    for (std::size_t i = 0; i < list->size(); ++i)
      if ((*list)[i].is_object())
        if (auto fault = check((*list)[i])) return where + "[" + std::to_string(i) + "]: " + *fault;
    return std::nullopt;
  };
  const Json* lights = nullptr;
  if (const auto extensions = document.find("extensions");
      extensions != document.end() && extensions->is_object())
    if (const auto punctual = extensions->find("KHR_lights_punctual");
        punctual != extensions->end() && punctual->is_object())
      if (const auto list = punctual->find("lights"); list != punctual->end()) lights = &*list;
  if (auto fault = each(lights, "extensions.KHR_lights_punctual.lights",
                        [](const Json& light) -> std::optional<std::string> {
                          if (!light.contains("type")) return "has no type";
                          if (light["type"] == "spot" && !light.contains("spot"))
                            return "a spot light needs its spot object";
                          return std::nullopt;
                        }))
    return fault;
  const auto images = document.find("images");
  return each(images == document.end() ? nullptr : &*images, "images",
              [](const Json& image) -> std::optional<std::string> {
                if (image.contains("uri") == image.contains("bufferView"))
                  return "needs either a uri or a bufferView";
                if (image.contains("bufferView") && !image.contains("mimeType"))
                  return "an image in a bufferView needs its mimeType";
                return std::nullopt;
              });
}

Status checkGltfBytes(std::string_view bytes, const std::string& name,
                      std::vector<std::string>* fileUris) {
  std::string_view json = bytes;
  if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0) {
    auto chunk = glbJsonChunk(bytes);
    if (!chunk) return Error{chunk.error().kind, name, chunk.error().message};
    json = *chunk;
  }
  // Some exporters pad the JSON chunk with NULs instead of spaces.
  while (!json.empty() && (json.back() == '\0' || json.back() == ' ')) json.remove_suffix(1);
  if (std::string fault = jsonTextFault(json); !fault.empty())
    return Error{ErrorKind::BadJson, name, fault};
  auto parsed = parseJsonText(json, name, ErrorKind::BadJson);
  if (!parsed) return parsed.error();
  const Json document = std::move(parsed.value());
  if (!document.is_object())
    return Error{ErrorKind::BadJson, name, "the JSON is " + describe(document) + ", not an object"};
  // Each rule's path split once per process, not once per file.
  static const std::vector<std::vector<std::string>> kSegments = [] {
    std::vector<std::vector<std::string>> segments;
    for (const Rule& rule : kRules) segments.push_back(split(rule.path));
    return segments;
  }();
  for (std::size_t r = 0; r < kRules.size(); ++r)
    if (auto fault = checkPath(document, kSegments[r], 0, kRules[r], ""))
      return Error{ErrorKind::BadScene, name, *fault};
  if (auto fault = accessorBoundsFault(document)) return Error{ErrorKind::BadScene, name, *fault};
  if (auto fault = requiredMembersFault(document)) return Error{ErrorKind::BadScene, name, *fault};
  for (const char* kind : {"buffers", "images"}) {
    const auto list = document.find(kind);
    if (list == document.end() || !list->is_array()) continue;
    for (std::size_t i = 0; i < list->size(); ++i) {
      if (!(*list)[i].is_object()) continue;
      const auto uri = (*list)[i].find("uri");
      if (uri == (*list)[i].end() || !uri->is_string()) continue;
      const std::string text = uri->get<std::string>();
      if (text.rfind("data:", 0) == 0) {
        if (std::string fault = base64Fault(text); !fault.empty())
          return Error{ErrorKind::BadScene, name,
                       std::string(kind) + "[" + std::to_string(i) + "].uri: " + fault};
        continue;
      }
      std::string fault;
      if (!decodeFileUri(text, fault))
        return Error{
            ErrorKind::BadScene, name,
            std::string(kind) + "[" + std::to_string(i) + "].uri: " + fault + " (RFC 3986)"};
      if (fileUris) fileUris->push_back(text);
    }
  }
  if (const auto required = document.find("extensionsRequired"); required != document.end())
    for (std::size_t i = 0; i < required->size(); ++i) {
      const std::string extension = (*required)[i].get<std::string>();
      bool implemented = false;
      for (const char* known : kImplementedExtensions) implemented |= extension == known;
      if (!implemented)
        return Error{ErrorKind::BadScene, name,
                     "extensionsRequired[" + std::to_string(i) + "]: " + extension +
                         " is required by the file and not implemented by illum"};
    }
  return success();
}

}  // namespace illum
