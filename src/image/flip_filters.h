// SPDX-License-Identifier: MIT
//
// FLIP's filters (internal to image/flip.cpp, a header of its own so the tests can check the
// kernels): the contrast sensitivity Gaussians of the opponent channels and the
// Gaussian-derivative feature detectors, applied as separable passes over float planes.
#pragma once

#include <functional>
#include <vector>

namespace illum::flip {

// Weights at offsets -radius..radius.
struct Kernel {
  int radius = 0;
  std::vector<float> weights;
};

struct FlipKernels {
  // Contrast sensitivity, one per opponent channel. Blue-yellow is the sum of two separable
  // Gaussians, wideShare * wide(x) wide(y) + narrowShare * narrow(x) narrow(y), with each
  // 1D kernel summing to 1 and the shares to 1.
  Kernel achromatic, redGreen, blueYellowWide, blueYellowNarrow;
  float blueYellowWideShare = 0.0f, blueYellowNarrowShare = 0.0f;
  // Feature detection on the achromatic channel: a Gaussian summing to 1, its first and
  // second derivatives with positive weights summing to 1 and negative ones to -1.
  Kernel gaussian, firstDerivative, secondDerivative;
};

FlipKernels makeFlipKernels(float pixelsPerDegree);

// One row of an image in FLIP's opponent space YCxCz (linearized CIELAB), plus the relative
// luminance Y/Yn, in [0, 1], that the features are found in.
struct OpponentRow {
  explicit OpponentRow(int width);
  std::vector<float> y, cx, cz, luminance;
};

// The rows of each plane filtered along x that the vertical pass still needs: image row r is
// in slot r mod (2 radius + 1). A window, not whole planes: at 1080p two images' planes came to
// over 100 MB, and faulting that memory in cost more than the filtering.
class HorizontalRows {
 public:
  HorizontalRows(int width, int radius);
  enum Plane { kY, kCx, kCzWide, kCzNarrow, kGaussian, kFirstDerivative, kSecondDerivative };
  static constexpr int kPlanes = 7;
  float* row(Plane plane, int imageRow) {
    return values_.data() + (std::size_t(plane) * slots_ + imageRow % slots_) * width_;
  }
  const float* row(Plane plane, int imageRow) const {
    return const_cast<HorizontalRows*>(this)->row(plane, imageRow);
  }

 private:
  int width_, slots_;
  std::vector<float> values_;
};

// The largest radius of the kernels: how far the vertical pass reaches up and down.
int windowRadius(const FlipKernels& kernels);

// One row of the finished 2D filters: the filtered opponent colour, and the luminance's first
// (dx, dy) and second (ddx, ddy) derivatives along x and y.
struct FilteredRow {
  explicit FilteredRow(int width);
  std::vector<float> y, cx, cz, dx, dy, ddx, ddy;
};

// Filters image row `row` along x into its slots of out.
void filterRowHorizontally(const OpponentRow& in, const FlipKernels& kernels, int width, int row,
                           HorizontalRows& out);
// Filters down the columns for image row `row`; `in` must hold the rows within windowRadius of
// it (clamped to the image).
void filterRowVertically(const HorizontalRows& in, const FlipKernels& kernels, int width,
                         int height, int row, FilteredRow& out);

// Runs work(begin, end) over consecutive row ranges covering [0, rows), one per core.
void parallelRows(int rows, const std::function<void(int begin, int end)>& work);

}  // namespace illum::flip
