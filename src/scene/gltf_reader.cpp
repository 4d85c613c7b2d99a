// SPDX-License-Identifier: MIT
//
// A parsed glTF model into illum's plain Scene, every index, range and type checked on the way,
// so nothing downstream sees a half-valid file.
#include "scene/gltf_reader.h"

#include "core/decimal.h"
#include "scene/gltf_reader_parts.h"

#include "scene/gltf_loader.h"

#include "image/png.h"
#include "scene/gltf_accessors.h"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <tuple>

namespace illum {
namespace gltf_reading {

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

// Depth-first, in the order a recursive walk would take, with an explicit stack: a hierarchy
// ten thousand nodes deep is a valid file, not a stack overflow.
Status Reader::readNodes(const std::vector<int>& roots) {
  constexpr int kNone = -1;
  std::vector<int> parent(model_.nodes.size(), kNone);
  std::vector<bool> visited(model_.nodes.size(), false);
  struct Pending {
    int index;
    int parent;
    glm::dmat4 parentWorld;
  };
  std::vector<Pending> stack;
  for (auto root = roots.rbegin(); root != roots.rend(); ++root)
    stack.push_back({*root, kNone, glm::dmat4(1.0)});
  while (!stack.empty()) {
    const Pending next = stack.back();
    stack.pop_back();
    const std::string where = element("nodes", next.index);
    if (next.index < 0 || std::size_t(next.index) >= model_.nodes.size())
      return Error{ErrorKind::BadScene, "", where + ": does not exist"};
    if (visited[next.index]) {
      for (int ancestor = next.parent; ancestor != kNone; ancestor = parent[ancestor])
        if (ancestor == next.index)
          return Error{ErrorKind::BadScene, "", where + ": is its own ancestor"};
      return Error{ErrorKind::BadScene, "", where + ": has more than one parent"};
    }
    visited[next.index] = true;
    parent[next.index] = next.parent;
    const glm::dmat4 world = next.parentWorld * localTransform(model_.nodes[next.index]);
    if (!allFinite(world))
      return Error{ErrorKind::BadScene, "", where + ": transform is not finite"};
    if (Status status = readNode(next.index, world); !status) return status;
    const std::vector<int>& children = model_.nodes[next.index].children;
    for (auto child = children.rbegin(); child != children.rend(); ++child)
      stack.push_back({*child, next.index, world});
  }
  return success();
}

Status Reader::readNode(int index, const glm::dmat4& world) {
  const std::string where = element("nodes", index);
  const tinygltf::Node& node = model_.nodes[index];
  if (node.mesh >= 0) {
    if (std::size_t(node.mesh) >= model_.meshes.size())
      return Error{ErrorKind::BadScene, "",
                   where + ": mesh " + std::to_string(node.mesh) + " does not exist"};
    for (std::size_t p = 0; p < model_.meshes[node.mesh].primitives.size(); ++p)
      if (Status status = readPrimitive(node.mesh, int(p), world); !status) return status;
  }
  if (node.camera >= 0 && !scene_.camera)
    if (Status status = readCamera(node.camera, world); !status) return status;
  if (node.extensions.count("KHR_lights_punctual"))
    if (Status status = readLight(index, world); !status) return status;
  return success();
}

// How many triangle-list indices n indices of a mode become.
std::size_t triangleIndexCount(int mode, std::size_t n) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return n / 3 * 3;
  return n < 3 ? 0 : 3 * (n - 2);
}

std::vector<std::uint32_t> trianglesFrom(int mode, std::vector<std::uint32_t> indices) {
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    indices.resize(triangleIndexCount(mode, indices.size()));
    return indices;
  }
  std::vector<std::uint32_t> triangles;
  triangles.reserve(triangleIndexCount(mode, indices.size()));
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

// A normal as the shaders can use it, or nullopt when it has no direction. Normals of
// ordinary length are kept as stored (the shaders normalize, and a round trip stays exact);
// one whose squared length would overflow or underflow in float, like (3e38, 3e38, 3e38), is
// scaled by its largest component before it is normalized.
std::optional<glm::vec3> usableNormal(const glm::vec3& stored) {
  const double largest = std::max(
      {std::abs(double(stored.x)), std::abs(double(stored.y)), std::abs(double(stored.z))});
  if (!std::isfinite(largest) || largest == 0.0) return std::nullopt;
  if (largest >= 1e-3 && largest <= 1e3) return stored;
  return glm::vec3(glm::normalize(glm::dvec3(stored) / largest));
}

Status Reader::readNormals(const tinygltf::Primitive& primitive, const std::string& where,
                           Mesh& mesh) {
  const auto normal = primitive.attributes.find("NORMAL");
  if (normal == primitive.attributes.end()) {
    note("no-normals", where + ": has no normals; computed from the faces");
    computeNormals(mesh);
    return success();
  }
  std::vector<float> values;
  if (Status status = accessors_.readFloats(normal->second, 3, values); !status) return status;
  if (values.size() != 3 * mesh.positions.size())
    return Error{ErrorKind::BadScene, "", where + ": NORMAL and POSITION counts differ"};
  bool repair = false;
  mesh.normals.reserve(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto usable = usableNormal({values[3 * v], values[3 * v + 1], values[3 * v + 2]});
    repair = repair || !usable;
    mesh.normals.push_back(usable.value_or(glm::vec3(0.0f)));
  }
  if (repair) {
    note("zero-normals", where + ": zero or non-finite normals; recomputed from the faces");
    computeNormals(mesh);
  }
  return success();
}

Status Reader::readPrimitive(int meshIndex, int primitiveIndex, const glm::dmat4& world) {
  const tinygltf::Primitive& primitive = model_.meshes[meshIndex].primitives[primitiveIndex];
  const std::string where =
      element("meshes", meshIndex) + "." + element("primitives", primitiveIndex);
  if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      primitive.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    note("not-triangles", where + ": points and lines are not lit surfaces; skipped");
    return success();
  }
  const auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end())
    return Error{ErrorKind::BadScene, "", where + ": has no POSITION attribute"};

  // Both budgets are checked on the counts, before anything is allocated for them.
  std::size_t vertexCount = 0, indexCount = 0;
  if (Status status = accessors_.count(position->second, vertexCount); !status) return status;
  if (primitive.indices >= 0) {
    if (Status status = accessors_.count(primitive.indices, indexCount); !status) return status;
  } else {
    indexCount = vertexCount;
  }
  if (vertexCount > kMaxSceneVertices - vertexTotal_)
    return Error{ErrorKind::BadScene, "",
                 where + ": the scene exceeds illum's limit of " +
                     std::to_string(kMaxSceneVertices) + " vertices"};
  if (triangleIndexCount(primitive.mode, indexCount) > kMaxSceneIndices - indexTotal_)
    return Error{ErrorKind::BadScene, "",
                 where + ": the scene exceeds illum's limit of " +
                     std::to_string(kMaxSceneIndices) + " indices"};
  vertexTotal_ += vertexCount;
  indexTotal_ += triangleIndexCount(primitive.mode, indexCount);

  Mesh mesh;
  std::vector<float> values;
  if (Status status = accessors_.readFloats(position->second, 3, values); !status) return status;
  for (float v : values)
    if (!std::isfinite(v))
      return Error{ErrorKind::BadScene, "",
                   element("accessors", position->second) + ": position is not finite"};
  mesh.positions.reserve(vertexCount);
  for (std::size_t v = 0; v < vertexCount; ++v)
    mesh.positions.emplace_back(values[3 * v], values[3 * v + 1], values[3 * v + 2]);

  std::vector<std::uint32_t> indices;
  if (primitive.indices >= 0) {
    if (Status status = accessors_.readIndices(primitive.indices, vertexCount, indices); !status)
      return status;
  } else {
    indices.resize(vertexCount);
    for (std::size_t v = 0; v < vertexCount; ++v) indices[v] = std::uint32_t(v);
  }
  mesh.indices = trianglesFrom(primitive.mode, std::move(indices));
  if (Status status = readNormals(primitive, where, mesh); !status) return status;

  std::size_t material = 0;
  if (primitive.material < 0) {
    material = defaultMaterial();
  } else if (std::size_t(primitive.material) < model_.materials.size()) {
    material = std::size_t(primitive.material);
  } else {
    return Error{ErrorKind::BadScene, "",
                 where + ": material " + std::to_string(primitive.material) + " does not exist"};
  }
  if (Status status = readBaseColorInputs(primitive, material, where, mesh); !status) return status;
  scene_.meshes.push_back(std::move(mesh));
  scene_.draws.push_back({scene_.meshes.size() - 1, material, world});
  return success();
}

