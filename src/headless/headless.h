// SPDX-License-Identifier: MIT
//
// A current OpenGL 3.3+ core context without a window, for `illum render` and the tests.
#pragma once

#include "core/error.h"

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace illum {

enum class Backend { Auto, Egl, OsMesa };

// Core 3.3+ for everything illum draws; a compatibility profile only for the benchmark's
// peer, Mesa's legacy fixed-function lighting.
enum class GlProfile { Core, Compatibility };

std::optional<Backend> backendNamed(std::string_view name);  // auto, egl, osmesa

class HeadlessContext {
 public:
  virtual ~HeadlessContext() = default;
  // Which API and platform made the context, e.g. "EGL surfaceless".
  virtual std::string platform() const = 0;
  // Any GL entry point by name, legacy ones included (for the fixed-function peer).
  virtual void* procAddress(const char* name) const = 0;
  // "<platform>: <GL_RENDERER>, OpenGL <GL_VERSION>"
  std::string description() const;
};

// Auto tries an EGL device (a GPU), then Mesa's EGL surfaceless platform, then OSMesa; Egl
// and OsMesa try only theirs. On success the context is current and the GL functions loaded.
// A NoBackend error lists every attempt and why it failed. `notes` receives a line for each
// fallback taken, so a user learns why the frame came from where it did.
Expected<std::unique_ptr<HeadlessContext>> createHeadlessContext(
    Backend backend, std::string* notes = nullptr, GlProfile profile = GlProfile::Core);

using HeadlessContextResult = Expected<std::unique_ptr<HeadlessContext>>;

// Each platform's own constructor, in its own file; a NoBackend Error whose message is why
// (its subject empty: createHeadlessContext names the attempt).
HeadlessContextResult createEglDeviceContext(GlProfile profile);
HeadlessContextResult createEglSurfacelessContext(GlProfile profile);
HeadlessContextResult createOsMesaContext(GlProfile profile);

// The Error each of them returns.
Error noContext(std::string why);

}  // namespace illum
