// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"
#include "gl/objects.h"

#include <cstdint>
#include <vector>

namespace illum::gl {

enum class ColorFormat {
  Rgba8,    // what a PNG stores: the framebuffer clamps to 0..1 and rounds
  Srgb8,    // the same, sRGB-encoded by the GL (--srgb)
  Rgba32F,  // unclamped floats: the only way to see a NaN or Inf a shader produced
};

// An offscreen colour + depth framebuffer: what every frame illum renders is drawn into.
class RenderTarget {
 public:
  static Expected<RenderTarget> create(int width, int height, ColorFormat format);

  void bind() const;  // binds it for drawing and reading, with the viewport covering it
  int width() const { return width_; }
  int height() const { return height_; }
  ColorFormat format() const { return format_; }
  GLuint framebuffer() const { return framebuffer_.id(); }
  GLuint colorTexture() const { return color_.id(); }  // for a pass that reads the frame

  // RGBA bytes, row 0 at the top (PNG order). Rgba8 or Srgb8 targets only.
  std::vector<std::uint8_t> readRgba8() const;
  // RGBA floats, row 0 at the top. Rgba32F targets only.
  std::vector<float> readRgba32F() const;
  // The same into `pixels`, whose memory is reused: a frame read many times pays for it once.
  void readRgba32F(std::vector<float>& pixels) const;

 private:
  RenderTarget() = default;

  Framebuffer framebuffer_;
  Texture color_;
  Renderbuffer depth_;
  int width_ = 0;
  int height_ = 0;
  ColorFormat format_ = ColorFormat::Rgba8;
};

// Reads width x height of the colour buffer of a framebuffer (0: the window's back buffer),
// from (x, y) counted from the bottom left, as RGBA bytes, row 0 at the top.
std::vector<std::uint8_t> readFramebufferRgba8(GLuint framebuffer, int width, int height, int x = 0,
                                               int y = 0);

}  // namespace illum::gl
