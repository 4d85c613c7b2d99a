// SPDX-License-Identifier: MIT
// EGL_MESA_platform_surfaceless: Mesa's drivers (llvmpipe included) with no display at all.
#include "headless/egl_context.h"

#include <EGL/eglext.h>

namespace illum {

std::unique_ptr<HeadlessContext> createEglSurfacelessContext(std::string& whyNot,
                                                             GlProfile profile) {
  if (!hasExtension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS),
                    "EGL_MESA_platform_surfaceless")) {
    whyNot = "no EGL_MESA_platform_surfaceless";
    return nullptr;
  }
  auto platformDisplay = eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  EGLDisplay display =
      platformDisplay ? platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                      : EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
    whyNot = "cannot initialise the surfaceless display";
    return nullptr;
  }
  return makeEglContext(display, "EGL surfaceless", whyNot, profile);
}

}  // namespace illum
