// SPDX-License-Identifier: MIT
//
// The window front end: the same Renderer as `illum render`, drawn into a GLFW window.
// Keys 1-4 pick the program; dragging with the left button orbits the camera.
#include "viewer/viewer.h"

#include "gl/gl.h"
#include "render/renderer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <string>

namespace illum {
namespace {

constexpr ShadingModel kModelForKey[] = {ShadingModel::Gouraud, ShadingModel::Phong,
                                         ShadingModel::Blinn, ShadingModel::GouraudBlinn};

struct ViewState {
  ShadingModel model = ShadingModel::Phong;
  double orbitAngle = 0.0;
  bool dragging = false;
  double lastX = 0.0;
};

void* glfwProcAddress(const char* name) {
  return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

std::string title(ShadingModel model) {
  return "illum - " + std::string(nameOf(model)) +
         "  (keys 1-4: gouraud, phong, blinn, gouraud-blinn)";
}

// Owns GLFW for the length of the viewer, so every exit path terminates it.
struct GlfwSession {
  bool ok = glfwInit() == GLFW_TRUE;
  ~GlfwSession() {
    if (ok) glfwTerminate();
  }
};

}  // namespace

Status runViewer(const Scene& scene) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    return Error{ErrorKind::NoBackend, "display",
                 "no display to open a window on; 'illum render' renders headless to PNG"};
  glfwSetErrorCallback(nullptr);
  GlfwSession session;
  if (!session.ok) return Error{ErrorKind::NoBackend, "display", "GLFW cannot start"};
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  GLFWwindow* window =
      glfwCreateWindow(1280, 720, title(ShadingModel::Phong).c_str(), nullptr, nullptr);
  if (!window)
    return Error{ErrorKind::NoBackend, "display", "cannot open an OpenGL 3.3 core window"};
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  if (const char* missing = gl::loadFunctions(glfwProcAddress)) {
    glfwDestroyWindow(window);
    return Error{ErrorKind::NoBackend, "display", std::string("the window's GL lacks ") + missing};
  }

  ViewState state;
  glfwSetWindowUserPointer(window, &state);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    auto& s = *static_cast<ViewState*>(glfwGetWindowUserPointer(w));
    if (action != GLFW_PRESS) return;
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_4) {
      s.model = kModelForKey[key - GLFW_KEY_1];
      glfwSetWindowTitle(w, title(s.model).c_str());
    }
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, GLFW_TRUE);
  });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int) {
    auto& s = *static_cast<ViewState*>(glfwGetWindowUserPointer(w));
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    s.dragging = action == GLFW_PRESS;
    double y = 0.0;
    glfwGetCursorPos(w, &s.lastX, &y);
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double) {
    auto& s = *static_cast<ViewState*>(glfwGetWindowUserPointer(w));
    if (!s.dragging) return;
    s.orbitAngle -= 0.01 * (x - s.lastX);
    s.lastX = x;
  });

  Status result = success();
  {
    Renderer renderer;
    renderer.upload(scene);
    // Every program is compiled before the first frame, so switching never hitches.
    for (ShadingModel model : kAllShadingModels)
      if (result = renderer.prepare(scene, model); !result) break;
    const Bounds bounds = worldBounds(scene);
    const glm::dvec3 center = bounds.empty() ? glm::dvec3(0.0) : bounds.center();
    while (result && !glfwWindowShouldClose(window)) {
      int width = 0, height = 0;
      glfwGetFramebufferSize(window, &width, &height);
      if (width > 0 && height > 0) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        result = renderer.draw(scene, orbited(sceneCamera(scene), center, state.orbitAngle),
                               state.model, width, height);
        glfwSwapBuffers(window);
      }
      glfwPollEvents();
    }
  }
  glfwDestroyWindow(window);
  return result;
}

}  // namespace illum
