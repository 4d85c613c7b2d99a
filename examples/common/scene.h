// SPDX-License-Identifier: MIT
//
// The one scene every example host draws, as plain C data: a UV sphere, squashed by its node's
// scale, lit by up to four point lights, seen from a camera above and in front. write_scene.c
// writes the same scene as glTF for `illum render` and the browser examples, so each host's
// frame can be compared with illum's, pixel for pixel. Header-only; no illum code.
#ifndef ILLUM_EXAMPLE_SCENE_H
#define ILLUM_EXAMPLE_SCENE_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

enum { SCENE_WIDTH = 320, SCENE_HEIGHT = 240 };
enum { SPHERE_SEGMENTS = 48, SPHERE_RINGS = 24 };  // around Y, pole to pole
enum { SCENE_MAX_LIGHTS = 4 };

static const float kBackground[3] = {0.08f, 0.08f, 0.1f};  // linear RGB, illum's default
static const float kSphereScale[3] = {1.2f, 0.9f, 1.0f};   // the mesh node's scale: not uniform
static const float kCameraPosition[3] = {0.0f, 1.2f, 3.4f};
static const float kCameraPitch = -0.33929261f;  // about X: -atan(1.2 / 3.4), at the origin
static const float kYfov = 0.7f, kZnear = 0.1f, kZfar = 20.0f;

// The material (IllumMaterial) and the ambient intensity I_a.
static const float kBaseColor[3] = {0.8f, 0.25f, 0.2f};
static const float kAmbient = 0.1f, kDiffuse = 0.6f, kSpecular = 0.3f, kShininess = 32.0f;
static const float kAmbientIntensity[3] = {1.0f, 1.0f, 1.0f};

// World-space positions and linear intensities (colour times intensity).
static const float kLightPosition[SCENE_MAX_LIGHTS][3] = {
    {2.0f, 2.5f, 3.0f}, {-3.0f, 1.0f, 1.0f}, {0.5f, -3.0f, 2.0f}, {1.0f, 3.0f, -2.0f}};
static const float kLightIntensity[SCENE_MAX_LIGHTS][3] = {
    {0.8f, 0.8f, 0.8f}, {0.25f, 0.35f, 0.7f}, {0.5f, 0.4f, 0.2f}, {0.3f, 0.6f, 0.3f}};

typedef struct {
  int vertexCount, indexCount;
  float* positions;   // xyz per vertex, local space
  float* normals;     // xyz per vertex, unit length
  uint16_t* indices;  // counter-clockwise seen from outside
} SphereMesh;

// A UV sphere of radius 1: (SEGMENTS + 1) x (RINGS + 1) vertices, the seam duplicated.
static inline SphereMesh sceneSphere(void) {
  SphereMesh mesh;
  mesh.vertexCount = (SPHERE_SEGMENTS + 1) * (SPHERE_RINGS + 1);
  mesh.indexCount = SPHERE_SEGMENTS * SPHERE_RINGS * 6;
  mesh.positions = (float*)malloc(sizeof(float) * 3 * (size_t)mesh.vertexCount);
  mesh.normals = (float*)malloc(sizeof(float) * 3 * (size_t)mesh.vertexCount);
  mesh.indices = (uint16_t*)malloc(sizeof(uint16_t) * (size_t)mesh.indexCount);
  const double pi = 3.14159265358979323846;
  int v = 0, i = 0;
  for (int ring = 0; ring <= SPHERE_RINGS; ++ring) {
    const double theta = pi * ring / SPHERE_RINGS;  // from +Y down
    for (int segment = 0; segment <= SPHERE_SEGMENTS; ++segment, ++v) {
      const double phi = 2.0 * pi * segment / SPHERE_SEGMENTS;
      const float p[3] = {(float)(sin(theta) * sin(phi)), (float)cos(theta),
                          (float)(sin(theta) * cos(phi))};
      for (int k = 0; k < 3; ++k) mesh.positions[3 * v + k] = mesh.normals[3 * v + k] = p[k];
    }
  }
  for (int ring = 0; ring < SPHERE_RINGS; ++ring)
    for (int segment = 0; segment < SPHERE_SEGMENTS; ++segment) {
      const uint16_t a = (uint16_t)(ring * (SPHERE_SEGMENTS + 1) + segment);
      const uint16_t b = (uint16_t)(a + SPHERE_SEGMENTS + 1);
      const uint16_t quad[6] = {a, b, (uint16_t)(a + 1), (uint16_t)(a + 1), b, (uint16_t)(b + 1)};
      for (int k = 0; k < 6; ++k) mesh.indices[i++] = quad[k];
    }
  return mesh;
}

