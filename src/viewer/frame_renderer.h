// SPDX-License-Identifier: MIT
//
// The viewer's GL side: the programs, the two RGBA32F targets the panes are drawn into (the
// frame, and per-pixel Phong where a pane needs it as a reference), the present pass to the
// window, and what each frame measured. No window, no ImGui: the viewer hands it the panes and
// their cameras.
#pragma once

#include "gl/objects.h"
#include "gl/render_target.h"
#include "render/presenter.h"
#include "render/renderer.h"
#include "ui/settings.h"
#include "viewer/panes.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace illum {

class FrameRenderer {
 public:
  // Uploads the scene and builds, before any frame, every program (from shaderDir when given:
  // a folder that does not compile is the caller's bad input) and the present pass.
  Status start(const Scene& scene, const std::optional<std::filesystem::path>& shaderDir);

  struct Frame {
    const Scene& scene;
    const ViewerSettings& settings;
    const std::vector<Pane>& panes;
    const std::vector<Camera>& cameras;  // one per pane
    int width = 0, height = 0;           // the framebuffer's pixels
    double markerRadius = 0.05;          // the lights' discs, world units
  };
  // The panes, the reference where a pane shows a difference or the captions an error, the
  // wireframe and the light markers, then the present pass into the window's framebuffer.
  Status draw(const Frame& frame);

  Renderer& renderer() { return *renderer_; }
  // Each pane's time when settings.paneTimes is on (0 otherwise).
  const std::vector<double>& paneMilliseconds() const { return paneMilliseconds_; }
  // Each pane's RMSE against per-pixel Phong, levels of 255, when settings.paneErrors is on.
  const std::vector<double>& paneErrors() const { return paneErrors_; }
  // The last scene pass's time, as the frame tab says it.
  const std::string& timing() const { return timing_; }

 private:
  Status ensureTargets(int width, int height);
  // The wireframe and the light markers, over the measured frame; then each pane presented.
  Status drawOverlays(const Frame& frame);
  void presentPanes(const Frame& frame);

  std::optional<Renderer> renderer_;
  std::optional<Presenter> presenter_;
  std::optional<gl::RenderTarget> frame_, reference_;
  std::optional<gl::Query> timer_;
  std::vector<double> paneMilliseconds_, paneErrors_;
  std::string timing_;
};

}  // namespace illum
