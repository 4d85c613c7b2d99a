// SPDX-License-Identifier: MIT
#include "choice/measure.h"

#include "gl/render_target.h"
#include "render/renderer.h"

#include "gl/gl.h"
#include "scene/shapes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace illum::choice {
namespace {

using Clock = std::chrono::steady_clock;

// Marks pixels no triangle covered, in the float target: no lit value is negative.
const glm::dvec3 kUncovered(-1.0);

lighting::MaterialConstants benchMaterial(double shininess) {
  lighting::MaterialConstants material;
  material.baseColor = {0.8, 0.4, 0.3};
  material.kAmbient = 0.1;
  material.kDiffuse = 0.5;
  material.kSpecular = 0.4;
  material.shininess = shininess;
  return material;
}

}  // namespace

// A sphere covering about a third of the frame, lit by `lights` point lights spread over the
// front, their total intensity 1.2 whatever their number.
Scene benchScene(int segments, int lights, double shininess) {
  Scene scene;
  scene.meshes.push_back(uvSphere(kRadius, segments, std::max(2, segments / 2)));
  scene.materials.push_back({"bench", benchMaterial(shininess), false});
  scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  scene.ambient = glm::dvec3(1.0);
  scene.background = kUncovered;
  for (int j = 0; j < lights; ++j) {
    const double azimuth = glm::radians(-50.0 + 100.0 * (j + 0.5) / lights);
    const double elevation = glm::radians(15.0 + 45.0 * double((j * 5) % lights) / lights);
    const glm::dvec3 direction(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                               std::cos(elevation) * std::cos(azimuth));
    scene.lights.push_back({"bench", 5.0 * direction, {1, 1, 1}, 1.2 / lights});
  }
  Camera camera;
  camera.yfov = glm::radians(40.0);
  camera.znear = 0.5;
  camera.zfar = 20.0;
  const double distance = kRadius / (0.87 * std::tan(0.5 * camera.yfov));
  camera.worldFromCamera = glm::inverse(
      glm::lookAt(glm::dvec3(0.0, 0.0, distance), glm::dvec3(0.0), glm::dvec3(0.0, 1.0, 0.0)));
  scene.camera = camera;
  return scene;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double at = p * double(values.size() - 1);
  const std::size_t below = std::size_t(std::floor(at));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (at - double(below)) * (values[above] - values[below]);
}

// Frames of A and B in alternation (A, B, A, B, ...) in this one process: on a shared machine
// the ratio of neighbours stays within a few percent while plain timings wander by 3-5x.
Timing alternate(const std::function<void()>& a, const std::function<void()>& b, int pairs) {
  const auto timed = [](const std::function<void()>& frame) {
    const auto start = Clock::now();
    frame();
    glFinish();
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  };
  Timing timing;
  timing.firstA = timed(a);
  timed(b);
  std::vector<double> as, bs, ratios;
  for (int i = 0; i < pairs; ++i) {
    as.push_back(timed(a));
    bs.push_back(timed(b));
    ratios.push_back(as.back() / bs.back());
  }
  timing.medianA = percentile(as, 0.5);
  timing.p10A = percentile(as, 0.1);
  timing.p90A = percentile(as, 0.9);
  timing.medianB = percentile(bs, 0.5);
  timing.ratio = percentile(ratios, 0.5);
  timing.timesA = std::move(as);
  timing.timesB = std::move(bs);
  return timing;
}

// Levels of 8 bits between a float frame and the exact answer, on pixels inside both the
// exact silhouette (by 1.5 pixels) and the mesh.
Accuracy compare(const std::vector<float>& frame, const ExactFrame& exact,
                 const std::vector<float>& specularFrame, const ExactFrame& exactSpecular) {
  Accuracy accuracy;
  std::vector<double> worst;
  double sum2 = 0.0, peakFrame = 0.0, peakExact = 0.0;
  for (std::size_t i = 0; i < exact.interior.size(); ++i) {
    if (!exact.interior[i] || frame[4 * i] < -0.5f) continue;
    double pixelWorst = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double a = std::clamp(double(frame[4 * i + c]), 0.0, 1.0) * 255.0;
      const double b = std::clamp(exact.color[i][c], 0.0, 1.0) * 255.0;
      sum2 += (a - b) * (a - b);
      pixelWorst = std::max(pixelWorst, std::abs(a - b));
    }
    worst.push_back(pixelWorst);
    if (!specularFrame.empty()) {
      // The highlight unclamped: a normalized peak is far above 1.
      peakFrame = std::max(peakFrame, double(specularFrame[4 * i + 1]));
      peakExact = std::max(peakExact, exactSpecular.color[i].g);
    }
  }
  accuracy.pixels = worst.size();
  if (worst.empty()) return accuracy;
  accuracy.rmse = std::sqrt(sum2 / (3.0 * double(worst.size())));
  accuracy.maxError = *std::max_element(worst.begin(), worst.end());
  accuracy.p99 = percentile(worst, 0.99);
  accuracy.badShare =
      double(std::count_if(worst.begin(), worst.end(), [](double e) { return e > 2.0; })) /
      double(worst.size());
  accuracy.highlightKept = peakExact > 0.0 ? peakFrame / peakExact : 0.0;
  return accuracy;
}

// Each pixel's draw, from an unlit frame whose colour is the draw's index; -1 for background.
Expected<std::vector<int>> drawIndices(Renderer& renderer, const Scene& scene, const Camera& camera,
                                       gl::RenderTarget& target) {
  Scene indexed = scene;
  indexed.background = glm::dvec3(-1.0);
  indexed.materials.clear();
  for (std::size_t d = 0; d < indexed.draws.size(); ++d) {
    Material material;
    material.constants.baseColor = glm::dvec3(double(d));
    // As drawn: a double-sided surface seen from behind is pixels to measure, not background.
    material.doubleSided = scene.materials[scene.draws[d].material].doubleSided;
    indexed.materials.push_back(material);
    indexed.draws[d].material = d;
  }
  target.bind();
  if (Status status = renderer.drawUnlit(indexed, camera, {0, 0, target.width(), target.height()});
      !status)
    return status.error();
  const std::vector<float> pixels = target.readRgba32F();
  std::vector<int> draws(pixels.size() / 4);
  for (std::size_t i = 0; i < draws.size(); ++i) draws[i] = int(std::lround(pixels[4 * i]));
  return draws;
}

}  // namespace illum::choice
