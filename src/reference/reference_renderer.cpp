// SPDX-License-Identifier: MIT
#include "reference/reference_renderer.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace illum::reference {
namespace {

using glm::dvec3;

// Moller-Trumbore; returns t along origin + t direction, or nothing.
bool intersect(dvec3 origin, dvec3 direction, dvec3 a, dvec3 b, dvec3 c, double& t, double& u,
               double& v) {
  const dvec3 edge1 = b - a, edge2 = c - a;
  const dvec3 p = glm::cross(direction, edge2);
  const double determinant = glm::dot(edge1, p);
  if (std::abs(determinant) < 1e-300) return false;
  const double inverse = 1.0 / determinant;
  const dvec3 s = origin - a;
  u = glm::dot(s, p) * inverse;
  if (u < 0.0 || u > 1.0) return false;
  const dvec3 q = glm::cross(s, edge1);
  v = glm::dot(direction, q) * inverse;
  if (v < 0.0 || u + v > 1.0) return false;
  t = glm::dot(edge2, q) * inverse;
  return t >= 0.0;
}

}  // namespace

std::uint8_t toByte(double value) {
  return std::uint8_t(std::lround(255.0 * std::clamp(value, 0.0, 1.0)));
}

ViewSpace toViewSpace(const Scene& scene, const Camera& camera, ShadingModel model, int width,
                      int height) {
  const lighting::Lobe lobe = programInfo(model).lobe;
  ViewSpace out;
  const glm::dmat4 view = viewFromWorld(camera);
  out.projection = clipFromView(camera, double(width) / height);
  out.unproject = glm::inverse(out.projection);
  out.perspective = camera.projection == Camera::Projection::Perspective;
  out.width = width;
  out.height = height;
  LightsInView lights = lightsInView(scene, view);
  out.lights = std::move(lights.lights);
  out.shapes = std::move(lights.shapes);

  for (const Draw& draw : scene.draws) {
    const Mesh& mesh = scene.meshes[draw.mesh];
    const Material& material = scene.materials[draw.material];
    const glm::dmat4 viewFromLocal = view * draw.worldFromLocal;
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(viewFromLocal)));
    const bool inputs = hasBaseColorInputs(scene, draw);
    ViewSpaceDraw drawn;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const dvec3 position(viewFromLocal * glm::dvec4(dvec3(mesh.positions[i]), 1.0));
      const dvec3 V = lighting::viewDirection(position);
      const dvec3 N = lighting::shadingNormal(normalMatrix * dvec3(mesh.normals[i]), V);
      drawn.positions.push_back(position);
      drawn.normals.push_back(N);
      const auto lit = [&](const lighting::MaterialConstants& constants, dvec3 normal) {
        return lighting::illuminateShaped(constants, scene.ambient, out.lights, out.shapes, normal,
                                          V, position, lobe);
      };
      if (inputs) {
        drawn.vertexColors.push_back(mesh.colors.empty() ? dvec3(1.0)
                                                         : dvec3(glm::dvec4(mesh.colors[i])));
        drawn.texCoords.push_back(
            mesh.texCoords.empty() ? dvec3(0.0) : dvec3(glm::dvec2(mesh.texCoords[i]), 0.0));
      }
      if (isPerVertex(model) && inputs) {
        // As per_vertex.vert: ambient and diffuse with C = factor times COLOR_0, tinted by the
        // texture per pixel; the highlight apart.
        lighting::MaterialConstants tinted = material.constants, shine = material.constants;
        tinted.baseColor *= drawn.vertexColors.back();
        tinted.kSpecular = 0.0;
        shine.kAmbient = shine.kDiffuse = 0.0;
        drawn.colorsFront.push_back(lit(tinted, N));
        drawn.colorsBack.push_back(lit(tinted, -N));
        drawn.specularFront.push_back(lit(shine, N));
        drawn.specularBack.push_back(lit(shine, -N));
      } else if (isPerVertex(model)) {
        drawn.colorsFront.push_back(lit(material.constants, N));
        drawn.colorsBack.push_back(lit(material.constants, -N));
      }
    }
    out.draws.push_back(std::move(drawn));
  }
  return out;
}