Status Reader::readLight(int nodeIndex, const glm::dmat4& world) {
  const std::string where = element("nodes", nodeIndex) + ".extensions.KHR_lights_punctual";
  const Value& extension = model_.nodes[nodeIndex].extensions.at("KHR_lights_punctual");
  if (!extension.Has("light") || !extension.Get("light").IsInt())
    return Error{ErrorKind::BadScene, "", where + ": expected an integer 'light'"};
  const int index = extension.Get("light").Get<int>();
  if (index < 0 || std::size_t(index) >= model_.lights.size())
    return Error{ErrorKind::BadScene, "",
                 where + ": light " + std::to_string(index) + " does not exist"};
  const tinygltf::Light& source = model_.lights[index];
  const std::string lightWhere = element("lights", index);
  Light light;
  if (source.type == "spot") {
    light.type = lighting::LightType::Spot;
    light.innerConeAngle = source.spot.innerConeAngle;
    light.outerConeAngle = source.spot.outerConeAngle;
    if (!(light.innerConeAngle < light.outerConeAngle))
      return Error{ErrorKind::BadScene, "",
                   lightWhere + ".spot: innerConeAngle must be less than outerConeAngle"};
  } else if (source.type == "directional") {
    light.type = lighting::LightType::Directional;
  } else if (source.type != "point") {
    return Error{ErrorKind::BadScene, "",
                 lightWhere + ".type: expected \"point\", \"spot\" or \"directional\", got \"" +
                     source.type + "\""};
  }
  if (scene_.lights.size() == kMaxLights) {
    note("too-many-lights",
         lightWhere + ": more than " + std::to_string(kMaxLights) + " lights; skipped");
    return success();
  }
  light.name = source.name;
  light.positionWorld = glm::dvec3(world[3]);
  // The light points down its node's -Z; scale does not change a direction.
  const glm::dvec3 direction = -glm::dvec3(world[2]);
  if (light.type != lighting::LightType::Point) {
    if (!(glm::length(direction) > 0.0))
      return Error{ErrorKind::BadScene, "",
                   where + ": the node's transform is singular, so the light has no direction"};
    light.directionWorld = glm::normalize(direction);
  }
  // Below 1e-18 a range's square leaves float's normal numbers, and the GPU would read it as
  // no range at all; at 1e-18 the light is as dark everywhere as the file asks.
  if (source.range > 0.0 && light.type != lighting::LightType::Directional)
    light.range = std::max(source.range, 1e-18);
  if (source.color.size() == 3) light.color = {source.color[0], source.color[1], source.color[2]};
  light.intensity = source.intensity;
  if (light.intensity < 0.0 || glm::any(glm::lessThan(light.color, glm::dvec3(0.0))))
    return Error{ErrorKind::BadValue, "", lightWhere + ": negative color or intensity"};
  scene_.lights.push_back(light);
  return success();
}

