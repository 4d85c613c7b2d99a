// SPDX-License-Identifier: MIT
//
// Draws a Scene with one of the programs (kPrograms) into the bound framebuffer. The window and the
// headless path both use this class, so a golden frame tests what users see.
#pragma once

#include "core/error.h"
#include "gl/objects.h"
#include "render/shader_library.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace illum {

struct Camera;
struct Mesh;
struct Scene;

// A rectangle of the bound framebuffer, in pixels from its bottom-left corner.
struct Viewport {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

class Renderer {
 public:
  // Needs a current GL 3.3 core context whose functions are loaded.
  explicit Renderer(std::vector<ShaderFile> shaders = embeddedShaderFiles());
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // Uploads the scene's meshes and textures, replacing any uploaded before.
  void upload(const Scene& scene);

  // Compiles every program variant the uploaded scene needs for `model`, so the first frame
  // does not pay for it (and a bad shader is reported before anything is drawn).
  Status prepare(const Scene& scene, ShadingModel model);

  // Clears the viewport and draws the scene as seen by camera into it (the bound
  // framebuffer). Meshes are those uploaded last (the scene's own mesh list is not read, so
  // a copy without it will do); materials and lights are read on every call, so they may
  // change between frames.
  Status draw(const Scene& scene, const Camera& camera, ShadingModel model,
              const Viewport& viewport);

  // The cost floor: clears and draws every draw in its base colour, with no lighting at all.
  Status drawUnlit(const Scene& scene, const Camera& camera, const Viewport& viewport);

  // Draws every triangle's edges in one colour over what is in the viewport.
  Status drawWireframe(const Scene& scene, const Camera& camera, const Viewport& viewport,
                       glm::vec3 color);

  // Draws a small unlit sphere of the given colour at each world position (light markers).
  Status drawMarkers(const std::vector<glm::dvec3>& positions, const std::vector<glm::vec3>& colors,
                     double radius, const Camera& camera, const Viewport& viewport);

  // Benchmark only: draw with a loop bounded by a uniform over arrays of kMaxLights, instead
  // of programs compiled for the scene's light count.
  void useUniformLightLoop(bool enabled) { uniformLightLoop_ = enabled; }

  // Replaces the shader files and rebuilds every program the scene needs. If any fails to
  // compile, the old files and programs stay in use and the Error says where.
  Status reloadShaders(std::vector<ShaderFile> shaders, const Scene& scene);

 private:
  struct CompiledProgram;
  struct GpuMesh {
    gl::VertexArray vertexArray;
    gl::Buffer positions;
    gl::Buffer normals;
    gl::Buffer indices;
    gl::Buffer colors, texCoords;  // empty names where the mesh has none
    GLsizei indexCount = 0;
  };

  Expected<const CompiledProgram*> program(const ProgramVariant& variant);
  // The unlit program and its two uniforms.
  struct FlatProgram {
    gl::Program program;
    GLint clipFromLocal, color;
  };
  Expected<const FlatProgram*> flatProgram();
  static GpuMesh uploadMesh(const Mesh& mesh);
  static void drawFlat(const FlatProgram& flat, const GpuMesh& mesh,
                       const glm::dmat4& clipFromLocal, glm::vec3 color);

  std::vector<ShaderFile> shaders_;
  std::map<ProgramVariant, std::unique_ptr<CompiledProgram>> programs_;
  std::vector<GpuMesh> meshes_;
  std::vector<bool> meshColors_;  // which of them have COLOR_0
  // The scene's base colour textures, sRGB with mipmaps and their samplers, and a white texel
  // for draws that have COLOR_0 but no texture.
  std::vector<gl::Texture> textures_;
  gl::Texture white_;
  std::unique_ptr<FlatProgram> flat_;
  bool uniformLightLoop_ = false;
  std::optional<GpuMesh> marker_;
};

}  // namespace illum
