// SPDX-License-Identifier: MIT
#include "scene/shapes.h"

#include <cassert>
#include <cmath>

namespace illum {

Mesh uvSphere(double radius, int segments, int rings) {
  assert(segments >= 3 && rings >= 2);
  Mesh mesh;
  // One vertex column is duplicated at the seam and one row at each pole, so every quad has
  // its own corners; the duplicates share positions and normals, so shading is seamless.
  for (int ring = 0; ring <= rings; ++ring) {
    const double polar = lighting::kPi * ring / rings;
    for (int segment = 0; segment <= segments; ++segment) {
      const double azimuth = 2.0 * lighting::kPi * segment / segments;
      const glm::dvec3 normal(std::sin(polar) * std::sin(azimuth), std::cos(polar),
                              std::sin(polar) * std::cos(azimuth));
      mesh.positions.emplace_back(radius * normal);
      mesh.normals.emplace_back(normal);
    }
  }
  const auto vertex = [segments](int ring, int segment) {
    return static_cast<std::uint32_t>(ring * (segments + 1) + segment);
  };
  for (int ring = 0; ring < rings; ++ring) {
    for (int segment = 0; segment < segments; ++segment) {
      const std::uint32_t a = vertex(ring, segment), b = vertex(ring + 1, segment),
                          c = vertex(ring + 1, segment + 1), d = vertex(ring, segment + 1);
      // Counter-clockwise seen from outside; the triangle that would collapse at a pole is left
      // out.
      if (ring != 0) mesh.indices.insert(mesh.indices.end(), {a, b, d});
      if (ring != rings - 1) mesh.indices.insert(mesh.indices.end(), {d, b, c});
    }
  }
  return mesh;
}

Mesh grid(double size, int cells) {
  assert(cells >= 1);
  Mesh mesh;
  for (int row = 0; row <= cells; ++row) {
    for (int column = 0; column <= cells; ++column) {
      const double x = size * (double(column) / cells - 0.5);
      const double z = size * (double(row) / cells - 0.5);
      mesh.positions.emplace_back(x, 0.0, z);
      mesh.normals.emplace_back(0.0f, 1.0f, 0.0f);
    }
  }
  const auto vertex = [cells](int row, int column) {
    return static_cast<std::uint32_t>(row * (cells + 1) + column);
  };
  for (int row = 0; row < cells; ++row) {
    for (int column = 0; column < cells; ++column) {
      const std::uint32_t a = vertex(row, column), b = vertex(row + 1, column),
                          c = vertex(row + 1, column + 1), d = vertex(row, column + 1);
      // +Z is "down" the rows, so a -> b -> c runs counter-clockwise seen from +Y.
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  }
  return mesh;
}

}  // namespace illum
