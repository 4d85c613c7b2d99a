// SPDX-License-Identifier: MIT
#include "gl/pass_state.h"

namespace illum::gl {

namespace {

void setEnabled(GLenum capability, bool enabled) {
  (enabled ? glEnable : glDisable)(capability);
}

}  // namespace

void PassState::apply() const {
  glViewport(x, y, width, height);
  setEnabled(GL_DEPTH_TEST, depthTest);
  glDepthFunc(depthFunc);
  setEnabled(GL_CULL_FACE, cullBackFaces);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  // No illum pass blends; the ImGui backend sets and restores its own blending.
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  setEnabled(GL_FRAMEBUFFER_SRGB, srgbEncode);
  glPolygonMode(GL_FRONT_AND_BACK, wireframe ? GL_LINE : GL_FILL);
  setEnabled(GL_POLYGON_OFFSET_LINE, wireframe);
  if (wireframe) glPolygonOffset(-1.0f, -1.0f);
}

}  // namespace illum::gl
