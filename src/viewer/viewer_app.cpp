// SPDX-License-Identifier: MIT
//
// The frame loop, the panel beside the picture, and what the panel's buttons ask for.
#include "viewer/viewer_app.h"

#include "choice/model_choice.h"
#include "core/atomic_file.h"
#include "gl/gl.h"
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"
#include "scene/gltf_writer.h"
#include "ui/ui_scale.h"
#include "viewer/viewer_reads.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>

namespace illum {
namespace {

// The shader folder's text, empty while it cannot be read: what a reload would compile.
std::vector<std::string> shaderText(const std::filesystem::path& folder) {
  std::vector<std::string> text;
  if (auto files = loadShaderFiles(folder))
    for (ShaderFile& file : *files) text.push_back(std::move(file.text));
  return text;
}

}  // namespace

Viewer::Viewer(GLFWwindow* window, Scene scene, const ViewerOptions& options)
    : window_(window), model_(std::move(scene)), options_(options) {
  model_.settings.panel = options.showPanel ? PanelMode::Docked : PanelMode::Hidden;
  model_.settings.uiScale = options.uiScale;
  shaderDir_ = options.shaderDir;
  if (shaderDir_) watchedShaders_ = shaderText(*shaderDir_);
  actions_.assign(options.actions.begin(), options.actions.end());
}

Status Viewer::start() {
  frameRenderer_.emplace();
  if (Status status = frameRenderer_->start(model_.scene, shaderDir_); !status) return status;
  info_.renderer = gl::rendererDescription();
  info_.canTessellate = options_.builtInScene;
  say("window: " + info_.renderer);
  return success();
}

void Viewer::sayError(const Error& error) {
  std::fprintf(stderr, "%s\n", displayText(error.line()).c_str());
}

void Viewer::writeFailed(const Error& error) {
  sayError(error);
  info_.writeError = error.line();
  writeErrorUntil_ = std::chrono::steady_clock::now() + std::chrono::seconds(8);
}

void Viewer::say(const std::string& line) {
  std::fprintf(stderr, "illum: %s\n", displayText(line).c_str());
}

void Viewer::updateUiScale() {
  float contentX = 1.0f, contentY = 1.0f;
  glfwGetWindowContentScale(window_, &contentX, &contentY);
  // GLFW's content scale is in pixels per screen unit; where the framebuffer is already that
  // much denser than the window (macOS, Wayland), ImGui's units need none of it.
  const float framebufferScale = float(framebufferHeight_) / float(std::max(windowHeight_, 1));
  const float content = contentY / std::max(framebufferScale, 1e-3f);
  const float scale =
      automaticUiScale(float(windowWidth_), float(windowHeight_), content, model_.settings.uiScale);
  const float picture = automaticUiScale(float(windowWidth_), float(windowHeight_), content, 1.0f);
  if (std::abs(scale - appliedUiScale_) < 0.01f && std::abs(picture - appliedPictureScale_) < 0.01f)
    return;
  const bool uploaded = appliedUiScale_ > 0.0f;  // the first upload is the backend's own
  appliedUiScale_ = scale;
  appliedPictureScale_ = picture;
  applyUiScale(scale, picture);
  if (uploaded) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
}

WindowLayout Viewer::layout() const {
  return windowLayout(model_.settings.panel, float(windowWidth_), float(windowHeight_),
                      framebufferWidth_, framebufferHeight_, dockedPanelWidth(), panelBarHeight());
}

std::vector<Pane> Viewer::panes() const {
  return panesFor(model_.settings.layout, model_.settings.model, layout().scene,
                  model_.framing.aspect(), model_.settings.sideBySide);
}

void Viewer::drawPanel() {
  foldedBar_.reset();
  // Presenting, the panel floats over the picture a recording takes: while V records, it is
  // left out, as the docked panel is (V stops).
  if (recorder_.recording() && model_.settings.panel == PanelMode::Floating) return;
  const WindowLayout place = layout();
  const PanelRequests requests =
      illum::drawPanel(model_.settings, model_.scene, info_, place.panelX, place.panelY,
                       place.panelWidth, place.panelHeight);
  foldedBar_ = requests.foldedBar;
  if (requests.reloadShaders) reloadShaders();
  if (requests.save)
    if (Status status = save(model_.settings.savePath); !status) writeFailed(status.error());
  if (requests.capture) {
    Action screenshot;
    screenshot.verb = Action::Verb::Screenshot;
    screenshot.interactive = true;
    actions_.push_front(screenshot);
  }
  if (requests.record)
    if (Status status = toggleRecording(std::nullopt); !status) writeFailed(status.error());
  if (requests.resetCamera) model_.orbitCamera.reset();
  if (requests.tessellationChanged) retessellate();
  if (requests.autoPick) autoPick();
}

Status Viewer::drawFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  // The panel first: what it changes is drawn in this very frame.
  drawPanel();
  const std::vector<Pane> shown = panes();
  if (Status status = drawScene(shown); !status) return status;
  drawOverlay(shown);
  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, framebufferWidth_, framebufferHeight_);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return success();
}

