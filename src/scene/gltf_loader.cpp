// SPDX-License-Identifier: MIT
//
// The only file that knows tinygltf. It turns a glTF model into illum's plain Scene and checks
// every index, range and type on the way, so nothing downstream sees a half-valid file.
#include "scene/gltf_loader.h"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <set>

namespace illum {
namespace {

using tinygltf::Model;
using tinygltf::Value;

// An error in the file's contents: "accessors[3]: count exceeds bufferViews[1]".
struct Fault {
  ErrorKind kind;
  std::string message;
};

class Reader {
 public:
  Reader(const Model& model, Scene& scene) : model_(model), scene_(scene) {}

  std::optional<Fault> read();

 private:
  std::optional<Fault> readMaterials();
  std::optional<Fault> readNode(int index, const glm::dmat4& parentWorld, std::set<int>& onPath);
  std::optional<Fault> readPrimitive(int meshIndex, int primitiveIndex, const glm::dmat4& world);
  std::optional<Fault> readLight(int nodeIndex, const glm::dmat4& world);
  std::optional<Fault> readCamera(int cameraIndex, const glm::dmat4& world);
  std::optional<Fault> readAccessor(int index, int components, std::vector<float>& out);
  std::optional<Fault> readIndices(int index, std::size_t vertexCount,
                                   std::vector<std::uint32_t>& out);
  std::optional<Fault> checkedView(int accessorIndex, std::size_t count, std::size_t elementSize,
                                   int viewIndex, std::size_t byteOffset,
                                   const unsigned char*& data, std::size_t& stride);
  std::size_t defaultMaterial();
  void note(const std::string& text) { scene_.warnings.push_back(text); }

