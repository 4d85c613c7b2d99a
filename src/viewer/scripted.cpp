// SPDX-License-Identifier: MIT
//
// Runs the --actions parsed before the window opened (actions.h), a few each frame.
#include "core/process_stats.h"
#include "gl/gl.h"
#include "viewer/viewer_app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace illum {
namespace {

Error scriptError(const Action& action, const std::string& what) {
  return Error{ErrorKind::BadOption, "--actions",
               "action " + std::to_string(action.position) + " ('" + action.text + "'): " + what};
}

}  // namespace

Status Viewer::runActions(std::optional<CaptureRequest>& captureNow) {
  if (waitFrames_ > 0) {
    --waitFrames_;
    return success();
  }
  if (waitingForReload_) {
    if (reloads_ == reloadsAtWait_) return success();
    waitingForReload_ = false;
  }
  while (!actions_.empty()) {
    const Action action = actions_.front();
    actions_.pop_front();
    switch (action.verb) {
      case Action::Verb::Key:
        onKey(action.key->chord);
        break;
      case Action::Verb::Wait:
        if (action.hasValue) {  // wait reload
          if (!shaderDir_)
            return scriptError(action, "no shader folder to watch (give --shader-dir DIR)");
          waitingForReload_ = true;
          reloadsAtWait_ = reloads_;
          return success();
        }
        waitFrames_ = std::max(0, action.count - 1);
        return success();
      case Action::Verb::Set: {
        lighting::MaterialConstants& c =
            model_.scene.materials[std::size_t(model_.settings.material)].constants;
        const double value = action.value;
        if (action.name == "k_ambient") c.kAmbient = value;
        if (action.name == "k_diffuse") c.kDiffuse = value;
        if (action.name == "k_specular") c.kSpecular = value;
        if (action.name == "shininess") c.shininess = value;
        if (action.name == "ambient") model_.scene.ambient = glm::dvec3(value);
        if (action.name == "normalize") c.normalized = value != 0.0;
        if (action.name == "exact-blinn-factor") c.form.exactBlinnFactor = value != 0.0;
        if (action.name == "specular-times-nl") c.form.specularTimesNoL = value != 0.0;
        if (action.name == "light-falloff")
          model_.scene.lightFalloff = value != 0.0 ? LightFalloff::Gltf : LightFalloff::Lecture;
        if (action.name == "incidence") {
          model_.settings.incidenceDegrees = float(std::clamp(value, 0.0, 89.0));
          model_.settings.lobeFromProbe = false;
        }
        if (action.name == "log-scale") model_.settings.lobeLogScale = value != 0.0;
        if (action.name == "across") model_.settings.lobeAcross = value != 0.0;
        if (action.name == "fixed-scale") model_.settings.lobeFixedScale = value != 0.0;
        if (action.name == "outer-ring")
          model_.settings.lobeTop = float(std::clamp(value, 0.1, 1000.0));
        if (action.name == "ui-scale") model_.settings.uiScale = float(std::clamp(value, 0.5, 3.0));
        if (action.name == "pane-times") model_.settings.paneTimes = value != 0.0;
        if (action.name == "pane-errors") model_.settings.paneErrors = value != 0.0;
        if (action.name == "timings") model_.settings.showTimings = value != 0.0;
        if (action.name == "keep-within") model_.settings.keepConstraint = value != 0.0;
        if (action.name == "exposure")
          model_.settings.exposureStops = float(std::clamp(value, -8.0, 8.0));
        if (action.name == "over-one") model_.settings.markOverOne = value != 0.0;
        if (action.name == "heat")
          model_.settings.differenceScale = float(std::clamp(value, 2.55, 255.0) / 255.0);
        if (action.name == "mesh" && options_.builtInScene) {
          model_.settings.tessellation = float(std::clamp(value, 0.3, 4.0));
          retessellate();
        }
        break;
      }
      case Action::Verb::AddLight:
        if (model_.scene.lights.size() >= kMaxLights)
          return scriptError(action, "the scene has " + std::to_string(kMaxLights) +
                                         " lights, as many as the programs take");
        model_.scene.lights.push_back(addedLight(model_.scene));
        model_.settings.lights.emplace_back();
        break;
      case Action::Verb::Light: {
        if (std::size_t(action.count) >= model_.scene.lights.size())
          return scriptError(action, "no light " + std::to_string(action.count) +
                                         " (the scene has " +
                                         std::to_string(model_.scene.lights.size()) + ")");
        Light& light = model_.scene.lights[std::size_t(action.count)];
        const auto& v = action.numbers;
        if (action.name == "position") light.positionWorld = {v[0], v[1], v[2]};
        if (action.name == "colour") light.color = {v[0], v[1], v[2]};
        if (action.name == "intensity") light.intensity = v[0];
        if (action.name == "on" || action.name == "off")
          model_.settings.lights[std::size_t(action.count)].enabled = action.name == "on";
        break;
      }
      case Action::Verb::Pane:
        model_.settings.sideBySide[std::size_t(action.count)] = action.model;
        break;
      case Action::Verb::Camera: {
        const auto& v = action.numbers;
        constexpr double kRadians = lighting::kPi / 180.0;
        if (action.name == "orbit") model_.orbit().orbit(v[0] * kRadians, v[1] * kRadians);
        if (action.name == "zoom") model_.orbit().zoom(v[0]);
        if (action.name == "pan") model_.orbit().pan(v[0], v[1]);
        if (action.name == "reset") model_.orbitCamera.reset();
        break;
      }
      case Action::Verb::Panel:
        model_.settings.panel = action.name == "on"      ? PanelMode::Docked
                                : action.name == "bar"   ? PanelMode::Bar
                                : action.name == "float" ? PanelMode::Floating
                                                         : PanelMode::Hidden;
        break;
      case Action::Verb::Tab: {
        const auto& names = panelTabNames();
        model_.settings.selectTab =
            PanelTab(std::find(names.begin(), names.end(), action.name) - names.begin());
        // The tab switches in the next frame's panel; let it be drawn before what follows.
        waitFrames_ = 1;
        return success();
      }
      case Action::Verb::Probe:
        if (action.count >= windowWidth_ || action.y >= windowHeight_)
          return scriptError(action, "outside the " + std::to_string(windowWidth_) + "x" +
                                         std::to_string(windowHeight_) + " window");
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
        if (Status status = save(action.hasValue ? action.name : model_.settings.savePath); !status)
          return status;
        break;
      case Action::Verb::Screenshot:
        captureNow = CaptureRequest{
            action.hasValue ? std::filesystem::path(action.name) : recorder_.nextCaptureName(),
            action.interactive};
        return success();
      case Action::Verb::Record:
        // A script that records and cannot fails with the reason: its video is the point.
        if (action.name == "stop") {
          if (recorder_.recording())
            if (Status status = toggleRecording(std::nullopt); !status) return status;
        } else if (!recorder_.recording()) {
          if (Status status = toggleRecording(
                  action.hasValue ? std::optional<std::filesystem::path>(action.name)
                                  : std::nullopt);
              !status)
            return status;
        }
        break;
      case Action::Verb::Auto:
        if (action.hasValue) model_.settings.autoError = float(action.value);
        autoPick();
        break;
      case Action::Verb::OrbitLights:
        for (LightState& light : model_.settings.lights) light.orbiting = true;
        break;
      case Action::Verb::Report: {
        std::string errors;
        for (double rmse : frameRenderer_->paneErrors())
          if (!std::isnan(rmse)) errors += " " + std::to_string(rmse);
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