Status Reader::readCamera(int cameraIndex, const glm::dmat4& world) {
  const std::string where = element("cameras", cameraIndex);
  if (std::size_t(cameraIndex) >= model_.cameras.size())
    return Error{ErrorKind::BadScene, "", where + ": does not exist"};
  const tinygltf::Camera& source = model_.cameras[cameraIndex];
  Camera camera;
  // A camera's node may carry scale; the view must not, or lighting would be distorted.
  for (int c = 0; c < 3; ++c) {
    const glm::dvec3 axis(world[c]);
    const double length = glm::length(axis);
    if (!(length > 0.0))
      return Error{ErrorKind::BadScene, "", where + ": node transform is singular"};
    camera.worldFromCamera[c] = glm::dvec4(axis / length, 0.0);
  }
  camera.worldFromCamera[3] = world[3];
  if (source.type == "orthographic") {
    camera.projection = Camera::Projection::Orthographic;
    camera.ymag = source.orthographic.ymag;
    camera.znear = source.orthographic.znear;
    camera.zfar = source.orthographic.zfar;
    if (!(camera.ymag > 0.0) || !(*camera.zfar > camera.znear))
      return Error{ErrorKind::BadScene, "", where + ": needs ymag > 0 and zfar > znear"};
  } else {
    camera.yfov = source.perspective.yfov;
    camera.znear = source.perspective.znear;
    if (source.perspective.zfar > 0.0) camera.zfar = source.perspective.zfar;
    if (!(camera.yfov > 0.0 && camera.yfov < lighting::kPi) || !(camera.znear > 0.0) ||
        (camera.zfar && !(*camera.zfar > camera.znear)))
      return Error{ErrorKind::BadScene, "", where + ": needs 0 < yfov < pi and 0 < znear < zfar"};
  }
  scene_.camera = camera;
  return success();
}

