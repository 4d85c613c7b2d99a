// SPDX-License-Identifier: MIT
#include "scene/scene.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace illum {

void Bounds::add(glm::dvec3 point) {
  min = glm::min(min, point);
  max = glm::max(max, point);
}

Bounds worldBounds(const Scene& scene) {
  Bounds bounds;
  for (const Draw& draw : scene.draws)
    for (const glm::vec3& position : scene.meshes[draw.mesh].positions)
      bounds.add(glm::dvec3(draw.worldFromLocal * glm::dvec4(glm::dvec3(position), 1.0)));
  return bounds;
}

LightsInView lightsInView(const Scene& scene, const glm::dmat4& view) {
  LightsInView out;
  for (const Light& light : scene.lights) {
    lighting::LightShape shape;
    shape.type = light.type;
    shape.inverseSquare = scene.lightFalloff == LightFalloff::Gltf;
    shape.direction = glm::normalize(glm::dvec3(view * glm::dvec4(light.directionWorld, 0.0)));
    shape.range = light.range.value_or(0.0);
    if (light.type == lighting::LightType::Spot) {
      const double inner = std::cos(light.innerConeAngle), outer = std::cos(light.outerConeAngle);
      shape.coneScale = 1.0 / std::max(inner - outer, 0.001);
      shape.coneOffset = -outer * shape.coneScale;
    }
    out.lights.push_back(
        {glm::dvec3(view * glm::dvec4(light.positionWorld, 1.0)), light.radiance()});
    out.shapes.push_back(shape);
  }
  return out;
}

namespace {

double srgbDecoded(std::uint8_t byte) {
  const double c = byte / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// A texel index of a row or column of `size` texels, wrapped as glTF's sampler says. In double
// until it is in range: a coordinate of 1e7 on a wide texture is past int.
int wrapped(double index, int size, int mode) {
  if (mode == 0x812F) return int(std::clamp(index, 0.0, size - 1.0));  // CLAMP_TO_EDGE
  const double period = mode == 0x8370 ? 2.0 * size : size;            // MIRRORED_REPEAT: 2 copies
  double m = std::fmod(index, period);
  if (m < 0.0) m += period;
  const int i = int(m);
  return i < size ? i : int(period) - 1 - i;
}

}  // namespace

glm::dvec3 sampleTexture(const Texture& texture, glm::dvec2 uv) {
  const auto texel = [&](double i, double j) {
    const std::uint8_t* p =
        &texture.rgba[4 * (std::size_t(wrapped(j, texture.height, texture.wrapT)) * texture.width +
                           std::size_t(wrapped(i, texture.width, texture.wrapS)))];
    return glm::dvec3(srgbDecoded(p[0]), srgbDecoded(p[1]), srgbDecoded(p[2]));
  };
  const double x = uv.x * texture.width, y = uv.y * texture.height;
  if (texture.magFilter == 0x2600) return texel(std::floor(x), std::floor(y));  // NEAREST
  const double fx = x - 0.5, fy = y - 0.5;
  const double i = std::floor(fx), j = std::floor(fy);
  const double a = fx - i, b = fy - j;
  return (1.0 - a) * (1.0 - b) * texel(i, j) + a * (1.0 - b) * texel(i + 1, j) +
         (1.0 - a) * b * texel(i, j + 1) + a * b * texel(i + 1, j + 1);
}

bool hasShapedLights(const Scene& scene) {
  if (scene.lights.empty()) return false;
  return scene.lightFalloff == LightFalloff::Gltf ||
         std::any_of(scene.lights.begin(), scene.lights.end(),
                     [](const Light& light) { return light.type != lighting::LightType::Point; });
}

Light addedLight(const Scene& scene) {
  const Bounds bounds = worldBounds(scene);
  const glm::dvec3 center = bounds.empty() ? glm::dvec3(0.0) : bounds.center();
  const double size = bounds.empty() ? 1.0 : glm::length(bounds.max - bounds.min);
  const std::size_t k = scene.lights.size();
  const double angle = double(k) * 2.39996322972865332;  // the golden angle, radians
  static const glm::dvec3 kColours[] = {
      {1.0, 1.0, 1.0}, {1.0, 0.75, 0.5}, {0.5, 0.75, 1.0}, {0.7, 1.0, 0.6}, {1.0, 0.6, 0.9}};
  Light light;
  light.name = "light " + std::to_string(k);
  light.positionWorld =
      center + size * glm::dvec3(0.6 * std::sin(angle), 0.8, 0.6 * std::cos(angle));
  light.color = kColours[k % 5];
  light.intensity = 0.5;
  return light;
}

std::optional<std::string> shadingRangeFault(const Scene& scene) {
  const auto number = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", x);
    return std::string(text);
  };
  const auto largest = [](glm::dvec3 v) { return std::max({v.x, v.y, v.z}); };
  const auto farthest = [](glm::dvec3 v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  };
  const std::string coordinates = " beyond " + number(kMaxCoordinate) +
                                  ", where the shaders' squared distances leave float's range";
  double lightSum = 0.0;
  for (std::size_t j = 0; j < scene.lights.size(); ++j) {
    const Light& light = scene.lights[j];
    const std::string where = "light " + std::to_string(j) + " ('" + light.name + "')";
    if (!(farthest(light.positionWorld) <= kMaxCoordinate))
      return where + ": its position has a coordinate" + coordinates;
    const double radiance = largest(light.radiance());
    if (!(radiance <= kMaxRadiance))
      return where + ": colour times intensity is " + number(radiance) + ", beyond " +
             number(kMaxRadiance);
    // Under glTF's falloff a surface 0.1 from the light gets 1 / 0.01 of its intensity.
    lightSum +=
        radiance *
        (scene.lightFalloff == LightFalloff::Gltf ? 1.0 / lighting::kMinFalloffDistance2 : 1.0);
  }
  if (const Bounds bounds = worldBounds(scene);
      !bounds.empty() && !(std::max(farthest(bounds.min), farthest(bounds.max)) <= kMaxCoordinate))
    return "the meshes, placed by their nodes, reach a coordinate" + coordinates;
  if (scene.camera && !(farthest(glm::dvec3(scene.camera->worldFromCamera[3])) <= kMaxCoordinate))
    return "the camera's position has a coordinate" + coordinates;
  if (!(largest(scene.ambient) <= kMaxShadingValue))
    return "the ambient intensity " + number(largest(scene.ambient)) + " is beyond " +
           number(kMaxShadingValue);
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    const lighting::MaterialConstants& c = scene.materials[m].constants;
    const double factor = c.normalized ? (c.shininess + 2.0) / (2.0 * lighting::kPi) : 1.0;
    const double brightest =
        c.kAmbient * largest(scene.ambient) + lightSum * (c.kDiffuse + c.kSpecular * factor);
    if (!(brightest <= kMaxRadiance))
      return "materials[" + std::to_string(m) + "]: its brightest value, k_a I_a + " +
             "sum of I_in (k_d + k_s f(n)), is " + number(brightest) +
             " with these lights, beyond " + number(kMaxRadiance) +
             " (float overflows in the shaders)";
  }
  return std::nullopt;
}