Status Viewer::run() {
  auto last = std::chrono::steady_clock::now();
  lastFrame_ = last;
  while (!glfwWindowShouldClose(window_) && !quit_) {
    glfwPollEvents();
    // Sizes and scale first: scripted probes and key presses lay out as this frame will.
    glfwGetWindowSize(window_, &windowWidth_, &windowHeight_);
    glfwGetFramebufferSize(window_, &framebufferWidth_, &framebufferHeight_);
    if (framebufferWidth_ <= 0 || framebufferHeight_ <= 0) {  // minimised
      glfwWaitEvents();
      continue;
    }
    updateUiScale();
    std::optional<CaptureRequest> captureNow;
    if (Status status = runActions(captureNow); !status) return status;
    const auto now = std::chrono::steady_clock::now();
    model_.animateLights(std::chrono::duration<double>(now - last).count());
    last = now;
    reloadShadersIfChanged(now);
    if (now > writeErrorUntil_) info_.writeError.clear();
    if (Status status = drawFrame(); !status) return status;
    ++frameCount_;
    if (captureNow)
      if (Status status = capture(captureNow->path); !status) {
        if (!captureNow->interactive) return status;
        writeFailed(status.error());
      }
    if (recorder_.recording()) recordFrame();
    if (options_.exitAfterFrames > 0 && frameCount_ >= options_.exitAfterFrames) {
      if (options_.screenshot)
        if (Status status = capture(*options_.screenshot); !status) return status;
      break;
    }
    glfwSwapBuffers(window_);
    // The whole frame, swap included: what the room sees, as fps and ms.
    const auto end = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(end - lastFrame_).count();
    lastFrame_ = end;
    frameMilliseconds_ = frameCount_ == 1 ? ms : 0.9 * frameMilliseconds_ + 0.1 * ms;
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.0f fps, %.1f ms",
                  1000.0 / std::max(frameMilliseconds_, 1e-3), frameMilliseconds_);
    info_.frameRate = rate;
  }
  // A video that fails to finish is an error.
  if (recorder_.recording()) return toggleRecording(std::nullopt);
  return success();
}

void Viewer::reloadShadersIfChanged(std::chrono::steady_clock::time_point now) {
  // Reading a dozen small files four times a second costs nothing a frame shows. Their text is
  // compared, not their times: an edit within the file system's clock tick still counts.
  if (!shaderDir_ || now - lastShaderPoll_ < std::chrono::milliseconds(250)) return;
  lastShaderPoll_ = now;
  if (shaderText(*shaderDir_) != watchedShaders_) reloadShaders();
}

