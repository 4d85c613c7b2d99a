// SPDX-License-Identifier: MIT
// Shared by the EGL platforms: a GL 3.3 core context, current without a surface.
#pragma once

#include "headless/headless.h"

#include <EGL/egl.h>

namespace illum {

// Takes an initialised display; on failure it is terminated.
HeadlessContextResult makeEglContext(EGLDisplay display, std::string platform, GlProfile profile);

// Looks up an EGL extension function by name; nullptr when the library lacks it.
template <typename Function>
Function eglFunction(const char* name) {
  return reinterpret_cast<Function>(eglGetProcAddress(name));
}

bool hasExtension(const char* extensions, const char* name);

}  // namespace illum
