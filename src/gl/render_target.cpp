// SPDX-License-Identifier: MIT
#include "gl/render_target.h"

#include <cstdio>

#include <cassert>
#include <cstring>
#include <string>

namespace illum::gl {
namespace {

GLenum internalFormat(ColorFormat format) {
  switch (format) {
    case ColorFormat::Rgba8:
      return GL_RGBA8;
    case ColorFormat::Srgb8:
      return GL_SRGB8_ALPHA8;
    case ColorFormat::Rgba32F:
      return GL_RGBA32F;
  }
  return GL_RGBA8;
}

// glReadPixels returns the bottom row first; PNG wants the top row first.
template <typename T>
void flipRows(std::vector<T>& pixels, std::size_t rowLength, int height) {
  std::vector<T> row(rowLength);
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
    T* a = pixels.data() + std::size_t(top) * rowLength;
    T* b = pixels.data() + std::size_t(bottom) * rowLength;
    std::memcpy(row.data(), a, rowLength * sizeof(T));
    std::memcpy(a, b, rowLength * sizeof(T));
    std::memcpy(b, row.data(), rowLength * sizeof(T));
  }
}

}  // namespace

Expected<RenderTarget> RenderTarget::create(int width, int height, ColorFormat format) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize)
    return Error{ErrorKind::BadOption, "--size",
                 std::to_string(width) + "x" + std::to_string(height) +
                     " is beyond this GL's largest framebuffer (" + std::to_string(maxSize) + "x" +
                     std::to_string(maxSize) + ")"};
  RenderTarget target;
  target.width_ = width;
  target.height_ = height;
  target.format_ = format;
  target.color_ = Texture::create();
  target.depth_ = Renderbuffer::create();
  target.framebuffer_ = Framebuffer::create();
  // A texture rather than a renderbuffer, so the viewer's present pass can sample the frame.
  glBindTexture(GL_TEXTURE_2D, target.color_.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormat(format)), width, height, 0, GL_RGBA,
               format == ColorFormat::Rgba32F ? GL_FLOAT : GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, target.depth_.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.color_.id(),
                         0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            target.depth_.id());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLenum error = glGetError();
  if (status != GL_FRAMEBUFFER_COMPLETE || error != GL_NO_ERROR) {
    char codes[64];
    std::snprintf(codes, sizeof codes, "status 0x%04X, GL error 0x%04X", unsigned(status),
                  unsigned(error));
    return Error{ErrorKind::GlFailure, "framebuffer",
                 "cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                     " render target (" + codes + ")"};
  }
  return target;
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glViewport(0, 0, width_, height_);
}

std::vector<std::uint8_t> readFramebufferRgba8(GLuint framebuffer, int width, int height, int x,
                                               int y) {
  std::vector<std::uint8_t> pixels(std::size_t(width) * height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glReadBuffer(framebuffer == 0 ? GL_BACK : GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // RGBA / UNSIGNED_BYTE is the layout llvmpipe copies out fastest (BGRA and RGB are 2-4x
  // slower), and it is what the PNG encoder takes.
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  flipRows(pixels, std::size_t(width) * 4, height);
  return pixels;
}

std::vector<std::uint8_t> RenderTarget::readRgba8() const {
  assert(format_ != ColorFormat::Rgba32F);
  return readFramebufferRgba8(framebuffer_.id(), width_, height_);
}

std::vector<float> RenderTarget::readRgba32F() const {
  std::vector<float> pixels;
  readRgba32F(pixels);
  return pixels;
}

void RenderTarget::readRgba32F(std::vector<float>& pixels) const {
  assert(format_ == ColorFormat::Rgba32F);
  pixels.resize(std::size_t(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, pixels.data());
  flipRows(pixels, std::size_t(width_) * 4, height_);
}

}  // namespace illum::gl
