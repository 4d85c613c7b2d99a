// SPDX-License-Identifier: MIT
//
// A glTF model's materials into illum's: the lecture model's constants from extras.illum or
// derived from glTF's PBR values, base colour textures, their samplers and coordinate sets.
#include "scene/gltf_reader_parts.h"

#include "image/png.h"
#include "scene/gltf_loader.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace illum::gltf_reading {
namespace {

bool isFilter(int value, bool minifying) {
  return value == -1 || value == 0x2600 || value == 0x2601 ||
         (minifying && value >= 0x2700 && value <= 0x2703);
}

bool isWrap(int value) {
  return value == 0x812F || value == 0x8370 || value == 0x2901;  // clamp, mirrored, repeat
}

}  // namespace

// A glTF texture: its image decoded (PNG or JPEG, the two glTF allows) within the scene's
// texel budget, and its sampler's filters and wrap modes, each checked.
Status Reader::readTexture(int textureIndex, const std::string& where, std::size_t& out) {
  if (const auto found = textureOf_.find(textureIndex); found != textureOf_.end()) {
    out = found->second;
    return success();
  }
  if (textureIndex < 0 || std::size_t(textureIndex) >= model_.textures.size())
    return Error{ErrorKind::BadScene, "",
                 where + ": texture " + std::to_string(textureIndex) + " does not exist"};
  const tinygltf::Texture& texture = model_.textures[textureIndex];
  const std::string textureName = element("textures", textureIndex);
  if (texture.source < 0 || std::size_t(texture.source) >= model_.images.size())
    return Error{ErrorKind::BadScene, "",
                 textureName + ": its source image " + std::to_string(texture.source) +
                     (texture.source < 0 ? " is missing" : " does not exist")};
  if (scene_.textures.size() == kMaxTextures)
    return Error{ErrorKind::BadScene, "",
                 textureName + ": the scene exceeds illum's limit of " +
                     std::to_string(kMaxTextures) + " base colour textures"};
  Texture result;
  if (texture.sampler >= 0) {
    if (std::size_t(texture.sampler) >= model_.samplers.size())
      return Error{
          ErrorKind::BadScene, "",
          textureName + ": sampler " + std::to_string(texture.sampler) + " does not exist"};
    const tinygltf::Sampler& sampler = model_.samplers[texture.sampler];
    const std::string samplerName = element("samplers", texture.sampler);
    for (auto [value, key, ok] :
         {std::tuple{sampler.magFilter, "magFilter", isFilter(sampler.magFilter, false)},
          {sampler.minFilter, "minFilter", isFilter(sampler.minFilter, true)},
          {sampler.wrapS, "wrapS", isWrap(sampler.wrapS)},
          {sampler.wrapT, "wrapT", isWrap(sampler.wrapT)}})
      if (!ok)
        return Error{
            ErrorKind::BadScene, "",
            samplerName + "." + key + ": " + std::to_string(value) + " is not a value glTF allows"};
    if (sampler.magFilter != -1) result.magFilter = sampler.magFilter;
    if (sampler.minFilter != -1) result.minFilter = sampler.minFilter;
    result.wrapS = sampler.wrapS;
    result.wrapT = sampler.wrapT;
  }
  const tinygltf::Image& image = model_.images[texture.source];
  const std::string imageName = element("images", texture.source);
  result.name = image.name.empty() ? imageName : imageName + " ('" + image.name + "')";
  // The loader keeps each image's bytes undecoded; an image in a bufferView is read here,
  // with the view's range checked against its buffer.
  const unsigned char* bytes = image.image.data();
  std::size_t size = image.image.size();
  if (image.bufferView >= 0) {
    if (std::size_t(image.bufferView) >= model_.bufferViews.size())
      return Error{
          ErrorKind::BadScene, "",
          imageName + ": bufferView " + std::to_string(image.bufferView) + " does not exist"};
    const tinygltf::BufferView& view = model_.bufferViews[image.bufferView];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model_.buffers.size() ||
        view.byteOffset > model_.buffers[view.buffer].data.size() ||
        view.byteLength > model_.buffers[view.buffer].data.size() - view.byteOffset)
      return Error{
          ErrorKind::BadScene, "",
          imageName + ": " + element("bufferViews", image.bufferView) + " lies outside its buffer"};
    bytes = model_.buffers[view.buffer].data.data() + view.byteOffset;
    size = view.byteLength;
  }
  if (size == 0)
    return Error{ErrorKind::BadScene, "",
                 imageName + ": no image data" +
                     (image.uri.empty() ? std::string() : " ('" + image.uri + "' was not read)")};
  const std::size_t budget = kMaxTexels - texelTotal_;
  const bool png = size >= 8 && std::memcmp(bytes, "\x89PNG\r\n\x1a\n", 8) == 0;
  const bool jpeg = size >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff;
  if (!png && !jpeg)
    return Error{ErrorKind::BadScene, "",
                 imageName + ": neither a PNG nor a JPEG (glTF allows only these)"};
  auto decoded = png ? decodePngBytes(bytes, size, budget) : decodeJpegBytes(bytes, size, budget);
  if (!decoded) {
    Error error = decoded.error();
    error.message = imageName + ": " + error.message +
                    (error.message.find("texels left") != std::string::npos
                         ? " of illum's budget of " + std::to_string(kMaxTexels) + " per scene"
                         : "");
    return error;
  }
  texelTotal_ += std::size_t(decoded->width) * decoded->height;
  result.width = decoded->width;
  result.height = decoded->height;
  result.rgba = std::move(decoded->rgba);
  if (texture.extensions.count("KHR_texture_basisu") ||
      texture.extensions.count("EXT_texture_webp"))
    note("texture-extension", textureName +
                                  ": its extension's image is not read; the PNG or "
                                  "JPEG source is used");
  scene_.textures.push_back(std::move(result));
  out = textureOf_[textureIndex] = scene_.textures.size() - 1;
  return success();
}

