// SPDX-License-Identifier: MIT
#include "choice/model_choice.h"

#include "choice/measure.h"
#include "core/atomic_file.h"
#include "gl/render_target.h"
#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

namespace illum::choice {
namespace {

const int kSegments[] = {12, 24, 48, 96, 192};

// The programs a choice may pick: not one that exists to show a mistake.
std::vector<ShadingModel> choosablePrograms() {
  std::vector<ShadingModel> models;
  for (const ProgramInfo& program : kPrograms)
    if (program.choosable) models.push_back(program.model);
  return models;
}

// The cache is a CSV whose first column is the key; commas in the renderer become ';'.
std::string cacheKey(int lights, double shininess, int width, int height) {
  std::string key = gl::text(GL_RENDERER) + " " + gl::text(GL_VERSION) +
                    " lights=" + std::to_string(lights) + " n=" + std::to_string(shininess) +
                    " size=" + std::to_string(width) + "x" + std::to_string(height);
  for (char& c : key)
    if (c == ',') c = ';';
  return key;
}

std::vector<Candidate> cached(const std::filesystem::path& file, const std::string& key) {
  std::vector<Candidate> candidates;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string rowKey, model;
    std::getline(fields, rowKey, ',');
    std::getline(fields, model, ',');
    Candidate c;
    char comma = 0;
    const auto named = shadingModelNamed(model);
    if (rowKey != key || !named || !programInfo(*named).choosable) continue;
    c.model = *named;
    if (fields >> c.segments >> comma >> c.cost >> comma >> c.rmseLevels >> comma >>
        c.highlightKept)
      candidates.push_back(c);
  }
  return candidates;
}

}  // namespace

std::optional<std::filesystem::path> defaultCalibrationCache() {
  if (const char* cache = std::getenv("XDG_CACHE_HOME"); cache && *cache)
    return std::filesystem::path(cache) / "illum" / "calibration.csv";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "illum" / "calibration.csv";
  return std::nullopt;
}

Expected<std::vector<Candidate>> calibrate(int lights, double shininess, int width, int height,
                                           const std::optional<std::filesystem::path>& cacheFile,
                                           const std::function<void(const std::string&)>& log) {
  const std::string key = cacheKey(lights, shininess, width, height);
  if (cacheFile) {
    auto candidates = cached(*cacheFile, key);
    if (candidates.size() == std::size(kSegments) * choosablePrograms().size()) {
      log("calibration for this machine read from " + cacheFile->string());
      return candidates;
    }
  }
  log("calibrating on this machine (once; then cached)");
  // Error is measured at a fixed 640x360, cost at the frame size asked for.
  const int errorWidth = 640, errorHeight = 360;
  auto costTarget = gl::RenderTarget::create(width, height, gl::ColorFormat::Rgba8);
  if (!costTarget) return costTarget.error();
  auto errorTarget = gl::RenderTarget::create(errorWidth, errorHeight, gl::ColorFormat::Rgba32F);
  if (!errorTarget) return errorTarget.error();
  std::vector<Candidate> candidates;
  std::ostringstream rows;
  for (int segments : kSegments) {
    const Scene scene = benchScene(segments, lights, shininess);
    Scene specular = scene;
    specular.materials[0].constants.kAmbient = specular.materials[0].constants.kDiffuse = 0.0;
    Renderer renderer;
    renderer.upload(scene);
    for (ShadingModel model : choosablePrograms()) {
      if (Status status = renderer.prepare(scene, model); !status) return status.error();
      const Camera& camera = *scene.camera;
      const Timing timing = alternate(
          [&] {
            costTarget->bind();
            (void)renderer.draw(scene, camera, model, {0, 0, width, height});
          },
          [&] {
            costTarget->bind();
            (void)renderer.drawUnlit(scene, camera, {0, 0, width, height});
          },
          3);
      errorTarget->bind();
      (void)renderer.draw(scene, camera, model, {0, 0, errorWidth, errorHeight});
      const auto pixels = errorTarget->readRgba32F();
      errorTarget->bind();
      (void)renderer.draw(specular, camera, model, {0, 0, errorWidth, errorHeight});
      const auto specularPixels = errorTarget->readRgba32F();
      lighting::MaterialConstants material = scene.materials[0].constants;
      const lighting::Lobe lobe = programInfo(model).lobe;
      const ExactFrame exact =
          exactSphere(kRadius, material, scene, camera, errorWidth, errorHeight, lobe);
      material.kAmbient = material.kDiffuse = 0.0;
      const ExactFrame exactSpecular =
          exactSphere(kRadius, material, scene, camera, errorWidth, errorHeight, lobe);
      const Accuracy accuracy = compare(pixels, exact, specularPixels, exactSpecular);
      candidates.push_back({model, segments, timing.ratio, accuracy.rmse, accuracy.highlightKept});
      rows << key << ',' << nameOf(model) << ',' << segments << ',' << timing.ratio << ','
           << accuracy.rmse << ',' << accuracy.highlightKept << '\n';
    }
  }
  if (cacheFile) {
    // Appended to what is there: other light counts and sizes stay cached.
    std::error_code ec;
    std::filesystem::create_directories(cacheFile->parent_path(), ec);
    std::string all;
    if (std::ifstream old(*cacheFile); old) all.assign(std::istreambuf_iterator<char>(old), {});
    all += rows.str();
    (void)writeFileAtomically(*cacheFile, all);  // a cache: best effort
  }
  return candidates;
}

