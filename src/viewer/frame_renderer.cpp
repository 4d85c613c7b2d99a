// SPDX-License-Identifier: MIT
#include "viewer/frame_renderer.h"

#include "scene/scene.h"

#include "gl/gl.h"
#include "gl/pass_state.h"
#include "render/shader_library.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace illum {

Status FrameRenderer::start(const Scene& scene,
                            const std::optional<std::filesystem::path>& shaderDir) {
  renderer_.emplace();
  renderer_->upload(scene);
  // --shader-dir is compiled before the first frame, as `illum render` does: a folder that
  // does not compile is bad input (exit 2), not a silent fall back to the built-in shaders.
  if (shaderDir) {
    auto files = loadShaderFiles(*shaderDir);
    if (!files) return files.error();
    if (Status status = renderer_->reloadShaders(std::move(files.value()), scene); !status)
      return status;
  }
  // Every program for the scene is built before the first frame: switching never hitches.
  for (ShadingModel model : kAllShadingModels)
    if (Status status = renderer_->prepare(scene, model); !status) return status;
  auto presenter = Presenter::create(embeddedShaderFiles());
  if (!presenter) return presenter.error();
  presenter_.emplace(std::move(presenter.value()));
  timer_ = gl::Query::create();
  return success();
}

Status FrameRenderer::ensureTargets(int width, int height) {
  for (auto* target : {&frame_, &reference_}) {
    if (*target && (*target)->width() == width && (*target)->height() == height) continue;
    auto created = gl::RenderTarget::create(width, height, gl::ColorFormat::Rgba32F);
    if (!created) return created.error();
    target->emplace(std::move(created.value()));
  }
  return success();
}

namespace {

// Mesa 22.3's llvmpipe answers about 0 for any pass: a timer that reads under a tenth of the wall
// clock is not believed.
std::string passTiming(double gpu, double wall) {
  char timing[200];
  if (gpu > 0.1 * wall)
    std::snprintf(timing, sizeof timing, "scene pass %.2f ms GPU (timer query), %.2f ms wall", gpu,
                  wall);
  else
    std::snprintf(timing, sizeof timing,
                  "scene pass %.2f ms wall; the GL timer query reads %.3f ms, not believed", wall,
                  gpu);
  return timing;
}

}  // namespace

Status FrameRenderer::draw(const Frame& f) {
  if (Status status = ensureTargets(f.width, f.height); !status) return status;
  const Scene& scene = f.scene;
  const ViewerSettings& settings = f.settings;
  paneMilliseconds_.assign(f.panes.size(), 0.0);

  const auto drawPanes = [&](const gl::RenderTarget& target, bool reference) -> Status {
    target.bind();
    // The whole target is cleared first: the panel's strip and the grid's spare cells stay
    // the background, not a stale frame.
    glViewport(0, 0, f.width, f.height);
    glClearColor(float(scene.background.r), float(scene.background.g), float(scene.background.b),
                 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (std::size_t p = 0; p < f.panes.size(); ++p) {
      const Pane& pane = f.panes[p];
      if (pane.shows == PaneShows::LobePlot) continue;
      const auto started = std::chrono::steady_clock::now();
      const ShadingModel model = reference ? ShadingModel::Phong : pane.model;
      if (Status s = renderer_->draw(sceneToDraw(scene, settings, model), f.cameras[p], model,
                                     pane.viewport);
          !s)
        return s;
      if (settings.paneTimes && !reference) {
        glFinish();  // only when asked: it stalls the pipeline once per pane
        paneMilliseconds_[p] =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
                .count();
      }
    }
    return success();
  };

  const auto started = std::chrono::steady_clock::now();
  glBeginQuery(GL_TIME_ELAPSED, timer_->id());
  Status status = drawPanes(*frame_, false);
  // The reference, per-pixel Phong in every pane, for the heat map or the captions' error.
  const bool measure = settings.paneErrors;
  if (status && (differencePane(f.panes) || measure)) status = drawPanes(*reference_, true);
  glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  const double wall =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  GLuint64 nanoseconds = 0;
  glGetQueryObjectui64v(timer_->id(), GL_QUERY_RESULT, &nanoseconds);
  const double gpu = double(nanoseconds) * 1e-6;
  timing_ = passTiming(gpu, wall);
  if (!status) return status;
  paneErrors_.clear();
  if (measure) {  // a readback of both targets: only when asked
    const std::vector<float> drawn = frame_->readRgba32F(), phong = reference_->readRgba32F();
    for (const Pane& pane : f.panes)  // the plot's pane has no picture to measure: NaN
      paneErrors_.push_back(pane.shows == PaneShows::LobePlot
                                ? std::nan("")
                                : paneRmseLevels(drawn, phong, f.width, f.height, pane.viewport));
  }
  if (Status overlays = drawOverlays(f); !overlays) return overlays;
  presentPanes(f);
  return success();
}

Status FrameRenderer::drawOverlays(const Frame& f) {
  const Scene& scene = f.scene;
  const ViewerSettings& settings = f.settings;
  std::vector<glm::dvec3> markerPositions;
  std::vector<glm::vec3> markerColors;
  for (std::size_t j = 0; j < scene.lights.size(); ++j) {
    markerPositions.push_back(scene.lights[j].positionWorld);
    markerColors.emplace_back(settings.lights[j].enabled
                                  ? glm::clamp(scene.lights[j].color, 0.0, 1.0)
                                  : glm::dvec3(0.25));
  }
  // The wireframe and the light markers go over the measured frame: they are no program's
  // error, and a marker inside a pane would count as one.
  frame_->bind();
  for (std::size_t p = 0; p < f.panes.size(); ++p) {
    const Pane& pane = f.panes[p];
    if (pane.shows == PaneShows::LobePlot) continue;
    // Not over a heat map, where the wires would read as error.
    if (settings.wireframe && pane.shows != PaneShows::Difference)
      if (Status s =
              renderer_->drawWireframe(scene, f.cameras[p], pane.viewport, {0.9f, 0.9f, 0.9f});
          !s)
        return s;
    if (settings.showMarkers && settings.layout == Layout::Single)
      if (Status s = renderer_->drawMarkers(markerPositions, markerColors, f.markerRadius,
                                            f.cameras[p], pane.viewport);
          !s)
        return s;
  }
  return success();
}

void FrameRenderer::presentPanes(const Frame& f) {
  const Scene& scene = f.scene;
  const ViewerSettings& settings = f.settings;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  PresentOptions present;
  present.differenceScale = settings.differenceScale;
  present.markNonFinite = settings.markNonFinite;
  present.exposure = std::exp2(settings.exposureStops);
  present.markOverOne = settings.markOverOne;
  // Each pane over its own viewport, texel for pixel, as its picture or its heat map: no pixel
  // is presented twice. Around them (the panel's strip, the grid's spare cells, the lobe plot's
  // pane) the background, as a pane presents it.
  const glm::dvec3 around = glm::clamp(scene.background * double(present.exposure), 0.0, 1.0);
  gl::PassState::over(0, 0, f.width, f.height).apply();  // unencoded, as the present pass writes
  glClearColor(float(around.r), float(around.g), float(around.b), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  for (const Pane& pane : f.panes) {
    if (pane.shows == PaneShows::LobePlot) continue;
    present.showDifference = pane.shows == PaneShows::Difference;
    presenter_->present(frame_->colorTexture(), reference_->colorTexture(), pane.viewport, present);
  }
}

}  // namespace illum
