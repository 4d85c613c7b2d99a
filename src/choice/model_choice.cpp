// SPDX-License-Identifier: MIT
#include "choice/model_choice.h"

#include "choice/calibration_cache.h"
#include "choice/measure.h"
#include "core/atomic_file.h"
#include "core/file_read.h"
#include "gl/render_target.h"
#include "image/flip.h"
#include "image/png.h"
#include "render/renderer.h"
#include "scene/default_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <utility>

namespace illum::choice {
namespace {

// Not a program that exists to show a mistake, however cheap it is.
std::vector<ShadingModel> choosablePrograms() {
  std::vector<ShadingModel> models;
  for (const ProgramInfo& program : kPrograms)
    if (program.choosable) models.push_back(program.model);
  return models;
}

// The cache is a CSV whose first column is the key; commas in the renderer become ';'.
std::string cacheKey(const std::vector<Scene>& scenes, const std::vector<ShaderFile>& shaders,
                     int width, int height, bool srgb) {
  std::uint64_t hash = 0;
  for (const Scene& scene : scenes) hash = hash * 31 + sceneFingerprint(scene);
  for (const ShaderFile& file : shaders)
    hash = hash * 31 + std::hash<std::string>{}(file.name + '\0' + file.text);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  std::string key = "v4 " + gl::text(GL_RENDERER) + " " + gl::text(GL_VERSION) + " scene=" + hex +
                    " size=" + std::to_string(width) + "x" + std::to_string(height) +
                    (srgb ? " srgb" : " linear");
  for (char& c : key)
    if (c == ',') c = ';';
  return key;
}

// 8-bit levels of a linear value as written. The sRGB curve is tabulated (linear between 4097
// samples, within 0.01 levels of the formula): the choice encodes millions of values.
class Encoder {
 public:
  explicit Encoder(bool srgb) : srgb_(srgb) {
    for (std::size_t i = 0; i < kSamples; ++i) {
      table_[i] = 255.0 * srgbEncoded(double(i) / (kSamples - 1));
    }
  }
  double operator()(double linear) const {
    const double v = std::clamp(linear, 0.0, 1.0);
    if (!srgb_) return 255.0 * v;
    const double at = v * (kSamples - 1);
    const std::size_t i = std::min(std::size_t(at), kSamples - 2);
    return table_[i] + (at - double(i)) * (table_[i + 1] - table_[i]);
  }

 private:
  static constexpr std::size_t kSamples = 4097;
  bool srgb_;
  double table_[kSamples];
};

// Pixels whose 3x3 neighbourhood sees one draw in this frame and the same one in the reference.
std::vector<bool> interior(const std::vector<int>& draws, const std::vector<int>& reference,
                           int width, int height) {
  std::vector<bool> inside(draws.size(), false);
  for (int y = 1; y + 1 < height; ++y)
    for (int x = 1; x + 1 < width; ++x) {
      const std::size_t i = std::size_t(y) * width + x;
      bool same = draws[i] >= 0 && reference[i] == draws[i];
      for (int dy = -1; dy <= 1 && same; ++dy)
        for (int dx = -1; dx <= 1 && same; ++dx) {
          const std::size_t j = std::size_t(y + dy) * width + (x + dx);
          same = draws[j] == draws[i] && reference[j] == draws[i];
        }
      inside[i] = same;
    }
  return inside;
}

// LDR-FLIP between the frame and its reference, both sRGB-encoded, averaged over `inside`.
double meanFlip(const std::vector<float>& frame,
                const std::vector<std::vector<float>>& referenceFrames,
                const std::vector<int>& referenceDraws, const Scene& finest, ShadingModel model,
                const std::vector<bool>& inside, int width, int height) {
  const Encoder srgb(true);
  Image test{width, height, std::vector<std::uint8_t>(frame.size(), 255)};
  Image reference = test;
  for (std::size_t i = 0; i < inside.size(); ++i) {
    const int draw = referenceDraws[i];
    const auto lobe =
        draw < 0 ? programInfo(model).lobe
                 : finest.materials[finest.draws[std::size_t(draw)].material].reference.value_or(
                       programInfo(model).lobe);
    for (std::size_t c = 0; c < 3; ++c) {
      test.rgba[4 * i + c] = std::uint8_t(std::lround(srgb(frame[4 * i + c])));
      reference.rgba[4 * i + c] =
          std::uint8_t(std::lround(srgb(referenceFrames[std::size_t(lobe)][4 * i + c])));
    }
  }
  const FlipResult flip = computeFlip(reference, test, kDefaultPixelsPerDegree);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < inside.size(); ++i)
    if (inside[i]) sum += flip.errorMap[i], ++count;
  return count ? sum / double(count) : 0.0;
}

}  // namespace