Choice choose(const std::vector<Candidate>& candidates, double maxError,
              std::optional<int> segments) {
  Choice choice;
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates) {
    if (segments && c.segments != *segments) continue;
    if (c.rmseLevels > 255.0 * maxError || 1.0 - c.highlightKept > maxError) continue;
    if (!best || c.cost < best->cost) best = &c;
  }
  char line[400];
  if (!best) {
    std::snprintf(line, sizeof line,
                  "no program%s keeps RMSE within %.2f levels and highlight loss within %.1f%%",
                  segments ? " at this tessellation" : " at any tessellation", 255.0 * maxError,
                  100.0 * maxError);
    choice.explanation = line;
    return choice;
  }
  choice.picked = *best;
  // Name the cheapest candidate that was turned down, to say why the pick costs what it does.
  const Candidate* cheaper = nullptr;
  for (const Candidate& c : candidates)
    if ((!segments || c.segments == *segments) && c.cost < best->cost &&
        (!cheaper || c.cost < cheaper->cost))
      cheaper = &c;
  std::snprintf(line, sizeof line,
                "picked %s at %d segments: %.2fx the unlit floor, RMSE %.2f levels, highlight kept "
                "%.1f%%",
                std::string(nameOf(best->model)).c_str(), best->segments, best->cost,
                best->rmseLevels, 100.0 * best->highlightKept);
  choice.explanation = line;
  if (cheaper) {
    std::snprintf(line, sizeof line,
                  "; the cheaper %s at %d segments (%.2fx) misses it: RMSE %.2f levels, highlight "
                  "kept %.1f%%",
                  std::string(nameOf(cheaper->model)).c_str(), cheaper->segments, cheaper->cost,
                  cheaper->rmseLevels, 100.0 * cheaper->highlightKept);
    choice.explanation += line;
  }
  return choice;
}

Expected<Candidate> pickForScene(const Scene& scene, bool builtInScene, double maxError, int width,
                                 int height, const std::optional<std::filesystem::path>& cacheFile,
                                 const std::function<void(const std::string&)>& log) {
  const int lights = std::max<int>(1, int(scene.lights.size()));
  double shininess = 0.0;  // the sharpest material sets the bar
  for (const Material& material : scene.materials)
    shininess = std::max(shininess, material.constants.shininess);
  auto candidates = calibrate(lights, shininess, width, height, cacheFile, log);
  if (!candidates) return candidates.error();
  // A file's meshes are what they are: its densest one picks the calibration row (a
  // k-segment sphere has about k^2 triangles), rounded down to stay on the safe side.
  std::optional<int> segments;
  if (!builtInScene) {
    std::size_t triangles = 0;
    for (const Draw& draw : scene.draws)
      triangles = std::max(triangles, scene.meshes[draw.mesh].triangleCount());
    segments = kSegments[0];
    for (int k : kSegments)
      if (k <= std::sqrt(double(triangles))) segments = k;
  }
  const Choice choice = choose(*candidates, maxError, segments);
  char bound[32];
  std::snprintf(bound, sizeof bound, "%g", maxError);
  log("--max-error " + std::string(bound) + ": " + choice.explanation);
  if (choice.picked) return *choice.picked;
  const Candidate* best = nullptr;
  for (const Candidate& c : *candidates)
    if ((!segments || c.segments == *segments) && (!best || c.rmseLevels < best->rmseLevels))
      best = &c;
  log("warning: nothing meets the bound; rendering with the most accurate, " +
      std::string(nameOf(best->model)));
  return *best;
}

}  // namespace illum::choice