  const Model& model_;
  Scene& scene_;
  std::optional<std::size_t> defaultMaterial_;
  std::set<int> visitedNodes_;
  std::size_t vertexTotal_ = 0;
};

std::string element(const char* array, int index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

std::size_t componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// One component as a float, with glTF's rules for normalized integers.
float componentAsFloat(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<std::int8_t>(*p);
      return normalized ? std::max(v / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? *p / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? float(v / 4294967295.0) : float(v);
    }
  }
  return 0.0f;
}

std::optional<std::uint32_t> indexAt(const unsigned char* p, int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
  return std::nullopt;
}

std::optional<Fault> Reader::checkedView(int accessorIndex, std::size_t count,
                                         std::size_t elementSize, int viewIndex,
                                         std::size_t byteOffset, const unsigned char*& data,
                                         std::size_t& stride) {
  const std::string where = element("accessors", accessorIndex);
  if (viewIndex < 0 || std::size_t(viewIndex) >= model_.bufferViews.size())
    return Fault{ErrorKind::BadScene,
                 where + ": bufferView " + std::to_string(viewIndex) + " does not exist"};
  const tinygltf::BufferView& view = model_.bufferViews[viewIndex];
  const std::string viewName = element("bufferViews", viewIndex);
  if (view.buffer < 0 || std::size_t(view.buffer) >= model_.buffers.size())
    return Fault{ErrorKind::BadScene,
                 viewName + ": buffer " + std::to_string(view.buffer) + " does not exist"};
  const std::vector<unsigned char>& buffer = model_.buffers[view.buffer].data;
  if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
    return Fault{ErrorKind::BadScene, viewName + ": range exceeds " +
                                          element("buffers", view.buffer) + " (" +
                                          std::to_string(buffer.size()) + " bytes)"};
  stride = view.byteStride != 0 ? view.byteStride : elementSize;
  if (stride < elementSize)
    return Fault{ErrorKind::BadScene, viewName + ": byteStride is smaller than one element"};
  if (count == 0) {
    data = buffer.data() + view.byteOffset;
    return std::nullopt;
  }
  // The last element must end inside the view; written to avoid overflow on huge counts.
  const std::size_t length = view.byteLength;
  if (byteOffset > length || elementSize > length - byteOffset ||
      (count - 1) > (length - byteOffset - elementSize) / stride)
    return Fault{ErrorKind::BadScene,
                 where + ": " + std::to_string(count) + " elements exceed " + viewName};
  data = buffer.data() + view.byteOffset + byteOffset;
  return std::nullopt;
}

std::optional<Fault> Reader::readAccessor(int index, int components, std::vector<float>& out) {
  const std::string where = element("accessors", index);
  if (index < 0 || std::size_t(index) >= model_.accessors.size())
    return Fault{ErrorKind::BadScene, where + ": does not exist"};
  const tinygltf::Accessor& accessor = model_.accessors[index];
  if (tinygltf::GetNumComponentsInType(accessor.type) != components)
    return Fault{ErrorKind::BadScene,
                 where + ": expected " + std::to_string(components) + " components per element"};
  const std::size_t size = componentSize(accessor.componentType);
  if (size == 0) return Fault{ErrorKind::BadScene, where + ": unknown componentType"};
  if (accessor.count > kMaxSceneVertices)
    return Fault{ErrorKind::BadScene, where + ": " + std::to_string(accessor.count) +
                                          " elements exceed illum's limit of " +
                                          std::to_string(kMaxSceneVertices)};
  const std::size_t elementSize = size * components;
  out.assign(accessor.count * components, 0.0f);
  if (accessor.bufferView >= 0) {
    const unsigned char* data = nullptr;
    std::size_t stride = 0;
    if (auto fault = checkedView(index, accessor.count, elementSize, accessor.bufferView,
                                 accessor.byteOffset, data, stride))
      return fault;
    for (std::size_t i = 0; i < accessor.count; ++i)
      for (int c = 0; c < components; ++c)
        out[i * components + c] = componentAsFloat(data + i * stride + c * size,
                                                   accessor.componentType, accessor.normalized);
  }
  if (accessor.sparse.isSparse) {
    const auto& sparse = accessor.sparse;
    const std::size_t count = std::size_t(std::max(sparse.count, 0));
    if (count > accessor.count)
      return Fault{ErrorKind::BadScene, where + ": sparse.count exceeds count"};
    const std::size_t indexSize = componentSize(sparse.indices.componentType);
    const unsigned char* indexData = nullptr;
    const unsigned char* valueData = nullptr;
    std::size_t indexStride = 0, valueStride = 0;
    if (indexSize == 0 || sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
      return Fault{ErrorKind::BadScene, where + ": sparse.indices has a bad componentType"};
    if (auto fault = checkedView(index, count, indexSize, sparse.indices.bufferView,
                                 sparse.indices.byteOffset, indexData, indexStride))
      return fault;
    if (auto fault = checkedView(index, count, elementSize, sparse.values.bufferView,
                                 sparse.values.byteOffset, valueData, valueStride))
      return fault;
    for (std::size_t i = 0; i < count; ++i) {
      const auto target = indexAt(indexData + i * indexSize, sparse.indices.componentType);
      if (!target || *target >= accessor.count)
        return Fault{ErrorKind::BadScene, where + ": sparse index out of range"};
      for (int c = 0; c < components; ++c)
        out[*target * components + c] = componentAsFloat(
            valueData + i * elementSize + c * size, accessor.componentType, accessor.normalized);
    }
  }
  return std::nullopt;
}

std::optional<Fault> Reader::readIndices(int index, std::size_t vertexCount,
                                         std::vector<std::uint32_t>& out) {
  const std::string where = element("accessors", index);
  if (index < 0 || std::size_t(index) >= model_.accessors.size())
    return Fault{ErrorKind::BadScene, where + ": does not exist"};
  const tinygltf::Accessor& accessor = model_.accessors[index];
  const std::size_t size = componentSize(accessor.componentType);
  if (accessor.type != TINYGLTF_TYPE_SCALAR || size == 0 ||
      accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
      accessor.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
      accessor.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
    return Fault{ErrorKind::BadScene, where + ": indices must be unsigned integer scalars"};
  if (accessor.count > kMaxSceneIndices)
    return Fault{ErrorKind::BadScene, where + ": " + std::to_string(accessor.count) +
                                          " indices exceed illum's limit of " +
                                          std::to_string(kMaxSceneIndices)};
  // Indices go through the float reader only for sparse data; dense ones are read exactly.
  if (accessor.sparse.isSparse) {
    std::vector<float> values;
    if (auto fault = readAccessor(index, 1, values)) return fault;
    out.assign(values.begin(), values.end());
  } else {
    if (accessor.bufferView < 0)
      return Fault{ErrorKind::BadScene, where + ": indices need a bufferView"};
    const unsigned char* data = nullptr;
    std::size_t stride = 0;
    if (auto fault = checkedView(index, accessor.count, size, accessor.bufferView,
                                 accessor.byteOffset, data, stride))
      return fault;
    out.resize(accessor.count);
    for (std::size_t i = 0; i < accessor.count; ++i)
      out[i] = *indexAt(data + i * stride, accessor.componentType);
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i] >= vertexCount)
      return Fault{ErrorKind::BadScene, where + ": index " + std::to_string(out[i]) + " at " +
                                            std::to_string(i) + " exceeds the vertex count " +
                                            std::to_string(vertexCount)};
  return std::nullopt;
}

// Reads `key` of an extras.illum object as a number.
std::optional<Fault> numberField(const Value& object, const char* key, const std::string& where,
                                 double& out) {
  if (!object.Has(key)) return std::nullopt;
  const Value& value = object.Get(key);
  if (!value.IsNumber())
    return Fault{ErrorKind::BadScene, where + "." + key + ": expected a number"};
  out = value.GetNumberAsDouble();
  if (!std::isfinite(out))
    return Fault{ErrorKind::BadValue, where + "." + key + ": must be finite"};
  return std::nullopt;
}

std::optional<Fault> Reader::readMaterials() {
  for (std::size_t i = 0; i < model_.materials.size(); ++i) {
    const tinygltf::Material& source = model_.materials[i];
    const std::string where = element("materials", int(i));
    Material material;
    material.name = source.name;
    material.doubleSided = source.doubleSided;
    const auto& factor = source.pbrMetallicRoughness.baseColorFactor;
    if (factor.size() >= 3) material.constants.baseColor = {factor[0], factor[1], factor[2]};
    if (source.extras.Has("illum")) {
      const Value& illum = source.extras.Get("illum");
      const std::string illumWhere = where + ".extras.illum";
      if (!illum.IsObject()) return Fault{ErrorKind::BadScene, illumWhere + ": expected an object"};
      lighting::MaterialConstants& c = material.constants;
      for (auto [key, target] : {std::pair{"k_ambient", &c.kAmbient},
                                 {"k_diffuse", &c.kDiffuse},
                                 {"k_specular", &c.kSpecular},
                                 {"shininess", &c.shininess}}) {
        if (auto fault = numberField(illum, key, illumWhere, *target)) return fault;
        if (*target < 0.0)
          return Fault{ErrorKind::BadValue, illumWhere + "." + key + ": must not be negative (" +
                                                std::to_string(*target) + ")"};
      }
      if (illum.Has("normalize")) {
        if (!illum.Get("normalize").IsBool())
          return Fault{ErrorKind::BadScene, illumWhere + ".normalize: expected true or false"};
        c.normalized = illum.Get("normalize").Get<bool>();
      }
      if (c.kDiffuse + c.kSpecular > 1.0 || c.kAmbient > 1.0)
        note(where +
             ": k_diffuse + k_specular > 1 or k_ambient > 1: reflects more light than "
             "arrives; rendered as the formula says");
    }
    scene_.materials.push_back(material);
  }
  return std::nullopt;
}

std::size_t Reader::defaultMaterial() {
  if (!defaultMaterial_) {
    defaultMaterial_ = scene_.materials.size();
    scene_.materials.push_back(Material{"default", {}, false});
  }
  return *defaultMaterial_;
}

// A node with both a matrix and TRS breaks the spec; tinygltf keeps only the matrix, and so
// the file is drawn as the matrix says.
glm::dmat4 localTransform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) m = glm::translate(m, glm::make_vec3(node.translation.data()));
  if (node.rotation.size() == 4) {
    const auto& r = node.rotation;  // glTF stores x, y, z, w
    m *= glm::mat4_cast(glm::normalize(glm::dquat(r[3], r[0], r[1], r[2])));
  }
  if (node.scale.size() == 3) m = glm::scale(m, glm::make_vec3(node.scale.data()));
  return m;
}

bool allFinite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

std::optional<Fault> Reader::readNode(int index, const glm::dmat4& parentWorld,
                                      std::set<int>& onPath) {
  const std::string where = element("nodes", index);
  if (index < 0 || std::size_t(index) >= model_.nodes.size())
    return Fault{ErrorKind::BadScene, where + ": does not exist"};
  if (onPath.count(index)) return Fault{ErrorKind::BadScene, where + ": is its own ancestor"};
  if (!visitedNodes_.insert(index).second)
    return Fault{ErrorKind::BadScene, where + ": has more than one parent"};
  const tinygltf::Node& node = model_.nodes[index];
  const glm::dmat4 world = parentWorld * localTransform(node);
  if (!allFinite(world)) return Fault{ErrorKind::BadScene, where + ": transform is not finite"};

  if (node.mesh >= 0) {
    if (std::size_t(node.mesh) >= model_.meshes.size())
      return Fault{ErrorKind::BadScene,
                   where + ": mesh " + std::to_string(node.mesh) + " does not exist"};
    for (std::size_t p = 0; p < model_.meshes[node.mesh].primitives.size(); ++p)
      if (auto fault = readPrimitive(node.mesh, int(p), world)) return fault;
  }
  if (node.camera >= 0 && !scene_.camera)
    if (auto fault = readCamera(node.camera, world)) return fault;
  if (node.extensions.count("KHR_lights_punctual"))
    if (auto fault = readLight(index, world)) return fault;

  onPath.insert(index);
  for (int child : node.children)
    if (auto fault = readNode(child, world, onPath)) return fault;
  onPath.erase(index);
  return std::nullopt;
}

std::vector<std::uint32_t> trianglesFrom(int mode, const std::vector<std::uint32_t>& indices) {
  std::vector<std::uint32_t> triangles;
  if (mode == TINYGLTF_MODE_TRIANGLES) return indices;
  for (std::size_t i = 2; i < indices.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      // Every other triangle of a strip is flipped back to counter-clockwise.
      if (i % 2 == 0)
        triangles.insert(triangles.end(), {indices[i - 2], indices[i - 1], indices[i]});
      else
        triangles.insert(triangles.end(), {indices[i - 1], indices[i - 2], indices[i]});
    } else {  // fan
      triangles.insert(triangles.end(), {indices[0], indices[i - 1], indices[i]});
    }
  }
  return triangles;
}

