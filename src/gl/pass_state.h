// SPDX-License-Identifier: MIT
#pragma once

#include "gl/gl.h"

namespace illum::gl {

// The fixed-function state a pass draws with, declared whole and applied at the pass's start,
// so that no pass depends on what the one before it left behind (a wireframe's line mode, a
// marker pass's culling, a failed frame's sRGB switch).
struct PassState {
  GLint x = 0, y = 0;
  GLsizei width = 0, height = 0;
  bool depthTest = false;
  GLenum depthFunc = GL_LESS;
  bool cullBackFaces = false;  // counter-clockwise faces are the front ones
  // On for passes into illum's own targets: an SRGB8 target then encodes, and RGBA8 or RGBA32F
  // targets are unaffected, so the target's format alone decides. Off for the window.
  bool srgbEncode = false;
  bool wireframe = false;  // lines, pulled towards the eye so they win against their faces

  // Everything off over the rectangle: the start of every pass's declaration.
  static PassState over(GLint x, GLint y, GLsizei width, GLsizei height) {
    PassState state;
    state.x = x;
    state.y = y;
    state.width = width;
    state.height = height;
    return state;
  }

  void apply() const;
};

}  // namespace illum::gl
