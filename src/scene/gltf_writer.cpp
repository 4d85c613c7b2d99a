// SPDX-License-Identifier: MIT
#include "scene/gltf_writer.h"

#include "core/atomic_file.h"
#include "image/png.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>

namespace illum {
namespace {

// Shortest text that reads back as the same double.
std::string number(double value) {
  char text[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(text, sizeof text, "%.*g", precision, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

std::string numbers(const double* values, int count) {
  std::string out = "[";
  for (int i = 0; i < count; ++i) out += (i ? ", " : "") + number(values[i]);
  return out + "]";
}

std::string vector3(glm::dvec3 v) {
  return numbers(glm::value_ptr(v), 3);
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", unsigned(c));
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t left = bytes.size() - i;
    std::uint32_t chunk = std::uint32_t(bytes[i]) << 16;
    if (left > 1) chunk |= std::uint32_t(bytes[i + 1]) << 8;
    if (left > 2) chunk |= bytes[i + 2];
    out += alphabet[(chunk >> 18) & 63];
    out += alphabet[(chunk >> 12) & 63];
    out += left > 1 ? alphabet[(chunk >> 6) & 63] : '=';
    out += left > 2 ? alphabet[chunk & 63] : '=';
  }
  return out;
}

// Collects the binary data and the bufferViews and accessors that describe it.
class BufferBuilder {
 public:
  int addVec3(const std::vector<glm::vec3>& values, bool withBounds) {
    glm::vec3 low(0.0f), high(0.0f);
    if (!values.empty()) low = high = values[0];
    for (const glm::vec3& v : values) low = glm::min(low, v), high = glm::max(high, v);
    std::string accessor = R"({"bufferView": )" +
                           std::to_string(addView(values.data(), values.size() * 12, 34962)) +
                           R"(, "componentType": 5126, "count": )" + std::to_string(values.size()) +
                           R"(, "type": "VEC3")";
    if (withBounds)  // the spec requires min and max on POSITION
      accessor += ", \"min\": " + vector3(low) + ", \"max\": " + vector3(high);
    accessors_.push_back(accessor + "}");
    return int(accessors_.size()) - 1;
  }

  // COLOR_0 (VEC4) or TEXCOORD_0 (VEC2): components floats per element.
  int addFloats(const float* values, std::size_t count, int components) {
    accessors_.push_back(
        R"({"bufferView": )" +
        std::to_string(addView(values, count * components * sizeof(float), 34962)) +
        R"(, "componentType": 5126, "count": )" + std::to_string(count) + R"(, "type": ")" +
        (components == 4 ? "VEC4" : "VEC2") + "\"}");
    return int(accessors_.size()) - 1;
  }

  int addIndices(const std::vector<std::uint32_t>& indices) {
    accessors_.push_back(R"({"bufferView": )" +
                         std::to_string(addView(indices.data(), indices.size() * 4, 34963)) +
                         R"(, "componentType": 5125, "count": )" + std::to_string(indices.size()) +
                         R"(, "type": "SCALAR"})");
    return int(accessors_.size()) - 1;
  }

  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  const std::vector<std::string>& views() const { return views_; }
  const std::vector<std::string>& accessors() const { return accessors_; }

 private:
  int addView(const void* data, std::size_t length, int target) {
    const std::size_t offset = bytes_.size();  // always a multiple of 4: all data is 4-byte
    const auto* first = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), first, first + length);
    views_.push_back(R"({"buffer": 0, "byteOffset": )" + std::to_string(offset) +
                     R"(, "byteLength": )" + std::to_string(length) + R"(, "target": )" +
                     std::to_string(target) + "}");
    return int(views_.size()) - 1;
  }

  std::vector<std::uint8_t> bytes_;
  std::vector<std::string> views_;
  std::vector<std::string> accessors_;
};

std::string joined(const std::vector<std::string>& items, const std::string& indent) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ",\n" : "\n") + indent + items[i];
  return out;
}

std::string materialJson(const Material& material) {
  const lighting::MaterialConstants& c = material.constants;
  const double color[4] = {c.baseColor.r, c.baseColor.g, c.baseColor.b, 1.0};
  std::string out = "{";
  if (!material.name.empty()) out += R"("name": )" + quoted(material.name) + ", ";
  out += R"("pbrMetallicRoughness": {"baseColorFactor": )" + numbers(color, 4) +
         R"(, "metallicFactor": 0)";
  if (material.baseColorTexture)
    out += R"(, "baseColorTexture": {"index": )" + std::to_string(*material.baseColorTexture) + "}";
  out += "}, ";
  if (material.doubleSided) out += R"("doubleSided": true, )";
  out += R"("extras": {"illum": {"k_ambient": )" + number(c.kAmbient) + R"(, "k_diffuse": )" +
         number(c.kDiffuse) + R"(, "k_specular": )" + number(c.kSpecular) + R"(, "shininess": )" +
         number(c.shininess) + R"(, "normalize": )" + (c.normalized ? "true" : "false");
  if (material.reference != lighting::Lobe::Phong)
    out += std::string(R"(, "reference": )") + (!material.reference ? R"("either")"
                                                : *material.reference == lighting::Lobe::Blinn
                                                    ? R"("blinn")"
                                                    : R"("phong")");
  if (c.form.exactBlinnFactor) out += R"(, "blinn_factor": "exact")";
  if (c.form.specularTimesNoL) out += R"(, "specular_form": "brdf")";
  out += "}}}";
  return out;
}