std::vector<Hit> castRays(const Scene& scene, const ViewSpace& space, int left, int top, int right,
                          int bottom) {
  const int width = space.width, height = space.height;
  const int regionWidth = right - left + 1;
  // Rays through pixel centres: from the near plane (NDC z = -1) towards NDC z = 0, which
  // serves perspective, infinite perspective and orthographic cameras alike.
  std::vector<dvec3> origins(std::size_t(regionWidth) * (bottom - top + 1)),
      directions(origins.size());
  for (int y = top; y <= bottom; ++y) {
    for (int x = left; x <= right; ++x) {
      const double ndcX = (x + 0.5) / width * 2.0 - 1.0;
      const double ndcY = 1.0 - (y + 0.5) / height * 2.0;  // row 0 is the top
      const glm::dvec4 nearPoint = space.unproject * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
      const glm::dvec4 midPoint = space.unproject * glm::dvec4(ndcX, ndcY, 0.0, 1.0);
      const dvec3 origin = dvec3(nearPoint) / nearPoint.w;
      const std::size_t i = std::size_t(y - top) * regionWidth + (x - left);
      origins[i] = origin;
      directions[i] = dvec3(midPoint) / midPoint.w - origin;
    }
  }

  // Each triangle visits only the pixels its screen rectangle covers, and keeps the nearest
  // hit: the same result as testing every pixel against every triangle, much faster.
  std::vector<Hit> hits(origins.size());
  for (std::size_t d = 0; d < space.draws.size(); ++d) {
    const Mesh& mesh = scene.meshes[scene.draws[d].mesh];
    const bool doubleSided = scene.materials[scene.draws[d].material].doubleSided;
    const std::vector<dvec3>& p = space.draws[d].positions;
    for (std::size_t tri = 0; tri * 3 + 2 < mesh.indices.size(); ++tri) {
      const dvec3 a = p[mesh.indices[3 * tri]], b = p[mesh.indices[3 * tri + 1]],
                  c = p[mesh.indices[3 * tri + 2]];
      // OpenGL decides facing by winding in window space; for a triangle in front of the
      // eye that is the side of its plane the eye is on.
      const dvec3 faceNormal = glm::cross(b - a, c - a);
      const bool front = space.perspective ? glm::dot(faceNormal, -a) > 0.0 : faceNormal.z > 0.0;
      if (!front && !doubleSided) continue;

      int x0 = left, x1 = right, y0 = top, y1 = bottom;
      bool inFront = true;
      double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
      for (const dvec3& vertex : {a, b, c}) {
        const glm::dvec4 clip = space.projection * glm::dvec4(vertex, 1.0);
        if (clip.w <= 0.0) inFront = false;
        const double sx = (clip.x / clip.w * 0.5 + 0.5) * width;
        const double sy = (0.5 - clip.y / clip.w * 0.5) * height;
        minX = std::min(minX, sx), maxX = std::max(maxX, sx);
        minY = std::min(minY, sy), maxY = std::max(maxY, sy);
      }
      if (inFront) {
        x0 = std::max(x0, int(std::floor(minX)) - 1), x1 = std::min(x1, int(std::ceil(maxX)));
        y0 = std::max(y0, int(std::floor(minY)) - 1), y1 = std::min(y1, int(std::ceil(maxY)));
      }
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const std::size_t i = std::size_t(y - top) * regionWidth + (x - left);
          double t, u, v;
          if (intersect(origins[i], directions[i], a, b, c, t, u, v) && t < hits[i].t)
            hits[i] = {t, int(d), tri, u, v, front};
        }
      }
    }
  }
  return hits;
}