// COLOR_0, and the texture coordinates the material's base colour texture reads.
Status Reader::readBaseColorInputs(const tinygltf::Primitive& primitive, std::size_t material,
                                   const std::string& where, Mesh& mesh) {
  const std::size_t count = mesh.positions.size();
  if (const auto color = primitive.attributes.find("COLOR_0");
      color != primitive.attributes.end()) {
    const tinygltf::Accessor* accessor =
        color->second >= 0 && std::size_t(color->second) < model_.accessors.size()
            ? &model_.accessors[color->second]
            : nullptr;
    if (accessor && accessor->type != TINYGLTF_TYPE_VEC3 && accessor->type != TINYGLTF_TYPE_VEC4)
      return Error{ErrorKind::BadScene, "",
                   element("accessors", color->second) + ": COLOR_0 must be VEC3 or VEC4"};
    const int components = accessor && accessor->type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
    std::vector<float> values;
    if (Status status = accessors_.readFloats(color->second, components, values); !status)
      return status;
    if (values.size() != components * count)
      return Error{ErrorKind::BadScene, "", where + ": COLOR_0 and POSITION counts differ"};
    for (float v : values)
      if (!(v >= 0.0f && v <= 1.0f))
        return Error{ErrorKind::BadScene, "",
                     element("accessors", color->second) +
                         ": a COLOR_0 value is outside 0..1 (an integer colour must be "
                         "normalized)"};
    mesh.colors.resize(count, glm::vec4(1.0f));
    for (std::size_t v = 0; v < count; ++v)
      for (int c = 0; c < components; ++c) mesh.colors[v][c] = values[components * v + c];
  }
  const int set = material < texCoordOf_.size() ? texCoordOf_[material] : -1;
  if (set < 0) return success();
  const std::string name = "TEXCOORD_" + std::to_string(set);
  const auto texCoord = primitive.attributes.find(name);
  if (texCoord == primitive.attributes.end())
    return Error{ErrorKind::BadScene, "",
                 where + ": its material's baseColorTexture reads " + name +
                     ", which the primitive does not have"};
  std::vector<float> values;
  if (Status status = accessors_.readFloats(texCoord->second, 2, values); !status) return status;
  if (values.size() != 2 * count)
    return Error{ErrorKind::BadScene, "", where + ": " + name + " and POSITION counts differ"};
  for (float v : values)
    if (!std::isfinite(v))
      return Error{ErrorKind::BadScene, "",
                   element("accessors", texCoord->second) + ": a texture coordinate is not finite"};
  mesh.texCoords.resize(count);
  for (std::size_t v = 0; v < count; ++v) mesh.texCoords[v] = {values[2 * v], values[2 * v + 1]};
  return success();
}

