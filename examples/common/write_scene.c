// SPDX-License-Identifier: MIT
//
// Writes scene.h's scene as a self-contained glTF 2.0 file (the buffer embedded as base64),
// with the first LIGHTS lights, for `illum render` and the browser examples:
//   write_scene OUT.gltf LIGHTS
#include "scene.h"

#include <stdio.h>
#include <string.h>

static void base64(FILE* out, const unsigned char* data, size_t size) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (size_t i = 0; i < size; i += 3) {
    const unsigned value = (unsigned)data[i] << 16 | (i + 1 < size ? data[i + 1] : 0u) << 8 |
                           (i + 2 < size ? data[i + 2] : 0u);
    fputc(digits[value >> 18 & 63], out);
    fputc(digits[value >> 12 & 63], out);
    fputc(i + 1 < size ? digits[value >> 6 & 63] : '=', out);
    fputc(i + 2 < size ? digits[value & 63] : '=', out);
  }
}

int main(int argc, char** argv) {
  const int lights = argc == 3 ? atoi(argv[2]) : 0;
  if (lights < 1 || lights > SCENE_MAX_LIGHTS) {
    fprintf(stderr, "usage: write_scene OUT.gltf LIGHTS (1..%d)\n", SCENE_MAX_LIGHTS);
    return 2;
  }
  SphereMesh mesh = sceneSphere();
  const size_t vec3Bytes = sizeof(float) * 3 * (size_t)mesh.vertexCount;
  const size_t indexBytes = sizeof(uint16_t) * (size_t)mesh.indexCount;
  const size_t size = 2 * vec3Bytes + indexBytes;
  unsigned char* buffer = (unsigned char*)malloc(size);
  memcpy(buffer, mesh.positions, vec3Bytes);
  memcpy(buffer + vec3Bytes, mesh.normals, vec3Bytes);
  memcpy(buffer + 2 * vec3Bytes, mesh.indices, indexBytes);

  FILE* out = fopen(argv[1], "w");
  if (!out) {
    perror(argv[1]);
    return 1;
  }
  fprintf(out,
          "{\n  \"asset\": {\"version\": \"2.0\", \"generator\": \"illum "
          "examples/common/write_scene.c\"},\n");
  fprintf(out, "  \"extensionsUsed\": [\"KHR_lights_punctual\"],\n  \"scene\": 0,\n");
  fprintf(out, "  \"scenes\": [{\"nodes\": [0, 1");
  for (int j = 0; j < lights; ++j) fprintf(out, ", %d", 2 + j);
  /* The lecture notes' lights, which the hosts implement: no falloff with distance. */
  fprintf(out, "], \"extras\": {\"illum\": {\"ambient\": [%.9g, %.9g, %.9g], "
               "\"lights\": \"lecture\"}}}],\n",
          kAmbientIntensity[0], kAmbientIntensity[1], kAmbientIntensity[2]);
  fprintf(out, "  \"nodes\": [\n    {\"mesh\": 0, \"scale\": [%.9g, %.9g, %.9g]},\n",
          kSphereScale[0], kSphereScale[1], kSphereScale[2]);
  fprintf(
      out,
      "    {\"camera\": 0, \"translation\": [%.9g, %.9g, %.9g], \"rotation\": [%.9g, 0, 0, %.9g]}",
      kCameraPosition[0], kCameraPosition[1], kCameraPosition[2], sin(kCameraPitch / 2.0),
      cos(kCameraPitch / 2.0));
  for (int j = 0; j < lights; ++j)
    fprintf(out,
            ",\n    {\"translation\": [%.9g, %.9g, %.9g], \"extensions\": "
            "{\"KHR_lights_punctual\": {\"light\": %d}}}",
            kLightPosition[j][0], kLightPosition[j][1], kLightPosition[j][2], j);
  fprintf(out, "\n  ],\n  \"extensions\": {\"KHR_lights_punctual\": {\"lights\": [");
  for (int j = 0; j < lights; ++j)
    fprintf(out, "%s\n    {\"type\": \"point\", \"color\": [%.9g, %.9g, %.9g], \"intensity\": 1}",
            j ? "," : "", kLightIntensity[j][0], kLightIntensity[j][1], kLightIntensity[j][2]);
  fprintf(out, "\n  ]}},\n");
  fprintf(out,
          "  \"cameras\": [{\"type\": \"perspective\", \"perspective\": {\"yfov\": %.9g, "
          "\"znear\": %.9g, \"zfar\": %.9g}}],\n",
          kYfov, kZnear, kZfar);
  fprintf(out,
          "  \"materials\": [{\"pbrMetallicRoughness\": {\"baseColorFactor\": [%.9g, %.9g, %.9g, "
          "1]},\n",
          kBaseColor[0], kBaseColor[1], kBaseColor[2]);
  fprintf(out,
          "    \"extras\": {\"illum\": {\"k_ambient\": %.9g, \"k_diffuse\": %.9g, \"k_specular\": "
          "%.9g, \"shininess\": %.9g, \"normalize\": true}}}],\n",
          kAmbient, kDiffuse, kSpecular, kShininess);
  fprintf(out,
          "  \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 0, \"NORMAL\": 1}, "
          "\"indices\": 2, \"material\": 0}]}],\n");
  fprintf(out, "  \"accessors\": [\n");
  float low[3] = {1e30f, 1e30f, 1e30f}, high[3] = {-1e30f, -1e30f, -1e30f};  // glTF wants both
  for (int v = 0; v < mesh.vertexCount; ++v)
    for (int k = 0; k < 3; ++k) {
      low[k] = fminf(low[k], mesh.positions[3 * v + k]);
      high[k] = fmaxf(high[k], mesh.positions[3 * v + k]);
    }
  fprintf(out,
          "    {\"bufferView\": 0, \"componentType\": 5126, \"count\": %d, \"type\": \"VEC3\", "
          "\"min\": [%.9g, %.9g, %.9g], \"max\": [%.9g, %.9g, %.9g]},\n",
          mesh.vertexCount, low[0], low[1], low[2], high[0], high[1], high[2]);
  fprintf(out,
          "    {\"bufferView\": 1, \"componentType\": 5126, \"count\": %d, \"type\": \"VEC3\"},\n",
          mesh.vertexCount);
  fprintf(out,
          "    {\"bufferView\": 2, \"componentType\": 5123, \"count\": %d, \"type\": \"SCALAR\"}\n "
          " ],\n",
          mesh.indexCount);
  fprintf(out, "  \"bufferViews\": [\n");
  fprintf(out, "    {\"buffer\": 0, \"byteOffset\": 0, \"byteLength\": %zu, \"target\": 34962},\n",
          vec3Bytes);
  fprintf(out,
          "    {\"buffer\": 0, \"byteOffset\": %zu, \"byteLength\": %zu, \"target\": 34962},\n",
          vec3Bytes, vec3Bytes);
  fprintf(
      out,
      "    {\"buffer\": 0, \"byteOffset\": %zu, \"byteLength\": %zu, \"target\": 34963}\n  ],\n",
      2 * vec3Bytes, indexBytes);
  fprintf(out,
          "  \"buffers\": [{\"byteLength\": %zu, \"uri\": \"data:application/octet-stream;base64,",
          size);
  base64(out, buffer, size);
  fprintf(out, "\"}]\n}\n");
  free(buffer);
  freeSphere(&mesh);
  return fclose(out) == 0 ? 0 : 1;
}
