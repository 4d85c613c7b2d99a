// SPDX-License-Identifier: MIT
//
// LDR-FLIP, the perceptual difference of Andersson et al., "FLIP: A Difference Evaluator for
// Alternating Images", HPG 2020, written from the paper: how different two sRGB images look
// when a viewer flips between them at a given viewing distance.
#pragma once

#include "image/png.h"

#include <vector>

namespace illum {

// FLIP's default viewing condition: a 0.7 m wide 4K display seen from 0.7 m, rounded.
constexpr double kDefaultPixelsPerDegree = 67.0;

struct FlipResult {
  int width = 0;
  int height = 0;
  std::vector<float> errorMap;  // per pixel, in [0, 1], row 0 at the top
  double mean = 0.0;
  float max = 0.0f;
  // Weighted by error, as FLIP's tool reports them (see weightedPercentile): the error that
  // half (a quarter, three quarters) of the summed error lies below, so that a few large
  // errors are not drowned by a sea of identical pixels as the plain median would be.
  double weightedMedian = 0.0;
  double weightedFirstQuartile = 0.0;
  double weightedThirdQuartile = 0.0;
};

// Both images hold sRGB-encoded values (alpha is ignored) and have the same size;
// pixelsPerDegree is the viewing condition, > 0. Uses the machine's cores.
FlipResult computeFlip(const Image& reference, const Image& test, double pixelsPerDegree);

// The smallest value v of `values` such that the values up to and including v, in ascending
// order, sum to more than fraction times the sum of all (FLIP's tool's weighted percentile);
// 0 when the sum is 0. Reorders `values`; linear time.
double weightedPercentile(std::vector<float>& values, double fraction);

}  // namespace illum
