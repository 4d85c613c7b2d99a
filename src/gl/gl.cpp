// SPDX-License-Identifier: MIT
#include "gl/gl.h"

namespace illum {

#define ILLUM_GL_DEFINE(type, name) type name = nullptr;
ILLUM_GL_FUNCTIONS(ILLUM_GL_DEFINE)
#undef ILLUM_GL_DEFINE

namespace gl {

const char* loadFunctions(ProcAddressFunction getProcAddress) {
#define ILLUM_GL_LOAD(type, name)                       \
  name = reinterpret_cast<type>(getProcAddress(#name)); \
  if (name == nullptr) return #name;
  ILLUM_GL_FUNCTIONS(ILLUM_GL_LOAD)
#undef ILLUM_GL_LOAD
  return nullptr;
}

std::string text(GLenum name) {
  const auto* value = reinterpret_cast<const char*>(glGetString(name));
  return value ? value : "?";
}

std::string rendererDescription() {
  return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

}  // namespace gl
}  // namespace illum
