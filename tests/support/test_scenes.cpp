// SPDX-License-Identifier: MIT
#include "test_scenes.h"

#include "scene/default_scene.h"
#include "scene/shapes.h"

#include <glm/gtc/matrix_transform.hpp>

namespace illum::test {

Camera lookingAt(glm::dvec3 eye, glm::dvec3 center, glm::dvec3 up, double yfov) {
  Camera camera;
  camera.yfov = yfov;
  camera.znear = 0.1;
  camera.zfar = 50.0;
  camera.worldFromCamera = glm::inverse(glm::lookAt(eye, center, up));
  return camera;
}

namespace {

Material shiny(double shininess, glm::dvec3 color = {0.9, 0.6, 0.3}) {
  Material material;
  material.constants.baseColor = color;
  material.constants.kAmbient = 0.15;
  material.constants.kDiffuse = 0.5;
  material.constants.kSpecular = 0.3;
  material.constants.shininess = shininess;
  return material;
}

}  // namespace

TestScene flatGrid() {
  TestScene test{"flat-grid", {}, lookingAt({0.5, 2.2, 3.0}, {0, 0, 0}), 160, 120};
  test.scene.meshes.push_back(grid(4.0, 6));
  test.scene.materials.push_back(shiny(24.0));
  test.scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  test.scene.lights.push_back({"white", {-0.8, 1.2, 0.6}, {1, 1, 1}, 1.0});
  test.scene.lights.push_back({"blue", {1.5, 0.8, -0.5}, {0.3, 0.5, 1.0}, 0.8});
  return test;
}

TestScene coarseSphere() {
  TestScene test{"coarse-sphere", {}, lookingAt({0.0, 0.6, 3.2}, {0, 0, 0}), 160, 120};
  test.scene.meshes.push_back(uvSphere(1.0, 12, 6));
  test.scene.materials.push_back(shiny(40.0, {0.3, 0.5, 0.9}));
  test.scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  test.scene.lights.push_back({"key", {2.0, 2.5, 3.0}, {1, 1, 1}, 1.0});
  test.scene.lights.push_back({"rim", {-3.0, 0.5, -1.0}, {1.0, 0.8, 0.6}, 0.7});
  test.scene.lights.push_back({"fill", {0.0, -2.0, 2.0}, {0.4, 0.4, 0.5}, 0.5});
  return test;
}

TestScene stretchedGrid() {
  TestScene test{
      "stretched-grid", {}, lookingAt({0.3, 3.0, 2.0}, {0, 0, 0}, {0, 1, 0}, 0.9), 160, 120};
  test.scene.meshes.push_back(grid(2.0, 4));
  test.scene.materials.push_back(shiny(20.0));
  test.scene.draws.push_back(
      {0, 0,
       glm::scale(glm::dmat4(1.0), glm::dvec3(3.0, 1.0, 1.0)) *
           glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::dvec3(0, 0, 1))});
  test.scene.lights.push_back({"a", {0.5, 2.0, 1.0}, {1, 1, 1}, 1.0});
  return test;
}

TestScene backFacingQuad() {
  TestScene test{"back-facing-quad", {}, lookingAt({0.4, -2.5, 0.8}, {0, 0, 0}), 160, 120};
  test.scene.meshes.push_back(grid(3.0, 3));
  Material material = shiny(16.0);
  material.doubleSided = true;
  test.scene.materials.push_back(material);
  test.scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  test.scene.lights.push_back({"below", {-0.5, -1.5, 0.5}, {1, 1, 1}, 1.0});
  test.scene.lights.push_back({"above", {0.0, 2.0, 0.0}, {1, 0, 0}, 1.0});  // lights the other side
  return test;
}

TestScene orthographicGrid() {
  TestScene test = flatGrid();
  test.name = "orthographic-grid";
  test.camera.projection = Camera::Projection::Orthographic;
  test.camera.ymag = 1.6;
  return test;
}

