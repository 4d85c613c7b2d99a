// SPDX-License-Identifier: MIT
//
// The window: GLFW, the GL context, ImGui, and the callbacks that hand input to the Viewer.
#include "gl/gl.h"
#include "ui/ui_scale.h"
#include "viewer/viewer_app.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdlib>
#include <optional>
#include <string>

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

Viewer* viewerOf(GLFWwindow* window) {
  return static_cast<Viewer*>(glfwGetWindowUserPointer(window));
}

}  // namespace

Status runViewer(Scene scene, const ViewerOptions& options) {
  const auto named = [](const char* variable) {
    const char* value = std::getenv(variable);
    return value && *value ? std::optional<std::string>(value) : std::nullopt;
  };
  const auto x11 = named("DISPLAY"), wayland = named("WAYLAND_DISPLAY");
  constexpr const char* kHeadless = "; 'illum render' renders headless to PNG";
  if (!x11 && !wayland)
    return Error{ErrorKind::NoBackend, "display",
                 std::string("no display to open a window on") + kHeadless};
  if (glfwInit() != GLFW_TRUE)
    return Error{ErrorKind::NoBackend, "display",
                 "cannot connect to the display " +
                     (x11 ? "DISPLAY=" + *x11 : "WAYLAND_DISPLAY=" + *wayland) +
                     " (is its server running?)" + kHeadless};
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
      viewerOf(window)->onKey({key, mods});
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
  ImGui_ImplGlfw_InitForOpenGL(session.window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  if (Status status = viewer.start(); !status) return status;
  return viewer.run();
}

}  // namespace illum
