// SPDX-License-Identifier: MIT
//
// A minimal desktop OpenGL 3.3 host for illum's exported GLSL: no window (EGL surfaceless,
// Mesa), no illum code linked. It loads DIR/<program>.vert and .frag as exported by
//   illum export-shaders --target glsl330 --lights N --out DIR
// draws examples/common/scene.h's sphere with the first N lights and writes one PNG.
//   gl33_host DIR PROGRAM N OUT.png
// Read top to bottom: init (context, program, mesh), frame (uniforms, draw), cleanup.
#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stb/stb_image_write.h>

#include <stdio.h>

#include "../common/scene.h"

static char* readFile(const char* path) {
  FILE* file = fopen(path, "rb");
  if (!file) return NULL;
  fseek(file, 0, SEEK_END);
  const long size = ftell(file);
  fseek(file, 0, SEEK_SET);
  char* text = (char*)malloc((size_t)size + 1);
  text[fread(text, 1, (size_t)size, file)] = '\0';
  fclose(file);
  return text;
}

static GLuint compile(GLenum stage, const char* path) {
  char* source = readFile(path);
  if (!source) {
    fprintf(stderr, "gl33_host: cannot read %s\n", path);
    exit(1);
  }
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, (const char* const*)&source, NULL);
  glCompileShader(shader);
  free(source);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof log, NULL, log);
    fprintf(stderr, "gl33_host: %s:\n%s\n", path, log);
    exit(1);
  }
  return shader;
}

// A uniform's location by its name in the exported files; -1 (ignored by glUniform*) where a
// stage does not use it, as the fragment stage of Gouraud does not use the lights.
static GLint uniform(GLuint program, const char* name) {
  return glGetUniformLocation(program, name);
}

int main(int argc, char** argv) {
  if (argc != 5) {
    fprintf(stderr, "usage: gl33_host SHADER_DIR PROGRAM LIGHTS OUT.png\n");
    return 2;
  }
  const int lights = atoi(argv[3]);

  // --- init: an EGL context with no surface; frames go into a framebuffer object.
  EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, NULL, NULL);
  if (!eglInitialize(display, NULL, NULL)) {
    fprintf(stderr, "gl33_host: no EGL display\n");
    return 1;
  }
  const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config;
  EGLint configs = 0;
  eglChooseConfig(display, configAttributes, &config, 1, &configs);
  eglBindAPI(EGL_OPENGL_API);
  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
  EGLContext context = eglCreateContext(display, configs ? config : EGL_NO_CONFIG_KHR,
                                        EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT ||
      !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    fprintf(stderr, "gl33_host: no OpenGL 3.3 core context\n");
    return 1;
  }

  GLuint color, depth, framebuffer;
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, SCENE_WIDTH, SCENE_HEIGHT);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, SCENE_WIDTH, SCENE_HEIGHT);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);

  // The program: the exported files as they are.
  char path[4096];
  snprintf(path, sizeof path, "%s/%s.vert", argv[1], argv[2]);
  const GLuint vertex = compile(GL_VERTEX_SHADER, path);
  snprintf(path, sizeof path, "%s/%s.frag", argv[1], argv[2]);
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, path);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);

  // The mesh: illumPosition at location 0, illumNormal at location 1.
  SphereMesh mesh = sceneSphere();
  GLuint vertexArray, buffers[3];
  glGenVertexArrays(1, &vertexArray);
  glBindVertexArray(vertexArray);
  glGenBuffers(3, buffers);
  const float* attributes[2] = {mesh.positions, mesh.normals};
  for (GLuint location = 0; location < 2; ++location) {
    glBindBuffer(GL_ARRAY_BUFFER, buffers[location]);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * 3 * (size_t)mesh.vertexCount),
                 attributes[location], GL_STATIC_DRAW);
    glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, NULL);
    glEnableVertexAttribArray(location);
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(sizeof(uint16_t) * (size_t)mesh.indexCount),
               mesh.indices, GL_STATIC_DRAW);

  // --- frame: the matrices, the material and the lights (in view space), then one draw.
  float model[16], view[16], projection[16], viewFromLocal[16], clipFromLocal[16], normals[9];
  sceneModel(model);
  sceneView(view);
  sceneProjection(projection, (float)SCENE_WIDTH / SCENE_HEIGHT, 0);
  multiply(view, model, viewFromLocal);
  multiply(projection, viewFromLocal, clipFromLocal);
  normalMatrix(viewFromLocal, normals);

  glUseProgram(program);
  glUniformMatrix4fv(uniform(program, "illumClipFromLocal"), 1, GL_FALSE, clipFromLocal);
  glUniformMatrix4fv(uniform(program, "illumViewFromLocal"), 1, GL_FALSE, viewFromLocal);
  glUniformMatrix3fv(uniform(program, "illumNormalViewFromLocal"), 1, GL_FALSE, normals);
  glUniform3fv(uniform(program, "illumAmbientIntensity"), 1, kAmbientIntensity);
  glUniform3fv(uniform(program, "illumMaterial.baseColor"), 1, kBaseColor);
  glUniform1f(uniform(program, "illumMaterial.kAmbient"), kAmbient);
  glUniform1f(uniform(program, "illumMaterial.kDiffuse"), kDiffuse);
  glUniform1f(uniform(program, "illumMaterial.kSpecular"), kSpecular);
  glUniform1f(uniform(program, "illumMaterial.shininess"), kShininess);
  glUniform1i(uniform(program, "illumMaterial.normalized"), 1);
  for (int j = 0; j < lights; ++j) {
    float position[3];
    toView(view, kLightPosition[j], position);
    snprintf(path, sizeof path, "illumLights[%d].position", j);
    glUniform3fv(uniform(program, path), 1, position);
    snprintf(path, sizeof path, "illumLights[%d].intensity", j);
    glUniform3fv(uniform(program, path), 1, kLightIntensity[j]);
  }

  glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);  // the material is single-sided
  glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_SHORT, NULL);

  // GL's rows start at the bottom; a PNG's at the top.
  unsigned char* pixels = (unsigned char*)malloc(4 * SCENE_WIDTH * SCENE_HEIGHT);
  glReadPixels(0, 0, SCENE_WIDTH, SCENE_HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  stbi_flip_vertically_on_write(1);
  const int written =
      stbi_write_png(argv[4], SCENE_WIDTH, SCENE_HEIGHT, 4, pixels, 4 * SCENE_WIDTH);
  const GLenum error = glGetError();

  // --- cleanup.
  free(pixels);
  freeSphere(&mesh);
  glDeleteBuffers(3, buffers);
  glDeleteVertexArrays(1, &vertexArray);
  glDeleteProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteRenderbuffers(1, &color);
  glDeleteRenderbuffers(1, &depth);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, context);
  eglTerminate(display);
  if (error != GL_NO_ERROR) fprintf(stderr, "gl33_host: GL error 0x%x\n", error);
  if (!written) fprintf(stderr, "gl33_host: cannot write %s\n", argv[4]);
  return written && error == GL_NO_ERROR ? 0 : 1;
}
