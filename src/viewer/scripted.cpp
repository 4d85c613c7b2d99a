// SPDX-License-Identifier: MIT
//
// Runs the --actions parsed before the window opened (actions.h), a few each frame.
#include "core/process_stats.h"
#include "gl/gl.h"
#include "viewer/viewer_app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace illum {
namespace {

Error scriptError(const Action& action, const std::string& what) {
  return Error{ErrorKind::BadOption, "--actions",
               "action " + std::to_string(action.position) + " ('" + action.text + "'): " + what};
}

}  // namespace

bool Viewer::applySetting(const std::string& name, double value) {
  // One row per name of settableNames() (actions.cpp), which has checked the value's range.
  using Setter = void (*)(Viewer&, double);
  static const std::map<std::string, Setter> kSetters = {
      {"k_ambient", [](Viewer& v, double x) { v.editedConstants().kAmbient = x; }},
      {"k_diffuse", [](Viewer& v, double x) { v.editedConstants().kDiffuse = x; }},
      {"k_specular", [](Viewer& v, double x) { v.editedConstants().kSpecular = x; }},
      {"shininess", [](Viewer& v, double x) { v.editedConstants().shininess = x; }},
      {"ambient", [](Viewer& v, double x) { v.model_.scene.ambient = glm::dvec3(x); }},
      {"normalize", [](Viewer& v, double x) { v.editedConstants().normalized = x != 0.0; }},
      {"exact-blinn-factor",
       [](Viewer& v, double x) { v.editedConstants().form.exactBlinnFactor = x != 0.0; }},
      {"specular-times-nl",
       [](Viewer& v, double x) { v.editedConstants().form.specularTimesNoL = x != 0.0; }},
      {"light-falloff",
       [](Viewer& v, double x) {
         v.model_.scene.lightFalloff = x != 0.0 ? LightFalloff::Gltf : LightFalloff::Lecture;
       }},
      {"incidence",
       [](Viewer& v, double x) {
         v.model_.settings.incidenceDegrees = float(x);
         v.model_.settings.lobeFromProbe = false;
       }},
      {"log-scale", [](Viewer& v, double x) { v.model_.settings.lobeLogScale = x != 0.0; }},
      {"across", [](Viewer& v, double x) { v.model_.settings.lobeAcross = x != 0.0; }},
      {"fixed-scale", [](Viewer& v, double x) { v.model_.settings.lobeFixedScale = x != 0.0; }},
      {"outer-ring", [](Viewer& v, double x) { v.model_.settings.lobeTop = float(x); }},
      {"ui-scale", [](Viewer& v, double x) { v.model_.settings.uiScale = float(x); }},
      {"pane-times", [](Viewer& v, double x) { v.model_.settings.paneTimes = x != 0.0; }},
      {"pane-errors", [](Viewer& v, double x) { v.model_.settings.paneErrors = x != 0.0; }},
      {"timings", [](Viewer& v, double x) { v.model_.settings.showTimings = x != 0.0; }},
      {"keep-within", [](Viewer& v, double x) { v.model_.settings.keepConstraint = x != 0.0; }},
      {"exposure", [](Viewer& v, double x) { v.model_.settings.exposureStops = float(x); }},
      {"over-one", [](Viewer& v, double x) { v.model_.settings.markOverOne = x != 0.0; }},
      {"heat", [](Viewer& v, double x) { v.model_.settings.differenceScale = float(x / 255.0); }},
      {"mesh",
       [](Viewer& v, double x) {
         if (!v.options_.builtInScene) return;  // a scene file's meshes are its own
         v.model_.settings.tessellation = float(x);
         v.retessellate();
       }},
  };
  const auto setter = kSetters.find(name);
  if (setter == kSetters.end()) return false;
  setter->second(*this, value);
  return true;
}

lighting::MaterialConstants& Viewer::editedConstants() {
  return model_.scene.materials[std::size_t(model_.settings.material)].constants;
}