// scenes[].extras.illum.lights: how the lights fall off. A file that does not say is lit as
// KHR_lights_punctual says, since it was not written for the lecture notes; but a scene with
// extras.illum and no "lights" was written for illum (every saved scene before the key
// existed), so it keeps the lecture notes' lights.
Status readLightFalloff(const Model& model, int sceneIndex, LightFalloff& falloff) {
  falloff = LightFalloff::Gltf;
  if (sceneIndex < 0) return success();
  const Value& extras = model.scenes[sceneIndex].extras;
  if (!extras.Has("illum")) return success();
  falloff = LightFalloff::Lecture;
  if (!extras.Get("illum").Has("lights")) return success();
  const Value& value = extras.Get("illum").Get("lights");
  const std::string name = value.IsString() ? value.Get<std::string>() : "";
  if (name != "lecture" && name != "gltf")
    return Error{ErrorKind::BadScene, "",
                 element("scenes", sceneIndex) +
                     ".extras.illum.lights: expected \"lecture\" or \"gltf\", got \"" + name +
                     "\""};
  falloff = name == "lecture" ? LightFalloff::Lecture : LightFalloff::Gltf;
  return success();
}

Status readAmbient(const Model& model, int sceneIndex, glm::dvec3& ambient) {
  if (sceneIndex < 0) return success();
  const Value& extras = model.scenes[sceneIndex].extras;
  if (!extras.Has("illum") || !extras.Get("illum").Has("ambient")) return success();
  const std::string where = element("scenes", sceneIndex) + ".extras.illum.ambient";
  const Value& value = extras.Get("illum").Get("ambient");
  if (value.IsNumber()) {
    ambient = glm::dvec3(value.GetNumberAsDouble());
  } else if (value.IsArray() && value.ArrayLen() == 3 && value.Get(0).IsNumber() &&
             value.Get(1).IsNumber() && value.Get(2).IsNumber()) {
    ambient = {value.Get(0).GetNumberAsDouble(), value.Get(1).GetNumberAsDouble(),
               value.Get(2).GetNumberAsDouble()};
  } else {
    return Error{ErrorKind::BadScene, "", where + ": expected a number or an array of 3 numbers"};
  }
  if (glm::any(glm::lessThan(ambient, glm::dvec3(0.0))))
    return Error{ErrorKind::BadValue, "", where + ": must not be negative"};
  return success();
}

