// SPDX-License-Identifier: MIT
//
// Move-only owners of GL object names. The only code in illum that creates or deletes GL
// objects lives in src/gl/. An object is either valid or empty (id 0), never half-built.
#pragma once

#include "core/error.h"
#include "gl/gl.h"

#include <string>
#include <utility>

namespace illum::gl {

// How many GL objects illum holds right now: long runs must keep it constant.
inline long gLiveObjects = 0;
inline long liveObjectCount() {
  return gLiveObjects;
}

template <typename Traits>
class Object {
 public:
  Object() = default;
  static Object create() {
    Object object(Traits::create());
    if (object.id_ != 0) ++gLiveObjects;
    return object;
  }

  Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  Object& operator=(Object&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  ~Object() { reset(); }

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  explicit Object(GLuint id) : id_(id) {}
  void reset() {
    if (id_ != 0) {
      Traits::destroy(id_);
      --gLiveObjects;
    }
    id_ = 0;
  }

  GLuint id_ = 0;
};

// The traits of an object made and deleted by a glGen*/glDelete* pair; both are pointers
// loaded at run time, named here by reference.
template <auto& generate, auto& remove>
struct GenDelete {
  static GLuint create() {
    GLuint id = 0;
    generate(1, &id);
    return id;
  }
  static void destroy(GLuint id) { remove(1, &id); }
};
struct ProgramTraits {
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint id) { glDeleteProgram(id); }
};

using Buffer = Object<GenDelete<glGenBuffers, glDeleteBuffers>>;
using VertexArray = Object<GenDelete<glGenVertexArrays, glDeleteVertexArrays>>;
using Renderbuffer = Object<GenDelete<glGenRenderbuffers, glDeleteRenderbuffers>>;
using Framebuffer = Object<GenDelete<glGenFramebuffers, glDeleteFramebuffers>>;
using Texture = Object<GenDelete<glGenTextures, glDeleteTextures>>;
using Query = Object<GenDelete<glGenQueries, glDeleteQueries>>;

// A linked program. Uniform locations are looked up once by the code that owns it.
class Program {
 public:
  // Compiles and links; on failure the Error carries the driver's log (ShaderCompile) with
  // `name` as its subject, and nothing is left behind.
  static Expected<Program> link(const std::string& name, const std::string& vertexSource,
                                const std::string& fragmentSource);

  GLuint id() const { return object_.id(); }
  GLint uniform(const char* name) const { return glGetUniformLocation(object_.id(), name); }

 private:
  explicit Program(Object<ProgramTraits> object) : object_(std::move(object)) {}
  Object<ProgramTraits> object_;
};

}  // namespace illum::gl
