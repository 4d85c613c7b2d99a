// SPDX-License-Identifier: MIT
//
// Runs the --actions parsed before the window opened (actions.h), a few each frame.
#include "core/process_stats.h"
#include "gl/gl.h"
#include "viewer/viewer_app.h"

#include <algorithm>
#include <cstdio>

namespace illum {

Status Viewer::runActions(std::optional<CaptureRequest>& captureNow) {
  if (waitFrames_ > 0) {
    --waitFrames_;
    return success();
  }
  while (!actions_.empty()) {
    const Action action = actions_.front();
    actions_.pop_front();
    switch (action.verb) {
      case Action::Verb::Key:
        onKey(action.key->chord);
        break;
      case Action::Verb::Wait:
        waitFrames_ = std::max(0, action.count - 1);
        return success();
      case Action::Verb::Set: {
        lighting::MaterialConstants& c =
            scene_.materials[std::size_t(settings_.material)].constants;
        const double value = action.value;
        if (action.name == "k_ambient") c.kAmbient = value;
        if (action.name == "k_diffuse") c.kDiffuse = value;
        if (action.name == "k_specular") c.kSpecular = value;
        if (action.name == "shininess") c.shininess = value;
        if (action.name == "ambient") scene_.ambient = glm::dvec3(value);
        if (action.name == "normalize") c.normalized = value != 0.0;
        if (action.name == "exact-blinn-factor") c.form.exactBlinnFactor = value != 0.0;
        if (action.name == "specular-times-nl") c.form.specularTimesNoL = value != 0.0;
        if (action.name == "incidence") {
          settings_.incidenceDegrees = float(std::clamp(value, 0.0, 89.0));
          settings_.lobeFromProbe = false;
        }
        if (action.name == "log-scale") settings_.lobeLogScale = value != 0.0;
        if (action.name == "ui-scale") settings_.uiScale = float(std::clamp(value, 0.5, 3.0));
        if (action.name == "pane-times") settings_.paneTimes = value != 0.0;
        if (action.name == "pane-errors") settings_.paneErrors = value != 0.0;
        break;
      }
      case Action::Verb::AddLight:
        if (scene_.lights.size() < kMaxLights) {
          scene_.lights.push_back({"added", {0.0, 1.5, 3.0}, {0.3, 0.6, 1.0}, 1.0});
          settings_.lights.emplace_back();
        }
        break;
      case Action::Verb::Panel:
        settings_.panel = action.name == "on"    ? PanelMode::Docked
                          : action.name == "bar" ? PanelMode::Bar
                                                 : PanelMode::Hidden;
        break;
      case Action::Verb::Tab: {
        const auto& names = panelTabNames();
        settings_.selectTab =
            PanelTab(std::find(names.begin(), names.end(), action.name) - names.begin());
        // The tab switches in the next frame's panel; let it be drawn before what follows.
        waitFrames_ = 1;
        return success();
      }
      case Action::Verb::Probe:
        probeAt(action.count, action.y);
        break;
      case Action::Verb::Resize:
        glfwSetWindowSize(window_, action.count, action.y);
        waitFrames_ = 2;  // the window system answers with the new size within a frame or two
        return success();
      case Action::Verb::Reload:
        if (action.hasValue) shaderDir_ = action.name;
        reloadShaders();
        break;
      case Action::Verb::Save:
        if (Status status = save(action.hasValue ? action.name : settings_.savePath); !status)
          return status;
        break;
      case Action::Verb::Screenshot:
        captureNow = CaptureRequest{
            action.hasValue ? action.name : "illum-capture-" + std::to_string(captures_++) + ".png",
            action.interactive};
        return success();
      case Action::Verb::Record:
        // A script that records and cannot fails with the reason: its video is the point.
        if (action.name == "stop") {
          if (video_)
            if (Status status = toggleRecording(std::nullopt); !status) return status;
        } else if (!video_) {
          if (Status status = toggleRecording(
                  action.hasValue ? std::optional<std::filesystem::path>(action.name)
                                  : std::nullopt);
              !status)
            return status;
        }
        break;
      case Action::Verb::Auto:
        if (action.hasValue) settings_.autoError = float(action.value);
        autoPick();
        break;
      case Action::Verb::OrbitLights:
        for (LightState& light : settings_.lights) light.orbiting = true;
        break;
      case Action::Verb::Report: {
        std::string errors;
        for (double rmse : paneErrors_) errors += " " + std::to_string(rmse);
        const Viewport picture = layout().scene;
        std::fprintf(stderr,
                     "illum: frame %d: RSS %zu KiB, GL objects %ld, %s a frame; %s; picture %d,%d "
                     "%dx%d%s%s\n",
                     frameCount_, residentKiB(), gl::liveObjectCount(), info_.frameRate.c_str(),
                     info_.frameTime.c_str(), picture.x, picture.y, picture.width, picture.height,
                     errors.empty() ? "" : "; pane RMSE vs Phong", errors.c_str());
        break;
      }
      case Action::Verb::Quit:
        quit_ = true;
        return success();
    }
  }
  return success();
}

}  // namespace illum
