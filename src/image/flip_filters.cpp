// SPDX-License-Identifier: MIT
#include "image/flip_filters.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace illum::flip {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The contrast sensitivity functions of the paper (section 4.1) as spatial Gaussians
// a sqrt(pi / b) exp(-pi^2 x^2 / b), x in degrees.
struct CsfGaussian {
  double amplitude, spread;  // a, b
  double scale() const { return amplitude * std::sqrt(kPi / spread); }
  double shape(double degrees) const { return std::exp(-kPi * kPi * degrees * degrees / spread); }
};
constexpr CsfGaussian kAchromatic{1.0, 0.0047};
constexpr CsfGaussian kRedGreen{1.0, 0.0053};
constexpr CsfGaussian kBlueYellowWide{34.1, 0.04};
constexpr CsfGaussian kBlueYellowNarrow{13.5, 0.025};
// The achromatic and red-green CSFs have a second Gaussian of amplitude 0 and spread 1e-5:
// no weight, and too narrow to set the radius.
constexpr double kWidestSpread = 0.04;

// The feature detectors' width in degrees (paper, section 4.2): sigma = w/2.
constexpr double kFeatureWidth = 0.082;

// Weights this far below the largest change no float sum: dropping them saves most taps of
// the narrow achromatic and red-green kernels.
constexpr double kNegligibleWeight = 1e-9;

Kernel trimmed(int radius, std::vector<double> weights) {
  const double peak = *std::max_element(
      weights.begin(), weights.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  int keep = radius;
  while (keep > 0 && std::abs(weights[radius - keep]) < kNegligibleWeight * std::abs(peak) &&
         std::abs(weights[radius + keep]) < kNegligibleWeight * std::abs(peak))
    --keep;
  Kernel kernel{keep, {}};
  for (int offset = -keep; offset <= keep; ++offset)
    kernel.weights.push_back(float(weights[radius + offset]));
  return kernel;
}

std::vector<double> sampled(int radius, double pixelsPerDegree, const CsfGaussian& gaussian,
                            double* sum) {
  std::vector<double> weights;
  *sum = 0.0;
  for (int offset = -radius; offset <= radius; ++offset) {
    weights.push_back(gaussian.shape(offset / pixelsPerDegree));
    *sum += weights.back();
  }
  return weights;
}

Kernel normalizedCsf(int radius, double pixelsPerDegree, const CsfGaussian& gaussian) {
  double sum = 0.0;
  std::vector<double> weights = sampled(radius, pixelsPerDegree, gaussian, &sum);
  for (double& weight : weights) weight /= sum;
  return trimmed(radius, std::move(weights));
}

// Positive weights scaled to sum to 1, negative ones to -1.
std::vector<double> balanced(std::vector<double> weights) {
  double positive = 0.0, negative = 0.0;
  for (double weight : weights) (weight > 0.0 ? positive : negative) += weight;
  for (double& weight : weights) weight /= weight > 0.0 ? positive : -negative;
  return weights;
}

// Clamp-to-edge horizontal convolution of one row, the kernel's taps outermost so that the
// inner loop runs along contiguous memory.
void convolveRow(const float* padded, int width, int padding, const Kernel& kernel, float* out) {
  const float* first = padded + padding - kernel.radius;
  for (int x = 0; x < width; ++x) out[x] = kernel.weights[0] * first[x];
  for (int tap = 1; tap < int(kernel.weights.size()); ++tap) {
    const float weight = kernel.weights[tap];
    const float* source = padded + padding - kernel.radius + tap;
    for (int x = 0; x < width; ++x) out[x] += weight * source[x];
  }
}

// out (+)= share * (kernel applied down the columns of plane at row), clamped at the edges.
void convolveColumn(const HorizontalRows& rows, HorizontalRows::Plane plane, int width, int height,
                    int row, const Kernel& kernel, float share, bool accumulate, float* out) {
  if (!accumulate) std::fill(out, out + width, 0.0f);
  for (int tap = 0; tap < int(kernel.weights.size()); ++tap) {
    const int sourceRow = std::clamp(row + tap - kernel.radius, 0, height - 1);
    const float weight = share * kernel.weights[tap];
    const float* source = rows.row(plane, sourceRow);
    for (int x = 0; x < width; ++x) out[x] += weight * source[x];
  }
}

}  // namespace

