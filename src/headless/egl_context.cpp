// SPDX-License-Identifier: MIT
#include "headless/egl_context.h"

#include "gl/gl.h"

#include <EGL/eglext.h>

#include <cstring>

namespace illum {
namespace {

void* eglProcAddress(const char* name) {
  return reinterpret_cast<void*>(eglGetProcAddress(name));
}

class EglContext final : public HeadlessContext {
 public:
  EglContext(EGLDisplay display, EGLContext context, std::string platform)
      : display_(display), context_(context), platform_(std::move(platform)) {}
  // The display is deliberately not terminated: eglTerminate unloads Mesa's driver, and the
  // few bytes the driver never frees then show up as leaks LeakSanitizer cannot attribute
  // (or suppress). The display is a process-wide singleton; the context is what we own.
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  std::string platform() const override { return platform_; }
  void* procAddress(const char* name) const override { return eglProcAddress(name); }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string platform_;
};

std::string eglErrorText() {
  char text[32];
  std::snprintf(text, sizeof text, "EGL error 0x%04x", unsigned(eglGetError()));
  return text;
}

}  // namespace

bool hasExtension(const char* extensions, const char* name) {
  if (extensions == nullptr) return false;
  const std::size_t length = std::strlen(name);
  for (const char* at = std::strstr(extensions, name); at; at = std::strstr(at + 1, name))
    if ((at == extensions || at[-1] == ' ') && (at[length] == ' ' || at[length] == '\0'))
      return true;
  return false;
}

HeadlessContextResult makeEglContext(EGLDisplay display, std::string platform, GlProfile profile) {
  const auto fail = [&](std::string why) {
    eglTerminate(display);
    return noContext(std::move(why));
  };
  if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
    return fail("no EGL_KHR_surfaceless_context");
  if (!eglBindAPI(EGL_OPENGL_API)) return fail("no desktop OpenGL API (" + eglErrorText() + ")");

  // illum draws into its own framebuffer objects, so the config's surfaces do not matter.
  const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configCount = 0;
  if (!eglChooseConfig(display, configAttributes, &config, 1, &configCount) || configCount < 1)
    config = nullptr;  // EGL_KHR_no_config_context (checked below) takes a null config
  if (!config &&
      !hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context"))
    return fail("no OpenGL-capable EGL config");

  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      profile == GlProfile::Core
                                          ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                          : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                      EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT) return fail("no OpenGL 3.3 core context (" + eglErrorText() + ")");
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    return fail("cannot make the context current (" + eglErrorText() + ")");
  }
  auto result = std::make_unique<EglContext>(display, context, std::move(platform));
  if (const char* missing = gl::loadFunctions(eglProcAddress)) {
    return noContext(std::string("the context lacks ") +
                     missing);  // the destructor releases context and display
  }
  return HeadlessContextResult(std::move(result));
}

}  // namespace illum
