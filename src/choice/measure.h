// SPDX-License-Identifier: MIT
//
// What `illum bench` and `--max-error` measure with: the benchmark sphere, frames timed in
// alternation, and error against the exact sphere.
#pragma once

#include "choice/exact_sphere.h"
#include "core/error.h"
#include "scene/scene.h"

#include <functional>
#include <vector>

namespace illum {
class Renderer;
namespace gl {
class RenderTarget;
}
}  // namespace illum

namespace illum::choice {

inline constexpr double kRadius = 1.0;

// A UV sphere of `segments` covering about a third of the frame, lit by `lights` point
// lights spread over the front (total intensity 1.2 whatever their number), with the
// shininess given. Its background is -1, so a float frame shows which pixels it covers.
Scene benchScene(int segments, int lights, double shininess);

double percentile(std::vector<double> values, double p);

struct Timing {
  double medianA = 0.0, p10A = 0.0, p90A = 0.0, medianB = 0.0, ratio = 0.0, firstA = 0.0;
  std::vector<double> timesA, timesB;  // ms, pair by pair
};

// Frames of A and B in alternation (A, B, A, B, ...) in this one process: on a shared machine
// the ratio of neighbours stays within a few percent while plain timings wander by 3-5x.
// Each frame is timed by wall clock around glFinish.
Timing alternate(const std::function<void()>& a, const std::function<void()>& b, int pairs);

// Each pixel's draw, from an unlit frame whose colour is the draw's index; -1 for background.
Expected<std::vector<int>> drawIndices(Renderer& renderer, const Scene& scene, const Camera& camera,
                                       gl::RenderTarget& target);

struct Accuracy {
  double rmse = 0.0, maxError = 0.0, p99 = 0.0, badShare = 0.0, highlightKept = 0.0;
  std::size_t pixels = 0;
};

// 8-bit levels between a float frame and the exact answer, on pixels inside both the exact
// silhouette (by 1.5 pixels) and the mesh; the highlight kept is the specular-only frame's
// peak over the exact specular peak (skipped when specularFrame is empty).
Accuracy compare(const std::vector<float>& frame, const ExactFrame& exact,
                 const std::vector<float>& specularFrame, const ExactFrame& exactSpecular);

}  // namespace illum::choice
