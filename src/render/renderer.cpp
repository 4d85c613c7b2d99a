// SPDX-License-Identifier: MIT
#include "render/renderer.h"

#include "scene/scene.h"

#include "gl/pass_state.h"
#include "scene/shapes.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <set>
#include <string>
#include <type_traits>

namespace illum {

// A linked program and its uniform locations, looked up once after linking.
struct Renderer::CompiledProgram {
  gl::Program program;
  GLint clipFromLocal, viewFromLocal, normalViewFromLocal, ambientIntensity;
  GLint baseColor, kAmbient, kDiffuse, kSpecular, shininess, normalized, lightCount, baseColorMap;
  std::vector<GLint> lightPosition, lightIntensity;
  struct ShapeUniforms {
    GLint type, inverseSquare, direction, range, coneScale, coneOffset;
  };
  std::vector<ShapeUniforms> lightShape;  // -1 each where the program has no shapes

  explicit CompiledProgram(gl::Program linked, int lightSlots) : program(std::move(linked)) {
    clipFromLocal = program.uniform("illumClipFromLocal");
    viewFromLocal = program.uniform("illumViewFromLocal");
    normalViewFromLocal = program.uniform("illumNormalViewFromLocal");
    ambientIntensity = program.uniform("illumAmbientIntensity");
    baseColor = program.uniform("illumMaterial.baseColor");
    kAmbient = program.uniform("illumMaterial.kAmbient");
    kDiffuse = program.uniform("illumMaterial.kDiffuse");
    kSpecular = program.uniform("illumMaterial.kSpecular");
    shininess = program.uniform("illumMaterial.shininess");
    normalized = program.uniform("illumMaterial.normalized");
    lightCount = program.uniform("illumLightCount");      // only in a uniform-loop variant
    baseColorMap = program.uniform("illumBaseColorMap");  // only with ILLUM_BASE_COLOR_INPUTS
    for (int j = 0; j < lightSlots; ++j) {
      const std::string light = "illumLights[" + std::to_string(j) + "].";
      lightPosition.push_back(program.uniform((light + "position").c_str()));
      lightIntensity.push_back(program.uniform((light + "intensity").c_str()));
      const std::string shape = "illumLightShapes[" + std::to_string(j) + "].";
      const auto member = [&](const char* name) { return program.uniform((shape + name).c_str()); };
      lightShape.push_back({member("type"), member("inverseSquare"), member("direction"),
                            member("range"), member("coneScale"), member("coneOffset")});
    }
  }
};

Renderer::Renderer(std::vector<ShaderFile> shaders) : shaders_(std::move(shaders)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

Renderer::GpuMesh Renderer::uploadMesh(const Mesh& mesh) {
  GpuMesh gpu;
  gpu.vertexArray = gl::VertexArray::create();
  gpu.indices = gl::Buffer::create();
  gpu.indexCount = GLsizei(mesh.indices.size());
  glBindVertexArray(gpu.vertexArray.id());
  // A float vector per vertex at `location`. An empty one leaves the array disabled: the
  // attribute then reads its current value (COLOR_0: white, set in draw()).
  const auto attribute = [](GLuint location, gl::Buffer& buffer, const auto& data) {
    using Vector = typename std::decay_t<decltype(data)>::value_type;
    if (data.empty()) return;
    buffer = gl::Buffer::create();
    glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(Vector)), data.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, Vector::length(), GL_FLOAT, GL_FALSE, sizeof(Vector), nullptr);
  };
  attribute(0, gpu.positions, mesh.positions);
  attribute(1, gpu.normals, mesh.normals);
  attribute(2, gpu.colors, mesh.colors);
  attribute(3, gpu.texCoords, mesh.texCoords);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices.id());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  return gpu;
}

namespace {

bool usesMipmaps(int minFilter) {
  return minFilter >= GL_NEAREST_MIPMAP_NEAREST && minFilter <= GL_LINEAR_MIPMAP_LINEAR;
}

}  // namespace

