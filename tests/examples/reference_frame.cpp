// SPDX-License-Identifier: MIT
//
// The CPU reference's frame of a scene, the independent oracle the example hosts are compared
// with (not `illum render`, which runs the same exported shaders and could not see a bug in
// them):
//   reference_frame SCENE.gltf PROGRAM WIDTHxHEIGHT OUT.png [--srgb]
// The scene's camera (or the one illum frames it with), float64 lighting, then the 8-bit
// encoding of docs/model.md: (12) linear, or with --srgb (13) on the clamped value.
#include "image/png.h"
#include "reference/reference_renderer.h"
#include "scene/gltf_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace {

double srgbEncoded(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

}  // namespace

int main(int argc, char** argv) {
  int width = 0, height = 0;
  if ((argc != 5 && argc != 6) || std::sscanf(argv[3], "%dx%d", &width, &height) != 2 ||
      width <= 0 || height <= 0 || (argc == 6 && std::strcmp(argv[5], "--srgb") != 0)) {
    std::fprintf(stderr,
                 "usage: reference_frame SCENE.gltf PROGRAM WIDTHxHEIGHT OUT.png [--srgb]\n");
    return 2;
  }
  const bool srgb = argc == 6;
  auto scene = illum::loadGltfScene(argv[1]);
  const auto model = illum::shadingModelNamed(argv[2]);
  if (!scene || !model) {
    std::fprintf(stderr, "reference_frame: %s\n",
                 scene ? "unknown program" : scene.error().line().c_str());
    return 2;
  }
  const illum::reference::Frame frame =
      illum::reference::render(*scene, illum::sceneCamera(*scene), *model, width, height);
  illum::Image image{width, height, {}};
  for (const glm::dvec3& color : frame.color) {
    for (int c = 0; c < 3; ++c)
      image.rgba.push_back(srgb ? illum::reference::toByte(srgbEncoded(color[c]))
                                : illum::reference::toByte(color[c]));
    image.rgba.push_back(255);
  }
  if (illum::Status written = illum::writePng(argv[4], image, srgb); !written) {
    std::fprintf(stderr, "reference_frame: %s\n", written.error().line().c_str());
    return 1;
  }
  return 0;
}
