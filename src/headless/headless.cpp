// SPDX-License-Identifier: MIT
#include "headless/headless.h"

#include "gl/gl.h"

#include <vector>

namespace illum {

std::optional<Backend> backendNamed(std::string_view name) {
  if (name == "auto") return Backend::Auto;
  if (name == "egl") return Backend::Egl;
  if (name == "osmesa") return Backend::OsMesa;
  return std::nullopt;
}

Error noContext(std::string why) {
  return Error{ErrorKind::NoBackend, "", std::move(why)};
}

std::string HeadlessContext::description() const {
  return platform() + ": " + gl::rendererDescription();
}

Expected<std::unique_ptr<HeadlessContext>> createHeadlessContext(Backend backend,
                                                                 std::string* notes,
                                                                 GlProfile profile) {
  using Constructor = HeadlessContextResult (*)(GlProfile);
  struct Attempt {
    const char* name;
    Constructor create;
  };
  std::vector<Attempt> attempts;
  if (backend != Backend::OsMesa) {
    attempts.push_back({"EGL device", createEglDeviceContext});
    attempts.push_back({"EGL surfaceless", createEglSurfacelessContext});
  }
  if (backend != Backend::Egl) attempts.push_back({"OSMesa", createOsMesaContext});

  std::string tried;
  for (const Attempt& attempt : attempts) {
    auto context = attempt.create(profile);
    if (context) return context;
    const std::string& whyNot = context.error().message;
    tried += (tried.empty() ? "" : "; ") + std::string(attempt.name) + ": " + whyNot;
    // The device platform is only a preference; falling back from it is not news.
    const bool last = &attempt == &attempts.back();
    if (notes && attempt.create != createEglDeviceContext && !last)
      *notes += "illum: " + std::string(attempt.name) + " unavailable (" + whyNot +
                "); falling back to " + (&attempt + 1)->name + "\n";
  }
  return Error{ErrorKind::NoBackend, "--backend",
               "no OpenGL 3.3 context could be created (" + tried + ")"};
}

}  // namespace illum
