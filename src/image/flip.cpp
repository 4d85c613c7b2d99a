// SPDX-License-Identifier: MIT
//
// The LDR-FLIP pipeline of the paper, section by section. Every 2D filter is separable (or
// a sum of two separable Gaussians), so each is a horizontal pass and a vertical pass over
// float planes; pixels outside the image repeat the nearest edge pixel.
#include "image/flip.h"

#include "image/flip_filters.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>

namespace illum {
namespace {

using namespace flip;

// Colour pipeline constants (paper, section 4.1): the exponent of the power compression, and
// the share pc of cmax mapped onto pt of the error range.
constexpr float kColorExponent = 0.7f;     // q_c
constexpr float kColorBreakShare = 0.4f;   // p_c
constexpr float kColorBreakError = 0.95f;  // p_t
constexpr float kFeatureExponent = 0.5f;   // q_f (a square root)
constexpr float kHuntScale = 0.01f;        // a' = 0.01 L a, b' = 0.01 L b

// Linear sRGB (D65) to CIE XYZ and back.
constexpr float kRgbToXyz[3][3] = {{0.4123908f, 0.3575843f, 0.1804808f},
                                   {0.2126390f, 0.7151687f, 0.0721923f},
                                   {0.0193308f, 0.1191948f, 0.9505322f}};
constexpr float kXyzToRgb[3][3] = {{3.2409699f, -1.5373832f, -0.4986108f},
                                   {-0.9692436f, 1.8759675f, 0.0415551f},
                                   {0.0556301f, -0.2039770f, 1.0569715f}};
// The D65 white point the opponent space and L*a*b* are relative to.
constexpr float kWhite[3] = {0.950428545f, 1.0f, 1.088900371f};

float srgbToLinear(float encoded) {
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

// std::hypot guards against overflow these magnitudes never reach, at several times the cost.
float length(float x, float y) {
  return std::sqrt(x * x + y * y);
}

struct Lab {
  float l, a, b;
};

// The cube root to float precision at a fraction of std::cbrt's cost (a quarter of FLIP's
// time went there): an exponent-third first guess, good to about 5%, and two Halley steps,
// each of which cubes the relative error.
float cubeRoot(float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  bits = bits / 3 + 709921077u;  // thirds the exponent, rebiased
  float guess = 0.0f;
  std::memcpy(&guess, &bits, sizeof guess);
  double root = guess;
  for (int step = 0; step < 2; ++step) {
    const double cubed = root * root * root;
    root *= (cubed + 2.0 * value) / (2.0 * cubed + value);
  }
  return float(root);
}

// CIE L*a*b*'s cube root with its linear toe.
float labCompand(float ratio) {
  constexpr float kDelta = 6.0f / 29.0f;
  constexpr float kDeltaCubed = kDelta * kDelta * kDelta;
  return ratio > kDeltaCubed ? cubeRoot(ratio) : ratio / (3.0f * kDelta * kDelta) + 4.0f / 29.0f;
}

Lab linearRgbToHuntLab(float r, float g, float b) {
  float xyz[3];
  for (int i = 0; i < 3; ++i)
    xyz[i] = (kRgbToXyz[i][0] * r + kRgbToXyz[i][1] * g + kRgbToXyz[i][2] * b) / kWhite[i];
  const float fx = labCompand(xyz[0]), fy = labCompand(xyz[1]), fz = labCompand(xyz[2]);
  const float lightness = 116.0f * fy - 16.0f;
  // The Hunt effect: colourfulness grows with luminance, so chroma is scaled by L.
  return {lightness, kHuntScale * lightness * 500.0f * (fx - fy),
          kHuntScale * lightness * 200.0f * (fy - fz)};
}

// HyAB: city-block in lightness, Euclidean in the chromatic plane.
float hyab(const Lab& p, const Lab& q) {
  const float da = p.a - q.a, db = p.b - q.b;
  return std::abs(p.l - q.l) + std::sqrt(da * da + db * db);
}

// The filtered opponent colour back to linear RGB, clamped to the displayable range, in the
// Hunt-adjusted L*a*b* that the colour difference is measured in.
Lab opponentToHuntLab(float y, float cx, float cz) {
  const float yRatio = (y + 16.0f) / 116.0f;
  const float xyz[3] = {(yRatio + cx / 500.0f) * kWhite[0], yRatio * kWhite[1],
                        (yRatio - cz / 200.0f) * kWhite[2]};
  float rgb[3];
  for (int i = 0; i < 3; ++i)
    rgb[i] = std::clamp(
        kXyzToRgb[i][0] * xyz[0] + kXyzToRgb[i][1] * xyz[1] + kXyzToRgb[i][2] * xyz[2], 0.0f, 1.0f);
  return linearRgbToHuntLab(rgb[0], rgb[1], rgb[2]);
}

// The largest colour distance there is: between green and blue, compressed like the rest.
float maxColorDistance() {
  return std::pow(hyab(linearRgbToHuntLab(0, 1, 0), linearRgbToHuntLab(0, 0, 1)), kColorExponent);
}

void toOpponentRow(const Image& image, const std::array<float, 256>& linear, int row,
                   OpponentRow& out) {
  for (int i = 0; i < image.width; ++i) {
    const std::uint8_t* pixel = &image.rgba[4 * (std::size_t(row) * image.width + i)];
    const float rgb[3] = {linear[pixel[0]], linear[pixel[1]], linear[pixel[2]]};
    float ratio[3];  // X/Xn, Y/Yn, Z/Zn
    for (int c = 0; c < 3; ++c)
      ratio[c] = (kRgbToXyz[c][0] * rgb[0] + kRgbToXyz[c][1] * rgb[1] + kRgbToXyz[c][2] * rgb[2]) /
                 kWhite[c];
    out.y[i] = 116.0f * ratio[1] - 16.0f;
    out.cx[i] = 500.0f * (ratio[0] - ratio[1]);
    out.cz[i] = 200.0f * (ratio[1] - ratio[2]);
    out.luminance[i] = ratio[1];
  }
}

}  // namespace

FlipResult computeFlip(const Image& reference, const Image& test, double pixelsPerDegree) {
  assert(reference.width == test.width && reference.height == test.height);
  assert(pixelsPerDegree > 0.0);
  const int width = reference.width;
  const int height = reference.height;
  const std::size_t pixels = std::size_t(width) * height;
  const FlipKernels kernels = makeFlipKernels(float(pixelsPerDegree));

  std::array<float, 256> linear{};
  for (int level = 0; level < 256; ++level) linear[level] = srgbToLinear(float(level) / 255.0f);

  const Image* images[2] = {&reference, &test};
  FlipResult result;
  result.width = width;
  result.height = height;
  result.errorMap.resize(pixels);
  const float cmax = maxColorDistance();
  const float breakDistance = kColorBreakShare * cmax;
  const int radius = windowRadius(kernels);
  parallelRows(height, [&](int begin, int end) {
    OpponentRow opponent(width);
    HorizontalRows horizontal[2] = {HorizontalRows(width, radius), HorizontalRows(width, radius)};
    FilteredRow filtered[2] = {FilteredRow(width), FilteredRow(width)};
    int nextHorizontal = std::max(0, begin - radius);
    for (int y = begin; y < end; ++y) {
      // Rows are filtered along x just before the vertical pass first reaches them.
      for (; nextHorizontal <= std::min(height - 1, y + radius); ++nextHorizontal) {
        for (int side = 0; side < 2; ++side) {
          toOpponentRow(*images[side], linear, nextHorizontal, opponent);
          filterRowHorizontally(opponent, kernels, width, nextHorizontal, horizontal[side]);
        }
      }
      for (int side = 0; side < 2; ++side)
        filterRowVertically(horizontal[side], kernels, width, height, y, filtered[side]);
      const FilteredRow& r = filtered[0];
      const FilteredRow& t = filtered[1];
      float* out = result.errorMap.data() + std::size_t(y) * width;
      for (int x = 0; x < width; ++x) {
        float color = std::pow(hyab(opponentToHuntLab(r.y[x], r.cx[x], r.cz[x]),
                                    opponentToHuntLab(t.y[x], t.cx[x], t.cz[x])),
                               kColorExponent);
        // Most of the visible range onto [0, p_t], the rest up to cmax onto (p_t, 1].
        color = color < breakDistance
                    ? color * (kColorBreakError / breakDistance)
                    : kColorBreakError + (color - breakDistance) / (cmax - breakDistance) *
                                             (1.0f - kColorBreakError);
        const float edge = std::abs(length(r.dx[x], r.dy[x]) - length(t.dx[x], t.dy[x]));
        const float point = std::abs(length(r.ddx[x], r.ddy[x]) - length(t.ddx[x], t.ddy[x]));
        static_assert(kFeatureExponent == 0.5f);
        const float feature = std::sqrt(std::max(edge, point) / std::sqrt(2.0f));
        // Differences in edges and points raise the colour error towards 1.
        out[x] = std::pow(color, 1.0f - feature);
      }
    }
  });

  double sum = 0.0;
  for (float error : result.errorMap) {
    sum += error;
    result.max = std::max(result.max, error);
  }
  result.mean = result.errorMap.empty() ? 0.0 : sum / double(result.errorMap.size());
  // Zeros add nothing to any weighted sum, so only the rest need ordering.
  std::vector<float> nonZero;
  nonZero.reserve(result.errorMap.size());
  for (float error : result.errorMap)
    if (error > 0.0f) nonZero.push_back(error);
  result.weightedFirstQuartile = weightedPercentile(nonZero, 0.25);
  result.weightedMedian = weightedPercentile(nonZero, 0.5);
  result.weightedThirdQuartile = weightedPercentile(nonZero, 0.75);
  return result;
}

double weightedPercentile(std::vector<float>& values, double fraction) {
  const double total = std::accumulate(values.begin(), values.end(), 0.0);
  if (!(total > 0.0)) return 0.0;
  const double target = fraction * total;
  // The answer's rank lies in [low, high); `below` sums the values ranked under low. Each
  // step partitions at the middle rank and keeps the half the running sum crosses in.
  std::size_t low = 0;
  std::size_t high = values.size();
  double below = 0.0;
  while (high - low > 64) {
    const std::size_t middle = low + (high - low) / 2;
    std::nth_element(values.begin() + std::ptrdiff_t(low), values.begin() + std::ptrdiff_t(middle),
                     values.begin() + std::ptrdiff_t(high));
    const double lowerHalf = std::accumulate(values.begin() + std::ptrdiff_t(low),
                                             values.begin() + std::ptrdiff_t(middle), 0.0);
    if (below + lowerHalf > target) {
      high = middle;
    } else {
      below += lowerHalf;
      low = middle;
    }
  }
  std::sort(values.begin() + std::ptrdiff_t(low), values.begin() + std::ptrdiff_t(high));
  for (std::size_t i = low; i < high; ++i) {
    below += values[i];
    if (below > target) return values[i];
  }
  return values[high - 1];  // only by rounding: the last value always crosses
}

}  // namespace illum
