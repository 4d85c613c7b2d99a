// SPDX-License-Identifier: MIT
// EGL_MESA_platform_surfaceless: Mesa's drivers (llvmpipe included) with no display at all.
#include "headless/egl_context.h"

#include <EGL/eglext.h>

namespace illum {

HeadlessContextResult createEglSurfacelessContext(GlProfile profile) {
  if (!hasExtension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS),
                    "EGL_MESA_platform_surfaceless")) {
    return noContext("no EGL_MESA_platform_surfaceless");
  }
  auto platformDisplay = eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  EGLDisplay display =
      platformDisplay ? platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                      : EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
    return noContext("cannot initialise the surfaceless display");
  }
  return makeEglContext(display, "EGL surfaceless", profile);
}

}  // namespace illum
