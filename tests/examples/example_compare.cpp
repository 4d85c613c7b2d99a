// SPDX-License-Identifier: MIT
//
// Compares an example host's frame with the CPU reference's frame of the same scene and camera:
//   example_compare REFERENCE.png HOST.png LABEL
// over the interior pixels of the object: those whose 3x3 neighbourhood in the reference is
// all object (not the background colour of pixel (0, 0)); silhouette pixels depend on each
// rasterizer's coverage rules and are left out. A pixel's difference is its largest over R, G
// and B, in 8-bit levels. Prints one line of figures and exits with 1 beyond the "other"
// profile of illum's exact-frame tests (max 2 levels, mean 0.5: the hosts run on lavapipe and
// SwiftShader, not the llvmpipe the tight profile is calibrated on), 2 when a file cannot be
// read.
#include "image/png.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

namespace {

// stb_image, not illum's reader: the comparison judges illum's output with nothing of illum's.
std::optional<illum::Image> decoded(const char* path) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path, &width, &height, &channels, 4);
  if (pixels == nullptr) return std::nullopt;
  illum::Image image{width, height,
                     std::vector<std::uint8_t>(pixels, pixels + std::size_t(width) * height * 4)};
  stbi_image_free(pixels);
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: example_compare REFERENCE.png HOST.png LABEL\n");
    return 2;
  }
  auto reference = decoded(argv[1]);
  auto host = decoded(argv[2]);
  if (!reference || !host) {
    std::fprintf(stderr, "example_compare: %s: cannot be decoded (%s)\n",
                 !reference ? argv[1] : argv[2], stbi_failure_reason());
    return 2;
  }
  if (reference->width != host->width || reference->height != host->height) {
    std::fprintf(stderr, "example_compare: %s: %dx%d, the reference is %dx%d\n", argv[2],
                 host->width, host->height, reference->width, reference->height);
    return 1;
  }
  const int w = reference->width, h = reference->height;
  const auto at = [w](const illum::Image& image, int x, int y, int c) {
    return int(image.rgba[std::size_t(4 * (y * w + x) + c)]);
  };
  const auto isObject = [&](int x, int y) {
    for (int c = 0; c < 3; ++c)
      if (at(*reference, x, y, c) != at(*reference, 0, 0, c)) return true;
    return false;
  };
  long interior = 0, over2 = 0;
  double sum = 0.0;
  int worst = 0, worstX = -1, worstY = -1;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      bool inside = true;
      for (int dy = -1; dy <= 1 && inside; ++dy)
        for (int dx = -1; dx <= 1 && inside; ++dx) inside = isObject(x + dx, y + dy);
      if (!inside) continue;
      int difference = 0;
      for (int c = 0; c < 3; ++c)
        difference = std::max(difference, std::abs(at(*reference, x, y, c) - at(*host, x, y, c)));
      ++interior;
      sum += difference;
      over2 += difference > 2;
      if (difference > worst) worst = difference, worstX = x, worstY = y;
    }
  // A frame that shows no object compares nothing: that is a failure, not a pass.
  const double share = interior ? double(over2) / double(interior) : 1.0;
  const double mean = interior ? sum / double(interior) : 0.0;
  const bool ok = interior > w * h / 20 && worst <= 2 && mean <= 0.5;
  std::printf("%s: interior pixels %ld, mean %.4f, max %d", argv[3], interior, mean, worst);
  if (worst > 0) std::printf(" (at %d,%d)", worstX, worstY);
  std::printf(", more than 2 levels off %.4f%%: %s\n", 100.0 * share,
              ok ? "within the budget (max 2, mean 0.5)" : "OVER the budget (max 2, mean 0.5)");
  return ok ? 0 : 1;
}
