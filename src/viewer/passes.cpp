// SPDX-License-Identifier: MIT
//
// The scene passes (each pane the whole scene with its own aspect, into an RGBA32F target),
// the present pass, and the overlay ImGui draws over the picture: each pane's caption and
// the light markers at the edge for lights out of view.
#include "gl/gl.h"
#include "ui/ui_scale.h"
#include "viewer/viewer_app.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace illum {

Status Viewer::drawScene(const std::vector<Pane>& shown) {
  for (auto* target : {&frame_, &reference_}) {
    if (!*target || (*target)->width() != framebufferWidth_ ||
        (*target)->height() != framebufferHeight_) {
      auto created =
          gl::RenderTarget::create(framebufferWidth_, framebufferHeight_, gl::ColorFormat::Rgba32F);
      if (!created) return created.error();
      target->emplace(std::move(created.value()));
    }
  }
  std::vector<glm::dvec3> markerPositions;
  std::vector<glm::vec3> markerColors;
  for (std::size_t j = 0; j < scene_.lights.size(); ++j) {
    markerPositions.push_back(scene_.lights[j].positionWorld);
    markerColors.emplace_back(settings_.lights[j].enabled
                                  ? glm::clamp(scene_.lights[j].color, 0.0, 1.0)
                                  : glm::dvec3(0.25));
  }
  const double markerRadius =
      bounds_.empty() ? 0.05 : 0.012 * glm::length(bounds_.max - bounds_.min);
  const bool timePanes = settings_.paneTimes;
  paneMilliseconds_.assign(shown.size(), 0.0);

  const auto drawPanes = [&](const gl::RenderTarget& target, bool reference) -> Status {
    target.bind();
    // The whole target is cleared first: the panel's strip and the grid's spare cells stay
    // the background, not a stale frame.
    glViewport(0, 0, framebufferWidth_, framebufferHeight_);
    glClearColor(float(scene_.background.r), float(scene_.background.g), float(scene_.background.b),
                 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (std::size_t p = 0; p < shown.size(); ++p) {
      const Pane& pane = shown[p];
      if (pane.shows == PaneShows::LobePlot) continue;
      const auto started = std::chrono::steady_clock::now();
      const ShadingModel model = reference ? ShadingModel::Phong : pane.model;
      const Camera view = paneView(pane.viewport);
      if (Status s =
              renderer_->draw(sceneToDraw(scene_, settings_, model), view, model, pane.viewport);
          !s)
        return s;
      if (timePanes && !reference) {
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
  const bool anyDifference = std::any_of(shown.begin(), shown.end(), [](const Pane& pane) {
    return pane.shows == PaneShows::Difference;
  });
  const bool measure = settings_.paneErrors && !anyDifference;
  if (status && (anyDifference || measure)) status = drawPanes(*reference_, true);
  glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  sceneMilliseconds_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  GLuint64 nanoseconds = 0;
  glGetQueryObjectui64v(timer_->id(), GL_QUERY_RESULT, &nanoseconds);
  gpuMilliseconds_ = double(nanoseconds) * 1e-6;
  char timing[200];
  // Mesa 22.3's llvmpipe answers about 0 for any pass: a timer that reads under a tenth of
  // the wall clock is not believed.
  if (gpuMilliseconds_ > 0.1 * sceneMilliseconds_)
    std::snprintf(timing, sizeof timing, "scene pass %.2f ms GPU (timer query), %.2f ms wall",
                  gpuMilliseconds_, sceneMilliseconds_);
  else
    std::snprintf(timing, sizeof timing,
                  "scene pass %.2f ms wall; the GL timer query reads %.3f ms, not believed",
                  sceneMilliseconds_, gpuMilliseconds_);
  info_.frameTime = timing;
  if (!status) return status;
  paneErrors_.clear();
  if (measure) {  // a readback of both targets: only when asked
    const std::vector<float> drawn = frame_->readRgba32F(), phong = reference_->readRgba32F();
    for (const Pane& pane : shown)
      paneErrors_.push_back(
          paneRmseLevels(drawn, phong, framebufferWidth_, framebufferHeight_, pane.viewport));
  }
  // The wireframe and the light markers go over the measured frame: they are no program's
  // error, and a marker inside a pane would count as one.
  frame_->bind();
  for (const Pane& pane : shown) {
    if (pane.shows == PaneShows::LobePlot) continue;
    const Camera view = paneView(pane.viewport);
    if (settings_.wireframe)
      if (Status s = renderer_->drawWireframe(scene_, view, pane.viewport, {0.9f, 0.9f, 0.9f}); !s)
        return s;
    if (settings_.showMarkers && settings_.layout == Layout::Single)
      if (Status s = renderer_->drawMarkers(markerPositions, markerColors, markerRadius, view,
                                            pane.viewport);
          !s)
        return s;
  }

  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  PresentOptions present;
  present.differenceScale = settings_.differenceScale;
  present.markNonFinite = settings_.markNonFinite;
  present.exposure = std::exp2(settings_.exposureStops);
  present.markOverOne = settings_.markOverOne;
  // Texel for pixel over the whole window: the panel's strip holds the background, and the
  // panel is drawn over it, never over the scene.
  presenter_->present(frame_->colorTexture(), reference_->colorTexture(),
                      {0, 0, framebufferWidth_, framebufferHeight_}, present);
  present.showDifference = true;
  for (const Pane& pane : shown)
    if (pane.shows == PaneShows::Difference)
      presenter_->present(frame_->colorTexture(), reference_->colorTexture(), pane.viewport,
                          present);
  return success();
}

void Viewer::drawLobePane(const PaneRect& pane) {
  const LobePlotInput input = lobePlotInput(settings_, scene_, info_);
  std::string caption = input.cut == LobeCut::InPlane
                            ? "S in the plane of incidence"
                            : "S across the plane of incidence, through R";
  char incidence[48];
  std::snprintf(incidence, sizeof incidence, ", L at %.0f deg from N", settings_.incidenceDegrees);
  caption += incidence;
  const float band = drawCaption(ImGui::GetBackgroundDrawList(), pane, caption);
  ImGui::SetNextWindowPos({pane.x, pane.y + band}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({pane.width, std::max(pane.height - band, 1.0f)}, ImGuiCond_Always);
  // Drawn on the picture, taking no clicks: the pane is the room's, the panel the controls.
  ImGui::Begin("lobe plot", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBringToFrontOnFocus);
  drawLobePlot(input, ImGui::GetContentRegionAvail().y, false);
  ImGui::End();
}

void Viewer::drawOverlay(const std::vector<Pane>& shown) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float toWindow =
      framebufferWidth_ > 0 ? float(windowWidth_) / float(framebufferWidth_) : 1.0f;
  for (std::size_t p = 0; p < shown.size(); ++p) {
    const Viewport& v = shown[p].viewport;
    const Camera view = paneView(v);
    const PaneRect rect{float(v.x) * toWindow,
                        float(framebufferHeight_ - v.y - v.height) * toWindow,
                        float(v.width) * toWindow, float(v.height) * toWindow};
    if (shown[p].shows == PaneShows::LobePlot) {
      drawLobePane(rect);
      continue;
    }
    std::string caption(programInfo(shown[p].model).label);
    const std::string state = paneState(scene_, settings_, shown[p].model);
    if (!state.empty()) caption += ", " + state;
    if (shown[p].shows == PaneShows::Difference)
      caption += shown[p].model == ShadingModel::Phong ? " - itself: black, nothing differs"
                                                       : " - per-pixel Phong";
    if (settings_.paneTimes && paneMilliseconds_[p] > 0.0) {
      char ms[32];
      std::snprintf(ms, sizeof ms, "  %.1f ms", paneMilliseconds_[p]);
      caption += ms;
    }
    if (p < paneErrors_.size()) {
      char rmse[48];
      std::snprintf(rmse, sizeof rmse, "  RMSE %.2f", paneErrors_[p]);
      caption += rmse;
    }
    // One program in its default state needs no caption (the panel or the bar names it), and
    // its frame stays comparable pixel for pixel with `illum render`'s; a state the picture
    // would not show (4n, one term) is captioned. The light markers stay below the caption.
    PaneRect markerRect = rect;
    TakenRects taken;
    // Presenting, the picture names its program: no panel or bar is there to.
    if (settings_.layout != Layout::Single || !paneErrors_.empty() || !state.empty() ||
        settings_.panel == PanelMode::Floating) {
      // The empty picture left of the pane, up to the next pane in its row or the area's edge.
      int emptyFrom = layout().scene.x;
      for (const Pane& other : shown)
        if (other.viewport.x + other.viewport.width <= v.x && other.viewport.y < v.y + v.height &&
            v.y < other.viewport.y + other.viewport.height)
          emptyFrom = std::max(emptyFrom, other.viewport.x + other.viewport.width);
      const float band = drawCaption(draw, rect, caption, float(v.x - emptyFrom) * toWindow);
      markerRect.y += band;
      markerRect.height = std::max(markerRect.height - band, 1.0f);
      taken.rects.push_back({rect.x, rect.y, rect.x + rect.width, rect.y + band});
    }
    // Markers and names only where one program fills the window: in a comparison the panes
    // frame their content edge to edge, and an arrow at the edge would sit on the scene.
    if (settings_.showMarkers && settings_.layout == Layout::Single) {
      const glm::dmat4 clip = clipFromView(view, double(v.width) / v.height) * viewFromWorld(view);
      for (std::size_t j = 0; j < scene_.lights.size(); ++j)
        drawLightMarker(draw, markerRect, clip, scene_.lights[j].positionWorld,
                        glm::clamp(scene_.lights[j].color, 0.0, 1.0), int(j), taken);
    }
  }
  if (probeMark_) drawProbeMark(draw, *probeMark_);
  // The difference view's scale on the picture too, where the room reads the heat map.
  const auto heatPane = std::find_if(shown.begin(), shown.end(), [](const Pane& pane) {
    return pane.shows == PaneShows::Difference;
  });
  if (heatPane != shown.end()) {
    const Viewport& v = heatPane->viewport;
    const float size = ImGui::GetFontSize(), pad = 0.5f * size;
    const float width = 0.35f * float(v.width) * toWindow, height = 0.8f * size;
    const ImVec2 origin(float(v.x + v.width) * toWindow - width - 2.0f * pad,
                        float(framebufferHeight_ - v.y) * toWindow - height - 2.5f * size);
    char top[48];
    std::snprintf(top, sizeof top, "%.0f levels", double(settings_.differenceScale * 255.0f));
    draw->AddRectFilled({origin.x - pad, origin.y - pad},
                        {origin.x + width + pad, origin.y + height + 1.6f * size},
                        IM_COL32(0, 0, 0, 170));
    drawHeatBar(draw, origin, width, height);
    draw->AddText({origin.x, origin.y + height + 0.2f * size}, IM_COL32(255, 255, 255, 255), "0");
    draw->AddText({origin.x + width - ImGui::CalcTextSize(top).x, origin.y + height + 0.2f * size},
                  IM_COL32(255, 255, 255, 255), top);
  }
  // A shader that failed to compile is said on the picture, where the room looks.
  if (!info_.shaderError.empty() && !shown.empty()) {
    const Viewport area = layout().scene;
    const PaneRect picture{float(area.x) * toWindow,
                           float(framebufferHeight_ - area.y - area.height) * toWindow,
                           float(area.width) * toWindow, float(area.height) * toWindow};
    drawBanner(draw, picture, info_.shaderError);
  }
}

}  // namespace illum
