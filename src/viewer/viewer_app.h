// SPDX-License-Identifier: MIT
//
// The viewer: the window's loop, coordinating the jobs that have classes of their own. Input
// becomes commands through the key table (keys.h) and the action table (actions.h); the model
// those commands change is the scene and ViewerSettings (ui/settings.h), which the panel edits
// too; FrameRenderer (frame_renderer.h) owns the GL targets and draws the panes; Recorder
// (recorder.h) writes screenshots and videos. This class's files: viewer_app.cpp (the frame
// loop, the panel, the size of things), input.cpp (keys, the mouse, the probe), scripted.cpp
// (running parsed --actions), passes.cpp (the panes' cameras, captions and light markers),
// window.cpp (GLFW and ImGui).
#pragma once

#include "ui/panel.h"
#include "viewer/frame_renderer.h"
#include "viewer/overlay.h"
#include "viewer/panes.h"
#include "viewer/recorder.h"
#include "viewer/view_model.h"
#include "viewer/viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <deque>
#include <filesystem>
#include <optional>
#include <set>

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
  // The window's split between panel and scene for this frame's size and scale.
  WindowLayout layout() const;
  std::vector<Pane> panes() const;
  void updateUiScale();
  Status drawFrame();
  Status drawScene(const std::vector<Pane>& panes);
  void drawOverlay(const std::vector<Pane>& panes);
  std::string paneCaption(const Pane& pane, std::size_t index, const std::string& state);
  void drawHeatLegend(ImDrawList* draw, const Viewport& pane,
                      const std::optional<ImVec2>& captionEnd, float toWindow);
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
  bool scriptWaits();
  Status applyLight(const Action& action);
  Status applyRecord(const Action& action);
  void applyCamera(const Action& action);
  void reportFrame();
  // `set NAME VALUE`, the value already checked against its range; false for a name the
  // viewer has no setter for.
  bool applySetting(const std::string& name, double value);
  lighting::MaterialConstants& editedConstants();  // the material the sliders edit
  void probeAt(double windowX, double windowY);
  void reloadShaders();
  // The shader folder polled: a change of its text reloads, without a key.
  void reloadShadersIfChanged(std::chrono::steady_clock::time_point now);
  // Each checked against what the viewer reads (options_.inputs) and shown on the status line;
  // a failure is the caller's to print or return. A scene is saved only if it would load again.
  // An empty path saves to the first free illum-scene-N.gltf.
  Status save(std::filesystem::path path);
  Status capture(const std::filesystem::path& path);
  // Starts a recording (to path, or the next illum-recording-N.mp4) or ends the one running.
  Status toggleRecording(std::optional<std::filesystem::path> path);
  void recordFrame();
  void say(const std::string& line);
  void sayError(const Error& error);
  // A write asked for by a key or the panel that was refused or failed: said on stderr and on
  // the picture, where the room looks, for a few seconds.
  void writeFailed(const Error& error);
  void retessellate();
  void autoPick();
  int lightUnderCursor(double x, double y) const;

  GLFWwindow* window_;
  ViewModel model_;
  ViewerOptions options_;
  PanelInfo info_;
  std::optional<FrameRenderer> frameRenderer_;
  Recorder recorder_{options_.inputs};  // a reference: a later reload's folder counts too
  std::optional<std::filesystem::path> shaderDir_;
  std::vector<std::string> watchedShaders_;      // the folder's text at the last reload
  std::set<std::filesystem::path> foldersRead_;  // shader folders added to options_.inputs
  std::chrono::steady_clock::time_point lastShaderPoll_{};
  int reloads_ = 0;  // every reload, good or bad: `wait reload` waits for the next
  bool waitingForReload_ = false;
  int reloadsAtWait_ = 0;
  // A scripted resize, until the window has that size or this many frames went by.
  std::optional<std::pair<int, int>> resizeTo_;
  int resizeWaits_ = 0;
  static constexpr int kMostResizeFrames = 120;
  int saves_ = 0;  // the next illum-scene-N.gltf to try
  std::chrono::steady_clock::time_point writeErrorUntil_{};
  std::deque<Action> actions_;
  int waitFrames_ = 0;
  int frameCount_ = 0;
  bool quit_ = false;
  // The sizes of this frame: the window in screen units, the framebuffer in pixels.
  int windowWidth_ = 0, windowHeight_ = 0, framebufferWidth_ = 0, framebufferHeight_ = 0;
  float appliedUiScale_ = 0.0f, appliedPictureScale_ = 0.0f;
  // Mouse: which button drags what.
  enum class Drag { None, Orbit, Pan, Light } drag_ = Drag::None;
  int dragLight_ = -1;
  double cursorX_ = 0.0, cursorY_ = 0.0;
  // The probed pixel, in window units, marked on screen while the picture under it is the one
  // probed: the same layout, panel, window size and camera.
  struct ProbeMark {
    glm::vec2 at;
    Layout layout;
    PanelMode panel;
    int width, height;
    glm::dmat4 camera;
  };
  std::optional<ProbeMark> probeMark_;
  std::optional<ImVec4> foldedBar_;  // presenting: the folded panel, which captions move below
  bool probeMarkShown() const;
  // The whole frame by wall clock, swap included (the scene pass is frameRenderer_'s to time).
  double frameMilliseconds_ = 0.0;
  std::chrono::steady_clock::time_point lastFrame_{};
};

}  // namespace illum