std::optional<Fault> Reader::readPrimitive(int meshIndex, int primitiveIndex,
                                           const glm::dmat4& world) {
  const tinygltf::Primitive& primitive = model_.meshes[meshIndex].primitives[primitiveIndex];
  const std::string where =
      element("meshes", meshIndex) + "." + element("primitives", primitiveIndex);
  if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      primitive.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    note(where + ": points and lines are not lit surfaces; skipped");
    return std::nullopt;
  }
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end())
    return Fault{ErrorKind::BadScene, where + ": has no POSITION attribute"};

  Mesh mesh;
  std::vector<float> values;
  if (auto fault = readAccessor(position->second, 3, values)) return fault;
  for (float v : values)
    if (!std::isfinite(v))
      return Fault{ErrorKind::BadScene,
                   element("accessors", position->second) + ": position is not finite"};
  const std::size_t vertexCount = values.size() / 3;
  vertexTotal_ += vertexCount;
  if (vertexTotal_ > kMaxSceneVertices)
    return Fault{ErrorKind::BadScene, where + ": the scene exceeds illum's limit of " +
                                          std::to_string(kMaxSceneVertices) + " vertices"};
  for (std::size_t v = 0; v < vertexCount; ++v)
    mesh.positions.emplace_back(values[3 * v], values[3 * v + 1], values[3 * v + 2]);

  std::vector<std::uint32_t> indices;
  if (primitive.indices >= 0) {
    if (auto fault = readIndices(primitive.indices, vertexCount, indices)) return fault;
  } else {
    indices.resize(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v) indices[v] = std::uint32_t(v);
  }
  mesh.indices = trianglesFrom(primitive.mode, indices);
  mesh.indices.resize(mesh.indices.size() / 3 * 3);

  const auto normal = primitive.attributes.find("NORMAL");
  bool repair = normal == primitive.attributes.end();
  if (repair) {
    note(where + ": has no normals; computed from the faces");
  } else {
    if (auto fault = readAccessor(normal->second, 3, values)) return fault;
    if (values.size() != 3 * vertexCount)
      return Fault{ErrorKind::BadScene, where + ": NORMAL and POSITION counts differ"};
    for (std::size_t v = 0; v < vertexCount; ++v) {
      const glm::dvec3 n(values[3 * v], values[3 * v + 1], values[3 * v + 2]);
      const double length2 = glm::dot(n, n);
      repair = repair || !std::isfinite(length2) || length2 < lighting::kMinDirectionLength2;
      // Kept as stored: the shaders normalize, and a round trip stays exact.
      mesh.normals.emplace_back(values[3 * v], values[3 * v + 1], values[3 * v + 2]);
    }
    if (repair) note(where + ": zero or non-finite normals; recomputed from the faces");
  }
  if (repair) computeNormals(mesh);

  std::size_t material = 0;
  if (primitive.material < 0) {
    material = defaultMaterial();
  } else if (std::size_t(primitive.material) < model_.materials.size()) {
    material = std::size_t(primitive.material);
  } else {
    return Fault{ErrorKind::BadScene,
                 where + ": material " + std::to_string(primitive.material) + " does not exist"};
  }
  scene_.meshes.push_back(std::move(mesh));
  scene_.draws.push_back({scene_.meshes.size() - 1, material, world});
  return std::nullopt;
}

