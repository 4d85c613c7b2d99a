// SPDX-License-Identifier: MIT
#include "render/presenter.h"

#include "gl/pass_state.h"

namespace illum {

Expected<Presenter> Presenter::create(const std::vector<ShaderFile>& shaders) {
  auto source = assembleUtilityProgram(shaders, "present");
  if (!source) return source.error();
  auto program = gl::Program::link("present", source->vertex, source->fragment);
  if (!program) return program.error();
  return Presenter(std::move(program.value()), gl::VertexArray::create());
}

Presenter::Presenter(gl::Program program, gl::VertexArray vertexArray)
    : program_(std::move(program)), vertexArray_(std::move(vertexArray)) {
  frame_ = program_.uniform("frame");
  reference_ = program_.uniform("reference");
  showDifference_ = program_.uniform("showDifference");
  differenceScale_ = program_.uniform("differenceScale");
  markNonFinite_ = program_.uniform("markNonFinite");
  exposure_ = program_.uniform("exposure");
  markOverOne_ = program_.uniform("markOverOne");
}

void Presenter::present(GLuint frame, GLuint reference, const Viewport& viewport,
                        const PresentOptions& options) const {
  // Into the window: no depth, no culling, no encoding.
  gl::PassState::over(viewport.x, viewport.y, viewport.width, viewport.height).apply();
  glUseProgram(program_.id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, frame);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, reference);
  glUniform1i(frame_, 0);
  glUniform1i(reference_, 1);
  glUniform1i(showDifference_, options.showDifference ? 1 : 0);
  glUniform1f(differenceScale_, options.differenceScale);
  glUniform1i(markNonFinite_, options.markNonFinite ? 1 : 0);
  glUniform1f(exposure_, options.exposure);
  glUniform1i(markOverOne_, options.markOverOne ? 1 : 0);
  glBindVertexArray(vertexArray_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(0);
}

}  // namespace illum
