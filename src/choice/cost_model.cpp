// SPDX-License-Identifier: MIT
//
// The machine's cost model: what a frame costs per triangle, pixel and light, measured as ratios
// against one floor frame and kept in the --max-error cache.
#include "choice/cost_model.h"

#include "choice/calibration_cache.h"
#include "choice/measure.h"
#include "gl/render_target.h"
#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <sstream>

namespace illum::choice {
namespace {

// The frames the model is measured on, at 640x360: the benchmark sphere coarse (12 segments)
// and fine (128), each drawn with one light and with kManyLights.
constexpr int kWidth = 640, kHeight = 360, kCoarseSegments = 12, kFineSegments = 128;
constexpr int kManyLights = 16;
// A ratio is measured in rounds of pairs until its interval is this narrow, or the pairs run
// out: a loaded machine takes more rounds, not a different answer.
constexpr double kStableSpread = 0.03;
constexpr int kPairsPerRound = 8, kMostPairs = 32;
// A cached model is measured again when a check's ratio is off the prediction by more than this
// factor: a busy machine stretches both sides of a check alike, a model that does not describe
// the machine is off by more.
constexpr double kCheckFactor = 2.0;
// The widest tie: a model measured among other jobs can have a spread of 100%, which would make
// every candidate a tie and the pick the most accurate one, whatever it costs.
constexpr double kWidestTie = 0.1;

// Half the width of the median's 95% interval (the order statistics n/2 -+ 0.98 sqrt(n)),
// relative to the median.
Ratio ratioOf(std::vector<double> ratios) {
  std::sort(ratios.begin(), ratios.end());
  const double n = double(ratios.size());
  const double reach = 0.98 * std::sqrt(n);
  const auto at = [&](double rank) { return ratios[std::size_t(std::clamp(rank, 0.0, n - 1.0))]; };
  Ratio ratio;
  ratio.median = percentile(ratios, 0.5);
  ratio.spread =
      ratio.median > 0.0
          ? 0.5 * (at(std::ceil(n / 2.0 + reach)) - at(std::floor(n / 2.0 - reach))) / ratio.median
          : 1.0;
  return ratio;
}

// How many times the shorter frame of a pair is drawn to last about as long as the longer, so a
// busy machine's interruptions land on both sides alike: their ratio, from 1 to 16.
int repeatsFor(double ratio) {
  return std::clamp(int(std::lround(ratio)), 1, 16);
}

std::function<void()> repeated(const std::function<void()>& frame, int times) {
  return [frame, times] {
    for (int i = 0; i < times; ++i) {
      frame();
      glFinish();
    }
  };
}

Ratio stableRatio(const std::function<void()>& a, const std::function<void()>& b) {
  const int repeats = repeatsFor(alternate(a, b, 3).ratio);
  const std::function<void()> longB = repeated(b, repeats);
  std::vector<double> ratios;
  Ratio ratio;
  while (int(ratios.size()) < kMostPairs) {
    const Timing timing = alternate(a, longB, kPairsPerRound);
    for (std::size_t i = 0; i < timing.timesA.size(); ++i)
      ratios.push_back(timing.timesA[i] / timing.timesB[i] * repeats);
    ratio = ratioOf(ratios);
    if (ratio.spread <= kStableSpread) break;
  }
  return ratio;
}

// The benchmark sphere with one light and with sixteen, uploaded once.
struct Sphere {
  Scene one, many;
  Renderer renderer;
  Work work;
};

Expected<std::unique_ptr<Sphere>> sphere(int segments, gl::RenderTarget& target) {
  auto made = std::make_unique<Sphere>();
  made->one = benchScene(segments, 1, 32.0);
  made->many = benchScene(segments, kManyLights, 32.0);
  made->renderer.upload(made->one);
  auto draws = drawIndices(made->renderer, made->one, *made->one.camera, target);
  if (!draws) return draws.error();
  made->work = {made->one.meshes[0].triangleCount(), made->one.meshes[0].positions.size(),
                std::size_t(std::count(draws->begin(), draws->end(), 0)), 1};
  // The programs compile on their first frame, which alternate() leaves untimed: a cached
  // model's check compiles only the two it draws.
  return made;
}

struct Frames {
  std::unique_ptr<gl::RenderTarget> target;
  std::unique_ptr<Sphere> coarse, fine;