std::string cameraJson(const Camera& camera) {
  if (camera.projection == Camera::Projection::Orthographic) {
    // glTF needs xmag; illum takes the width from the viewport, so it mirrors ymag.
    return R"({"type": "orthographic", "orthographic": {"xmag": )" + number(camera.ymag) +
           R"(, "ymag": )" + number(camera.ymag) + R"(, "znear": )" + number(camera.znear) +
           R"(, "zfar": )" + number(camera.zfar.value_or(camera.znear + 1000.0)) + "}}";
  }
  std::string out = R"({"type": "perspective", "perspective": {"yfov": )" + number(camera.yfov) +
                    R"(, "znear": )" + number(camera.znear);
  if (camera.zfar) out += R"(, "zfar": )" + number(*camera.zfar);
  return out + "}}";
}

std::string matrixJson(const glm::dmat4& matrix) {
  return numbers(glm::value_ptr(matrix), 16);  // column-major, as glTF stores it
}

// A KHR_lights_punctual light.
std::string lightJson(const Light& light) {
  std::string entry = "{";
  if (!light.name.empty()) entry += R"("name": )" + quoted(light.name) + ", ";
  const char* type = light.type == lighting::LightType::Spot          ? "spot"
                     : light.type == lighting::LightType::Directional ? "directional"
                                                                      : "point";
  entry += R"("type": ")" + std::string(type) + R"(", "color": )" + vector3(light.color) +
           R"(, "intensity": )" + number(light.intensity);
  if (light.range) entry += R"(, "range": )" + number(*light.range);
  if (light.type == lighting::LightType::Spot)
    entry += R"(, "spot": {"innerConeAngle": )" + number(light.innerConeAngle) +
             R"(, "outerConeAngle": )" + number(light.outerConeAngle) + "}";
  return entry + "}";
}

// The node that places light `index`.
std::string lightNodeJson(const Light& light, std::size_t index) {
  std::string node = R"({"translation": )" + vector3(light.positionWorld);
  if (light.type != lighting::LightType::Point) {
    // A rotation that turns the node's -Z onto the light's direction.
    // (1 + u.v, u x v) normalized, u = -Z: exact however close v is to +Z, where GLM's
    // two-vector constructor snaps to a half turn.
    const glm::dvec3 from(0.0, 0.0, -1.0), to = light.directionWorld;
    const double real = 1.0 + glm::dot(from, to);
    const glm::dquat rotation = real > 0.0
                                    ? glm::normalize(glm::dquat(real, glm::cross(from, to)))
                                    : glm::dquat(0.0, 1.0, 0.0, 0.0);  // +Z: a half turn about X
    const double xyzw[4] = {rotation.x, rotation.y, rotation.z, rotation.w};
    node += R"(, "rotation": )" + numbers(xyzw, 4);
  }
  return node + R"(, "extensions": {"KHR_lights_punctual": {"light": )" + std::to_string(index) +
         "}}}";
}

// Each texture is its own image, as a PNG of its sRGB texels, and its own sampler: the
// "textures", "images" and "samplers" members.
std::string texturesJson(const std::vector<Texture>& all) {
  std::vector<std::string> textures, images, samplers;
  for (std::size_t t = 0; t < all.size(); ++t) {
    const Texture& texture = all[t];
    textures.push_back(R"({"sampler": )" + std::to_string(t) + R"(, "source": )" +
                       std::to_string(t) + "}");
    images.push_back(R"({"uri": "data:image/png;base64,)" +
                     base64(encodePng({texture.width, texture.height, texture.rgba}, true)) +
                     "\"}");
    samplers.push_back(R"({"magFilter": )" + std::to_string(texture.magFilter) +
                       R"(, "minFilter": )" + std::to_string(texture.minFilter) + R"(, "wrapS": )" +
                       std::to_string(texture.wrapS) + R"(, "wrapT": )" +
                       std::to_string(texture.wrapT) + "}");
  }
  return "  \"textures\": [" + joined(textures, "    ") + "\n  ],\n" + "  \"images\": [" +
         joined(images, "    ") + "\n  ],\n" + "  \"samplers\": [" + joined(samplers, "    ") +
         "\n  ],\n";
}

}  // namespace

