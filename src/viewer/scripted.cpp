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
        if (action.name == "light-falloff")
          scene_.lightFalloff = value != 0.0 ? LightFalloff::Gltf : LightFalloff::Lecture;
        if (action.name == "incidence") {
          settings_.incidenceDegrees = float(std::clamp(value, 0.0, 89.0));
          settings_.lobeFromProbe = false;
        }
        if (action.name == "log-scale") settings_.lobeLogScale = value != 0.0;
        if (action.name == "across") settings_.lobeAcross = value != 0.0;
        if (action.name == "fixed-scale") settings_.lobeFixedScale = value != 0.0;
        if (action.name == "outer-ring") settings_.lobeTop = float(std::clamp(value, 0.1, 1000.0));
        if (action.name == "ui-scale") settings_.uiScale = float(std::clamp(value, 0.5, 3.0));
        if (action.name == "pane-times") settings_.paneTimes = value != 0.0;
        if (action.name == "pane-errors") settings_.paneErrors = value != 0.0;
        if (action.name == "timings") settings_.showTimings = value != 0.0;
        if (action.name == "keep-within") settings_.keepConstraint = value != 0.0;
        if (action.name == "exposure")
          settings_.exposureStops = float(std::clamp(value, -8.0, 8.0));
        if (action.name == "over-one") settings_.markOverOne = value != 0.0;
        if (action.name == "heat")
          settings_.differenceScale = float(std::clamp(value, 2.55, 255.0) / 255.0);
        if (action.name == "mesh" && options_.builtInScene) {
          settings_.tessellation = float(std::clamp(value, 0.3, 4.0));
          retessellate();
        }
        break;
      }
      case Action::Verb::AddLight:
        if (scene_.lights.size() < kMaxLights) {
          scene_.lights.push_back(addedLight(scene_));
          settings_.lights.emplace_back();
        }
        break;
      case Action::Verb::Light: {
        if (std::size_t(action.count) >= scene_.lights.size())
          return Error{ErrorKind::BadOption, "--actions",
                       "action " + std::to_string(action.position) + " ('" + action.text +
                           "'): no light " + std::to_string(action.count) + " (the scene has " +
                           std::to_string(scene_.lights.size()) + ")"};
        Light& light = scene_.lights[std::size_t(action.count)];
        const auto& v = action.numbers;
        if (action.name == "position") light.positionWorld = {v[0], v[1], v[2]};
        if (action.name == "colour") light.color = {v[0], v[1], v[2]};
        if (action.name == "intensity") light.intensity = v[0];
        if (action.name == "on" || action.name == "off")
          settings_.lights[std::size_t(action.count)].enabled = action.name == "on";
        break;
      }
      case Action::Verb::Pane:
        settings_.sideBySide[std::size_t(action.count)] = action.model;
        break;
      case Action::Verb::Camera: {
        const auto& v = action.numbers;
        constexpr double kRadians = 3.14159265358979323846 / 180.0;
        if (action.name == "orbit") orbit().orbit(v[0] * kRadians, v[1] * kRadians);
        if (action.name == "zoom") orbit().zoom(v[0]);
        if (action.name == "pan") orbit().pan(v[0], v[1]);
        if (action.name == "reset") orbit_.reset();
        break;
      }
      case Action::Verb::Panel:
        settings_.panel = action.name == "on"      ? PanelMode::Docked
                          : action.name == "bar"   ? PanelMode::Bar
                          : action.name == "float" ? PanelMode::Floating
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