Camera sceneCamera(const Scene& scene) {
  if (scene.camera) return *scene.camera;
  // Look at the bounding sphere from the front and a little above, far enough to see all of
  // it with the default field of view.
  Camera camera;
  const Bounds bounds = worldBounds(scene);
  const glm::dvec3 center = bounds.empty() ? glm::dvec3(0.0) : bounds.center();
  const double radius =
      bounds.empty() ? 1.0 : std::max(0.5 * glm::length(bounds.max - bounds.min), 1e-3);
  const double distance = 1.1 * radius / std::sin(0.5 * camera.yfov);
  const glm::dvec3 eye = center + distance * glm::normalize(glm::dvec3(0.0, 0.35, 1.0));
  camera.worldFromCamera = glm::inverse(glm::lookAt(eye, center, glm::dvec3(0.0, 1.0, 0.0)));
  camera.znear = std::max(distance - 2.0 * radius, distance * 1e-3);
  camera.zfar = distance + 2.0 * radius;
  return camera;
}

double leastZnear(const Scene& scene, const Camera& camera) {
  const Bounds bounds = worldBounds(scene);
  if (camera.projection == Camera::Projection::Orthographic || bounds.empty()) return 0.0;
  const glm::dvec3 eye(camera.worldFromCamera[3]);
  double farthest = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 at(corner & 1 ? bounds.max.x : bounds.min.x,
                        corner & 2 ? bounds.max.y : bounds.min.y,
                        corner & 4 ? bounds.max.z : bounds.min.z);
    farthest = std::max(farthest, glm::length(at - eye));
  }
  if (camera.zfar) farthest = std::min(farthest, *camera.zfar);
  return std::ldexp(farthest, -16);
}

Camera orbited(const Camera& camera, glm::dvec3 center, double angleRadians) {
  Camera result = camera;
  const glm::dmat4 orbit = glm::translate(glm::dmat4(1.0), center) *
                           glm::rotate(glm::dmat4(1.0), angleRadians, glm::dvec3(0.0, 1.0, 0.0)) *
                           glm::translate(glm::dmat4(1.0), -center);
  result.worldFromCamera = orbit * camera.worldFromCamera;
  return result;
}

glm::dmat4 viewFromWorld(const Camera& camera) {
  return glm::inverse(camera.worldFromCamera);
}

glm::dmat4 clipFromView(const Camera& camera, double aspect) {
  const double n = camera.znear;
  if (camera.projection == Camera::Projection::Orthographic) {
    const double f = camera.zfar.value_or(n + 1000.0);
    const double ymag = camera.ymag;
    return glm::ortho(-ymag * aspect, ymag * aspect, -ymag, ymag, n, f);
  }
  if (camera.zfar) return glm::perspective(camera.yfov, aspect, n, *camera.zfar);
  // glTF's infinite projection: the limit of glm::perspective as zfar goes to infinity.
  const double t = std::tan(0.5 * camera.yfov);
  glm::dmat4 m(0.0);
  m[0][0] = 1.0 / (aspect * t);
  m[1][1] = 1.0 / t;
  m[2][2] = -1.0;
  m[2][3] = -1.0;
  m[3][2] = -2.0 * n;
  return m;
}

void computeNormals(Mesh& mesh) {
  std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    const glm::dvec3 pa(mesh.positions[a]), pb(mesh.positions[b]), pc(mesh.positions[c]);
    // The cross product's length is twice the area: summing it weights by area, and a
    // zero-area face adds nothing.
    const glm::dvec3 areaNormal = glm::cross(pb - pa, pc - pa);
    sums[a] += areaNormal;
    sums[b] += areaNormal;
    sums[c] += areaNormal;
  }
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t v = 0; v < sums.size(); ++v)
    mesh.normals[v] = glm::vec3(lighting::safeNormalize(sums[v], glm::dvec3(0.0)));
}

}  // namespace illum