std::string gltfText(const Scene& scene, const std::string& generator) {
  BufferBuilder buffer;
  std::vector<std::string> meshes, nodes, materials, lights;
  std::vector<std::string> meshAttributes;  // per scene mesh: its attributes and indices
  for (const Mesh& mesh : scene.meshes) {
    // One statement per accessor: the order of a +'s operands is unspecified.
    std::string attributes =
        R"({"attributes": {"POSITION": )" + std::to_string(buffer.addVec3(mesh.positions, true));
    attributes += R"(, "NORMAL": )" + std::to_string(buffer.addVec3(mesh.normals, false));
    if (!mesh.colors.empty())
      attributes += R"(, "COLOR_0": )" +
                    std::to_string(buffer.addFloats(&mesh.colors[0].x, mesh.colors.size(), 4));
    if (!mesh.texCoords.empty())
      attributes += R"(, "TEXCOORD_0": )" + std::to_string(buffer.addFloats(
                                                &mesh.texCoords[0].x, mesh.texCoords.size(), 2));
    attributes += R"(}, "indices": )" + std::to_string(buffer.addIndices(mesh.indices));
    meshAttributes.push_back(attributes);
  }
  // A glTF primitive carries its material, so each (mesh, material) pair is one glTF mesh.
  std::map<std::pair<std::size_t, std::size_t>, int> meshFor;
  for (const Draw& draw : scene.draws) {
    auto [entry, added] = meshFor.try_emplace({draw.mesh, draw.material}, int(meshes.size()));
    if (added) {
      meshes.push_back(R"({"primitives": [)" + meshAttributes[draw.mesh] + R"(, "material": )" +
                       std::to_string(draw.material) + "}]}");
    }
    std::string node = R"({"mesh": )" + std::to_string(entry->second);
    if (draw.worldFromLocal != glm::dmat4(1.0))
      node += R"(, "matrix": )" + matrixJson(draw.worldFromLocal);
    nodes.push_back(node + "}");
  }
  for (const Material& material : scene.materials) materials.push_back(materialJson(material));
  for (std::size_t j = 0; j < scene.lights.size(); ++j) {
    lights.push_back(lightJson(scene.lights[j]));
    nodes.push_back(lightNodeJson(scene.lights[j], j));
  }
  if (scene.camera)
    nodes.push_back(R"({"camera": 0, "matrix": )" + matrixJson(scene.camera->worldFromCamera) +
                    "}");

  std::vector<std::string> roots;
  for (std::size_t i = 0; i < nodes.size(); ++i) roots.push_back(std::to_string(i));
  std::string rootList;
  for (std::size_t i = 0; i < roots.size(); ++i) rootList += (i ? ", " : "") + roots[i];

  std::ostringstream out;
  out << "{\n  \"asset\": {\"version\": \"2.0\", \"generator\": " << quoted(generator) << "},\n";
  if (!lights.empty()) out << "  \"extensionsUsed\": [\"KHR_lights_punctual\"],\n";
  out << "  \"scene\": 0,\n  \"scenes\": [{\"nodes\": [" << rootList
      << "], \"extras\": {\"illum\": {\"ambient\": " << vector3(scene.ambient) << ", \"lights\": \""
      << (scene.lightFalloff == LightFalloff::Gltf ? "gltf" : "lecture") << "\"}}}],\n";
  out << "  \"nodes\": [" << joined(nodes, "    ") << "\n  ],\n";
  if (!meshes.empty()) out << "  \"meshes\": [" << joined(meshes, "    ") << "\n  ],\n";
  if (!materials.empty()) out << "  \"materials\": [" << joined(materials, "    ") << "\n  ],\n";
  if (scene.camera) out << "  \"cameras\": [" << cameraJson(*scene.camera) << "],\n";
  if (!scene.textures.empty()) out << texturesJson(scene.textures);
  if (!lights.empty())
    out << "  \"extensions\": {\"KHR_lights_punctual\": {\"lights\": [" << joined(lights, "    ")
        << "\n  ]}},\n";
  if (!buffer.bytes().empty()) {
    out << "  \"accessors\": [" << joined(buffer.accessors(), "    ") << "\n  ],\n";
    out << "  \"bufferViews\": [" << joined(buffer.views(), "    ") << "\n  ],\n";
    out << "  \"buffers\": [{\"byteLength\": " << buffer.bytes().size()
        << ", \"uri\": \"data:application/octet-stream;base64," << base64(buffer.bytes())
        << "\"}],\n";
  }
  std::string text = out.str();
  text.erase(text.size() - 2, 1);  // the comma after the last member
  return text + "}\n";
}

Status writeGltfScene(const std::filesystem::path& path, const Scene& scene,
                      const std::string& generator) {
  return writeFileAtomically(path, gltfText(scene, generator));
}

}  // namespace illum
