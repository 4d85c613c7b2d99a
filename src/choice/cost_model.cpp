// SPDX-License-Identifier: MIT
//
// The machine's cost model: what a frame costs per triangle, pixel and light, measured in
// alternating frames and kept in the --max-error cache.
#include "choice/calibration_cache.h"
#include "choice/measure.h"
#include "gl/render_target.h"
#include "render/renderer.h"

#include <algorithm>
#include <memory>
#include <sstream>

namespace illum::choice {

double predictedMs(const CostModel& model, const Work& work, ShadingModel program) {
  const double lights = work.lights;
  const double lighting = isPerVertex(program)
                              ? model.perVertexLight * double(work.vertices) * lights
                              : model.perPixelLight * double(work.pixels) * lights;
  return model.perTriangle * double(work.triangles) + model.perPixel * double(work.pixels) +
         lighting;
}

Expected<CostModel> measureCostModel(const std::optional<std::filesystem::path>& requestedCache) {
  const std::optional<std::filesystem::path> cacheFile =
      requestedCache ? std::optional(requestedCache->parent_path() / "cost-model.csv")
                     : std::nullopt;
  std::string key = "v1 " + gl::text(GL_RENDERER) + " " + gl::text(GL_VERSION);
  for (char& c : key)
    if (c == ',') c = ';';
  if (const auto text = cacheFile ? cacheText(*cacheFile) : std::nullopt) {
    std::istringstream in(*text);
    for (std::string line; std::getline(in, line);) {
      std::istringstream fields(line);
      std::string rowKey, when;
      std::getline(fields, rowKey, ',');
      std::getline(fields, when, ',');
      CostModel model;
      char comma = 0;
      // Milliseconds per triangle, vertex-light, pixel and pixel-light: a negative, non-finite
      // or absurd one (a millisecond each) is measured again.
      if (rowKey == key &&
          fields >> model.perTriangle >> comma >> model.perVertexLight >> comma >> model.perPixel >>
              comma >> model.perPixelLight &&
          sane(model.perTriangle, 1.0) && sane(model.perVertexLight, 1.0) &&
          sane(model.perPixel, 1.0) && sane(model.perPixelLight, 1.0)) {
        model.measuredAt = when;
        model.fromCache = true;
        return model;
      }
    }
  }
  // Each coefficient from one pair of frames that differ only in what it prices, timed in
  // alternation (medians of 9 pairs) on the benchmark sphere at 640x360.
  const int width = 640, height = 360, pairs = 9;
  auto target = gl::RenderTarget::create(width, height, gl::ColorFormat::Rgba32F);
  if (!target) return target.error();
  const Viewport whole{0, 0, width, height};
  struct Setup {
    Scene scene;
    Renderer renderer;
    Work work;
  };
  const auto setup = [&](int segments, int lights) -> Expected<std::unique_ptr<Setup>> {
    auto made = std::make_unique<Setup>();
    made->scene = benchScene(segments, lights, 32.0);
    made->renderer.upload(made->scene);
    auto draws = drawIndices(made->renderer, made->scene, *made->scene.camera, *target);
    if (!draws) return draws.error();
    made->work = {
        made->scene.meshes[0].triangleCount(), made->scene.meshes[0].positions.size(),
        std::size_t(std::count_if(draws->begin(), draws->end(), [](int d) { return d >= 0; })),
        lights};
    for (ShadingModel model : {ShadingModel::Gouraud, ShadingModel::Phong})
      if (Status status = made->renderer.prepare(made->scene, model); !status)
        return status.error();
    return made;
  };
  const auto frame = [&](Setup& s, std::optional<ShadingModel> model) {
    return [&s, model, &target, whole] {
      target->bind();
      if (model)
        (void)s.renderer.draw(s.scene, *s.scene.camera, *model, whole);
      else
        (void)s.renderer.drawUnlit(s.scene, *s.scene.camera, whole);
    };
  };
  auto coarse = setup(12, 1), fine = setup(192, 1), coarse8 = setup(12, 8), fine8 = setup(192, 8);
  for (const auto* made : {&coarse, &fine, &coarse8, &fine8})
    if (!*made) return made->error();
  Setup &c1 = **coarse, &f1 = **fine, &c8 = **coarse8, &f8 = **fine8;
  const auto difference = [&](Setup& a, std::optional<ShadingModel> am, Setup& b,
                              std::optional<ShadingModel> bm) {
    const Timing timing = alternate(frame(a, am), frame(b, bm), pairs);
    return std::max(0.0, timing.medianA - timing.medianB);
  };
  CostModel model;
  model.perTriangle = difference(f1, std::nullopt, c1, std::nullopt) /
                      double(f1.work.triangles - c1.work.triangles);
  const Timing unlit = alternate(
      frame(c1, std::nullopt), [] {}, pairs);
  model.perPixel = std::max(0.0, unlit.medianA - model.perTriangle * double(c1.work.triangles)) /
                   double(std::max<std::size_t>(1, c1.work.pixels));
  model.perVertexLight = difference(f8, ShadingModel::Gouraud, f1, ShadingModel::Gouraud) /
                         (7.0 * double(f1.work.vertices));
  model.perPixelLight = difference(c8, ShadingModel::Phong, c1, ShadingModel::Phong) /
                        (7.0 * double(std::max<std::size_t>(1, c1.work.pixels)));
  model.measuredAt = utcNow();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (cacheFile) {
    std::ostringstream row;
    row.precision(9);
    row << key << ',' << model.measuredAt << ',' << model.perTriangle << ',' << model.perVertexLight
        << ',' << model.perPixel << ',' << model.perPixelLight << '\n';
    appendToCache(*cacheFile, row.str());
  }
  return model;
}

}  // namespace illum::choice
