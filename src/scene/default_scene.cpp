// SPDX-License-Identifier: MIT
#include "scene/default_scene.h"

#include "scene/shapes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace illum {

Scene defaultScene(double tessellation) {
  Scene scene;
  scene.ambient = glm::dvec3(1.0);

  // A floor of few, large quads: Gouraud can only show a highlight where it hits a vertex.
  scene.meshes.push_back(grid(8.0, 4));
  Material floor;
  floor.name = "floor";
  floor.constants.baseColor = {0.55, 0.55, 0.5};
  floor.constants.kAmbient = 0.2;
  floor.constants.kDiffuse = 0.7;
  floor.constants.kSpecular = 0.2;
  floor.constants.shininess = 16.0;
  scene.materials.push_back(floor);
  scene.draws.push_back({0, 0, glm::dmat4(1.0)});

  Material shiny;
  shiny.name = "shiny";
  shiny.constants.baseColor = {0.8, 0.25, 0.2};
  shiny.constants.kAmbient = 0.2;
  shiny.constants.kDiffuse = 0.6;
  shiny.constants.kSpecular = 0.3;
  shiny.constants.shininess = 64.0;
  scene.materials.push_back(shiny);

  const struct {
    int segments;
    double x;
  } spheres[] = {{10, -2.3}, {20, 0.0}, {64, 2.3}};
  for (const auto& sphere : spheres) {
    const int segments = std::max(4, int(std::lround(sphere.segments * tessellation)) / 2 * 2);
    scene.meshes.push_back(uvSphere(1.0, segments, segments / 2));
    scene.draws.push_back({scene.meshes.size() - 1, 1,
                           glm::translate(glm::dmat4(1.0), glm::dvec3(sphere.x, 1.0, 0.0))});
  }

  scene.lights.push_back({"key", {-3.0, 5.0, 4.0}, {1.0, 1.0, 1.0}, 1.0});
  scene.lights.push_back({"warm", {4.0, 2.5, 1.5}, {1.0, 0.7, 0.4}, 0.6});

  Camera camera;
  camera.yfov = glm::radians(40.0);
  camera.znear = 0.1;
  camera.zfar = 50.0;
  camera.worldFromCamera = glm::inverse(
      glm::lookAt(glm::dvec3(0.0, 3.2, 7.5), glm::dvec3(0.0, 0.8, 0.0), glm::dvec3(0.0, 1.0, 0.0)));
  scene.camera = camera;
  return scene;
}

}  // namespace illum