std::optional<Fault> Reader::readLight(int nodeIndex, const glm::dmat4& world) {
  const std::string where = element("nodes", nodeIndex) + ".extensions.KHR_lights_punctual";
  const Value& extension = model_.nodes[nodeIndex].extensions.at("KHR_lights_punctual");
  if (!extension.Has("light") || !extension.Get("light").IsInt())
    return Fault{ErrorKind::BadScene, where + ": expected an integer 'light'"};
  const int index = extension.Get("light").Get<int>();
  if (index < 0 || std::size_t(index) >= model_.lights.size())
    return Fault{ErrorKind::BadScene,
                 where + ": light " + std::to_string(index) + " does not exist"};
  const tinygltf::Light& source = model_.lights[index];
  if (source.type != "point") {
    note(element("lights", index) + ": " + source.type + " lights are not in the model; skipped");
    return std::nullopt;
  }
  if (scene_.lights.size() == kMaxLights) {
    note(element("lights", index) + ": more than 16 point lights; skipped");
    return std::nullopt;
  }
  Light light;
  light.name = source.name;
  light.positionWorld = glm::dvec3(world[3]);
  if (source.color.size() == 3) light.color = {source.color[0], source.color[1], source.color[2]};
  light.intensity = source.intensity;
  if (light.intensity < 0.0 || glm::any(glm::lessThan(light.color, glm::dvec3(0.0))))
    return Fault{ErrorKind::BadValue, element("lights", index) + ": negative color or intensity"};
  scene_.lights.push_back(light);
  return std::nullopt;
}

