// SPDX-License-Identifier: MIT
//
// The window front end: the same Renderer as `illum render`, drawn into an RGBA32F target
// and presented to a GLFW window, with the ImGui panel on top.
#include "viewer/viewer.h"

#include "choice/model_choice.h"
#include "core/process_stats.h"
#include "gl/gl.h"
#include "gl/render_target.h"
#include "image/png.h"
#include "render/presenter.h"
#include "render/renderer.h"
#include "scene/default_scene.h"
#include "scene/gltf_writer.h"
#include "ui/panel.h"
#include "viewer/orbit_camera.h"
#include "viewer/panes.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <sstream>

namespace illum {
namespace {

void* glfwProcAddress(const char* name) {
  return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

// Owns GLFW, the window and ImGui for the length of the viewer, so every exit path tears
// them down in order.
struct WindowSession {
  GLFWwindow* window = nullptr;
  bool imgui = false;
  ~WindowSession() {
    if (imgui) {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplGlfw_Shutdown();
      ImGui::DestroyContext();
    }
    if (window) glfwDestroyWindow(window);
    // No glfwTerminate: it closes the X display, which unloads Mesa's driver, and the few
    // bytes the driver never frees then surface as leaks that LeakSanitizer can neither
    // attribute nor suppress. The process ends right after; the OS takes the rest.
  }
};

std::filesystem::file_time_type newestChange(const std::filesystem::path& folder) {
  std::filesystem::file_time_type newest{};
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    newest = std::max(newest, entry.last_write_time(ec));
  return newest;
}

class Viewer {
 public:
  Viewer(GLFWwindow* window, Scene scene, const ViewerOptions& options)
      : window_(window), scene_(std::move(scene)), options_(options) {
    settings_.showPanel = options.showPanel;
    settings_.lights.resize(scene_.lights.size());
    // The last material is the interesting one in the built-in scene (the floor comes first).
    settings_.material = std::max(0, int(scene_.materials.size()) - 1);
    shaderDir_ = options.shaderDir;
    if (shaderDir_) shaderStamp_ = newestChange(*shaderDir_);
    std::istringstream actions(options.actions);
    for (std::string action; std::getline(actions, action, ';');) {
      const auto first = action.find_first_not_of(' ');
      if (first != std::string::npos) actions_.push_back(action.substr(first));
    }
  }

  Status start();
  Status run();

  void onKey(int key, int mods);
  void onMouseButton(int button, int action);
  void onCursor(double x, double y);
  void onScroll(double dy);

 private:
  Camera camera() const { return orbit_ ? orbit_->camera() : sceneView_; }
  glm::dvec3 center() const { return bounds_.empty() ? glm::dvec3(0.0) : bounds_.center(); }
  OrbitCamera& orbit();
  Status drawFrame(int width, int height);
  Status drawScene(int width, int height);
  void drawPanel(int width, int height);
  Status runActions(bool& captureNow, std::filesystem::path& capturePath);
  void reloadShaders();
  void save(const std::filesystem::path& path);
  void capture(const std::filesystem::path& path, int width, int height);
  void animateLights(double seconds);
  void retessellate();
  void autoPick(int width, int height);
  int lightUnderCursor(double x, double y) const;

  GLFWwindow* window_;
  Scene scene_;
  // Found once (and again when the meshes are rebuilt), not per frame: both walk every vertex.
  Bounds bounds_ = worldBounds(scene_);
  Camera sceneView_ = sceneCamera(scene_);
  ViewerOptions options_;
  ViewerSettings settings_;
  PanelInfo info_;
  std::optional<Renderer> renderer_;
  std::optional<Presenter> presenter_;
  std::optional<gl::RenderTarget> frame_, reference_;
  std::optional<OrbitCamera> orbit_;
  std::optional<std::filesystem::path> shaderDir_;
  std::filesystem::file_time_type shaderStamp_{};
  std::deque<std::string> actions_;
  int waitFrames_ = 0;
  int frameCount_ = 0;
  bool quit_ = false;
  int captures_ = 0;
  // Mouse: which button drags what.
  enum class Drag { None, Orbit, Pan, Light } drag_ = Drag::None;
  int dragLight_ = -1;
  double cursorX_ = 0.0, cursorY_ = 0.0;
  // Frame timing: GL timer query where it works, CPU wall clock around the pass otherwise.
  std::optional<gl::Query> timer_;
  double sceneMilliseconds_ = 0.0, gpuMilliseconds_ = 0.0;
};

OrbitCamera& Viewer::orbit() {
  if (!orbit_) {
    orbit_.emplace(sceneView_, center());
  }
  return *orbit_;
}

Status Viewer::start() {
  renderer_.emplace();
  renderer_->upload(scene_);
  // Every program for the scene is built before the first frame: switching never hitches.
  for (ShadingModel model : kAllShadingModels)
    if (Status status = renderer_->prepare(scene_, model); !status) return status;
  auto presenter = Presenter::create(embeddedShaderFiles());
  if (!presenter) return presenter.error();
  presenter_.emplace(std::move(presenter.value()));
  timer_ = gl::Query::create();
  info_.renderer = gl::rendererDescription();
  info_.canTessellate = options_.builtInScene;
  std::fprintf(stderr, "illum: window: %s\n", info_.renderer.c_str());
  return success();
}

void Viewer::onKey(int key, int mods) {
  if (key >= GLFW_KEY_1 && key < GLFW_KEY_1 + int(std::min<std::size_t>(kPrograms.size(), 9)))
    settings_.model = kPrograms[std::size_t(key - GLFW_KEY_1)].model;
  if (key == GLFW_KEY_R && (mods & GLFW_MOD_CONTROL)) {
    reloadShaders();
    return;
  }
  switch (key) {
    case GLFW_KEY_F:
      orbit().frame(bounds_);
      break;
    case GLFW_KEY_R:
      orbit_.reset();
      break;
    case GLFW_KEY_H:
      settings_.showPanel = !settings_.showPanel;
      break;
    case GLFW_KEY_W:
      settings_.wireframe = !settings_.wireframe;
      break;
    case GLFW_KEY_L:
      settings_.showMarkers = !settings_.showMarkers;
      break;
    case GLFW_KEY_N:
      settings_.markNonFinite = !settings_.markNonFinite;
      break;
    case GLFW_KEY_M:
      settings_.matchPhong = !settings_.matchPhong;
      break;
    case GLFW_KEY_D:
      settings_.layout =
          settings_.layout == Layout::Difference ? Layout::Single : Layout::Difference;
      break;
    case GLFW_KEY_S:
      settings_.layout = settings_.layout == Layout::Single       ? Layout::Pair
                         : settings_.layout == Layout::Pair       ? Layout::SideBySide
                         : settings_.layout == Layout::SideBySide ? Layout::Grid
                                                                  : Layout::Single;
      break;
    case GLFW_KEY_T:
      settings_.term = Term((int(settings_.term) + 1) % 4);
      break;
    case GLFW_KEY_F12:
      actions_.push_front("screenshot");
      break;
    default:
      break;
  }
}

int Viewer::lightUnderCursor(double x, double y) const {
  int width = 0, height = 0, framebufferWidth = 0, framebufferHeight = 0;
  glfwGetWindowSize(window_, &width, &height);
  glfwGetFramebufferSize(window_, &framebufferWidth, &framebufferHeight);
  if (width <= 0 || height <= 0 || settings_.layout != Layout::Single) return -1;
  const Camera view = camera();
  const glm::dmat4 clip =
      clipFromView(view, double(framebufferWidth) / framebufferHeight) * viewFromWorld(view);
  for (std::size_t j = 0; j < scene_.lights.size(); ++j) {
    const glm::dvec4 p = clip * glm::dvec4(scene_.lights[j].positionWorld, 1.0);
    if (p.w <= 0.0) continue;
    const double sx = (p.x / p.w * 0.5 + 0.5) * width, sy = (0.5 - p.y / p.w * 0.5) * height;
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
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    dragLight_ = settings_.showMarkers ? lightUnderCursor(cursorX_, cursorY_) : -1;
    drag_ = dragLight_ >= 0 ? Drag::Light : Drag::Orbit;
  } else {
    drag_ = Drag::Pan;
  }
}

void Viewer::onCursor(double x, double y) {
  int width = 0, height = 0;
  glfwGetWindowSize(window_, &width, &height);
  const double dx = (x - cursorX_) / std::max(height, 1), dy = (y - cursorY_) / std::max(height, 1);
  cursorX_ = x;
  cursorY_ = y;
  switch (drag_) {
    case Drag::None:
      break;
    case Drag::Orbit:
      orbit().orbit(-3.0 * dx, 3.0 * dy);
      break;
    case Drag::Pan:
      orbit().pan(dx, -dy);
      break;
    case Drag::Light: {
      // In the plane through the light parallel to the image, as far as the cursor moved.
      const Camera view = camera();
      Light& light = scene_.lights[std::size_t(dragLight_)];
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
  orbit().zoom(dy);
}

void Viewer::reloadShaders() {
  if (!shaderDir_) {
    info_.shaderError = "no shader folder to reload from (start with --shader-dir DIR)";
    return;
  }
  shaderStamp_ = newestChange(*shaderDir_);
  auto files = loadShaderFiles(*shaderDir_);
  const Status status =
      files ? renderer_->reloadShaders(std::move(files.value()), scene_) : Status(files.error());
  if (status) {
    info_.shaderError.clear();
    info_.status = "shaders reloaded from " + shaderDir_->string();
  } else {
    // The renderer kept the last good programs; say what is wrong and where.
    info_.shaderError = status.error().line() + "\n(the last good programs stay in use)";
  }
  std::fprintf(stderr, "illum: %s\n",
               status ? info_.status.c_str() : status.error().line().c_str());
}

void Viewer::save(const std::filesystem::path& path) {
  Scene saved = scene_;
  saved.camera = camera();
  saved.lights.clear();
  for (std::size_t j = 0; j < scene_.lights.size(); ++j)
    if (settings_.lights[j].enabled) saved.lights.push_back(scene_.lights[j]);
  const Status status = writeGltfScene(path, saved, "illum viewer");
  info_.status = status ? "saved " + path.string() : status.error().line();
  std::fprintf(stderr, "illum: %s\n", info_.status.c_str());
}

void Viewer::capture(const std::filesystem::path& path, int width, int height) {
  const Image image{width, height, gl::readFramebufferRgba8(0, width, height)};
  const Status status = writePng(path, image, false);
  info_.status = status ? "captured " + path.string() : status.error().line();
  std::fprintf(stderr, "illum: %s\n", info_.status.c_str());
}

void Viewer::animateLights(double seconds) {
  const glm::dvec3 pivot = center();
  for (std::size_t j = 0; j < scene_.lights.size(); ++j) {
    if (!settings_.lights[j].orbiting) continue;
    const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), settings_.lights[j].orbitSpeed * seconds,
                                        glm::dvec3(0.0, 1.0, 0.0));
    glm::dvec3& p = scene_.lights[j].positionWorld;
    p = pivot + glm::dvec3(turn * glm::dvec4(p - pivot, 0.0));
  }
}

void Viewer::retessellate() {
  const Scene rebuilt = defaultScene(settings_.tessellation);
  scene_.meshes = rebuilt.meshes;
  bounds_ = worldBounds(scene_);
  renderer_->upload(scene_);
}

void Viewer::autoPick(int width, int height) {
  std::string said;
  auto picked = choice::pickForScene(scene_, options_.builtInScene, settings_.autoError, width,
                                    height, choice::defaultCalibrationCache(),
                                    [&said](const std::string& line) { said = line; });
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!picked) {
    info_.status = picked.error().line();
    return;
  }
  settings_.model = picked->model;
  if (options_.builtInScene) {
    settings_.tessellation = float(picked->segments / 10.0);  // the coarsest sphere has 10
    retessellate();
  }
  info_.status = said;
  std::fprintf(stderr, "illum: %s\n", said.c_str());
}

Status Viewer::runActions(bool& captureNow, std::filesystem::path& capturePath) {
  if (waitFrames_ > 0) {
    --waitFrames_;
    return success();
  }
  while (!actions_.empty()) {
    std::istringstream words(actions_.front());
    actions_.pop_front();
    std::string verb, argument;
    words >> verb;
    std::getline(words >> std::ws, argument);
    if (verb == "key") {
      static const std::map<std::string, int> keys = [] {
        std::map<std::string, int> named = {
            {"F", GLFW_KEY_F}, {"R", GLFW_KEY_R}, {"H", GLFW_KEY_H},    {"W", GLFW_KEY_W},
            {"N", GLFW_KEY_N}, {"M", GLFW_KEY_M}, {"D", GLFW_KEY_D},    {"S", GLFW_KEY_S},
            {"T", GLFW_KEY_T}, {"L", GLFW_KEY_L}, {"F12", GLFW_KEY_F12}};
        for (int i = 0; i < int(kPrograms.size()) && i < 9; ++i)  // a number key per program
          named[std::to_string(i + 1)] = GLFW_KEY_1 + i;
        return named;
      }();
      const auto key = keys.find(argument);
      if (key == keys.end())
        return Error{ErrorKind::BadOption, "--actions", "unknown key '" + argument + "'"};
      onKey(key->second, 0);
    } else if (verb == "wait") {
      waitFrames_ = std::max(0, std::atoi(argument.c_str()) - 1);
      return success();
    } else if (verb == "set") {
      std::istringstream parts(argument);
      std::string name;
      double value = 0.0;
      parts >> name >> value;
      lighting::MaterialConstants& c = scene_.materials[std::size_t(settings_.material)].constants;
      if (name == "k_ambient")
        c.kAmbient = value;
      else if (name == "k_diffuse")
        c.kDiffuse = value;
      else if (name == "k_specular")
        c.kSpecular = value;
      else if (name == "shininess")
        c.shininess = value;
      else if (name == "ambient")
        scene_.ambient = glm::dvec3(value);
      else
        return Error{ErrorKind::BadOption, "--actions", "cannot set '" + name + "'"};
    } else if (verb == "add-light") {
      if (scene_.lights.size() < kMaxLights) {
        scene_.lights.push_back({"added", {0.0, 1.5, 3.0}, {0.3, 0.6, 1.0}, 1.0});
        settings_.lights.emplace_back();
      }
    } else if (verb == "panel") {
      settings_.showPanel = argument != "off";
    } else if (verb == "reload") {
      if (!argument.empty()) shaderDir_ = argument;
      reloadShaders();
    } else if (verb == "save") {
      save(argument.empty() ? settings_.savePath : argument);
    } else if (verb == "screenshot") {
      captureNow = true;
      capturePath =
          argument.empty() ? "illum-capture-" + std::to_string(captures_++) + ".png" : argument;
      return success();
    } else if (verb == "auto") {
      if (!argument.empty()) settings_.autoError = float(std::atof(argument.c_str()));
      int width = 0, height = 0;
      glfwGetFramebufferSize(window_, &width, &height);
      autoPick(width, height);
    } else if (verb == "orbit-lights") {
      for (LightState& light : settings_.lights) light.orbiting = true;
    } else if (verb == "report") {
      std::fprintf(stderr, "illum: frame %d: RSS %zu KiB, GL objects %ld\n", frameCount_,
                   residentKiB(), gl::liveObjectCount());
    } else if (verb == "quit") {
      quit_ = true;
      return success();
    } else {
      return Error{ErrorKind::BadOption, "--actions", "unknown action '" + verb + "'"};
    }
  }
  return success();
}

Status Viewer::drawScene(int width, int height) {
  for (auto* target : {&frame_, &reference_}) {
    if (!*target || (*target)->width() != width || (*target)->height() != height) {
      auto created = gl::RenderTarget::create(width, height, gl::ColorFormat::Rgba32F);
      if (!created) return created.error();
      target->emplace(std::move(created.value()));
    }
  }
  const std::vector<Pane> panes = panesFor(settings_.layout, settings_.model, width, height);
  const Camera view = camera();
  std::vector<glm::dvec3> markerPositions;
  std::vector<glm::vec3> markerColors;
  for (std::size_t j = 0; j < scene_.lights.size(); ++j) {
    markerPositions.push_back(scene_.lights[j].positionWorld);
    markerColors.emplace_back(settings_.lights[j].enabled
                                  ? glm::clamp(scene_.lights[j].color, 0.0, 1.0)
                                  : glm::dvec3(0.25));
  }
  const double markerRadius =
      bounds_.empty() ? 0.05 : 0.012 * glm::length(bounds_.max - bounds_.min);

  const auto drawPanes = [&](const gl::RenderTarget& target, bool reference) -> Status {
    target.bind();
    for (const Pane& pane : panes) {
      const ShadingModel model = reference ? ShadingModel::Phong : pane.model;
      if (Status s =
              renderer_->draw(sceneToDraw(scene_, settings_, model), view, model, pane.viewport);
          !s)
        return s;
      if (reference) continue;
      if (settings_.wireframe)
        if (Status s = renderer_->drawWireframe(scene_, view, pane.viewport, {0.9f, 0.9f, 0.9f});
            !s)
          return s;
      if (settings_.showMarkers && settings_.layout != Layout::Difference)
        if (Status s = renderer_->drawMarkers(markerPositions, markerColors, markerRadius, view,
                                              pane.viewport);
            !s)
          return s;
    }
    return success();
  };

  const auto started = std::chrono::steady_clock::now();
  glBeginQuery(GL_TIME_ELAPSED, timer_->id());
  Status status = drawPanes(*frame_, false);
  if (status && settings_.layout == Layout::Difference) status = drawPanes(*reference_, true);
  glEndQuery(GL_TIME_ELAPSED);
  glFinish();
  sceneMilliseconds_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  GLuint64 nanoseconds = 0;
  glGetQueryObjectui64v(timer_->id(), GL_QUERY_RESULT, &nanoseconds);
  gpuMilliseconds_ = double(nanoseconds) * 1e-6;
  return status;
}

void Viewer::drawPanel(int width, int height) {
  char timing[200];
  // Mesa 22.3's llvmpipe answers about 0 for any pass: a timer that reads under a tenth of
  // the wall clock is not believed.
  if (gpuMilliseconds_ > 0.1 * sceneMilliseconds_)
    std::snprintf(timing, sizeof timing, "scene pass %.2f ms (GL timer query; %.2f ms wall)",
                  gpuMilliseconds_, sceneMilliseconds_);
  else
    std::snprintf(timing, sizeof timing,
                  "scene pass %.2f ms (CPU wall clock: this driver's timer queries read %.3f ms)",
                  sceneMilliseconds_, gpuMilliseconds_);
  info_.frameTime = timing;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  if (settings_.showPanel) {
    const PanelRequests requests = illum::drawPanel(settings_, scene_, info_);
    if (requests.reloadShaders) reloadShaders();
    if (requests.save) save(settings_.savePath);
    if (requests.capture) actions_.push_front("screenshot");
    if (requests.resetCamera) orbit_.reset();
    if (requests.tessellationChanged) retessellate();
    if (requests.autoPick) autoPick(width, height);
  }
  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

Status Viewer::drawFrame(int width, int height) {
  if (Status status = drawScene(width, height); !status) return status;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  PresentOptions present;
  present.showDifference = settings_.layout == Layout::Difference;
  present.differenceScale = settings_.differenceScale;
  present.markNonFinite = settings_.markNonFinite;
  presenter_->present(frame_->colorTexture(), reference_->colorTexture(), {0, 0, width, height},
                      present);
  drawPanel(width, height);
  return success();
}

Status Viewer::run() {
  auto last = std::chrono::steady_clock::now();
  int frames = 0;
  while (!glfwWindowShouldClose(window_) && !quit_) {
    glfwPollEvents();
    bool captureNow = false;
    std::filesystem::path capturePath;
    if (Status status = runActions(captureNow, capturePath); !status) return status;
    const auto now = std::chrono::steady_clock::now();
    animateLights(std::chrono::duration<double>(now - last).count());
    last = now;
    if (shaderDir_ && frames % 30 == 0 && newestChange(*shaderDir_) != shaderStamp_)
      reloadShaders();

    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    if (width <= 0 || height <= 0) {  // minimised
      glfwWaitEvents();
      continue;
    }
    if (Status status = drawFrame(width, height); !status) return status;
    frameCount_ = ++frames;
    if (captureNow) capture(capturePath, width, height);
    if (options_.exitAfterFrames > 0 && frames >= options_.exitAfterFrames) {
      if (options_.screenshot) capture(*options_.screenshot, width, height);
      break;
    }
    glfwSwapBuffers(window_);
  }
  return success();
}

Viewer* viewerOf(GLFWwindow* window) {
  return static_cast<Viewer*>(glfwGetWindowUserPointer(window));
}

}  // namespace

Status runViewer(Scene scene, const ViewerOptions& options) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    return Error{ErrorKind::NoBackend, "display",
                 "no display to open a window on; 'illum render' renders headless to PNG"};
  if (glfwInit() != GLFW_TRUE) return Error{ErrorKind::NoBackend, "display", "GLFW cannot start"};
  WindowSession session;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  session.window = glfwCreateWindow(options.width, options.height, "illum", nullptr, nullptr);
  if (!session.window)
    return Error{ErrorKind::NoBackend, "display", "cannot open an OpenGL 3.3 core window"};
  glfwMakeContextCurrent(session.window);
  glfwSwapInterval(1);
  if (const char* missing = gl::loadFunctions(glfwProcAddress))
    return Error{ErrorKind::NoBackend, "display", std::string("the window's GL lacks ") + missing};

