// SPDX-License-Identifier: MIT
//
// The viewer's state and its jobs, one file each: viewer_app.cpp (the frame loop, the panel,
// the size of things), input.cpp (keys through the key table, the mouse, the probe),
// scripted.cpp (running parsed --actions), passes.cpp (the scene passes, the present pass,
// captions and light markers), window.cpp (GLFW and ImGui).
#pragma once

#include "gl/objects.h"
#include "gl/render_target.h"
#include "render/presenter.h"
#include "render/renderer.h"
#include "render/video_writer.h"
#include "ui/panel.h"
#include "viewer/orbit_camera.h"
#include "viewer/overlay.h"
#include "viewer/panes.h"
#include "viewer/viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <optional>

namespace illum {

class Viewer {
 public:
  Viewer(GLFWwindow* window, Scene scene, const ViewerOptions& options);

  Status start();
  Status run();

  void onKey(KeyChord chord);
  void onMouseButton(int button, int action);
  void onCursor(double x, double y);
  void onScroll(double dy);

 private:
  Camera camera() const { return orbit_ ? orbit_->camera() : sceneView_; }
  // The camera `pane` draws with: one program's view keeps the camera's framing, the
  // comparison views frame the content for their panes.
  Camera paneView(const Viewport& pane) const;
  glm::dvec3 center() const { return bounds_.empty() ? glm::dvec3(0.0) : bounds_.center(); }
  OrbitCamera& orbit();
  // The window's split between panel and scene for this frame's size and scale.
  WindowLayout layout() const;
  std::vector<Pane> panes() const;
  void updateUiScale();
  Status drawFrame();
  Status drawScene(const std::vector<Pane>& panes);
  void drawOverlay(const std::vector<Pane>& panes);
  // The lobe plot filling a pane (window units), captioned by its cut.
  void drawLobePane(const PaneRect& pane);
  void drawPanel();
  // A screenshot asked for this frame: written after it is drawn. `interactive`: from a key
  // or the panel, whose failure the status line shows; a script's failure ends the run.
  struct CaptureRequest {
    std::filesystem::path path;
    bool interactive = false;
  };
  Status runActions(std::optional<CaptureRequest>& capture);
  void probeAt(double windowX, double windowY);
  void reloadShaders();
  // Each checked against what the viewer reads (options_.inputs) and shown on the status line;
  // a failure is the caller's to print or return. A scene is saved only if it would load again.
  Status save(const std::filesystem::path& path);
  Status capture(const std::filesystem::path& path);
  // Starts a recording (to path, or the next illum-recording-N.mp4) or ends the one running.
  Status toggleRecording(std::optional<std::filesystem::path> path);
  void recordFrame();
  void say(const std::string& line);
  void sayError(const Error& error);
  void animateLights(double seconds);
  void retessellate();
  void autoPick();
  int lightUnderCursor(double x, double y) const;

  GLFWwindow* window_;
  Scene scene_;
  // Found once (and again when the meshes are rebuilt), not per frame: both walk every vertex.
  Bounds bounds_ = worldBounds(scene_);
  Camera sceneView_ = sceneCamera(scene_);
  // What the scene camera frames, found with bounds_: the comparison views fit it to their
  // panes, relative to the camera as it orbits, so a zoom still zooms.
  Framing framing_ = framingOf(sceneView_, contentCorners(scene_));
  ViewerOptions options_;
  ViewerSettings settings_;
  PanelInfo info_;
  std::optional<Renderer> renderer_;
  std::optional<Presenter> presenter_;
  std::optional<gl::RenderTarget> frame_, reference_;
  std::optional<OrbitCamera> orbit_;
  std::optional<std::filesystem::path> shaderDir_;
  std::filesystem::file_time_type shaderStamp_{};
  std::deque<Action> actions_;
  int waitFrames_ = 0;
  int frameCount_ = 0;
  bool quit_ = false;
  int captures_ = 0, recordings_ = 0;
  std::optional<VideoWriter> video_;
  Viewport recordArea_;  // the picture when the recording started, in framebuffer pixels
  // The sizes of this frame: the window in screen units, the framebuffer in pixels.
  int windowWidth_ = 0, windowHeight_ = 0, framebufferWidth_ = 0, framebufferHeight_ = 0;
  float appliedUiScale_ = 0.0f;
  // Mouse: which button drags what.
  enum class Drag { None, Orbit, Pan, Light } drag_ = Drag::None;
  int dragLight_ = -1;
  double cursorX_ = 0.0, cursorY_ = 0.0;
  std::optional<glm::vec2> probeMark_;  // the probed pixel, in window units, marked on screen
  // Timing: the whole frame by wall clock; the scene pass by GL timer query where it works.
  std::optional<gl::Query> timer_;
  double sceneMilliseconds_ = 0.0, gpuMilliseconds_ = 0.0, frameMilliseconds_ = 0.0;
  std::vector<double> paneMilliseconds_;
  std::vector<double> paneErrors_;  // RMSE against per-pixel Phong, levels, when asked
  std::chrono::steady_clock::time_point lastFrame_{};
};

}  // namespace illum