FlipKernels makeFlipKernels(float pixelsPerDegree) {
  const double ppd = pixelsPerDegree;
  FlipKernels kernels;
  // Three standard deviations of the widest Gaussian, sigma^2 = b / (2 pi^2), in pixels.
  const int csfRadius = int(std::ceil(3.0 * std::sqrt(kWidestSpread / (2.0 * kPi * kPi)) * ppd));
  kernels.achromatic = normalizedCsf(csfRadius, ppd, kAchromatic);
  kernels.redGreen = normalizedCsf(csfRadius, ppd, kRedGreen);
  // The 2D blue-yellow kernel is A1 g1(x) g1(y) + A2 g2(x) g2(y), with A = a sqrt(pi / b)
  // and g = exp(-pi^2 x^2 / b); it sums to A1 S1^2 + A2 S2^2, S being the 1D sums.
  double wideSum = 0.0, narrowSum = 0.0;
  std::vector<double> wide = sampled(csfRadius, ppd, kBlueYellowWide, &wideSum);
  std::vector<double> narrow = sampled(csfRadius, ppd, kBlueYellowNarrow, &narrowSum);
  const double wideWeight = kBlueYellowWide.scale() * wideSum * wideSum;
  const double narrowWeight = kBlueYellowNarrow.scale() * narrowSum * narrowSum;
  kernels.blueYellowWideShare = float(wideWeight / (wideWeight + narrowWeight));
  kernels.blueYellowNarrowShare = float(narrowWeight / (wideWeight + narrowWeight));
  for (double& weight : wide) weight /= wideSum;
  for (double& weight : narrow) weight /= narrowSum;
  kernels.blueYellowWide = trimmed(csfRadius, std::move(wide));
  kernels.blueYellowNarrow = trimmed(csfRadius, std::move(narrow));

  const double sigma = 0.5 * kFeatureWidth * ppd;  // in pixels
  const int featureRadius = int(std::ceil(3.0 * sigma));
  std::vector<double> gaussian, first, second;
  double gaussianSum = 0.0;
  for (int offset = -featureRadius; offset <= featureRadius; ++offset) {
    const double value = std::exp(-double(offset) * offset / (2.0 * sigma * sigma));
    gaussian.push_back(value);
    gaussianSum += value;
    first.push_back(-offset * value);
    second.push_back((double(offset) * offset / (sigma * sigma) - 1.0) * value);
  }
  for (double& weight : gaussian) weight /= gaussianSum;
  kernels.gaussian = Kernel{featureRadius, {gaussian.begin(), gaussian.end()}};
  const std::vector<double> firstBalanced = balanced(first);
  const std::vector<double> secondBalanced = balanced(second);
  kernels.firstDerivative = Kernel{featureRadius, {firstBalanced.begin(), firstBalanced.end()}};
  kernels.secondDerivative = Kernel{featureRadius, {secondBalanced.begin(), secondBalanced.end()}};
  return kernels;
}

OpponentRow::OpponentRow(int width) : y(width), cx(width), cz(width), luminance(width) {}

HorizontalRows::HorizontalRows(int width, int radius)
    : width_(width),
      slots_(2 * radius + 1),
      values_(std::size_t(kPlanes) * slots_ * std::size_t(width)) {}

int windowRadius(const FlipKernels& kernels) {
  int radius = 0;
  for (const Kernel* kernel :
       {&kernels.achromatic, &kernels.redGreen, &kernels.blueYellowWide, &kernels.blueYellowNarrow,
        &kernels.gaussian, &kernels.firstDerivative, &kernels.secondDerivative})
    radius = std::max(radius, kernel->radius);
  return radius;
}

FilteredRow::FilteredRow(int width)
    : y(width), cx(width), cz(width), dx(width), dy(width), ddx(width), ddy(width) {}

void filterRowHorizontally(const OpponentRow& in, const FlipKernels& kernels, int width, int row,
                           HorizontalRows& out) {
  const int padding = windowRadius(kernels);
  std::vector<float> padded(std::size_t(width) + 2 * padding);
  // Repeats the edge pixels into the padding, so that no tap needs a bounds check.
  const auto pad = [&](const std::vector<float>& values) {
    std::fill(padded.begin(), padded.begin() + padding, values.front());
    std::copy(values.begin(), values.end(), padded.begin() + padding);
    std::fill(padded.begin() + padding + width, padded.end(), values.back());
    return padded.data();
  };
  using Rows = HorizontalRows;
  const float* source = pad(in.y);
  convolveRow(source, width, padding, kernels.achromatic, out.row(Rows::kY, row));
  source = pad(in.cx);
  convolveRow(source, width, padding, kernels.redGreen, out.row(Rows::kCx, row));
  source = pad(in.cz);
  convolveRow(source, width, padding, kernels.blueYellowWide, out.row(Rows::kCzWide, row));
  convolveRow(source, width, padding, kernels.blueYellowNarrow, out.row(Rows::kCzNarrow, row));
  source = pad(in.luminance);
  convolveRow(source, width, padding, kernels.gaussian, out.row(Rows::kGaussian, row));
  convolveRow(source, width, padding, kernels.firstDerivative,
              out.row(Rows::kFirstDerivative, row));
  convolveRow(source, width, padding, kernels.secondDerivative,
              out.row(Rows::kSecondDerivative, row));
}

void filterRowVertically(const HorizontalRows& in, const FlipKernels& kernels, int width,
                         int height, int row, FilteredRow& out) {
  using Rows = HorizontalRows;
  const auto column = [&](Rows::Plane plane, const Kernel& kernel, float share, float* values) {
    convolveColumn(in, plane, width, height, row, kernel, share,
                   values == out.cz.data() && plane == Rows::kCzNarrow, values);
  };
  column(Rows::kY, kernels.achromatic, 1.0f, out.y.data());
  column(Rows::kCx, kernels.redGreen, 1.0f, out.cx.data());
  column(Rows::kCzWide, kernels.blueYellowWide, kernels.blueYellowWideShare, out.cz.data());
  column(Rows::kCzNarrow, kernels.blueYellowNarrow, kernels.blueYellowNarrowShare, out.cz.data());
  // d/dx is the x-derivative across, the Gaussian down; d/dy the other way round.
  column(Rows::kFirstDerivative, kernels.gaussian, 1.0f, out.dx.data());
  column(Rows::kSecondDerivative, kernels.gaussian, 1.0f, out.ddx.data());
  column(Rows::kGaussian, kernels.firstDerivative, 1.0f, out.dy.data());
  column(Rows::kGaussian, kernels.secondDerivative, 1.0f, out.ddy.data());
}

void parallelRows(int rows, const std::function<void(int begin, int end)>& work) {
  const int threads =
      std::clamp(int(std::thread::hardware_concurrency()), 1, std::max(1, rows / 16));
  std::vector<std::thread> helpers;
  const auto rangeStart = [&](int index) { return int(std::int64_t(rows) * index / threads); };
  for (int index = 1; index < threads; ++index)
    helpers.emplace_back(work, rangeStart(index), rangeStart(index + 1));
  work(0, rangeStart(1));
  for (std::thread& helper : helpers) helper.join();
}

}  // namespace illum::flip