  Viewer viewer(session.window, std::move(scene), options);
  glfwSetWindowUserPointer(session.window, &viewer);
  // Installed before ImGui's, which call them after their own handling.
  glfwSetKeyCallback(session.window, [](GLFWwindow* window, int key, int, int action, int mods) {
    if (action == GLFW_PRESS && !ImGui::GetIO().WantCaptureKeyboard)
      viewerOf(window)->onKey(key, mods);
  });
  glfwSetMouseButtonCallback(session.window, [](GLFWwindow* window, int button, int action, int) {
    if (action == GLFW_RELEASE || !ImGui::GetIO().WantCaptureMouse)
      viewerOf(window)->onMouseButton(button, action);
  });
  glfwSetCursorPosCallback(session.window, [](GLFWwindow* window, double x, double y) {
    viewerOf(window)->onCursor(x, y);
  });
  glfwSetScrollCallback(session.window, [](GLFWwindow* window, double, double dy) {
    if (!ImGui::GetIO().WantCaptureMouse) viewerOf(window)->onScroll(dy);
  });

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  session.imgui = true;
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the user's folder
  float scaleX = 1.0f, scaleY = 1.0f;
  glfwGetWindowContentScale(session.window, &scaleX, &scaleY);
  // Legible from the back of a lecture room: 1.5x ImGui's default, times the monitor's scale.
  ImFontConfig font;
  font.SizePixels = 13.0f * 1.5f * scaleY;
  ImGui::GetIO().Fonts->AddFontDefault(&font);
  ImGui::GetStyle().ScaleAllSizes(1.5f * scaleY);
  ImGui_ImplGlfw_InitForOpenGL(session.window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  if (Status status = viewer.start(); !status) return status;
  return viewer.run();
}

}  // namespace illum
