// SPDX-License-Identifier: MIT
//
// Keys (looked up in the key table, keys.h), the mouse, and the pixel probe.
#include "reference/probe.h"
#include "viewer/viewer_app.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace illum {

void Viewer::onKey(KeyChord chord) {
  const KeyBinding* binding = keyFor(chord);
  if (!binding) return;
  switch (binding->command) {
    case KeyCommand::Program:
      model_.settings.model = kPrograms[std::size_t(binding->program)].model;
      break;
    case KeyCommand::CycleLayout:
      model_.settings.layout = model_.settings.layout == Layout::Single       ? Layout::Pair
                               : model_.settings.layout == Layout::Pair       ? Layout::SideBySide
                               : model_.settings.layout == Layout::SideBySide ? Layout::Grid
                                                                              : Layout::Single;
      break;
    case KeyCommand::Difference:
    case KeyCommand::WithDifference:
    case KeyCommand::WithLobe: {
      const Layout toggled = binding->command == KeyCommand::Difference ? Layout::Difference
                             : binding->command == KeyCommand::WithLobe ? Layout::WithLobe
                                                                        : Layout::WithDifference;
      model_.settings.layout = model_.settings.layout == toggled ? Layout::Single : toggled;
      break;
    }
    case KeyCommand::CycleTerm:
      model_.settings.term = Term((int(model_.settings.term) + 1) % 4);
      break;
    case KeyCommand::Wireframe:
      model_.settings.wireframe = !model_.settings.wireframe;
      break;
    case KeyCommand::MarkNonFinite:
      model_.settings.markNonFinite = !model_.settings.markNonFinite;
      break;
    case KeyCommand::MatchPhong:
      model_.settings.matchPhong = !model_.settings.matchPhong;
      break;
    case KeyCommand::Markers:
      model_.settings.showMarkers = !model_.settings.showMarkers;
      break;
    case KeyCommand::Panel:
      model_.settings.panel = model_.settings.panel == PanelMode::Docked ? PanelMode::Bar
                              : model_.settings.panel == PanelMode::Bar  ? PanelMode::Hidden
                                                                         : PanelMode::Docked;
      break;
    case KeyCommand::Present:
      model_.settings.panel =
          model_.settings.panel == PanelMode::Floating ? PanelMode::Docked : PanelMode::Floating;
      break;
    case KeyCommand::Probe:
      model_.settings.probeArmed = true;
      break;
    case KeyCommand::Frame: {
      const Viewport area = panes().front().viewport;
      // A narrow pane widens its field to keep the horizontal one (paneCamera): frame for that.
      model_.orbit().frame(model_.bounds,
                           std::max(kDesignAspect, double(area.width) / std::max(area.height, 1)));
      break;
    }
    case KeyCommand::ResetCamera:
      model_.orbitCamera.reset();
      break;
    case KeyCommand::OrbitLeft:
    case KeyCommand::OrbitRight:
    case KeyCommand::OrbitUp:
    case KeyCommand::OrbitDown: {
      // As the mouse would drag the scene: left turns it to the left, up tips the eye up.
      constexpr double kStep = 15.0 * lighting::kPi / 180.0;
      const KeyCommand c = binding->command;
      model_.orbit().orbit(c == KeyCommand::OrbitLeft    ? kStep
                           : c == KeyCommand::OrbitRight ? -kStep
                                                         : 0.0,
                           c == KeyCommand::OrbitUp     ? kStep
                           : c == KeyCommand::OrbitDown ? -kStep
                                                        : 0.0);
      break;
    }
    case KeyCommand::ZoomIn:
    case KeyCommand::ZoomOut:
      model_.orbit().zoom(binding->command == KeyCommand::ZoomIn ? 1.0 : -1.0);
      break;
    case KeyCommand::Record:
      if (Status status = toggleRecording(std::nullopt); !status) writeFailed(status.error());
      break;
    case KeyCommand::Capture: {
      Action screenshot;
      screenshot.verb = Action::Verb::Screenshot;
      screenshot.interactive = true;
      actions_.push_front(screenshot);
      break;
    }
    case KeyCommand::ReloadShaders:
      reloadShaders();
      break;
  }
}

