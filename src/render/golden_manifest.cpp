// SPDX-License-Identifier: MIT
#include "render/golden_manifest.h"

#include "core/file_read.h"
#include "scene/json_text.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

namespace illum {
namespace {

using Json = nlohmann::json;

constexpr std::uintmax_t kMaxManifestBytes = 4u << 20;

Expected<CompareThresholds> thresholdsFrom(const Json& object, const std::string& where,
                                           const std::string& file) {
  const auto bad = [&](const std::string& what) {
    return Error{ErrorKind::BadValue, file, where + ": " + what};
  };
  if (!object.is_object()) return bad("must be an object of thresholds");
  CompareThresholds thresholds;
  for (const auto& [key, value] : object.items()) {
    const ThresholdFigure* figure = nullptr;
    for (const ThresholdFigure& candidate : kThresholdFigures)
      if (key == candidate.key) figure = &candidate;
    if (!figure)
      return bad("unknown threshold '" + displayText(key) +
                 "' (expected max, mean, p99, bad_share or flip)");
    if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0 ||
        value.get<double>() > figure->most)
      return bad(std::string(figure->key) + " must be a number from 0 to " +
                 (figure->most > 1 ? "255" : "1"));
    thresholds.*(figure->field) = value.get<double>();
  }
  return thresholds;
}

Json thresholdsJson(const CompareThresholds& thresholds) {
  Json object = Json::object();
  for (const ThresholdFigure& figure : kThresholdFigures)
    if (thresholds.*(figure.field)) object[figure.key] = *(thresholds.*(figure.field));
  return object;
}

std::string text(const Json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : std::string();
}

int whole(const Json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_number_integer() ? it->get<int>() : 0;
}

}  // namespace

Expected<std::optional<GoldenManifest>> readGoldenManifest(const std::filesystem::path& goldenDir) {
  const std::filesystem::path path = goldenDir / kGoldenManifestName;
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec)))
    return std::optional<GoldenManifest>();
  auto bytes = readRegularFile(path, kMaxManifestBytes);
  if (!bytes) return bytes.error();
  auto manifest = parseGoldenManifest(*bytes, path.string());
  if (!manifest) return manifest.error();
  return std::optional<GoldenManifest>(std::move(manifest.value()));
}

Expected<GoldenManifest> parseGoldenManifest(std::string_view bytes, const std::string& name) {
  const std::filesystem::path path = name;
  auto document = parseJsonText(bytes, name, ErrorKind::BadValue);
  if (!document) return document.error();
  const Json json = std::move(document.value());
  if (!json.is_object())
    return Error{ErrorKind::BadValue, path.string(), "must hold one JSON object"};
  const auto bad = [&](const std::string& key, const std::string& what) {
    return Error{ErrorKind::BadValue, path.string(), key + ": " + what};
  };
  for (const auto& [key, value] : json.items()) {
    if (key == "illum" || key == "renderer" || key == "gl_version" || key == "encoding") {
      if (!value.is_string()) return bad(key, "must be a string");
    } else if (key == "frames") {
      if (!value.is_number_integer() || value.get<long long>() < 1 ||
          value.get<long long>() > 100000)
        return bad(key, "must be a whole number from 1 to 100000");
    } else if (key == "size") {
      if (!value.is_array() || value.size() != 2 || !value[0].is_number_integer() ||
          !value[1].is_number_integer() || value[0].get<long long>() < 1 ||
          value[1].get<long long>() < 1 || value[0].get<long long>() > 1 << 20 ||
          value[1].get<long long>() > 1 << 20)
        return bad(key, "must be [width, height] in pixels");
    } else if (key != "thresholds" && key != "scenes") {
      return bad(displayText(key),
                 "unknown key (expected illum, renderer, gl_version, size, encoding, frames, "
                 "thresholds or scenes)");
    }
  }
  if (json.contains("encoding") && json["encoding"] != "linear" && json["encoding"] != "srgb")
    return bad("encoding", "must be \"linear\" or \"srgb\"");
  GoldenManifest manifest;
  manifest.illumVersion = text(json, "illum");
  manifest.renderer = text(json, "renderer");
  manifest.glVersion = text(json, "gl_version");
  manifest.srgb = text(json, "encoding") == "srgb";
  manifest.frames = whole(json, "frames");
  if (json.contains("size")) {
    manifest.width = json["size"][0].get<int>();
    manifest.height = json["size"][1].get<int>();
  }
  if (const auto it = json.find("thresholds"); it != json.end()) {
    auto thresholds = thresholdsFrom(*it, "thresholds", path.string());
    if (!thresholds) return thresholds.error();
    manifest.thresholds = *thresholds;
  }
  if (const auto it = json.find("scenes"); it != json.end()) {
    if (!it->is_object())
      return Error{ErrorKind::BadValue, path.string(),
                   "scenes: must be an object of scene names, each with its thresholds"};
    for (const auto& [scene, thresholds] : it->items()) {
      auto parsed = thresholdsFrom(thresholds, "scenes." + displayText(scene), path.string());
      if (!parsed) return parsed.error();
      manifest.scenes[scene] = *parsed;
    }
  }
  return manifest;
}

std::string goldenManifestJson(const GoldenManifest& manifest) {
  Json json = Json::object();
  json["illum"] = manifest.illumVersion;
  json["renderer"] = manifest.renderer;
  json["gl_version"] = manifest.glVersion;
  // What it does not know it leaves out, rather than writing a value its reader refuses (the
  // manifest fuzzer's first finding: a size of 0x0 from a manifest that had none).
  if (manifest.width > 0 && manifest.height > 0) json["size"] = {manifest.width, manifest.height};
  json["encoding"] = manifest.srgb ? "srgb" : "linear";
  if (manifest.frames > 0) json["frames"] = manifest.frames;
  json["thresholds"] = thresholdsJson(manifest.thresholds);
  Json scenes = Json::object();
  for (const auto& [scene, thresholds] : manifest.scenes)
    scenes[scene] = thresholdsJson(thresholds);
  json["scenes"] = scenes;
  return json.dump(2) + "\n";
}

}  // namespace illum
