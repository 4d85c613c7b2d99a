// SPDX-License-Identifier: MIT
#include "gl/objects.h"

#include <algorithm>

namespace illum::gl {
namespace {

std::string infoLog(GLuint id, bool isProgram) {
  GLint length = 0;
  (isProgram ? glGetProgramiv : glGetShaderiv)(id, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::size_t(std::max(length, 1)), '\0');
  (isProgram ? glGetProgramInfoLog : glGetShaderInfoLog)(id, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  while (!log.empty() && (log.back() == '\n' || log.back() == ' ')) log.pop_back();
  return log;
}

// Owns a shader name for the length of a link; shaders are not kept once linked.
class ShaderName {
 public:
  explicit ShaderName(GLenum stage) : id_(glCreateShader(stage)) {}
  ShaderName(const ShaderName&) = delete;
  ShaderName& operator=(const ShaderName&) = delete;
  ~ShaderName() { glDeleteShader(id_); }
  GLuint id() const { return id_; }

 private:
  GLuint id_;
};

std::string compileLog(GLuint shader, const std::string& source) {
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  if (compiled == GL_TRUE) return {};
  const std::string log = infoLog(shader, false);
  return log.empty() ? "compile failed with no log" : log;
}

}  // namespace

Expected<Program> Program::link(const std::string& name, const std::string& vertexSource,
                                const std::string& fragmentSource) {
  ShaderName vertex(GL_VERTEX_SHADER), fragment(GL_FRAGMENT_SHADER);
  if (std::string log = compileLog(vertex.id(), vertexSource); !log.empty())
    return Error{ErrorKind::ShaderCompile, name + ".vert", log};
  if (std::string log = compileLog(fragment.id(), fragmentSource); !log.empty())
    return Error{ErrorKind::ShaderCompile, name + ".frag", log};
  auto program = Object<ProgramTraits>::create();
  glAttachShader(program.id(), vertex.id());
  glAttachShader(program.id(), fragment.id());
  glLinkProgram(program.id());
  glDetachShader(program.id(), vertex.id());
  glDetachShader(program.id(), fragment.id());
  GLint linked = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) return Error{ErrorKind::ShaderCompile, name, infoLog(program.id(), true)};
  return Program(std::move(program));
}

}  // namespace illum::gl