std::optional<Fault> Reader::readCamera(int cameraIndex, const glm::dmat4& world) {
  const std::string where = element("cameras", cameraIndex);
  if (std::size_t(cameraIndex) >= model_.cameras.size())
    return Fault{ErrorKind::BadScene, where + ": does not exist"};
  const tinygltf::Camera& source = model_.cameras[cameraIndex];
  Camera camera;
  // A camera's node may carry scale; the view must not, or lighting would be distorted.
  for (int c = 0; c < 3; ++c) {
    const glm::dvec3 axis(world[c]);
    const double length = glm::length(axis);
    if (!(length > 0.0)) return Fault{ErrorKind::BadScene, where + ": node transform is singular"};
    camera.worldFromCamera[c] = glm::dvec4(axis / length, 0.0);
  }
  camera.worldFromCamera[3] = world[3];
  if (source.type == "orthographic") {
    camera.projection = Camera::Projection::Orthographic;
    camera.ymag = source.orthographic.ymag;
    camera.znear = source.orthographic.znear;
    camera.zfar = source.orthographic.zfar;
    if (!(camera.ymag > 0.0) || !(*camera.zfar > camera.znear))
      return Fault{ErrorKind::BadScene, where + ": needs ymag > 0 and zfar > znear"};
  } else {
    camera.yfov = source.perspective.yfov;
    camera.znear = source.perspective.znear;
    if (source.perspective.zfar > 0.0) camera.zfar = source.perspective.zfar;
    if (!(camera.yfov > 0.0 && camera.yfov < lighting::kPi) || !(camera.znear > 0.0) ||
        (camera.zfar && !(*camera.zfar > camera.znear)))
      return Fault{ErrorKind::BadScene, where + ": needs 0 < yfov < pi and 0 < znear < zfar"};
  }
  scene_.camera = camera;
  return std::nullopt;
}