void Viewer::reloadShaders() {
  ++reloads_;
  if (!shaderDir_) {
    info_.shaderError = "no shader folder to reload from (start with --shader-dir DIR)";
    return;
  }
  // Each folder joins the read set once, however often a lecture reloads it.
  if (foldersRead_.insert(std::filesystem::absolute(*shaderDir_).lexically_normal()).second)
    readShaderFolder(options_.inputs, *shaderDir_);
  auto files = loadShaderFiles(*shaderDir_);
  watchedShaders_.clear();  // the text this reload compiles, read once
  if (files)
    for (const ShaderFile& file : *files) watchedShaders_.push_back(file.text);
  const Status status =
      files ? frameRenderer_->renderer().reloadShaders(std::move(files.value()), model_.scene)
            : Status(files.error());
  if (status) {
    info_.shaderError.clear();
    info_.status = "shaders reloaded from " + shaderDir_->string();
  } else {
    // The renderer kept the last good programs; say what is wrong and where.
    info_.shaderError = status.error().message + "\n(the last good programs stay in use)";
  }
  if (status)
    say(info_.status);
  else
    sayError(status.error());
}

Status Viewer::save(std::filesystem::path path) {
  if (path.empty()) path = nextFreeName(options_.inputs, "illum-scene", ".gltf", saves_);
  Scene saved = model_.scene;
  saved.camera = model_.camera();
  saved.lights.clear();
  for (std::size_t j = 0; j < model_.scene.lights.size(); ++j)
    if (model_.settings.lights[j].enabled) saved.lights.push_back(model_.scene.lights[j]);
  const std::string text = gltfText(saved, "illum viewer");
  Status status = options_.inputs.checkWrite(path, "save");
  if (status) {
    // What `illum render` would refuse is never written.
    if (auto loaded =
            parseGltfScene(text, std::filesystem::absolute(path).parent_path(), path.string());
        !loaded)
      status = Error{ErrorKind::BadValue, path.string(),
                     "not saved: the scene would not load again (" + loaded.error().message + ")"};
  }
  if (status) status = writeFileAtomically(path, text);
  info_.status = status ? "saved " + path.string() : status.error().line();
  if (status) say(info_.status);  // a failure is the caller's to report
  return status;
}

Status Viewer::capture(const std::filesystem::path& path) {
  const Status status = recorder_.capture(path, framebufferWidth_, framebufferHeight_);
  info_.status = status ? "captured " + path.string() : status.error().line();
  if (status) say(info_.status);  // a failure is the caller's to report
  return status;
}

Status Viewer::toggleRecording(std::optional<std::filesystem::path> path) {
  Status result = success();
  if (recorder_.recording()) {
    auto said = recorder_.stop();
    info_.status = said ? *said : said.error().line();
    if (!said) result = said.error();
  } else {
    // The picture beside the panel, captions included, and not the panel: a slide shows the
    // scene, and the panel's frame rate would change the video's every frame.
    auto file = recorder_.start(path, layout().scene);
    info_.status = file ? "recording " + file->string() + " (V stops)" : file.error().line();
    if (!file) result = file.error();
  }
  info_.recording = recorder_.recording();
  if (result) say(info_.status);  // an error is the caller's to report
  return result;
}

void Viewer::recordFrame() {
  if (Status status = recorder_.recordFrame(framebufferWidth_, framebufferHeight_); !status) {
    info_.status = status.error().line();
    sayError(status.error());
    info_.recording = false;
  }
}

void Viewer::retessellate() {
  model_.replaceMeshes(defaultScene(model_.settings.tessellation).meshes);
  frameRenderer_->renderer().upload(model_.scene);
}

void Viewer::autoPick() {
  std::string said;
  const Viewport area = layout().scene;
  auto picked = choice::pickForScene(model_.scene, options_.builtInScene, model_.settings.autoError,
                                     area.width, area.height, true, options_.calibrationCache,
                                     [&said](const std::string& line) { said = line; });
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!picked) {
    info_.status = picked.error().line();
    return;
  }
  model_.settings.model = picked->model;
  if (options_.builtInScene) {
    model_.settings.tessellation = float(picked->tessellation);
    retessellate();
  }
  info_.status = said;
  say(said);
}

}  // namespace illum