TestScene defaultFrame() {
  TestScene test{"default-scene", defaultScene(), {}, 320, 180};
  test.camera = sceneCamera(test.scene);
  return test;
}

TestScene gltfLights() {
  TestScene test{"gltf-lights", {}, lookingAt({0.0, 2.6, 3.2}, {0, 0, -0.2}), 160, 120};
  test.scene.lightFalloff = LightFalloff::Gltf;
  test.scene.meshes.push_back(grid(4.0, 16));
  test.scene.meshes.push_back(uvSphere(0.5, 24, 12));
  test.scene.materials.push_back(shiny(24.0, {0.8, 0.8, 0.75}));
  test.scene.materials.push_back(shiny(60.0, {0.3, 0.5, 0.9}));
  test.scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  test.scene.draws.push_back({1, 1, glm::translate(glm::dmat4(1.0), glm::dvec3(0.8, 0.5, -0.6))});
  // A point whose range ends on the floor, a spot whose cone edge crosses it, and a sun.
  Light point("point", {-1.0, 0.8, 0.2}, {1.0, 0.85, 0.7}, 1.2);
  point.range = 1.6;
  Light spot("spot", {0.6, 2.0, 0.8}, {0.6, 0.8, 1.0}, 4.0);
  spot.type = lighting::LightType::Spot;
  spot.directionWorld = glm::normalize(glm::dvec3(-0.2, -1.0, -0.5));
  spot.innerConeAngle = 0.25;
  spot.outerConeAngle = 0.5;
  Light sun("sun", {0.0, 0.0, 0.0}, {1.0, 1.0, 0.9}, 0.35);
  sun.type = lighting::LightType::Directional;
  sun.directionWorld = glm::normalize(glm::dvec3(0.5, -1.0, -0.3));
  test.scene.lights = {point, spot, sun};
  return test;
}

TestScene baseColorInputs() {
  TestScene test{"base-colour-inputs", {}, lookingAt({0.0, 2.8, 3.0}, {0, 0, -0.2}), 160, 120};
  // A 4x4 texture, repeated twice across a floor 4 wide: every texel covers many pixels, so
  // the GL magnifies it everywhere and the CPU reference's level-0 lookup is exact.
  Texture texture;
  texture.name = "checker";
  texture.width = texture.height = 4;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const bool dark = (i + j) % 2 == 1;
      const std::uint8_t value = dark ? 60 : 230;
      texture.rgba.insert(texture.rgba.end(),
                          {value, std::uint8_t(dark ? 90 : 200), std::uint8_t(40 * i + 30), 255});
    }
  test.scene.textures.push_back(texture);
  Mesh floor = grid(4.0, 8);
  for (const glm::vec3& p : floor.positions)
    floor.texCoords.push_back({(p.x + 2.0f) / 2.0f, (p.z + 2.0f) / 2.0f});
  Mesh ball = uvSphere(0.6, 24, 12);
  for (const glm::vec3& n : ball.normals) ball.colors.push_back(glm::vec4(0.5f + 0.5f * n, 1.0f));
  test.scene.meshes = {floor, ball};
  Material floorMaterial = shiny(24.0, {1.0, 1.0, 1.0});
  floorMaterial.baseColorTexture = 0;
  test.scene.materials = {floorMaterial, shiny(40.0, {0.9, 0.9, 0.9})};
  test.scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  test.scene.draws.push_back({1, 1, glm::translate(glm::dmat4(1.0), glm::dvec3(0.6, 0.6, -0.4))});
  test.scene.lights.push_back({"key", {-1.0, 2.0, 1.5}, {1, 1, 1}, 1.0});
  return test;
}

std::vector<TestScene> exactScenes() {
  return {flatGrid(),         coarseSphere(), stretchedGrid(), backFacingQuad(),
          orthographicGrid(), defaultFrame(), gltfLights(),    baseColorInputs()};
}

}  // namespace illum::test
