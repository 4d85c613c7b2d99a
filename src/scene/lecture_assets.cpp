// SPDX-License-Identifier: MIT
#include "scene/lecture_assets.h"

#include "scene/shapes.h"

#include <glm/gtc/matrix_transform.hpp>

namespace illum {
namespace {

Camera lookingAt(glm::dvec3 eye, glm::dvec3 center, double yfovDegrees = 40.0) {
  Camera camera;
  camera.yfov = glm::radians(yfovDegrees);
  camera.znear = 0.1;
  camera.zfar = 100.0;
  camera.worldFromCamera = glm::inverse(glm::lookAt(eye, center, glm::dvec3(0, 1, 0)));
  return camera;
}

Material material(std::string name, glm::dvec3 color, double kDiffuse, double kSpecular,
                  double shininess) {
  Material m;
  m.name = std::move(name);
  m.constants.baseColor = color;
  m.constants.kAmbient = 0.1;
  m.constants.kDiffuse = kDiffuse;
  m.constants.kSpecular = kSpecular;
  m.constants.shininess = shininess;
  return m;
}

void add(Scene& scene, Mesh mesh, std::size_t materialIndex, glm::dvec3 at) {
  scene.meshes.push_back(std::move(mesh));
  scene.draws.push_back(
      {scene.meshes.size() - 1, materialIndex, glm::translate(glm::dmat4(1.0), at)});
}

Scene oneSphere(int segments) {
  Scene scene;
  scene.materials.push_back(material("glossy red", {0.8, 0.2, 0.15}, 0.6, 0.4, 64.0));
  add(scene, uvSphere(1.0, segments, segments / 2), 0, glm::dvec3(0.0));
  scene.lights.push_back({"key", {2.0, 3.0, 4.0}, {1, 1, 1}, 1.0});
  scene.camera = lookingAt({0.0, 0.8, 4.2}, glm::dvec3(0.0), 36.0);
  return scene;
}

Scene grazingFloor() {
  Scene scene;
  scene.materials.push_back(material("floor", {0.7, 0.7, 0.65}, 0.6, 0.4, 24.0));
  add(scene, grid(10.0, 8), 0, glm::dvec3(0.0));
  // Low over the far edge: N.L is small everywhere, the highlight a long streak.
  scene.lights.push_back({"low sun", {0.0, 0.35, -6.0}, {1.0, 0.9, 0.75}, 2.0});
  scene.camera = lookingAt({0.0, 2.2, 6.0}, {0.0, 0.0, -1.0}, 45.0);
  return scene;
}

Scene colouredLights() {
  Scene scene;
  scene.materials.push_back(material("white", {0.9, 0.9, 0.9}, 0.6, 0.3, 48.0));
  scene.materials.push_back(material("floor", {0.6, 0.6, 0.6}, 0.7, 0.1, 8.0));
  add(scene, uvSphere(1.0, 48, 24), 0, {0.0, 1.0, 0.0});
  add(scene, grid(8.0, 16), 1, glm::dvec3(0.0));
  scene.lights.push_back({"red", {-2.5, 2.5, 1.5}, {1.0, 0.15, 0.1}, 1.0});
  scene.lights.push_back({"green", {2.5, 2.5, 1.5}, {0.1, 1.0, 0.2}, 1.0});
  scene.lights.push_back({"blue", {0.0, 3.0, -2.5}, {0.15, 0.3, 1.0}, 1.0});
  scene.ambient = glm::dvec3(0.5);
  scene.camera = lookingAt({0.0, 2.6, 5.5}, {0.0, 0.8, 0.0});
  return scene;
}

Scene sharpVersusRough() {
  Scene scene;
  scene.materials.push_back(material("sharp", {0.2, 0.35, 0.8}, 0.5, 0.5, 256.0));
  scene.materials.push_back(material("rough", {0.2, 0.35, 0.8}, 0.7, 0.3, 4.0));
  add(scene, uvSphere(1.0, 64, 32), 0, {-1.2, 0.0, 0.0});
  scene.draws.push_back({0, 1, glm::translate(glm::dmat4(1.0), glm::dvec3(1.2, 0.0, 0.0))});
  scene.lights.push_back({"key", {0.0, 3.0, 4.0}, {1, 1, 1}, 1.0});
  scene.camera = lookingAt({0.0, 0.5, 5.5}, glm::dvec3(0.0));
  return scene;
}

Scene concaveTorus() {
  Scene scene;
  scene.materials.push_back(material("brass", {0.8, 0.6, 0.25}, 0.5, 0.4, 40.0));
  Mesh ring = torus(1.0, 0.4, 48, 24);
  scene.meshes.push_back(std::move(ring));
  // Tilted towards the camera so the concave inner wall faces it.
  scene.draws.push_back(
      {0, 0, glm::rotate(glm::dmat4(1.0), glm::radians(50.0), glm::dvec3(1, 0, 0))});
  scene.lights.push_back({"key", {1.5, 2.5, 3.0}, {1, 1, 1}, 1.0});
  scene.lights.push_back({"fill", {-3.0, 0.5, 1.0}, {0.6, 0.7, 1.0}, 0.4});
  scene.camera = lookingAt({0.0, 0.4, 4.2}, glm::dvec3(0.0));
  return scene;
}

}  // namespace

std::vector<LectureAsset> lectureAssets() {
  return {
      {"coarse-sphere.gltf",
       "A 12-segment sphere with a sharp highlight (n = 64): Gouraud loses the highlight "
       "between the vertices, Phong and Blinn keep it.",
       oneSphere(12)},
      {"fine-sphere.gltf",
       "The same sphere with 96 segments: now Gouraud's highlight is close to Phong's.",
       oneSphere(96)},
      {"grazing-floor.gltf",
       "A coarse floor lit by a light just above its far edge: N.L is small everywhere, and "
       "Gouraud smears the streak of highlight over whole quads.",
       grazingFloor()},
      {"coloured-lights.gltf",
       "A white sphere on a floor under a red, a green and a blue light: the model sums "
       "lights, and the highlights take the light's colour, not the surface's.",
       colouredLights()},
      {"sharp-vs-rough.gltf",
       "The same blue under one light, n = 256 against n = 4: shininess sets the highlight's "
       "size, and with normalization on, its brightness too.",
       sharpVersusRough()},
      {"torus.gltf",
       "A tilted torus: on the concave inner wall the highlight bends the other way, and "
       "its silhouette shows where per-vertex lighting breaks up.",
       concaveTorus()},
  };
}

std::string lectureAssetsReadme() {
  std::string text =
      "# Lecture scenes\n\n"
      "Each file is a self-contained glTF 2.0 scene with illum's constants in `extras.illum`,\n"
      "written by `illum make-assets` from `src/scene/lecture_assets.cpp`; do not edit them by\n"
      "hand, change the code and regenerate (`build/release/app/illum make-assets`). The test\n"
      "suite checks that regenerating reproduces these files byte for byte.\n\n"
      "| file | what it shows |\n|---|---|\n";
  for (const LectureAsset& asset : lectureAssets())
    text += "| `" + asset.fileName + "` | " + asset.lesson + " |\n";
  return text;
}

}  // namespace illum
