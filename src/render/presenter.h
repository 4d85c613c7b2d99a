// SPDX-License-Identifier: MIT
//
// The viewer's last pass: takes the unclamped frame the programs drew (an RGBA32F target)
// to the window, clamped as a PNG would store it, or as a difference heat map, with
// non-finite pixels painted magenta on request.
#pragma once

#include "core/error.h"
#include "gl/objects.h"
#include "render/renderer.h"
#include "render/shader_library.h"

namespace illum {

struct PresentOptions {
  bool showDifference = false;    // |frame - reference| as a heat map
  float differenceScale = 0.25f;  // the difference shown at the top of the scale
  bool markNonFinite = false;
  float exposure = 1.0f;     // the frame times this before the clamp (the difference view too)
  bool markOverOne = false;  // a channel above 1, which the clamp would cut, in cyan
};

class Presenter {
 public:
  static Expected<Presenter> create(const std::vector<ShaderFile>& shaders);

  // Draws into the bound framebuffer's viewport; reference is read only for the difference.
  void present(GLuint frame, GLuint reference, const Viewport& viewport,
               const PresentOptions& options) const;

 private:
  Presenter(gl::Program program, gl::VertexArray vertexArray);
  gl::Program program_;
  gl::VertexArray vertexArray_;  // core profile draws need one, even without attributes
  GLint frame_, reference_, showDifference_, differenceScale_, markNonFinite_, exposure_,
      markOverOne_;
};

}  // namespace illum
