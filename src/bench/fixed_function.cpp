// SPDX-License-Identifier: MIT
#include "bench/fixed_function.h"

#include "gl/pass_state.h"

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include <algorithm>

namespace illum::bench {
namespace {

// OpenGL 1.x names, which glcorearb.h leaves out on purpose.
constexpr GLenum kLighting = 0x0B50, kLight0 = 0x4000, kAmbient = 0x1200, kDiffuse = 0x1201,
                 kSpecular = 0x1202, kPosition = 0x1203, kShininess = 0x1601,
                 kLightModelAmbient = 0x0B53, kLightModelLocalViewer = 0x0B51, kModelview = 0x1700,
                 kProjection = 0x1701, kVertexArray = 0x8074, kNormalArray = 0x8075,
                 kNormalize = 0x0BA1, kSmooth = 0x1D01;

}  // namespace

struct FixedFunctionPeer::Functions {
  void (*matrixMode)(GLenum);
  void (*loadMatrixf)(const GLfloat*);
  void (*lightfv)(GLenum, GLenum, const GLfloat*);
  void (*lightModelfv)(GLenum, const GLfloat*);
  void (*lightModeli)(GLenum, GLint);
  void (*materialfv)(GLenum, GLenum, const GLfloat*);
  void (*materialf)(GLenum, GLenum, GLfloat);
  void (*enableClientState)(GLenum);
  void (*disableClientState)(GLenum);
  void (*vertexPointer)(GLint, GLenum, GLsizei, const void*);
  void (*normalPointer)(GLenum, GLsizei, const void*);
  void (*shadeModel)(GLenum);
};

Expected<FixedFunctionPeer> FixedFunctionPeer::load(const HeadlessContext& context) {
  auto functions = std::make_shared<Functions>();
  bool complete = true;
  const auto get = [&](auto& pointer, const char* name) {
    pointer =
        reinterpret_cast<std::remove_reference_t<decltype(pointer)>>(context.procAddress(name));
    complete = complete && pointer != nullptr;
  };
  get(functions->matrixMode, "glMatrixMode");
  get(functions->loadMatrixf, "glLoadMatrixf");
  get(functions->lightfv, "glLightfv");
  get(functions->lightModelfv, "glLightModelfv");
  get(functions->lightModeli, "glLightModeli");
  get(functions->materialfv, "glMaterialfv");
  get(functions->materialf, "glMaterialf");
  get(functions->enableClientState, "glEnableClientState");
  get(functions->disableClientState, "glDisableClientState");
  get(functions->vertexPointer, "glVertexPointer");
  get(functions->normalPointer, "glNormalPointer");
  get(functions->shadeModel, "glShadeModel");
  GLint mask = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  if (!complete || (mask & GL_CONTEXT_CORE_PROFILE_BIT))
    return Error{ErrorKind::NoBackend, "fixed-function", "needs a compatibility-profile context"};
  return FixedFunctionPeer(std::move(functions));
}

void FixedFunctionPeer::draw(const Scene& scene, const Camera& camera,
                             const Viewport& viewport) const {
  const Functions& f = *functions_;
  const Draw& draw = scene.draws.at(0);
  const Mesh& mesh = scene.meshes.at(draw.mesh);
  const lighting::MaterialConstants& c = scene.materials.at(draw.material).constants;
  const glm::dmat4 view = viewFromWorld(camera);

  gl::PassState state =
      gl::PassState::over(viewport.x, viewport.y, viewport.width, viewport.height);
  state.depthTest = true;
  state.cullBackFaces = true;
  state.srgbEncode = true;
  state.apply();
  glClearColor(float(scene.background.r), float(scene.background.g), float(scene.background.b),
               1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(0);

  // The model's terms in the legacy vocabulary: scene ambient I_a times material ambient
  // k_a C; per light, diffuse I_in times k_d C and specular I_in times k_s (uncoloured);
  // no light ambient, no emission, no attenuation; H from a local viewer.
  f.matrixMode(kProjection);
  const glm::mat4 projection(clipFromView(camera, double(viewport.width) / viewport.height));
  f.loadMatrixf(glm::value_ptr(projection));
  f.matrixMode(kModelview);
  const glm::mat4 identity(1.0f);
  f.loadMatrixf(glm::value_ptr(identity));  // light positions are given in view space
  const glm::vec4 ambient(glm::vec3(scene.ambient), 1.0f), none(0.0f);
  f.lightModelfv(kLightModelAmbient, glm::value_ptr(ambient));
  f.lightModeli(kLightModelLocalViewer, 1);
  for (std::size_t j = 0; j < std::min<std::size_t>(scene.lights.size(), 8); ++j) {
    const GLenum light = kLight0 + GLenum(j);
    const glm::vec4 position(glm::vec3(view * glm::dvec4(scene.lights[j].positionWorld, 1.0)),
                             1.0f);
    const glm::vec4 radiance(glm::vec3(scene.lights[j].radiance()), 1.0f);
    glEnable(light);
    f.lightfv(light, kPosition, glm::value_ptr(position));
    f.lightfv(light, kAmbient, glm::value_ptr(none));
    f.lightfv(light, kDiffuse, glm::value_ptr(radiance));
    f.lightfv(light, kSpecular, glm::value_ptr(radiance));
  }
  const glm::vec4 materialAmbient(glm::vec3(c.kAmbient * c.baseColor), 1.0f);
  const glm::vec4 materialDiffuse(glm::vec3(c.kDiffuse * c.baseColor), 1.0f);
  const glm::vec4 materialSpecular(glm::vec3(float(c.kSpecular)), 1.0f);
  f.materialfv(GL_FRONT_AND_BACK, kAmbient, glm::value_ptr(materialAmbient));
  f.materialfv(GL_FRONT_AND_BACK, kDiffuse, glm::value_ptr(materialDiffuse));
  f.materialfv(GL_FRONT_AND_BACK, kSpecular, glm::value_ptr(materialSpecular));
  f.materialf(GL_FRONT_AND_BACK, kShininess, float(std::min(c.shininess, 128.0)));
  glEnable(kLighting);
  glEnable(kNormalize);
  f.shadeModel(kSmooth);

  const glm::mat4 modelview(view * draw.worldFromLocal);
  f.loadMatrixf(glm::value_ptr(modelview));
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glBindVertexArray(0);
  f.enableClientState(kVertexArray);
  f.enableClientState(kNormalArray);
  f.vertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
  f.normalPointer(GL_FLOAT, 0, mesh.normals.data());
  glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, mesh.indices.data());
  f.disableClientState(kVertexArray);
  f.disableClientState(kNormalArray);
  glDisable(kLighting);
  glDisable(kNormalize);
  for (std::size_t j = 0; j < std::min<std::size_t>(scene.lights.size(), 8); ++j)
    glDisable(kLight0 + GLenum(j));
}

}  // namespace illum::bench