static inline void freeSphere(SphereMesh* mesh) {
  free(mesh->positions);
  free(mesh->normals);
  free(mesh->indices);
}

// Column-major 4x4 matrices, as GLSL and glTF store them: m[column * 4 + row].
static inline void multiply(const float a[16], const float b[16], float out[16]) {
  float r[16];
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      r[c * 4 + row] = 0.0f;
      for (int k = 0; k < 4; ++k) r[c * 4 + row] += a[k * 4 + row] * b[c * 4 + k];
    }
  for (int k = 0; k < 16; ++k) out[k] = r[k];
}

// The model matrix M: the sphere node's scale.
static inline void sceneModel(float m[16]) {
  for (int k = 0; k < 16; ++k) m[k] = 0.0f;
  m[0] = kSphereScale[0], m[5] = kSphereScale[1], m[10] = kSphereScale[2], m[15] = 1.0f;
}

// The view matrix V: the inverse of the camera node's translation times its rotation about X.
static inline void sceneView(float v[16]) {
  const float c = cosf(kCameraPitch), s = sinf(kCameraPitch);
  // R^T, then -R^T t.
  const float r[9] = {1, 0, 0, 0, c, -s, 0, s, c};  // R^T, column-major 3x3
  for (int k = 0; k < 16; ++k) v[k] = 0.0f;
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) v[col * 4 + row] = r[col * 3 + row];
  for (int row = 0; row < 3; ++row) {
    float t = 0.0f;
    for (int k = 0; k < 3; ++k) t += r[k * 3 + row] * kCameraPosition[k];
    v[12 + row] = -t;
  }
  v[15] = 1.0f;
}

// OpenGL's perspective projection (clip depth -w..w), as glm::perspective and three.js make it.
// With zeroToOneDepth, Vulkan's (clip depth 0..w), same x and y.
static inline void sceneProjection(float p[16], float aspect, int zeroToOneDepth) {
  const float f = 1.0f / tanf(kYfov / 2.0f);
  for (int k = 0; k < 16; ++k) p[k] = 0.0f;
  p[0] = f / aspect;
  p[5] = f;
  p[11] = -1.0f;
  if (zeroToOneDepth) {
    p[10] = kZfar / (kZnear - kZfar);
    p[14] = kZnear * kZfar / (kZnear - kZfar);
  } else {
    p[10] = (kZfar + kZnear) / (kZnear - kZfar);
    p[14] = 2.0f * kZfar * kZnear / (kZnear - kZfar);
  }
}

// The inverse transpose of the upper 3x3 of m (column-major 3x3 out): what normals need.
static inline void normalMatrix(const float m[16], float out[9]) {
  const float a = m[0], b = m[4], c = m[8], d = m[1], e = m[5], f = m[9], g = m[2], h = m[6],
              i = m[10];  // rows: (a b c), (d e f), (g h i)
  const float det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  // The transpose of the inverse is the cofactor matrix over det (cof: its rows).
  const float cof[9] = {(e * i - f * h),  -(d * i - f * g), (d * h - e * g),
                        -(b * i - c * h), (a * i - c * g),  -(a * h - b * g),
                        (b * f - c * e),  -(a * f - c * d), (a * e - b * d)};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) out[col * 3 + row] = cof[row * 3 + col] / det;
}

// A light's position in view space: V times its world position.
static inline void toView(const float v[16], const float world[3], float out[3]) {
  for (int row = 0; row < 3; ++row)
    out[row] = v[row] * world[0] + v[4 + row] * world[1] + v[8 + row] * world[2] + v[12 + row];
}

#endif