ShadingModel referenceProgram(lighting::Lobe lobe) {
  for (const ProgramInfo& program : kPrograms)
    if (program.evaluation == Evaluation::PerPixel && program.unitNormal && program.lobe == lobe)
      return program.model;
  return ShadingModel::Phong;
}

SceneUnderTest sceneUnderTest(const Scene& scene, bool builtInScene) {
  if (!builtInScene) return {[scene](double) { return scene; }, {1.0}};
  return {[scene](double t) {
            Scene rebuilt = scene;
            rebuilt.meshes = defaultScene(t).meshes;
            return rebuilt;
          },
          {1.0, 2.0, 4.0, 8.0}};
}

namespace {

// What the candidates are measured against: each material's own lobe per pixel on the finest
// meshes, and which draw (and so which lobe) each pixel shows.
struct Reference {
  std::vector<std::vector<float>> frames{2};  // by lighting::Lobe
  std::vector<int> draws;
  std::vector<std::int8_t> lobes;  // per pixel: the material's lobe, or -1 for either
};

Status drawInto(Renderer& renderer, const Scene& scene, const Camera& camera, ShadingModel model,
                gl::RenderTarget& target, std::vector<float>& pixels) {
  if (Status status = renderer.prepare(scene, model); !status) return status;
  target.bind();
  if (Status status = renderer.draw(scene, camera, model, {0, 0, target.width(), target.height()});
      !status)
    return status;
  target.readRgba32F(pixels);
  return success();
}

Expected<Reference> referenceOf(const Scene& finest, const Camera& camera,
                                const std::vector<ShaderFile>& shaders, gl::RenderTarget& target) {
  Reference reference;
  Renderer renderer(shaders);
  renderer.upload(finest);
  auto draws = drawIndices(renderer, finest, camera, target);
  if (!draws) return draws.error();
  reference.draws = std::move(draws.value());
  for (lighting::Lobe lobe : {lighting::Lobe::Phong, lighting::Lobe::Blinn})
    if (Status status = drawInto(renderer, finest, camera, referenceProgram(lobe), target,
                                 reference.frames[std::size_t(lobe)]);
        !status)
      return status.error();
  reference.lobes.assign(reference.draws.size(), -1);
  for (std::size_t i = 0; i < reference.draws.size(); ++i)
    if (const int draw = reference.draws[i]; draw >= 0)
      if (const auto lobe = finest.materials[finest.draws[std::size_t(draw)].material].reference)
        reference.lobes[i] = std::int8_t(*lobe);
  return reference;
}

Loss lossOf(const std::vector<float>& frame, const Reference& reference,
            const std::vector<bool>& inside, lighting::Lobe ownLobe, const Encoder& encoded) {
  double squaredLevels = 0.0, squaredError = 0.0, squaredReference = 0.0;
  Loss loss;
  for (std::size_t i = 0; i < inside.size(); ++i) {
    if (!inside[i]) continue;
    const int lobe = reference.lobes[i] < 0 ? int(ownLobe) : reference.lobes[i];
    const std::vector<float>& expected = reference.frames[std::size_t(lobe)];
    for (std::size_t c = 0; c < 3; ++c) {
      const double got = frame[4 * i + c], want = expected[4 * i + c];
      const double levels = std::abs(encoded(got) - encoded(want));
      squaredLevels += levels * levels;
      loss.maxLevels = std::max(loss.maxLevels, levels);
      squaredError += (got - want) * (got - want);
      squaredReference += want * want;
    }
    ++loss.pixels;
  }
  if (loss.pixels > 0) loss.rmseLevels = std::sqrt(squaredLevels / (3.0 * double(loss.pixels)));
  if (squaredReference > 0.0) loss.relative = std::sqrt(squaredError / squaredReference);
  return loss;
}

Work workOf(const Scene& scene, const std::vector<int>& draws) {
  Work work;
  work.lights = int(scene.lights.size());
  for (const Draw& draw : scene.draws) {
    work.vertices += scene.meshes[draw.mesh].positions.size();
    work.triangles += scene.meshes[draw.mesh].triangleCount();
  }
  work.pixels =
      std::size_t(std::count_if(draws.begin(), draws.end(), [](int d) { return d >= 0; }));
  return work;
}

}  // namespace