void Renderer::upload(const Scene& scene) {
  meshes_.clear();
  meshColors_.clear();
  for (const Mesh& mesh : scene.meshes) {
    meshes_.push_back(uploadMesh(mesh));
    meshColors_.push_back(!mesh.colors.empty());
  }
  textures_.clear();
  glActiveTexture(GL_TEXTURE0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (const Texture& texture : scene.textures) {
    gl::Texture& gpu = textures_.emplace_back(gl::Texture::create());
    glBindTexture(GL_TEXTURE_2D, gpu.id());
    // sRGB texels, decoded by the GL before it filters, as glTF's base colour asks.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, texture.width, texture.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, texture.rgba.data());
    if (usesMipmaps(texture.minFilter)) glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, texture.minFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, texture.magFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, texture.wrapS);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, texture.wrapT);
  }
  if (!white_.id()) {
    white_ = gl::Texture::create();
    glBindTexture(GL_TEXTURE_2D, white_.id());
    const std::uint8_t texel[4] = {255, 255, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

Expected<const Renderer::CompiledProgram*> Renderer::program(const ProgramVariant& variant) {
  if (auto found = programs_.find(variant); found != programs_.end()) return found->second.get();
  auto source = assembleProgram(shaders_, variant, GlslTarget::Glsl330, true);
  if (!source) return source.error();
  auto linked =
      gl::Program::link(std::string(nameOf(variant.model)), source->vertex, source->fragment);
  if (!linked) {
    // The driver's first error, its location rewritten to "lighting.glsl:52(10)", then the
    // program and stage it broke and how many errors follow: one line, first error first.
    Error error = linked.error();
    const std::string stage(programInfo(variant.model).entryStem);
    const bool vertexStage = error.subject.size() > 5 &&
                             error.subject.compare(error.subject.size() - 5, 5, ".vert") == 0;
    const std::string log =
        describeCompileLog(error.message, stage + (vertexStage ? ".vert" : ".frag"));
    const std::size_t end = log.find('\n');
    const long more = std::count(log.begin(), log.end(), '\n');
    error.message = log.substr(0, end) + " (the " + std::string(nameOf(variant.model)) +
                    " program's " + (vertexStage ? "vertex" : "fragment") + " stage" +
                    (more ? "; " + std::to_string(more) + " more error" + (more > 1 ? "s" : "")
                          : std::string()) +
                    ")";
    error.subject.clear();
    return error;
  }
  auto compiled = std::make_unique<CompiledProgram>(
      std::move(linked.value()), variant.uniformLightLoop ? int(kMaxLights) : variant.lightCount);
  const CompiledProgram* result = compiled.get();
  programs_.emplace(variant, std::move(compiled));
  return result;
}

namespace {

// meshColors: which uploaded meshes have COLOR_0 (draw() and prepare() may get scenes without
// their mesh lists: the meshes are those uploaded).
ProgramVariant variantOf(const Scene& scene, const Draw& draw, ShadingModel model, int lightCount,
                         bool uniformLightLoop, const std::vector<bool>& meshColors) {
  const Material& material = scene.materials[draw.material];
  const bool baseColorInputs = material.baseColorTexture.has_value() ||
                               (draw.mesh < meshColors.size() && meshColors[draw.mesh]);
  return {model,
          lightCount,
          material.doubleSided,
          material.constants.form,
          hasShapedLights(scene),
          baseColorInputs,
          uniformLightLoop};
}

std::set<ProgramVariant> variantsFor(const Scene& scene, ShadingModel model,
                                     const std::vector<bool>& meshColors) {
  std::set<ProgramVariant> variants;
  for (const Draw& draw : scene.draws)
    variants.insert(variantOf(scene, draw, model, int(scene.lights.size()), false, meshColors));
  return variants;
}

}  // namespace

Status Renderer::prepare(const Scene& scene, ShadingModel model) {
  for (const ProgramVariant& variant : variantsFor(scene, model, meshColors_))
    if (auto compiled = program(variant); !compiled) return compiled.error();
  return success();
}

Status Renderer::reloadShaders(std::vector<ShaderFile> shaders, const Scene& scene) {
  std::swap(shaders_, shaders);
  auto previousPrograms = std::exchange(programs_, {});
  auto previousFlat = std::exchange(flat_, nullptr);
  Status status = success();
  for (ShadingModel model : kAllShadingModels)
    if (status) status = prepare(scene, model);
  if (status)
    if (auto flat = flatProgram(); !flat) status = flat.error();
  if (!status) {  // keep drawing with what worked before
    std::swap(shaders_, shaders);
    programs_ = std::move(previousPrograms);
    flat_ = std::move(previousFlat);
  }
  return status;
}

namespace {

// The state of a pass into one of illum's targets over viewport.
gl::PassState passOver(const Viewport& viewport) {
  gl::PassState state =
      gl::PassState::over(viewport.x, viewport.y, viewport.width, viewport.height);
  state.depthTest = true;
  state.srgbEncode = true;
  return state;
}

// Applies the scene pass's state and clears the viewport to the background. The scissor
// keeps the clear inside the viewport, so split views can share one target.
void beginScenePass(const Scene& scene, const Viewport& viewport, bool cullBackFaces) {
  gl::PassState state = passOver(viewport);
  state.cullBackFaces = cullBackFaces;
  state.apply();
  glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(float(scene.background.r), float(scene.background.g), float(scene.background.b),
               1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

glm::dmat4 clipFromWorld(const Camera& camera, const Viewport& viewport) {
  return clipFromView(camera, double(viewport.width) / double(viewport.height)) *
         viewFromWorld(camera);
}

}  // namespace

namespace {

// The inverse transpose, scaled so its largest entry is 1: the shaders normalize N anyway, and
// a node scaled by 1e30 would otherwise give normals whose squared length underflows in float.
glm::dmat3 normalViewFromLocal(const glm::dmat4& viewFromLocal) {
  const glm::dmat3 inverseTranspose = glm::transpose(glm::inverse(glm::dmat3(viewFromLocal)));
  double largest = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(inverseTranspose[c][r]));
  return largest > 0.0 && std::isfinite(largest) ? inverseTranspose / largest : inverseTranspose;
}

}  // namespace

Status Renderer::draw(const Scene& scene, const Camera& camera, ShadingModel model,
                      const Viewport& viewport) {
  assert(scene.lights.size() <= kMaxLights);
  const glm::dmat4 view = viewFromWorld(camera);
  const glm::dmat4 projection =
      clipFromView(camera, double(viewport.width) / double(viewport.height));

  beginScenePass(scene, viewport, true);

  const LightsInView inView = lightsInView(scene, view);
  const std::vector<lighting::PointLight>& lights = inView.lights;

  // What a mesh without COLOR_0 reads from its disabled array: white, not the GL's default
  // (0, 0, 0, 1).
  glVertexAttrib4f(2, 1.0f, 1.0f, 1.0f, 1.0f);
  for (const Draw& draw : scene.draws) {
    const Material& material = scene.materials[draw.material];
    auto compiled = program(variantOf(
        scene, draw, model, uniformLightLoop_ ? int(kMaxLights) : int(scene.lights.size()),
        uniformLightLoop_, meshColors_));
    if (!compiled) return compiled.error();
    const CompiledProgram& p = **compiled;
    glUseProgram(p.program.id());

    // Matrices are composed in double and rounded once, so a far-away scene keeps precision.
    const glm::dmat4 viewFromLocal = view * draw.worldFromLocal;
    const glm::mat4 clipFromLocal(projection * viewFromLocal);
    const glm::mat4 viewFromLocalF(viewFromLocal);
    const glm::mat3 normalMatrix(normalViewFromLocal(viewFromLocal));
    glUniformMatrix4fv(p.clipFromLocal, 1, GL_FALSE, glm::value_ptr(clipFromLocal));
    glUniformMatrix4fv(p.viewFromLocal, 1, GL_FALSE, glm::value_ptr(viewFromLocalF));
    glUniformMatrix3fv(p.normalViewFromLocal, 1, GL_FALSE, glm::value_ptr(normalMatrix));

    const lighting::MaterialConstants& c = material.constants;
    const glm::vec3 baseColor(c.baseColor), ambient(scene.ambient);
    glUniform3fv(p.baseColor, 1, glm::value_ptr(baseColor));
    glUniform3fv(p.ambientIntensity, 1, glm::value_ptr(ambient));
    glUniform1f(p.kAmbient, float(c.kAmbient));
    glUniform1f(p.kDiffuse, float(c.kDiffuse));
    glUniform1f(p.kSpecular, float(c.kSpecular));
    glUniform1f(p.shininess, float(c.shininess));
    glUniform1i(p.normalized, c.normalized ? 1 : 0);
    if (p.lightCount >= 0) glUniform1i(p.lightCount, GLint(lights.size()));
    for (std::size_t j = 0; j < lights.size(); ++j) {
      const glm::vec3 position(lights[j].position), intensity(lights[j].intensity);
      glUniform3fv(p.lightPosition[j], 1, glm::value_ptr(position));
      glUniform3fv(p.lightIntensity[j], 1, glm::value_ptr(intensity));
      const CompiledProgram::ShapeUniforms& u = p.lightShape[j];
      if (u.type < 0) continue;  // a lecture program: no shapes to set
      const lighting::LightShape& shape = inView.shapes[j];
      const glm::vec3 direction(shape.direction);
      glUniform1i(u.type, GLint(shape.type));
      glUniform1i(u.inverseSquare, shape.inverseSquare ? 1 : 0);
      glUniform3fv(u.direction, 1, glm::value_ptr(direction));
      glUniform1f(u.range, float(shape.range));
      glUniform1f(u.coneScale, float(shape.coneScale));
      glUniform1f(u.coneOffset, float(shape.coneOffset));
    }

    if (p.baseColorMap >= 0) {
      glUniform1i(p.baseColorMap, 0);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D,
                    material.baseColorTexture && *material.baseColorTexture < textures_.size()
                        ? textures_[*material.baseColorTexture].id()
                        : white_.id());
    }
    if (material.doubleSided)
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);
    assert(draw.mesh < meshes_.size());
    const GpuMesh& mesh = meshes_[draw.mesh];
    glBindVertexArray(mesh.vertexArray.id());
    glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  return success();
}

Expected<const Renderer::FlatProgram*> Renderer::flatProgram() {
  if (!flat_) {
    auto source = assembleUtilityProgram(shaders_, "flat");
    if (!source) return source.error();
    auto linked = gl::Program::link("flat", source->vertex, source->fragment);
    if (!linked) return linked.error();
    const GLint clip = linked->uniform("illumClipFromLocal"), color = linked->uniform("illumColor");
    flat_ = std::make_unique<FlatProgram>(FlatProgram{std::move(linked.value()), clip, color});
  }
  return flat_.get();
}

void Renderer::drawFlat(const FlatProgram& flat, const GpuMesh& mesh,
                        const glm::dmat4& clipFromLocal, glm::vec3 color) {
  const glm::mat4 matrix(clipFromLocal);
  glUniformMatrix4fv(flat.clipFromLocal, 1, GL_FALSE, glm::value_ptr(matrix));
  glUniform3fv(flat.color, 1, glm::value_ptr(color));
  glBindVertexArray(mesh.vertexArray.id());
  glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
}

Status Renderer::drawUnlit(const Scene& scene, const Camera& camera, const Viewport& viewport) {
  auto flat = flatProgram();
  if (!flat) return flat.error();
  beginScenePass(scene, viewport, true);
  glUseProgram((*flat)->program.id());
  const glm::dmat4 clip = clipFromWorld(camera, viewport);
  for (const Draw& draw : scene.draws) {
    const Material& material = scene.materials[draw.material];
    // The same faces as draw(): a double-sided surface seen from behind covers its pixels.
    if (material.doubleSided)
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);
    drawFlat(**flat, meshes_[draw.mesh], clip * draw.worldFromLocal,
             glm::vec3(material.constants.baseColor));
  }
  glBindVertexArray(0);
  glUseProgram(0);
  return success();
}

Status Renderer::drawWireframe(const Scene& scene, const Camera& camera, const Viewport& viewport,
                               glm::vec3 color) {
  auto flat = flatProgram();
  if (!flat) return flat.error();
  gl::PassState state = passOver(viewport);
  state.depthFunc = GL_LEQUAL;
  state.wireframe = true;
  state.apply();
  glUseProgram((*flat)->program.id());
  const glm::dmat4 clip = clipFromWorld(camera, viewport);
  for (const Draw& draw : scene.draws)
    drawFlat(**flat, meshes_[draw.mesh], clip * draw.worldFromLocal, color);
  glBindVertexArray(0);
  glUseProgram(0);
  return success();
}

Status Renderer::drawMarkers(const std::vector<glm::dvec3>& positions,
                             const std::vector<glm::vec3>& colors, double radius,
                             const Camera& camera, const Viewport& viewport) {
  auto flat = flatProgram();
  if (!flat) return flat.error();
  if (!marker_) marker_ = uploadMesh(uvSphere(1.0, 12, 6));
  gl::PassState state = passOver(viewport);
  state.cullBackFaces = true;
  state.apply();
  glUseProgram((*flat)->program.id());
  const glm::dmat4 clip = clipFromWorld(camera, viewport);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const glm::dmat4 model =
        glm::scale(glm::translate(glm::dmat4(1.0), positions[i]), glm::dvec3(radius));
    drawFlat(**flat, *marker_, clip * model, colors[i]);
  }
  glBindVertexArray(0);
  glUseProgram(0);
  return success();
}

}  // namespace illum