// What the script waits for before its next action: frames it asked for, the shader folder's
// next reload, or the window system's answer to a resize (the size it asked for, or another that
// the window system settled on: a window larger than the screen is not kept).
bool Viewer::scriptWaits() {
  if (waitFrames_ > 0) {
    --waitFrames_;
    return true;
  }
  if (waitingForReload_) {
    if (reloads_ == reloadsAtWait_) return true;
    waitingForReload_ = false;
  }
  if (resizeTo_) {
    const bool answered = windowWidth_ == resizeTo_->first && windowHeight_ == resizeTo_->second;
    if (!answered && ++resizeWaits_ < kMostResizeFrames) return true;
    resizeTo_.reset();
    resizeWaits_ = 0;
  }
  return false;
}

Status Viewer::applyLight(const Action& action) {
  if (std::size_t(action.count) >= model_.scene.lights.size())
    return scriptError(action, "no light " + std::to_string(action.count) + " (the scene has " +
                                   std::to_string(model_.scene.lights.size()) + ")");
  Light& light = model_.scene.lights[std::size_t(action.count)];
  const auto& v = action.numbers;
  if (action.name == "position") light.positionWorld = {v[0], v[1], v[2]};
  if (action.name == "colour") light.color = {v[0], v[1], v[2]};
  if (action.name == "intensity") light.intensity = v[0];
  if (action.name == "on" || action.name == "off")
    model_.settings.lights[std::size_t(action.count)].enabled = action.name == "on";
  return success();
}

// A script that records and cannot fails with the reason: its video is the point.
Status Viewer::applyRecord(const Action& action) {
  if (action.name == "stop")
    return recorder_.recording() ? toggleRecording(std::nullopt) : success();
  if (recorder_.recording()) return success();
  return toggleRecording(action.hasValue ? std::optional<std::filesystem::path>(action.name)
                                         : std::nullopt);
}

void Viewer::applyCamera(const Action& action) {
  const auto& v = action.numbers;
  constexpr double kRadians = lighting::kPi / 180.0;
  if (action.name == "orbit") model_.orbit().orbit(v[0] * kRadians, v[1] * kRadians);
  if (action.name == "zoom") model_.orbit().zoom(v[0]);
  if (action.name == "pan") model_.orbit().pan(v[0], v[1]);
  if (action.name == "reset") model_.orbitCamera.reset();
}

void Viewer::reportFrame() {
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
}

Status Viewer::runActions(std::optional<CaptureRequest>& captureNow) {
  if (scriptWaits()) return success();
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
      case Action::Verb::Set:
        if (!applySetting(action.name, action.value))
          return scriptError(action, "the viewer has no setter for '" + action.name + "'");
        break;
      case Action::Verb::AddLight:
        if (model_.scene.lights.size() >= kMaxLights)
          return scriptError(action, "the scene has " + std::to_string(kMaxLights) +
                                         " lights, as many as the programs take");
        model_.scene.lights.push_back(addedLight(model_.scene));
        model_.settings.lights.emplace_back();
        break;
      case Action::Verb::Light:
        if (Status status = applyLight(action); !status) return status;
        break;
      case Action::Verb::Pane:
        model_.settings.sideBySide[std::size_t(action.count)] = action.model;
        break;
      case Action::Verb::Camera:
        applyCamera(action);
        break;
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
        resizeTo_ = {action.count, action.y};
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
        if (Status status = applyRecord(action); !status) return status;
        break;
      case Action::Verb::Auto:
        if (action.hasValue) model_.settings.autoError = float(action.value);
        autoPick();
        break;
      case Action::Verb::OrbitLights:
        for (LightState& light : model_.settings.lights) light.orbiting = true;
        break;
      case Action::Verb::Report:
        reportFrame();
        break;
      case Action::Verb::Quit:
        quit_ = true;
        return success();
    }
  }
  return success();
}

}  // namespace illum
