// SPDX-License-Identifier: MIT
#include "scene/shapes.h"

#include <cassert>
#include <cmath>

namespace illum {
namespace {

// Indices for a (rows + 1) x (columns + 1) vertex lattice whose row index runs "down" and
// column index "right" as seen from outside; skipFirst and skipLast drop the triangle that
// collapses at a sphere's poles.
void addLatticeTriangles(Mesh& mesh, int rows, int columns, bool skipFirst, bool skipLast) {
  const auto vertex = [columns](int row, int column) {
    return static_cast<std::uint32_t>(row * (columns + 1) + column);
  };
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      const std::uint32_t a = vertex(row, column), b = vertex(row + 1, column),
                          c = vertex(row + 1, column + 1), d = vertex(row, column + 1);
      if (!(skipFirst && row == 0)) mesh.indices.insert(mesh.indices.end(), {a, b, d});
      if (!(skipLast && row == rows - 1)) mesh.indices.insert(mesh.indices.end(), {d, b, c});
    }
  }
}

}  // namespace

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
  addLatticeTriangles(mesh, rings, segments, true, true);
  return mesh;
}

Mesh torus(double majorRadius, double minorRadius, int segments, int sides) {
  assert(segments >= 3 && sides >= 3);
  Mesh mesh;
  for (int side = 0; side <= sides; ++side) {
    // The tube angle runs from the outer equator downwards, like a sphere's rings.
    const double tube = 2.0 * lighting::kPi * side / sides;
    for (int segment = 0; segment <= segments; ++segment) {
      const double azimuth = 2.0 * lighting::kPi * segment / segments;
      const glm::dvec3 normal(std::cos(tube) * std::sin(azimuth), -std::sin(tube),
                              std::cos(tube) * std::cos(azimuth));
      const glm::dvec3 center(majorRadius * std::sin(azimuth), 0.0,
                              majorRadius * std::cos(azimuth));
      mesh.positions.emplace_back(center + minorRadius * normal);
      mesh.normals.emplace_back(normal);
    }
  }
  addLatticeTriangles(mesh, sides, segments, false, false);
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
  // Rows run along +Z, which is "down" seen from +Y: the lattice faces +Y.
  addLatticeTriangles(mesh, cells, cells, false, false);
  return mesh;
}

}  // namespace illum
