// SPDX-License-Identifier: MIT
//
// A scene as plain data: what the lighting model needs and nothing more. No GL, no glTF types.
#pragma once

#include "lighting/lighting.h"
#include "scene/camera.h"
#include "scene/limits.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace illum {

// An indexed triangle list in its own (local) space, with one unit normal per vertex.
struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;  // three per triangle
  std::vector<glm::vec4> colors;       // glTF's COLOR_0, linear RGBA; empty: none (white)
  std::vector<glm::vec2> texCoords;    // the set the material's baseColorTexture reads

  std::size_t triangleCount() const { return indices.size() / 3; }
};

// A base colour texture and its glTF sampler. The texels are the image's, sRGB-encoded RGBA8,
// row 0 the image's top (glTF's texture coordinate (0, 0) is the top left corner).
struct Texture {
  std::string name;  // "images[2]", or the image's name
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  // OpenGL's enumerants, as glTF stores them.
  int magFilter = 0x2601;              // LINEAR
  int minFilter = 0x2703;              // LINEAR_MIPMAP_LINEAR
  int wrapS = 0x2901, wrapT = 0x2901;  // REPEAT
};

struct Material {
  std::string name;
  lighting::MaterialConstants constants;
  bool doubleSided = false;
  // The model the material means, evaluated per pixel: what --max-error measures a program
  // against (extras.illum.reference). None: either lobe is right, so a lobe swap is free.
  std::optional<lighting::Lobe> reference = lighting::Lobe::Phong;
  // Where the constants came from when the file did not give them (no extras.illum): glTF's
  // pbrMetallicRoughness, mapped as docs/model.md, section 7, says. Empty otherwise.
  std::string derivation{};
  // C = baseColor times this texture (scene.textures) times COLOR_0: glTF's base colour.
  std::optional<std::size_t> baseColorTexture{};
};

// One mesh placed in the world with one material (a glTF primitive under a node).
struct Draw {
  std::size_t mesh = 0;
  std::size_t material = 0;
  glm::dmat4 worldFromLocal{1.0};
};

struct Light {
  Light() = default;
  // The lecture notes' light: a point and its I_in.
  Light(std::string lightName, glm::dvec3 position, glm::dvec3 rgb, double scale)
      : name(std::move(lightName)), positionWorld(position), color(rgb), intensity(scale) {}

  std::string name;
  glm::dvec3 positionWorld{0.0};
  glm::dvec3 color{1.0};
  double intensity = 1.0;  // under glTF's falloff: candela (point, spot) or lux (directional)
  lighting::LightType type = lighting::LightType::Point;
  glm::dvec3 directionWorld{0.0, 0.0, -1.0};    // spot, directional: the node's -Z, unit
  std::optional<double> range;                  // point, spot: where glTF's window (15) ends
  double innerConeAngle = 0.0;                  // spot, radians: full intensity inside
  double outerConeAngle = lighting::kPi / 4.0;  // spot, radians: nothing outside

  glm::dvec3 radiance() const { return color * intensity; }  // I_in of the model
};

// How a scene's lights reach a surface (scenes[].extras.illum.lights).
enum class LightFalloff {
  Lecture,  // the lecture notes: no falloff, I_in = colour times intensity
  Gltf,     // KHR_lights_punctual: inverse square (14) with the range window (15)
};

struct Scene {
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Draw> draws;
  std::vector<Texture> textures;
  std::vector<Light> lights;
  // Lecture for scenes made in illum; a glTF file that does not say gets Gltf.
  LightFalloff lightFalloff = LightFalloff::Lecture;
  std::optional<Camera> camera;
  glm::dvec3 ambient{1.0};  // I_a; with the default k_a = 0.1 a dim grey
  glm::dvec3 background{0.08, 0.08, 0.1};
  std::vector<std::string> warnings;  // things read but not used, repaired or skipped
  std::vector<std::filesystem::path> externalFiles;  // the buffers read beside the glTF file
};

// Why a number of the scene would overflow float on the GPU (an element named: "materials[1]:
// ..."), or nullopt. The loader refuses such scenes, and the viewer never makes one.
std::optional<std::string> shadingRangeFault(const Scene& scene);

Bounds worldBounds(const Scene& scene);

// The CPU reference's texture lookup, in linear RGB: level 0 with the sampler's magnification
// filter (nearest, or bilinear between sRGB-decoded texels, as the GL filters sRGB textures)
// and its wrap modes. Exact where the texture is magnified; where a program minifies it, the
// GL's mipmaps average texels this lookup does not.
glm::dvec3 sampleTexture(const Texture& texture, glm::dvec2 uv);

// The scene's lights in the space of `view` (view space), each with the shape and falloff the
// lighting functions take: what every renderer and the CPU reference hand to the model.
struct LightsInView {
  std::vector<lighting::PointLight> lights;
  std::vector<lighting::LightShape> shapes;  // one per light
};
LightsInView lightsInView(const Scene& scene, const glm::dmat4& view);
// Whether any light needs more than the lecture notes' point light: glTF's falloff, a spot or
// a directional light. The programs then light with illumIlluminateShaped().
bool hasShapedLights(const Scene& scene);

// The light the viewer adds next: above the middle of the scene, each one a golden angle round
// from the one before, in a colour of its own and at half intensity, so that added lights
// neither stack on one spot nor burn the picture out.
Light addedLight(const Scene& scene);

// The camera frame 0 uses: the scene's own, or one that frames its bounding box.
Camera sceneCamera(const Scene& scene);

// The smallest znear at which a 24-bit depth buffer still tells apart depths 1/256 of the
// distance apart at the scene's farthest corner: that distance times 2^-16. A perspective
// projection's depth crowds towards 1 as znear shrinks, until in float everything is at 1 and
// fails the depth test. 0 for an orthographic camera, whose depth is linear.
double leastZnear(const Scene& scene, const Camera& camera);

// Normals from faces, weighted by area; zero-area faces do not contribute. A vertex that no
// face gives a direction keeps a zero normal, which the shaders treat as facing the eye.
void computeNormals(Mesh& mesh);

}  // namespace illum
