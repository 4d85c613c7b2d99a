// SPDX-License-Identifier: MIT
//
// The OpenGL 3.3 core entry points illum uses, loaded at run time from whichever context API
// made the context current (EGL, OSMesa, GLFW). illum links no libGL, so one binary runs on
// EGL devices, Mesa surfaceless and OSMesa alike.
#pragma once

#include <GL/glcorearb.h>

#include "gl/loader.h"

#include <string>

#define ILLUM_GL_FUNCTIONS(X)                                    \
  X(PFNGLGETSTRINGPROC, glGetString)                             \
  X(PFNGLGETERRORPROC, glGetError)                               \
  X(PFNGLGETINTEGERVPROC, glGetIntegerv)                         \
  X(PFNGLVIEWPORTPROC, glViewport)                               \
  X(PFNGLSCISSORPROC, glScissor)                                 \
  X(PFNGLCLEARCOLORPROC, glClearColor)                           \
  X(PFNGLCLEARPROC, glClear)                                     \
  X(PFNGLENABLEPROC, glEnable)                                   \
  X(PFNGLDISABLEPROC, glDisable)                                 \
  X(PFNGLCULLFACEPROC, glCullFace)                               \
  X(PFNGLFRONTFACEPROC, glFrontFace)                             \
  X(PFNGLDEPTHFUNCPROC, glDepthFunc)                             \
  X(PFNGLFINISHPROC, glFinish)                                   \
  X(PFNGLREADPIXELSPROC, glReadPixels)                           \
  X(PFNGLPIXELSTOREIPROC, glPixelStorei)                         \
  X(PFNGLREADBUFFERPROC, glReadBuffer)                           \
  X(PFNGLCREATESHADERPROC, glCreateShader)                       \
  X(PFNGLSHADERSOURCEPROC, glShaderSource)                       \
  X(PFNGLCOMPILESHADERPROC, glCompileShader)                     \
  X(PFNGLGETSHADERIVPROC, glGetShaderiv)                         \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)               \
  X(PFNGLDELETESHADERPROC, glDeleteShader)                       \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                     \
  X(PFNGLATTACHSHADERPROC, glAttachShader)                       \
  X(PFNGLDETACHSHADERPROC, glDetachShader)                       \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram)                         \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                       \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)             \
  X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                     \
  X(PFNGLUSEPROGRAMPROC, glUseProgram)                           \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)           \
  X(PFNGLUNIFORM1IPROC, glUniform1i)                             \
  X(PFNGLUNIFORM1FPROC, glUniform1f)                             \
  X(PFNGLUNIFORM3FVPROC, glUniform3fv)                           \
  X(PFNGLUNIFORMMATRIX3FVPROC, glUniformMatrix3fv)               \
  X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv)               \
  X(PFNGLGENBUFFERSPROC, glGenBuffers)                           \
  X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                     \
  X(PFNGLBINDBUFFERPROC, glBindBuffer)                           \
  X(PFNGLBUFFERDATAPROC, glBufferData)                           \
  X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                 \
  X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays)           \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                 \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray) \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)         \
  X(PFNGLDRAWELEMENTSPROC, glDrawElements)                       \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)                 \
  X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers)           \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                 \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer) \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus)   \
  X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer)                 \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)               \
  X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers)         \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)               \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)         \
  X(PFNGLGENTEXTURESPROC, glGenTextures)                         \
  X(PFNGLDELETETEXTURESPROC, glDeleteTextures)                   \
  X(PFNGLBINDTEXTUREPROC, glBindTexture)                         \
  X(PFNGLTEXIMAGE2DPROC, glTexImage2D)                           \
  X(PFNGLTEXPARAMETERIPROC, glTexParameteri)                     \
  X(PFNGLACTIVETEXTUREPROC, glActiveTexture)                     \
  X(PFNGLGENERATEMIPMAPPROC, glGenerateMipmap)                   \
  X(PFNGLVERTEXATTRIB4FPROC, glVertexAttrib4f)                   \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, glFramebufferTexture2D)       \
  X(PFNGLDRAWARRAYSPROC, glDrawArrays)                           \
  X(PFNGLPOLYGONMODEPROC, glPolygonMode)                         \
  X(PFNGLPOLYGONOFFSETPROC, glPolygonOffset)                     \
  X(PFNGLUNIFORM2FPROC, glUniform2f)                             \
  X(PFNGLGENQUERIESPROC, glGenQueries)                           \
  X(PFNGLDELETEQUERIESPROC, glDeleteQueries)                     \
  X(PFNGLBEGINQUERYPROC, glBeginQuery)                           \
  X(PFNGLENDQUERYPROC, glEndQuery)                               \
  X(PFNGLGETQUERYOBJECTUI64VPROC, glGetQueryObjectui64v)

namespace illum {

// Each entry point is a pointer in namespace illum with the GL name, so code in illum calls
// glCreateShader(...) as usual, while nothing clashes with the C symbols that a libGL or
// libOSMesa in the same process exports.
#define ILLUM_GL_DECLARE(type, name) extern type name;
ILLUM_GL_FUNCTIONS(ILLUM_GL_DECLARE)
#undef ILLUM_GL_DECLARE

namespace gl {

// glGetString as text, "?" where the driver answers nothing.
std::string text(GLenum name);
// "<GL_RENDERER>, OpenGL <GL_VERSION>", what illum logs at start-up and beside test failures.
std::string rendererDescription();

}  // namespace gl
}  // namespace illum