void Viewer::probeAt(double windowX, double windowY) {
  // Window units to framebuffer pixels, then to the pane's own pixels from its top left.
  const double toPixels = windowWidth_ > 0 ? double(framebufferWidth_) / windowWidth_ : 1.0;
  const int x = int(std::floor(windowX * toPixels)), y = int(std::floor(windowY * toPixels));
  const std::vector<Pane> shown = panes();
  const int index = paneAt(shown, framebufferHeight_, x, y);
  if (index < 0 || shown[std::size_t(index)].shows == PaneShows::LobePlot) return;
  const Pane& pane = shown[std::size_t(index)];
  const int paneX = x - pane.viewport.x;
  const int paneY = (framebufferHeight_ - 1 - y) - pane.viewport.y;  // from the bottom
  const int fromTop = pane.viewport.height - 1 - paneY;
  Scene drawn = sceneToDraw(model_.scene, model_.settings, pane.model);
  drawn.meshes = model_.scene.meshes;
  drawn.textures = model_.scene.textures;
  const Camera view = model_.paneView(pane.viewport);
  info_.probe = reference::probePixel(drawn, view, pane.model, pane.viewport.width,
                                      pane.viewport.height, paneX, fromTop);
  // On stdout, so scripts and tests read the same numbers the panel shows.
  for (const std::string& line : reference::probeLines(*info_.probe))
    std::printf("illum: probe: %s\n", line.c_str());
  std::fflush(stdout);
  model_.settings.probeArmed = false;
  model_.settings.lobeFromProbe = true;  // the lobe plot follows the new probe
  probeMark_ = ProbeMark{glm::vec2(float(windowX), float(windowY)),
                         model_.settings.layout,
                         model_.settings.panel,
                         windowWidth_,
                         windowHeight_,
                         model_.camera().worldFromCamera};
}

bool Viewer::probeMarkShown() const {
  return probeMark_ && probeMark_->layout == model_.settings.layout &&
         probeMark_->panel == model_.settings.panel && probeMark_->width == windowWidth_ &&
         probeMark_->height == windowHeight_ &&
         probeMark_->camera == model_.camera().worldFromCamera;
}

int Viewer::lightUnderCursor(double x, double y) const {
  const std::vector<Pane> shown = panes();
  if (shown.size() != 1 || windowWidth_ <= 0) return -1;
  const Viewport& area = shown.front().viewport;
  const double toWindow = double(windowWidth_) / framebufferWidth_;
  const Camera view = model_.paneView(area);
  const glm::dmat4 clip =
      clipFromView(view, double(area.width) / area.height) * viewFromWorld(view);
  for (std::size_t j = 0; j < model_.scene.lights.size(); ++j) {
    const glm::dvec4 p = clip * glm::dvec4(model_.scene.lights[j].positionWorld, 1.0);
    if (p.w <= 0.0) continue;
    const double sx = (area.x + (p.x / p.w * 0.5 + 0.5) * area.width) * toWindow;
    const double sy =
        (framebufferHeight_ - area.y - (p.y / p.w * 0.5 + 0.5) * area.height) * toWindow;
    if (std::hypot(sx - x, sy - y) < 14.0) return int(j);
  }
  return -1;
}

void Viewer::onMouseButton(int button, int action) {
  if (action == GLFW_RELEASE) {
    drag_ = Drag::None;
    return;
  }
  glfwGetCursorPos(window_, &cursorX_, &cursorY_);
  if (button == GLFW_MOUSE_BUTTON_LEFT && model_.settings.probeArmed) {
    probeAt(cursorX_, cursorY_);
  } else if (button == GLFW_MOUSE_BUTTON_LEFT) {
    dragLight_ = model_.settings.showMarkers ? lightUnderCursor(cursorX_, cursorY_) : -1;
    drag_ = dragLight_ >= 0 ? Drag::Light : Drag::Orbit;
  } else {
    drag_ = Drag::Pan;
  }
}

void Viewer::onCursor(double x, double y) {
  const double height = std::max(windowHeight_, 1);
  const double dx = (x - cursorX_) / height, dy = (y - cursorY_) / height;
  cursorX_ = x;
  cursorY_ = y;
  switch (drag_) {
    case Drag::None:
      break;
    case Drag::Orbit:
      model_.orbit().orbit(-3.0 * dx, 3.0 * dy);
      break;
    case Drag::Pan:
      model_.orbit().pan(dx, -dy);
      break;
    case Drag::Light: {
      // In the plane through the light parallel to the image, as far as the cursor moved.
      const Camera view = model_.camera();
      Light& light = model_.scene.lights[std::size_t(dragLight_)];
      const glm::dvec3 eye(view.worldFromCamera[3]);
      const glm::dvec3 right(view.worldFromCamera[0]), up(view.worldFromCamera[1]),
          back(view.worldFromCamera[2]);
      const double depth = std::abs(glm::dot(light.positionWorld - eye, back));
      const double visible = view.projection == Camera::Projection::Perspective
                                 ? 2.0 * depth * std::tan(0.5 * view.yfov)
                                 : 2.0 * view.ymag;
      light.positionWorld += visible * (dx * right - dy * up);
      break;
    }
  }
}

void Viewer::onScroll(double dy) {
  model_.orbit().zoom(dy);
}

}  // namespace illum
