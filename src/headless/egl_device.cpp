// SPDX-License-Identifier: MIT
// EGL_EXT_platform_device: a GPU's EGL device (NVIDIA's driver, Mesa on a DRM render node)
// without any display server.
#include "headless/egl_context.h"

#include <EGL/eglext.h>

#include <vector>

namespace illum {

HeadlessContextResult createEglDeviceContext(GlProfile profile) {
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
    return noContext("no EGL_EXT_platform_device");
  }
  auto queryDevices = eglFunction<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto queryDeviceString = eglFunction<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  auto platformDisplay = eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!queryDevices || !queryDeviceString || !platformDisplay) {
    return noContext("EGL device functions missing");
  }
  EGLint count = 0;
  if (!queryDevices(0, nullptr, &count) || count < 1) {
    return noContext("no EGL devices");
  }
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  queryDevices(count, devices.data(), &count);
  Error lastFailure = noContext("no hardware EGL device");
  for (EGLDeviceEXT device : devices) {
    // Mesa lists its software rasterizer as a device too; surfaceless is the plainer way to
    // reach it, and a hardware device is what this platform is for.
    if (hasExtension(queryDeviceString(device, EGL_EXTENSIONS), "EGL_MESA_device_software"))
      continue;
    EGLDisplay display = platformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) continue;
    auto context = makeEglContext(display, "EGL device", profile);
    if (context) return context;
    lastFailure = context.error();
  }
  return lastFailure;
}

}  // namespace illum