Expected<Measurement> measure(const SceneUnderTest& under, int width, int height, bool srgb,
                              const std::optional<std::filesystem::path>& requestedCache,
                              const MeasureOptions& options) {
  const bool usual = options.programs.empty() && !options.flip;
  const std::vector<ShadingModel> programs = usual ? choosablePrograms() : options.programs;
  const std::optional<std::filesystem::path> cacheFile =
      usual ? requestedCache : std::optional<std::filesystem::path>();
  // Each tessellation's scene, built once: for the key, and for the frames on a miss.
  std::vector<Scene> scenes;
  for (double t : under.tessellations) scenes.push_back(under.sceneAt(t));
  const std::string key = cacheKey(scenes, under.shaders, width, height, srgb);
  if (cacheFile)
    if (auto hit = cached(*cacheFile, key, programs.size() * under.tessellations.size()))
      return *hit;

  auto target = gl::RenderTarget::create(width, height, gl::ColorFormat::Rgba32F);
  if (!target) return target.error();
  const Scene& finest = scenes.back();
  const Camera camera = sceneCamera(finest);
  auto reference = referenceOf(finest, camera, under.shaders, *target);
  if (!reference) return reference.error();

  const auto encoder = std::make_unique<Encoder>(srgb);
  Measurement measurement;
  measurement.measuredAt = utcNow();
  std::ostringstream rows;
  std::vector<float> frame;
  for (std::size_t t = 0; t < scenes.size(); ++t) {
    const double tessellation = under.tessellations[t];
    const bool finestMeshes = t + 1 == scenes.size();
    const Scene& scene = scenes[t];
    Renderer renderer(under.shaders);
    renderer.upload(scene);
    auto draws = finestMeshes ? Expected<std::vector<int>>(reference->draws)
                              : drawIndices(renderer, scene, camera, *target);
    if (!draws) return draws.error();
    const std::vector<bool> inside = interior(*draws, reference->draws, width, height);
    const Work work = workOf(scene, *draws);
    for (ShadingModel model : programs) {
      // The finest meshes' per-pixel frames are the references themselves.
      const lighting::Lobe lobe = programInfo(model).lobe;
      const bool isReference = finestMeshes && referenceProgram(lobe) == model;
      if (!isReference)
        if (Status status = drawInto(renderer, scene, camera, model, *target, frame); !status)
          return status.error();
      const std::vector<float>& drawn = isReference ? reference->frames[std::size_t(lobe)] : frame;
      Loss loss = lossOf(drawn, *reference, inside, lobe, *encoder);
      if (options.flip)
        loss.flipMean = meanFlip(drawn, reference->frames, reference->draws, finest, model, inside,
                                 width, height);
      measurement.candidates.push_back({model, tessellation, work, loss, 0.0});
      rows << key << ',' << measurement.measuredAt << ',' << nameOf(model) << ',' << tessellation
           << ',' << work.triangles << ',' << work.vertices << ',' << work.pixels << ','
           << work.lights << ',' << loss.rmseLevels << ',' << loss.maxLevels << ',' << loss.relative
           << ',' << loss.pixels << '\n';
    }
  }
  if (cacheFile) replaceInCache(*cacheFile, key, rows.str());
  return measurement;
}

namespace {

std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

bool withinBound(const Candidate& c, double maxError) {
  return c.loss.rmseLevels <= 255.0 * maxError && c.loss.relative <= maxError;
}

std::string describe(const Candidate& c, bool withTessellation) {
  char text[200];
  std::snprintf(text, sizeof text, "%s%s: %.2f ms, RMSE %.2f levels, unclamped %.2f%%",
                std::string(nameOf(c.model)).c_str(),
                withTessellation ? (" x" + std::to_string(int(c.tessellation))).c_str() : "",
                c.cost, c.loss.rmseLevels, 100.0 * c.loss.relative);
  return text;
}

bool severalTessellations(const std::vector<Candidate>& candidates) {
  for (const Candidate& c : candidates)
    if (c.tessellation != candidates.front().tessellation) return true;
  return false;
}

}  // namespace

