// SPDX-License-Identifier: MIT
// OSMesa: Mesa's off-screen API, the fallback where EGL is unusable. Mesa 25.1 removed it, so
// it is compiled in only when the build finds libOSMesa (ILLUM_HAVE_OSMESA).
#include "headless/headless.h"

#ifdef ILLUM_HAVE_OSMESA
// osmesa.h pulls in GL/gl.h, whose prototypes would collide with src/gl/gl.h; this file
// therefore talks only OSMesa and hands its loader to gl::loadFunctions.
#include <GL/osmesa.h>

#include "gl/loader.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <functional>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

namespace illum {

#ifdef ILLUM_HAVE_OSMESA
namespace {

void* osMesaProcAddress(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

class OsMesaContext final : public HeadlessContext {
 public:
  explicit OsMesaContext(OSMesaContext context) : context_(context) {}
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  std::string platform() const override { return "OSMesa"; }
  void* procAddress(const char* name) const override { return osMesaProcAddress(name); }

  // OSMesa must be made current on a colour buffer, though illum draws into framebuffer
  // objects; one pixel is enough.
  unsigned char pixel[4] = {};

 private:
  OSMesaContext context_;
};

// Mesa 22's OSMesa dereferences a null screen when its Gallium driver cannot be loaded (say
// GALLIUM_DRIVER=nosuch), so the first context is made in a child process: if Mesa crashes or
// hangs there, this process says so instead of dying with it. The empty string: it survived.
std::string crashInChild(const std::function<bool()>& attempt) {
  const pid_t child = ::fork();
  if (child < 0) return {};      // cannot probe: try in-process, as before
  constexpr int kNoContext = 3;  // not 1: a sanitizer's report of the crash exits with 1
  if (child == 0) {
    // The child's Mesa warnings would only repeat the parent's attempt.
    if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) ::dup2(null, 2);
    _exit(attempt() ? 0 : kNoContext);
  }
  constexpr int kMaxWaitMs = 20000;
  int status = 0;
  for (int waited = 0;; waited += 10) {
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) break;
    if (done < 0 && errno != EINTR) return {};
    if (waited >= kMaxWaitMs) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      return "creating a context hung for " + std::to_string(kMaxWaitMs / 1000) + " s";
    }
    ::usleep(10000);
  }
  const std::string advice =
      "; check GALLIUM_DRIVER and the other Mesa settings in the environment";
  if (WIFSIGNALED(status))
    return std::string("Mesa crashed creating a context (") + strsignal(WTERMSIG(status)) + ")" +
           advice;
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != kNoContext)
    return "Mesa crashed creating a context (exit " + std::to_string(WEXITSTATUS(status)) + ")" +
           advice;
  return {};
}

OSMesaContext createContext(GlProfile profile) {
  const int attributes[] = {
      OSMESA_FORMAT,
      OSMESA_RGBA,
      OSMESA_DEPTH_BITS,
      24,
      OSMESA_PROFILE,
      profile == GlProfile::Core ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE,
      OSMESA_CONTEXT_MAJOR_VERSION,
      3,
      OSMESA_CONTEXT_MINOR_VERSION,
      3,
      0};
  return OSMesaCreateContextAttribs(attributes, nullptr);
}

}  // namespace

HeadlessContextResult createOsMesaContext(GlProfile profile) {
  static const std::string crash = crashInChild([profile] {
    OSMesaContext context = createContext(profile);
    if (context != nullptr) OSMesaDestroyContext(context);
    return context != nullptr;
  });
  if (!crash.empty()) return noContext(crash);
  OSMesaContext context = createContext(profile);
  if (context == nullptr) {
    return noContext("no OpenGL 3.3 core context");
  }
  auto result = std::make_unique<OsMesaContext>(context);
  if (!OSMesaMakeCurrent(context, result->pixel, GL_UNSIGNED_BYTE, 1, 1)) {
    return noContext("cannot make the context current");
  }
  if (const char* missing = gl::loadFunctions(osMesaProcAddress)) {
    return noContext(std::string("the context lacks ") + missing);
  }
  return HeadlessContextResult(std::move(result));
}

#else

HeadlessContextResult createOsMesaContext(GlProfile profile) {
  return noContext("not compiled in (libOSMesa was not found at build time)");
}

#endif

}  // namespace illum