Status Reader::read() {
  if (Status status = readMaterials(); !status) return status;
  int sceneIndex = model_.defaultScene;
  if (sceneIndex >= int(model_.scenes.size()))
    return Error{ErrorKind::BadScene, "",
                 "scene " + std::to_string(sceneIndex) + " does not exist"};
  if (sceneIndex < 0 && !model_.scenes.empty()) sceneIndex = 0;
  if (Status status = readAmbient(model_, sceneIndex, scene_.ambient); !status) return status;
  if (sceneIndex >= 0 && model_.scenes[sceneIndex].extras.Has("illum"))
    for (const std::string& key : model_.scenes[sceneIndex].extras.Get("illum").Keys())
      if (key != "ambient" && key != "lights")  // a misspelt key would be ignored in silence
        note("unknown-key",
             element("scenes", sceneIndex) + ".extras.illum: unknown key '" + key + "', ignored");
  if (Status status = readLightFalloff(model_, sceneIndex, scene_.lightFalloff); !status)
    return status;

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
  if (Status status = readNodes(roots); !status) return status;
  for (const tinygltf::Material& material : model_.materials)
    if (material.emissiveFactor != std::vector<double>{0.0, 0.0, 0.0}) {
      note("emissive", "emissiveFactor is not in the model; ignored");
      break;
    }
  for (const tinygltf::Material& material : model_.materials)
    if (material.alphaMode != "OPAQUE") {
      note("alpha", "alphaMode " + material.alphaMode +
                        " is not in the model (no transparency, no cut-outs); drawn opaque");
      break;
    }
  if (!model_.animations.empty())
    note("animations", "animations are ignored: frames are still poses");
  if (!model_.skins.empty())
    note("skins", "skins are ignored: meshes are drawn in their bind pose");
  if (scene_.draws.empty()) note("empty", "the scene has no triangles to draw");
  keepWhatTheGpuResolves();
  if (auto fault = shadingRangeFault(scene_)) return Error{ErrorKind::BadValue, "", *fault};
  notes_.appendTo(scene_.warnings);
  return success();
}

// What the GPU cannot hold is changed here, with a note, so that every renderer and the CPU
// reference draw the same scene: a znear the depth buffer cannot resolve at the scene's distance
// (which drops the geometry in silence), a shininess below the smallest normal float (which the
// GPU reads as 0: a lobe of 1 where it must be 0).
void Reader::keepWhatTheGpuResolves() {
  if (scene_.camera)
    if (const double least = leastZnear(scene_, *scene_.camera); scene_.camera->znear < least) {
      note("znear", "the camera's znear " + decimalText(scene_.camera->znear) +
                        " is too small for a 24-bit depth buffer at the scene's distance; " +
                        decimalText(least) + " used");
      scene_.camera->znear = least;
    }
  // The lobe's limit as n falls to 0 is max(cos, 0)^n, 1 where the cosine is positive and 0
  // elsewhere: FLT_MIN draws that, while the 0 the GPU would read draws 1 everywhere.
  const double smallest = double(std::numeric_limits<float>::min());
  for (Material& material : scene_.materials)
    if (double& n = material.constants.shininess; n > 0.0 && n < smallest) {
      note("shininess",
           "material '" + material.name + "': shininess " + decimalText(n) +
               " is below the smallest normal float, which the GPU reads as 0 (another "
               "lobe); " +
               decimalText(smallest) + " used");
      n = smallest;
    }
}

}  // namespace gltf_reading

Status readGltfModel(const tinygltf::Model& model, Scene& scene) {
  return gltf_reading::Reader(model, scene).read();
}

}  // namespace illum