std::optional<Fault> readAmbient(const Model& model, int sceneIndex, glm::dvec3& ambient) {
  if (sceneIndex < 0) return std::nullopt;
  const Value& extras = model.scenes[sceneIndex].extras;
  if (!extras.Has("illum") || !extras.Get("illum").Has("ambient")) return std::nullopt;
  const std::string where = element("scenes", sceneIndex) + ".extras.illum.ambient";
  const Value& value = extras.Get("illum").Get("ambient");
  if (value.IsNumber()) {
    ambient = glm::dvec3(value.GetNumberAsDouble());
  } else if (value.IsArray() && value.ArrayLen() == 3 && value.Get(0).IsNumber() &&
             value.Get(1).IsNumber() && value.Get(2).IsNumber()) {
    ambient = {value.Get(0).GetNumberAsDouble(), value.Get(1).GetNumberAsDouble(),
               value.Get(2).GetNumberAsDouble()};
  } else {
    return Fault{ErrorKind::BadScene, where + ": expected a number or an array of 3 numbers"};
  }
  if (glm::any(glm::lessThan(ambient, glm::dvec3(0.0))))
    return Fault{ErrorKind::BadValue, where + ": must not be negative"};
  return std::nullopt;
}

std::optional<Fault> Reader::read() {
  if (auto fault = readMaterials()) return fault;
  int sceneIndex = model_.defaultScene;
  if (sceneIndex >= int(model_.scenes.size()))
    return Fault{ErrorKind::BadScene, "scene " + std::to_string(sceneIndex) + " does not exist"};
  if (sceneIndex < 0 && !model_.scenes.empty()) sceneIndex = 0;
  if (auto fault = readAmbient(model_, sceneIndex, scene_.ambient)) return fault;

  std::vector<int> roots;
  if (sceneIndex >= 0) {
    roots = model_.scenes[sceneIndex].nodes;
  } else {  // no scenes at all: every node that is nobody's child
    std::vector<bool> isChild(model_.nodes.size(), false);
    for (const auto& node : model_.nodes)
      for (int child : node.children)
        if (child >= 0 && std::size_t(child) < isChild.size()) isChild[child] = true;
    for (std::size_t i = 0; i < isChild.size(); ++i)
      if (!isChild[i]) roots.push_back(int(i));
  }
  for (int root : roots) {
    std::set<int> onPath;
    if (auto fault = readNode(root, glm::dmat4(1.0), onPath)) return fault;
  }
  if (!model_.textures.empty()) note("textures are ignored: the model uses baseColorFactor only");
  for (const tinygltf::Material& material : model_.materials) {
    const auto& pbr = material.pbrMetallicRoughness;
    const bool defaultPbr = pbr.metallicFactor == 1.0 && pbr.roughnessFactor == 1.0 &&
                            material.emissiveFactor == std::vector<double>{0.0, 0.0, 0.0};
    // illum's own files set metallicFactor 0 for other viewers; that is no news either.
    if (!defaultPbr && !material.extras.Has("illum")) {
      note("PBR parameters other than baseColorFactor are ignored");
      break;
    }
  }
  if (!model_.animations.empty()) note("animations are ignored: frames are still poses");
  if (!model_.skins.empty()) note("skins are ignored: meshes are drawn in their bind pose");
  if (scene_.draws.empty()) note("the scene has no triangles to draw");
  return std::nullopt;
}

// External files (buffers; images are never decoded) are read only from inside the model's
// folder: tinygltf's defaults would expand "~" and environment variables and follow any path.
struct ExternalFiles {
  std::filesystem::path folder;  // canonical
  std::uintmax_t bytesLeft = kMaxSceneFileBytes;
};