// Reads `key` of an extras.illum object as a number.
static Status numberField(const Value& object, const char* key, const std::string& where,
                          double& out) {
  if (!object.Has(key)) return success();
  const Value& value = object.Get(key);
  if (!value.IsNumber())
    return Error{ErrorKind::BadScene, "", where + "." + key + ": expected a number"};
  out = value.GetNumberAsDouble();
  if (!std::isfinite(out))
    return Error{ErrorKind::BadValue, "", where + "." + key + ": must be finite"};
  return success();
}

// A material without extras.illum gets the lecture model's constants from glTF's
// pbrMetallicRoughness (docs/model.md, section 7): the diffuse share as the Lambert term glTF
// means, the exponent from the roughness (Beckmann's alpha = roughness^2, n = 2 / alpha^2 - 2),
// a white specular weight from the metalness (F0: 0.04 for a dielectric, C's luminance for a
// metal), and the normalized Blinn lobe times N.L (4b), the form of a BRDF.
static void deriveFromPbr(const tinygltf::Material& source, Material& material) {
  const auto& pbr = source.pbrMetallicRoughness;
  const double metallic = std::clamp(pbr.metallicFactor, 0.0, 1.0);
  const double roughness = std::clamp(pbr.roughnessFactor, 0.0, 1.0);
  const double alpha = roughness * roughness;
  lighting::MaterialConstants& c = material.constants;
  c.kDiffuse = (1.0 - metallic) / lighting::kPi;
  const double luminance = glm::dot(c.baseColor, glm::dvec3(0.2126, 0.7152, 0.0722));
  c.kSpecular = 0.04 * (1.0 - metallic) + luminance * metallic;
  c.shininess = alpha > 0.0 ? std::clamp(2.0 / (alpha * alpha) - 2.0, 0.0, kMaxPbrShininess)
                            : kMaxPbrShininess;
  c.normalized = true;
  c.form.specularTimesNoL = true;
  material.reference = lighting::Lobe::Blinn;
  char line[96];
  std::snprintf(line, sizeof line, "from glTF PBR: roughness %.2f, metallic %.2f", roughness,
                metallic);
  material.derivation = line;
}