Frame render(const Scene& scene, const Camera& camera, ShadingModel model, int width, int height) {
  const ProgramInfo& program = programInfo(model);
  const lighting::Lobe lobe = program.lobe;
  const ViewSpace space = toViewSpace(scene, camera, model, width, height);
  const std::vector<Hit> hits = castRays(scene, space, 0, 0, width - 1, height - 1);

  Frame frame;
  frame.width = width;
  frame.height = height;
  frame.color.assign(hits.size(), scene.background);
  frame.draw.assign(hits.size(), -1);
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const Hit& hit = hits[i];
    if (hit.draw < 0) continue;
    const ViewSpaceDraw& draw = space.draws[hit.draw];
    const Mesh& mesh = scene.meshes[scene.draws[hit.draw].mesh];
    const std::uint32_t* corner = &mesh.indices[3 * hit.triangle];
    const double w0 = 1.0 - hit.u - hit.v;
    const auto interpolate = [&](const std::vector<dvec3>& values) {
      return w0 * values[corner[0]] + hit.u * values[corner[1]] + hit.v * values[corner[2]];
    };
    frame.draw[i] = hit.draw;
    if (isPerVertex(model)) {
      frame.color[i] = perVertexColorAt(scene, space, hit);
    } else {
      const dvec3 position = interpolate(draw.positions);
      const dvec3 V = lighting::viewDirection(position);
      // As the GLSL: renormalized, or as interpolated for the program that shows that mistake.
      const dvec3 interpolated = interpolate(draw.normals);
      dvec3 N = program.unitNormal ? lighting::shadingNormal(interpolated, V) : interpolated;
      if (!hit.front) N = -N;
      lighting::MaterialConstants constants =
          scene.materials[scene.draws[hit.draw].material].constants;
      constants.baseColor = baseColorAt(scene, space, hit);
      frame.color[i] = lighting::illuminateShaped(constants, scene.ambient, space.lights,
                                                  space.shapes, N, V, position, lobe);
    }
  }
  return frame;
}

bool hasBaseColorInputs(const Scene& scene, const Draw& draw) {
  return scene.materials[draw.material].baseColorTexture.has_value() ||
         !scene.meshes[draw.mesh].colors.empty();
}

dvec3 perVertexColorAt(const Scene& scene, const ViewSpace& space, const Hit& hit) {
  const Draw& sceneDraw = scene.draws[std::size_t(hit.draw)];
  const ViewSpaceDraw& draw = space.draws[std::size_t(hit.draw)];
  const std::uint32_t* corner = &scene.meshes[sceneDraw.mesh].indices[3 * hit.triangle];
  const double w0 = 1.0 - hit.u - hit.v;
  const auto interpolate = [&](const std::vector<dvec3>& values) {
    return w0 * values[corner[0]] + hit.u * values[corner[1]] + hit.v * values[corner[2]];
  };
  dvec3 color = interpolate(hit.front ? draw.colorsFront : draw.colorsBack);
  if (draw.specularFront.empty()) return color;
  const Material& material = scene.materials[sceneDraw.material];
  if (material.baseColorTexture)
    color *= sampleTexture(scene.textures[*material.baseColorTexture],
                           glm::dvec2(interpolate(draw.texCoords)));
  return color + interpolate(hit.front ? draw.specularFront : draw.specularBack);
}

dvec3 baseColorAt(const Scene& scene, const ViewSpace& space, const Hit& hit) {
  const Draw& sceneDraw = scene.draws[std::size_t(hit.draw)];
  const Material& material = scene.materials[sceneDraw.material];
  const ViewSpaceDraw& draw = space.draws[std::size_t(hit.draw)];
  if (draw.vertexColors.empty()) return material.constants.baseColor;
  const std::uint32_t* corner = &scene.meshes[sceneDraw.mesh].indices[3 * hit.triangle];
  const double w0 = 1.0 - hit.u - hit.v;
  const auto interpolate = [&](const std::vector<dvec3>& values) {
    return w0 * values[corner[0]] + hit.u * values[corner[1]] + hit.v * values[corner[2]];
  };
  dvec3 color = material.constants.baseColor * interpolate(draw.vertexColors);
  if (material.baseColorTexture)
    color *= sampleTexture(scene.textures[*material.baseColorTexture],
                           glm::dvec2(interpolate(draw.texCoords)));
  return color;
}

std::vector<bool> interiorPixels(const Frame& frame) {
  std::vector<bool> interior(frame.draw.size(), false);
  for (int y = 1; y + 1 < frame.height; ++y) {
    for (int x = 1; x + 1 < frame.width; ++x) {
      const int center = frame.draw[frame.index(x, y)];
      bool same = center >= 0;
      for (int dy = -1; dy <= 1 && same; ++dy)
        for (int dx = -1; dx <= 1 && same; ++dx)
          same = frame.draw[frame.index(x + dx, y + dy)] == center;
      interior[frame.index(x, y)] = same;
    }
  }
  return interior;
}

}  // namespace illum::reference
