// SPDX-License-Identifier: MIT
//
// Each pane's camera for the frame renderer, and the overlay ImGui draws over the picture:
// each pane's caption, the lobe plot's pane, the light markers, the heat legend and the
// shader error banner.
#include "ui/ui_scale.h"
#include "viewer/viewer_app.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

namespace illum {

Status Viewer::drawScene(const std::vector<Pane>& shown) {
  std::vector<Camera> cameras;
  for (const Pane& pane : shown) cameras.push_back(model_.paneView(pane.viewport));
  const double markerRadius =
      model_.bounds.empty() ? 0.05 : 0.012 * glm::length(model_.bounds.max - model_.bounds.min);
  const Status status = frameRenderer_->draw({model_.scene, model_.settings, shown, cameras,
                                              framebufferWidth_, framebufferHeight_, markerRadius});
  info_.frameTime = frameRenderer_->timing();
  return status;
}

void Viewer::drawLobePane(const PaneRect& pane) {
  const LobePlotInput input = lobePlotFollowingProbe(model_.settings, model_.scene, info_);
  std::string caption = input.cut == LobeCut::InPlane
                            ? "S in the plane of incidence"
                            : "S across the plane of incidence, through R";
  char said[128];
  std::snprintf(said, sizeof said, ", L at %.0f\u00a0deg from N; %s scale",
                model_.settings.incidenceDegrees, input.logScale ? "log" : "linear");
  caption += said;
  if (input.fixedTop) {
    std::snprintf(said, sizeof said, ", fixed at %.3g", *input.fixedTop);
    caption += said;
  }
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

// The program, its state, and the pane's time and error when shown.
std::string Viewer::paneCaption(const Pane& pane, std::size_t p, const std::string& state) {
  std::string caption(programInfo(pane.model).label);
  if (!state.empty()) caption += ", " + state;
  if (pane.shows == PaneShows::Difference)
    caption += pane.model == ShadingModel::Phong ? " - itself: black, nothing differs"
                                                 : " - per-pixel Phong";
  const std::vector<double>& paneMilliseconds = frameRenderer_->paneMilliseconds();
  if (model_.settings.paneTimes && p < paneMilliseconds.size() && paneMilliseconds[p] > 0.0) {
    char ms[32];
    std::snprintf(ms, sizeof ms, "  %.1f\u00a0ms", paneMilliseconds[p]);
    caption += ms;
  }
  if (p < frameRenderer_->paneErrors().size() && !std::isnan(frameRenderer_->paneErrors()[p])) {
    char rmse[48];
    std::snprintf(rmse, sizeof rmse, "  RMSE\u00a0%.2f", frameRenderer_->paneErrors()[p]);
    caption += rmse;
  }
  return caption;
}

// The difference pane's scale: 0 to the levels the heat map's top colour means.
void Viewer::drawHeatLegend(ImDrawList* draw, const Viewport& v,
                            const std::optional<ImVec2>& heatCaption, float toWindow) {
  const float size = ImGui::GetFontSize(), pad = 0.5f * size;
  const float width = 0.35f * float(v.width) * toWindow, height = 0.8f * size;
  // At the pane's top right, over what is usually background: the bottom holds the floor,
  // whose error a lesson points at. Below the presenting panel's folded bar, if it is there.
  const float paneTop = float(framebufferHeight_ - v.y - v.height) * toWindow;
  // Under a caption long enough to reach it, and under the presenting panel's folded bar.
  const float left = float(v.x + v.width) * toWindow - width - 2.0f * pad;
  const float underCaption = heatCaption && heatCaption->x + pad > left ? heatCaption->y : 0.0f;
  const float underBar = foldedBar_ && paneTop < foldedBar_->w ? foldedBar_->w : 0.0f;
  const ImVec2 origin(left, std::max({paneTop, underCaption, underBar}) + 2.0f * pad);
  char top[48];
  std::snprintf(top, sizeof top, "%.0f levels", double(model_.settings.differenceScale * 255.0f));
  draw->AddRectFilled({origin.x - pad, origin.y - pad},
                      {origin.x + width + pad, origin.y + height + 1.6f * size},
                      IM_COL32(0, 0, 0, 170));
  drawHeatBar(draw, origin, width, height);
  draw->AddText({origin.x, origin.y + height + 0.2f * size}, IM_COL32(255, 255, 255, 255), "0");
  draw->AddText({origin.x + width - ImGui::CalcTextSize(top).x, origin.y + height + 0.2f * size},
                IM_COL32(255, 255, 255, 255), top);
}

void Viewer::drawOverlay(const std::vector<Pane>& shown) {
  // In the picture's font, which follows the window and not the panel's presentation scale.
  ImGui::PushFont(pictureFont());
  // Where the difference pane's caption ends, to the right and below.
  std::optional<ImVec2> heatCaption;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float toWindow =
      framebufferWidth_ > 0 ? float(windowWidth_) / float(framebufferWidth_) : 1.0f;
  for (std::size_t p = 0; p < shown.size(); ++p) {
    const Viewport& v = shown[p].viewport;
    const Camera view = model_.paneView(v);
    const PaneRect rect{float(v.x) * toWindow,
                        float(framebufferHeight_ - v.y - v.height) * toWindow,
                        float(v.width) * toWindow, float(v.height) * toWindow};
    if (shown[p].shows == PaneShows::LobePlot) {
      drawLobePane(rect);
      continue;
    }
    const std::string state = paneState(model_.scene, model_.settings, shown[p].model);
    const std::string caption = paneCaption(shown[p], p, state);
    // One program in its default state needs no caption (the panel or the bar names it), and
    // its frame stays comparable pixel for pixel with `illum render`'s; a state the picture
    // would not show (4n, one term) is captioned. The light markers stay below the caption.
    PaneRect markerRect = rect;
    TakenRects taken;

    // Presenting, the picture names its program: no panel or bar is there to.
    if (model_.settings.layout != Layout::Single || !frameRenderer_->paneErrors().empty() ||
        !state.empty() || model_.settings.panel == PanelMode::Floating) {
      // The empty picture left of the pane, up to the next pane in its row or the area's edge.
      int emptyFrom = layout().scene.x;
      for (const Pane& other : shown)
        if (other.viewport.x + other.viewport.width <= v.x && other.viewport.y < v.y + v.height &&
            v.y < other.viewport.y + other.viewport.height)
          emptyFrom = std::max(emptyFrom, other.viewport.x + other.viewport.width);
      // Below the presenting panel's folded bar where that would cover the caption.
      PaneRect under = rect;
      const ImFont* font = captionFont();
      const float captionRight =
          rect.x + std::min(rect.width,
                            font->CalcTextSizeA(font->FontSize, FLT_MAX, 0.0f, caption.c_str()).x +
                                2.0f * font->FontSize);
      if (foldedBar_ && foldedBar_->x < captionRight && rect.x < foldedBar_->z &&
          foldedBar_->y < rect.y + 2.0f * font->FontSize && rect.y < foldedBar_->w) {
        under.y = foldedBar_->w + 2.0f;
        under.height = std::max(rect.y + rect.height - under.y, 1.0f);
      }
      const float band = drawCaption(draw, under, caption, float(v.x - emptyFrom) * toWindow);
      markerRect.y = under.y + band;
      markerRect.height = std::max(rect.y + rect.height - markerRect.y, 1.0f);
      taken.rects.push_back({rect.x, rect.y, rect.x + rect.width, under.y + band});
      if (shown[p].shows == PaneShows::Difference) heatCaption = ImVec2(captionRight, markerRect.y);
    }
    // Markers and names only where one program fills the window: in a comparison the panes
    // frame their content edge to edge, and an arrow at the edge would sit on the scene.
    if (model_.settings.showMarkers && model_.settings.layout == Layout::Single) {
      const glm::dmat4 clip = clipFromView(view, double(v.width) / v.height) * viewFromWorld(view);
      for (std::size_t j = 0; j < model_.scene.lights.size(); ++j)
        drawLightMarker(draw, markerRect, clip, model_.scene.lights[j],
                        model_.settings.lights[j].enabled, int(j), taken);
    }
  }
  if (probeMarkShown()) drawProbeMark(draw, probeMark_->at);
  // The difference view's scale on the picture too, where the room reads the heat map.
  if (const Pane* heatPane = differencePane(shown))
    drawHeatLegend(draw, heatPane->viewport, heatCaption, toWindow);
  // A shader that failed to compile, and a write refused, are said on the picture, where the
  // room looks.
  const std::string banner = info_.shaderError +
                             (info_.shaderError.empty() || info_.writeError.empty() ? "" : "\n") +
                             info_.writeError;
  if (!banner.empty() && !shown.empty()) {
    const Viewport area = layout().scene;
    const PaneRect picture{float(area.x) * toWindow,
                           float(framebufferHeight_ - area.y - area.height) * toWindow,
                           float(area.width) * toWindow, float(area.height) * toWindow};
    drawBanner(draw, picture, banner);
  }
  ImGui::PopFont();
}

}  // namespace illum