  std::function<void()> frame(Sphere& s, bool manyLights, std::optional<ShadingModel> model) {
    return [this, &s, manyLights, model] {
      const Scene& scene = manyLights ? s.many : s.one;
      const Viewport whole{0, 0, kWidth, kHeight};
      target->bind();
      if (model)
        (void)s.renderer.draw(scene, *scene.camera, *model, whole);
      else
        (void)s.renderer.drawUnlit(scene, *scene.camera, whole);
    };
  }
  std::function<void()> floor() { return frame(*coarse, false, std::nullopt); }
};

Expected<Frames> frames() {
  auto target = gl::RenderTarget::create(kWidth, kHeight, gl::ColorFormat::Rgba32F);
  if (!target) return target.error();
  Frames made;
  made.target = std::make_unique<gl::RenderTarget>(std::move(target.value()));
  auto coarse = sphere(kCoarseSegments, *made.target);
  if (!coarse) return coarse.error();
  auto fine = sphere(kFineSegments, *made.target);
  if (!fine) return fine.error();
  made.coarse = std::move(coarse.value());
  made.fine = std::move(fine.value());
  return made;
}

CostRatios measuredRatios(Frames& f) {
  CostRatios r;
  r.coarse = f.coarse->work;
  r.fine = f.fine->work;
  r.manyLights = kManyLights;
  const Timing floor = alternate(
      f.floor(), [] {}, kPairsPerRound);
  r.floorMs = floor.medianA;
  const auto gouraud = ShadingModel::Gouraud, phong = ShadingModel::Phong;
  r.fineUnlit = stableRatio(f.frame(*f.fine, false, std::nullopt), f.floor());
  r.fineGouraud = stableRatio(f.frame(*f.fine, false, gouraud), f.floor());
  r.fineGouraudLights =
      stableRatio(f.frame(*f.fine, true, gouraud), f.frame(*f.fine, false, gouraud));
  r.coarsePhong = stableRatio(f.frame(*f.coarse, false, phong), f.floor());
  r.coarsePhongLights =
      stableRatio(f.frame(*f.coarse, true, phong), f.frame(*f.coarse, false, phong));
  return r;
}

// Whether the model still describes the machine: two checks, each 3 pairs, the shorter side
// repeated to last as long: 16 lights against one at the fine sphere's vertices (Gouraud), and at
// the coarse sphere's pixels (Phong). Each pair is of one kind of work on one mesh (llvmpipe runs
// the vertex stage on one thread and the fragment stage on every core), so a busy machine stretches
// both sides alike; a vertex frame against a fragment-bound one would not be (measured: 4.2
// quiet, 2.1 beside other jobs).
bool stillHolds(const CostModel& model, Frames& f, std::string& why) {
  const auto ratio = [&](const Work& one, ShadingModel program) {
    Work many = one;
    many.lights = kManyLights;
    return predictedMs(model, many, program) / predictedMs(model, one, program);
  };
  const auto gouraud = ShadingModel::Gouraud, phong = ShadingModel::Phong;
  struct Check {
    const char* what;
    std::function<void()> frame, base;
    double predicted;
  };
  const Check checks[] = {
      {"gouraud, 16 lights against 1", f.frame(*f.fine, true, gouraud),
       f.frame(*f.fine, false, gouraud), ratio(f.fine->work, gouraud)},
      {"phong, 16 lights against 1", f.frame(*f.coarse, true, phong),
       f.frame(*f.coarse, false, phong), ratio(f.coarse->work, phong)},
  };
  for (const Check& check : checks) {
    const int repeats = repeatsFor(check.predicted);
    const double measured =
        alternate(check.frame, repeated(check.base, repeats), 3).ratio * repeats;
    if (measured < check.predicted * kCheckFactor && measured > check.predicted / kCheckFactor)
      continue;
    char text[200];
    std::snprintf(text, sizeof text,
                  "the cached model put a check frame (%s) at %.2f and it took %.2f: measured "
                  "again",
                  check.what, check.predicted, measured);
    why = text;
    return false;
  }
  return true;
}

std::string modelKey() {
  // The profile is left out: a core and a compatibility context draw these frames alike, and
  // the bench and render must share one model.
  std::string version = gl::text(GL_VERSION);
  for (const char* profile : {" (Core Profile)", " (Compatibility Profile)"})
    if (const auto at = version.find(profile); at != std::string::npos)
      version.erase(at, std::char_traits<char>::length(profile));
  std::string key = "v2 " + gl::text(GL_RENDERER) + " " + version;
  std::replace(key.begin(), key.end(), ',', ';');
  return key;
}

// The key's row, when it makes sense; `why` says so when there is a row that does not.
std::optional<CostModel> cachedModel(const std::filesystem::path& file, const std::string& key,
                                     std::string& why) {
  const auto text = cacheText(file);
  if (!text) return std::nullopt;
  std::istringstream in(*text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string rowKey, when;
    std::getline(fields, rowKey, ',');
    if (rowKey != key) continue;
    std::getline(fields, when, ',');
    CostModel model;
    char comma = 0;
    // A coefficient that is not positive, finite and below a millisecond is measured again.
    if (fields >> model.perTriangle >> comma >> model.perVertexLight >> comma >> model.perPixel >>
            comma >> model.perPixelLight >> comma >> model.floorMs >> comma >> model.spread &&
        positive(model.perTriangle, 1.0) && positive(model.perVertexLight, 1.0) &&
        positive(model.perPixel, 1.0) && positive(model.perPixelLight, 1.0) &&
        positive(model.floorMs, 1e4) && sane(model.spread, 1.0)) {
      model.measuredAt = when;
      model.fromCache = true;
      return model;
    }
    why =
        "the cached cost model's row is not a model (each coefficient a positive number of "
        "milliseconds below 1, a spread from 0 to 1): measured again";
  }
  return std::nullopt;
}

}  // namespace

double predictedMs(const CostModel& model, const Work& work, ShadingModel program) {
  const double lights = work.lights;
  const double lighting = isPerVertex(program)
                              ? model.perVertexLight * double(work.vertices) * lights
                              : model.perPixelLight * double(work.pixels) * lights;
  return model.perTriangle * double(work.triangles) + model.perPixel * double(work.pixels) +
         lighting;
}

double tieFraction(const CostModel& model) {
  return std::clamp(model.spread, 0.05, kWidestTie);
}

CostModel costModelFrom(const CostRatios& r) {
  const auto above = [](const Ratio& ratio, double base) {
    return std::max(ratio.median - base, std::max(0.01, ratio.spread * ratio.median));
  };
  const double extraLights = double(std::max(1, r.manyLights - 1));
  const double triangles = double(
      std::max<std::size_t>(1, r.fine.triangles - std::min(r.fine.triangles, r.coarse.triangles)));
  const double coarsePixels = double(std::max<std::size_t>(1, r.coarse.pixels));
  // In floor frames first: the floor is the coarse sphere's triangles and pixels.
  const double perTriangle = above(r.fineUnlit, 1.0) / triangles;
  const double perPixel =
      std::max(1.0 - perTriangle * double(r.coarse.triangles), 0.01) / coarsePixels;
  const double perVertexLight = r.fineGouraud.median * above(r.fineGouraudLights, 1.0) /
                                (extraLights * double(std::max<std::size_t>(1, r.fine.vertices)));
  const double perPixelLight =
      r.coarsePhong.median * above(r.coarsePhongLights, 1.0) / (extraLights * coarsePixels);
  CostModel model;
  model.floorMs = r.floorMs;
  model.perTriangle = perTriangle * r.floorMs;
  model.perPixel = perPixel * r.floorMs;
  model.perVertexLight = perVertexLight * r.floorMs;
  model.perPixelLight = perPixelLight * r.floorMs;
  for (const Ratio* ratio :
       {&r.fineUnlit, &r.fineGouraud, &r.fineGouraudLights, &r.coarsePhong, &r.coarsePhongLights})
    model.spread = std::max(model.spread, ratio->spread);
  return model;
}

std::optional<CostModel> cachedCostModel(const std::filesystem::path& cacheFile) {
  std::string unused;
  return cachedModel(cacheFile.parent_path() / "cost-model.csv", modelKey(), unused);
}

Expected<CostModel> measureCostModel(const std::optional<std::filesystem::path>& requestedCache) {
  const std::optional<std::filesystem::path> cacheFile =
      requestedCache ? std::optional(requestedCache->parent_path() / "cost-model.csv")
                     : std::nullopt;
  const std::string key = modelKey();
  auto made = frames();
  if (!made) return made.error();
  Frames& f = *made;
  std::string note;
  if (const auto model = cacheFile ? cachedModel(*cacheFile, key, note) : std::nullopt) {
    if (stillHolds(*model, f, note)) {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      return *model;
    }
  }
  CostModel model = costModelFrom(measuredRatios(f));
  model.note = note;
  model.measuredAt = utcNow();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (model.spread > kWidestTie) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the cost model's spread is %.0f%%: measured among other jobs; delete %s on a "
                  "quiet machine to measure it again",
                  100.0 * model.spread, cacheFile ? cacheFile->string().c_str() : "the cache");
    model.note += (model.note.empty() ? "" : "; ") + std::string(text);
  }
  if (cacheFile) {
    std::ostringstream row;
    row.precision(9);
    row << key << ',' << model.measuredAt << ',' << model.perTriangle << ',' << model.perVertexLight
        << ',' << model.perPixel << ',' << model.perPixelLight << ',' << model.floorMs << ','
        << model.spread << '\n';
    replaceInCache(*cacheFile, key, row.str());
  }
  return model;
}

}  // namespace illum::choice