Status Reader::readMaterials() {
  for (std::size_t i = 0; i < model_.materials.size(); ++i) {
    const tinygltf::Material& source = model_.materials[i];
    const std::string where = element("materials", int(i));
    Material material;
    material.name = source.name;
    material.doubleSided = source.doubleSided;
    const auto& factor = source.pbrMetallicRoughness.baseColorFactor;
    if (factor.size() >= 3) material.constants.baseColor = {factor[0], factor[1], factor[2]};
    if (!source.extras.Has("illum")) deriveFromPbr(source, material);
    texCoordOf_.push_back(-1);
    if (const auto& info = source.pbrMetallicRoughness.baseColorTexture; info.index >= 0) {
      std::size_t texture = 0;
      if (Status status =
              readTexture(info.index, where + ".pbrMetallicRoughness.baseColorTexture", texture);
          !status)
        return status;
      material.baseColorTexture = texture;
      texCoordOf_.back() = info.texCoord;
      if (info.extensions.count("KHR_texture_transform"))
        note("texture-transform", where +
                                      ": KHR_texture_transform is not applied (illum reads "
                                      "texture coordinates as they are)");
    }
    for (const auto* other : {&source.normalTexture.index, &source.occlusionTexture.index,
                              &source.emissiveTexture.index,
                              &source.pbrMetallicRoughness.metallicRoughnessTexture.index})
      if (*other >= 0)
        note("other-textures",
             "normal, occlusion, emissive and metallic-roughness textures are not in the model; "
             "ignored");
    if (source.extras.Has("illum")) {
      const Value& illum = source.extras.Get("illum");
      const std::string illumWhere = where + ".extras.illum";
      if (!illum.IsObject())
        return Error{ErrorKind::BadScene, "", illumWhere + ": expected an object"};
      // A misspelt key would otherwise fall back to its default without a word.
      for (const std::string& key : illum.Keys())
        if (key != "k_ambient" && key != "k_diffuse" && key != "k_specular" && key != "shininess" &&
            key != "normalize" && key != "reference" && key != "blinn_factor" &&
            key != "specular_form")
          note("unknown-key", illumWhere + ": unknown key '" + key + "', ignored");
      lighting::MaterialConstants& c = material.constants;
      for (auto [key, target] : {std::pair{"k_ambient", &c.kAmbient},
                                 {"k_diffuse", &c.kDiffuse},
                                 {"k_specular", &c.kSpecular},
                                 {"shininess", &c.shininess}}) {
        if (Status status = numberField(illum, key, illumWhere, *target); !status) return status;
        if (*target < 0.0)
          return Error{
              ErrorKind::BadValue, "",
              illumWhere + "." + key + ": must not be negative (" + std::to_string(*target) + ")"};
      }
      if (illum.Has("normalize")) {
        if (!illum.Get("normalize").IsBool())
          return Error{ErrorKind::BadScene, "", illumWhere + ".normalize: expected true or false"};
        c.normalized = illum.Get("normalize").Get<bool>();
      }
      if (illum.Has("reference")) {
        const Value& reference = illum.Get("reference");
        const std::string name = reference.IsString() ? reference.Get<std::string>() : "";
        if (name == "phong" || name == "blinn")
          material.reference = name == "phong" ? lighting::Lobe::Phong : lighting::Lobe::Blinn;
        else if (name == "either")
          material.reference.reset();
        else
          return Error{ErrorKind::BadScene, "",
                       illumWhere +
                           ".reference: expected \"phong\", \"blinn\" or \"either\", got \"" +
                           name + "\""};
      }
      for (auto [key, choices, target] :
           {std::tuple{"blinn_factor", std::pair{"approximate", "exact"}, &c.form.exactBlinnFactor},
            std::tuple{"specular_form", std::pair{"lecture", "brdf"}, &c.form.specularTimesNoL}}) {
        if (!illum.Has(key)) continue;
        const Value& value = illum.Get(key);
        const std::string name = value.IsString() ? value.Get<std::string>() : "";
        if (name != choices.first && name != choices.second)
          return Error{ErrorKind::BadScene, "",
                       illumWhere + "." + key + ": expected \"" + choices.first + "\" or \"" +
                           choices.second + "\", got \"" + name + "\""};
        *target = name == choices.second;
      }
      if (c.kDiffuse + c.kSpecular > 1.0 || c.kAmbient > 1.0)
        note("energy",
             where +
                 ": k_diffuse + k_specular > 1 or k_ambient > 1: reflects more light than "
                 "arrives; rendered as the formula says");
    }
    scene_.materials.push_back(material);
  }
  return success();
}

std::size_t Reader::defaultMaterial() {
  if (!defaultMaterial_) {
    defaultMaterial_ = scene_.materials.size();
    scene_.materials.push_back(Material{"default", {}, false});
  }
  return *defaultMaterial_;
}

}  // namespace illum::gltf_reading