Choice choose(const std::vector<Candidate>& candidates, double maxError, double tie) {
  Choice choice;
  const bool tessellations = severalTessellations(candidates);
  const Candidate* cheapest = nullptr;
  for (const Candidate& c : candidates)
    if (withinBound(c, maxError) && (!cheapest || c.cost < cheapest->cost)) cheapest = &c;
  char line[400];
  if (!cheapest) {
    std::snprintf(
        line, sizeof line,
        "no program%s keeps RMSE within %.3g levels and the unclamped error within %.3g%%",
        tessellations ? " at any tessellation" : "", 255.0 * maxError, 100.0 * maxError);
    choice.explanation = line;
    return choice;
  }
  const auto tied = [&](const Candidate& c) { return c.cost <= cheapest->cost * (1.0 + tie); };
  const Candidate* best = cheapest;
  for (const Candidate& c : candidates)
    if (withinBound(c, maxError) && tied(c) &&
        (c.loss.relative < best->loss.relative ||
         (c.loss.relative == best->loss.relative && c.cost < best->cost)))
      best = &c;
  choice.picked = *best;
  choice.explanation = "picked " + describe(*best, tessellations);
  if (best != cheapest) {
    std::snprintf(line, sizeof line,
                  "; it ties with %s (costs within %.0f%%, what the cost model resolves) and "
                  "its error is smaller",
                  describe(*cheapest, tessellations).c_str(), 100.0 * tie);
    choice.explanation += line;
  }
  // The candidate just below the pick in cost, and beyond the tie, says why the pick costs what
  // it does.
  const Candidate* cheaper = nullptr;
  for (const Candidate& c : candidates)
    if (c.cost < cheapest->cost && (!cheaper || c.cost > cheaper->cost)) cheaper = &c;
  if (cheaper)
    choice.explanation += "; the cheaper " + describe(*cheaper, tessellations) + " misses it";
  return choice;
}

Expected<Candidate> pickForScene(const Scene& scene, bool builtInScene, double maxError, int width,
                                 int height, bool srgb,
                                 const std::optional<std::filesystem::path>& requestedCache,
                                 const std::function<void(const std::string&)>& log,
                                 const std::vector<ShaderFile>& shaders) {
  // Decided once, so that what is said ("cached in ...") is what is done.
  const std::optional<std::filesystem::path> cacheFile =
      requestedCache && cacheUsable(*requestedCache) ? requestedCache : std::nullopt;
  SceneUnderTest under = sceneUnderTest(scene, builtInScene);
  under.shaders = shaders;
  auto measured = measure(under, width, height, srgb, cacheFile);
  if (!measured) return measured.error();
  auto costs = measureCostModel(cacheFile);
  if (!costs) return costs.error();
  std::vector<Candidate>& candidates = measured->candidates;
  for (Candidate& c : candidates) c.cost = predictedMs(*costs, c.work, c.model);
  const bool tessellations = under.tessellations.size() > 1;
  char bound[32], line[200];
  std::snprintf(bound, sizeof bound, "--max-error %g: ", maxError);
  std::snprintf(line, sizeof line,
                "RMSE within %.3g levels (%s) and unclamped error within %.3g%%, against each "
                "material's reference",
                255.0 * maxError, srgb ? "sRGB" : "linear", 100.0 * maxError);
  log(bound + std::string(line));
  for (const Candidate& c : candidates) {
    const bool overRmse = c.loss.rmseLevels > 255.0 * maxError,
               overUnclamped = c.loss.relative > maxError;
    log("  " + describe(c, tessellations) +
        (overRmse && overUnclamped ? "  (over: both)"
         : overRmse                ? "  (over: RMSE)"
         : overUnclamped           ? "  (over: unclamped)"
                                   : ""));
  }
  log(std::string(measured->fromCache ? "  losses read from the cache (measured " : "  measured ") +
      measured->measuredAt + (measured->fromCache ? ")" : "") +
      (cacheFile ? std::string(measured->fromCache ? ": " : ", cached in ") + cacheFile->string()
                 : std::string()));
  if (!costs->note.empty()) log("  " + costs->note);
  log(std::string("  cost model ") +
      (costs->fromCache ? "read from the cache (measured " : "measured ") + costs->measuredAt +
      (costs->fromCache ? ")" : "") + ", ties within " + shortNumber(100.0 * tieFraction(*costs)) +
      "%: ms per frame = triangles x " + shortNumber(costs->perTriangle) + " + pixels x " +
      shortNumber(costs->perPixel) + " + lights x (vertices x " +
      shortNumber(costs->perVertexLight) + " per vertex, or pixels x " +
      shortNumber(costs->perPixelLight) + " per pixel)");
  if (!candidates.empty() && candidates.front().loss.pixels == 0)
    log("warning: no interior pixel of the scene is in view, so every program meets any bound: "
        "the pick says nothing about the scene");
  const Choice choice = choose(candidates, maxError, tieFraction(*costs));
  log(bound + choice.explanation);
  if (choice.picked) return *choice.picked;
  const Candidate* best = nullptr;
  for (const Candidate& c : candidates)
    if (!best || c.loss.relative < best->loss.relative) best = &c;
  log("warning: nothing meets the bound; rendering with the least unclamped error, " +
      describe(*best, tessellations));
  return *best;
}

}  // namespace illum::choice
