// SPDX-License-Identifier: MIT
#include "reference/probe.h"

#include "reference/reference_renderer.h"

#include <glm/geometric.hpp>

#include <cstdio>

namespace illum::reference {

using glm::dvec3;

Probe probePixel(const Scene& scene, const Camera& camera, ShadingModel model, int width,
                 int height, int x, int y) {
  Probe probe;
  probe.x = x, probe.y = y, probe.width = width, probe.height = height, probe.model = model;
  probe.value = scene.background;
  const ProgramInfo& program = programInfo(model);
  const ViewSpace space = toViewSpace(scene, camera, model, width, height);
  const Hit hit = castRays(scene, space, x, y, x, y).front();
  if (hit.draw >= 0) {
    probe.hit = true;
    probe.draw = hit.draw;
    probe.triangle = hit.triangle;
    probe.front = hit.front;
    const ViewSpaceDraw& draw = space.draws[std::size_t(hit.draw)];
    const Mesh& mesh = scene.meshes[scene.draws[std::size_t(hit.draw)].mesh];
    lighting::MaterialConstants material =
        scene.materials[scene.draws[std::size_t(hit.draw)].material].constants;
    material.baseColor = baseColorAt(scene, space, hit);  // glTF's COLOR_0 and texture
    const std::uint32_t* corner = &mesh.indices[3 * hit.triangle];
    const double weights[3] = {1.0 - hit.u - hit.v, hit.u, hit.v};
    // The same expression as render()'s, term for term, so the sums round alike.
    const auto interpolate = [&](const std::vector<dvec3>& values) {
      return weights[0] * values[corner[0]] + weights[1] * values[corner[1]] +
             weights[2] * values[corner[2]];
    };
    probe.position = interpolate(draw.positions);
    probe.V = lighting::viewDirection(probe.position);
    const dvec3 interpolated = interpolate(draw.normals);
    // Per-vertex programs have no per-pixel normal; show the renormalized one, the normal a
    // per-pixel program would shade this point with.
    probe.N = program.unitNormal || isPerVertex(model)
                  ? lighting::shadingNormal(interpolated, probe.V)
                  : interpolated;
    if (!hit.front) probe.N = -probe.N;
    probe.ambient = lighting::ambientTerm(scene.ambient, material.kAmbient, material.baseColor);
    for (std::size_t j = 0; j < space.lights.size(); ++j) {
      const lighting::PointLight& light = space.lights[j];
      ProbeLight terms;
      const dvec3& N = probe.N;
      terms.arriving =
          lighting::lightAttenuation(space.shapes[j], light.position, probe.position, N, terms.L);
      terms.NoL = glm::dot(N, terms.L);
      terms.R = 2.0 * terms.NoL * N - terms.L;
      terms.RoV = glm::dot(terms.R, probe.V);
      const dvec3 halfway = terms.L + probe.V;
      if (glm::dot(halfway, halfway) >= lighting::kMinHalfwayLength2) {
        terms.H = glm::normalize(halfway);
        terms.NoH = glm::dot(N, terms.H);
      }
      const dvec3 intensity = terms.arriving * light.intensity;
      terms.diffuse =
          intensity * lighting::diffuseTerm(terms.NoL, material.kDiffuse, material.baseColor);
      terms.specular = intensity * material.kSpecular *
                       lighting::specularTerm(N, terms.L, probe.V, material.shininess,
                                              material.normalized, program.lobe, material.form);
      probe.lights.push_back(terms);
    }
    probe.perPixel = lighting::illuminateShaped(material, scene.ambient, space.lights, space.shapes,
                                                probe.N, probe.V, probe.position, program.lobe);
    probe.perVertex = isPerVertex(model);
    if (probe.perVertex) {
      const std::vector<dvec3>& colors = hit.front ? draw.colorsFront : draw.colorsBack;
      for (int i = 0; i < 3; ++i)
        probe.vertices[std::size_t(i)] = {corner[i], weights[i], colors[corner[i]]};
      probe.value = perVertexColorAt(scene, space, hit);
    } else {
      probe.value = probe.perPixel;
    }
  }
  for (int c = 0; c < 3; ++c) probe.bytes[std::size_t(c)] = toByte(probe.value[c]);
  return probe;
}

std::vector<std::string> probeLines(const Probe& probe) {
  std::vector<std::string> lines;
  char line[256];
  const auto add = [&](const char* format, auto... values) {
    std::snprintf(line, sizeof line, format, values...);
    lines.emplace_back(line);
  };
  const auto v3 = [](const char* name, const dvec3& v) {
    char text[128];
    std::snprintf(text, sizeof text, "%s (%.4f, %.4f, %.4f)", name, v.x, v.y, v.z);
    return std::string(text);
  };
  add("pixel %d %d of %dx%d, %s", probe.x, probe.y, probe.width, probe.height,
      std::string(nameOf(probe.model)).c_str());
  if (!probe.hit) {
    lines.emplace_back("background");
  } else {
    add("draw %d, triangle %zu, %s face", probe.draw, probe.triangle,
        probe.front ? "front" : "back");
    lines.push_back(v3("N", probe.N));
    lines.push_back(v3("V", probe.V));
    lines.push_back(v3("ambient I_a k_a C", probe.ambient));
    for (std::size_t j = 0; j < probe.lights.size(); ++j) {
      const ProbeLight& l = probe.lights[j];
      const std::string tag = "light " + std::to_string(j) + ": ";
      lines.push_back(tag + v3("L", l.L) + " " + v3("R", l.R) + " " + v3("H", l.H));
      add("light %zu: N.L %.4f R.V %.4f N.H %.4f", j, l.NoL, l.RoV, l.NoH);
      if (l.arriving != 1.0)
        add("light %zu: arriving %.6g of I_in (falloff, range, cone)", j, l.arriving);
      lines.push_back(tag + v3("diffuse", l.diffuse) + " " + v3("specular", l.specular));
    }
    lines.push_back(v3(probe.perVertex ? "per pixel here (what the vertices approximate)" : "sum",
                       probe.perPixel));
    if (probe.perVertex)
      for (const ProbeVertex& vertex : probe.vertices) {
        char tag[64];
        std::snprintf(tag, sizeof tag, "vertex %u weight %.4f", vertex.index, vertex.weight);
        lines.push_back(v3(tag, vertex.color));
      }
  }
  lines.push_back(v3("value before the clamp", probe.value));
  add("value after the clamp (0..255) %d %d %d", probe.bytes[0], probe.bytes[1], probe.bytes[2]);
  return lines;
}

}  // namespace illum::reference
