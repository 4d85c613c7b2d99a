// SPDX-License-Identifier: MIT
//
// Draws a Scene with one of the four programs into the bound framebuffer. The window and the
// headless path both use this class, so a golden frame tests what users see.
#pragma once

#include "core/error.h"
#include "gl/objects.h"
#include "render/shader_library.h"
#include "scene/scene.h"

#include <map>
#include <memory>
#include <vector>

namespace illum {

class Renderer {
 public:
  // Needs a current GL 3.3 core context whose functions are loaded.
  explicit Renderer(std::vector<ShaderFile> shaders = embeddedShaderFiles());
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // Uploads the scene's meshes, replacing any uploaded before.
  void upload(const Scene& scene);

  // Compiles every program variant the uploaded scene needs for `model`, so the first frame
  // does not pay for it (and a bad shader is reported before anything is drawn).
  Status prepare(const Scene& scene, ShadingModel model);

  // Clears and draws the scene as seen by camera into the bound framebuffer, whose viewport
  // is width x height. The scene's meshes must have been uploaded; materials and lights are
  // read on every call, so they may change between frames.
  Status draw(const Scene& scene, const Camera& camera, ShadingModel model, int width, int height);

  // Replaces the shader files; compiled programs are rebuilt on demand. The old programs stay
  // in use if the new ones fail to compile (the Error says where).
  Status reloadShaders(std::vector<ShaderFile> shaders, const Scene& scene, ShadingModel model);

 private:
  struct CompiledProgram;
  struct GpuMesh {
    gl::VertexArray vertexArray;
    gl::Buffer positions;
    gl::Buffer normals;
    gl::Buffer indices;
    GLsizei indexCount = 0;
  };

  Expected<const CompiledProgram*> program(const ProgramVariant& variant);

  std::vector<ShaderFile> shaders_;
  std::map<ProgramVariant, std::unique_ptr<CompiledProgram>> programs_;
  std::vector<GpuMesh> meshes_;
};

}  // namespace illum