bool externalFileExists(const std::string& path, void*) {
  // Say yes to anything that exists, so that readExternalFile gets to explain a refusal
  // instead of tinygltf reporting "file not found".
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

std::string keepPath(const std::string& path, void*) {
  return path;
}

bool readExternalFile(std::vector<unsigned char>* out, std::string* error, const std::string& path,
                      void* userData) {
  auto& files = *static_cast<ExternalFiles*>(userData);
  std::error_code ec;
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(path, ec);
  const auto relative = resolved.lexically_relative(files.folder);
  if (ec || relative.empty() || *relative.begin() == "..") {
    *error = "'" + path + "' is outside the model's folder (absolute, '..' or a symbolic link)";
    return false;
  }
  if (!std::filesystem::is_regular_file(resolved, ec)) {
    *error = "'" + path + "' is not a regular file";
    return false;
  }
  const auto size = std::filesystem::file_size(resolved, ec);
  if (ec || size > files.bytesLeft) {
    *error = "'" + path + "' would exceed illum's limit of " +
             std::to_string(kMaxSceneFileBytes >> 20) + " MiB per scene";
    return false;
  }
  files.bytesLeft -= size;
  std::ifstream file(resolved, std::ios::binary);
  out->resize(size);
  if (!file.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
    *error = "'" + path + "' cannot be read";
    return false;
  }
  return true;
}

bool refuseWrite(std::string* error, const std::string&, const std::vector<unsigned char>&, void*) {
  *error = "illum never writes through the glTF reader";
  return false;
}

// tinygltf would decode images with stb; illum never uses them, so they are not decoded.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}

std::string firstLine(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

}  // namespace

Expected<Scene> loadGltfScene(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) return Error{ErrorKind::FileNotFound, name, "no such file"};
  if (!std::filesystem::is_regular_file(status))
    return Error{ErrorKind::FileUnreadable, name, "not a regular file"};
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return Error{ErrorKind::FileUnreadable, name, ec.message()};
  if (size > kMaxSceneFileBytes)
    return Error{
        ErrorKind::BadScene, name,
        "larger than illum's limit of " + std::to_string(kMaxSceneFileBytes >> 20) + " MiB"};
  std::ifstream file(path, std::ios::binary);
  if (!file) return Error{ErrorKind::FileUnreadable, name, "cannot be opened for reading"};
  std::string bytes(size, '\0');
  if (!file.read(bytes.data(), std::streamsize(size)))
    return Error{ErrorKind::FileUnreadable, name, "read failed"};
  return parseGltfScene(bytes, std::filesystem::absolute(path).parent_path(), name);
}

Expected<Scene> parseGltfScene(const std::string& bytes, const std::filesystem::path& folder,
                               const std::string& name) {
  if (bytes.empty()) return Error{ErrorKind::BadJson, name, "file is empty"};
  if (bytes.size() > kMaxSceneFileBytes)
    return Error{
        ErrorKind::BadScene, name,
        "larger than illum's limit of " + std::to_string(kMaxSceneFileBytes >> 20) + " MiB"};
  const auto size = bytes.size();
  std::error_code ec;
  ExternalFiles externalFiles{std::filesystem::weakly_canonical(folder, ec)};
  externalFiles.bytesLeft -= size;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImage, nullptr);
  loader.SetFsCallbacks(
      {externalFileExists, keepPath, readExternalFile, refuseWrite, &externalFiles});
  tinygltf::Model model;
  std::string error, warning;
  const std::string baseDir = folder.string();
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool isBinary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  bool loaded = false;
  try {
    loaded = isBinary ? loader.LoadBinaryFromMemory(&model, &error, &warning, data, unsigned(size),
                                                    baseDir)
                      : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(),
                                                   unsigned(size), baseDir);
  } catch (const std::exception& exception) {
    // tinygltf 2.7 throws on some malformed files (bad_alloc on a malformed percent-encoded
    // image URI, for one): a bad file, not a crash.
    return Error{ErrorKind::BadScene, name,
                 std::string("cannot be parsed (") + exception.what() + ")"};
  }
  if (!loaded) {
    const bool syntax =
        error.find("JSON") != std::string::npos || error.find("json") != std::string::npos;
    return Error{syntax ? ErrorKind::BadJson : ErrorKind::BadScene, name,
                 error.empty() ? "not a glTF 2.0 file" : firstLine(error)};
  }
  if (model.asset.version.rfind("2.", 0) != 0)
    return Error{ErrorKind::BadScene, name,
                 "asset.version is '" + model.asset.version + "', illum reads glTF 2.x"};

  Scene scene;
  if (auto fault = Reader(model, scene).read()) return Error{fault->kind, name, fault->message};
  return scene;
}

}  // namespace illum
