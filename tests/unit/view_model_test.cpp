// SPDX-License-Identifier: MIT
// The viewer's model without a window: what its commands change, and what it finds once.
#include "viewer/view_model.h"
#include "scene/default_scene.h"

#include <gtest/gtest.h>

namespace illum {
namespace {

TEST(ViewModel, StartsOnTheScenesCameraAndItsLastMaterial) {
  const ViewModel model(defaultScene());
  EXPECT_FALSE(model.orbitCamera) << "no orbit before the first move";
  EXPECT_EQ(model.camera().worldFromCamera, sceneCamera(defaultScene()).worldFromCamera);
  EXPECT_EQ(model.settings.lights.size(), model.scene.lights.size());
  EXPECT_EQ(model.settings.material, int(model.scene.materials.size()) - 1);
}

TEST(ViewModel, AnOrbitingLightKeepsItsDistanceAndHeightAndOthersStayPut) {
  ViewModel model(defaultScene());
  model.settings.lights[0].orbiting = true;
  const glm::dvec3 centre = model.center(), before = model.scene.lights[0].positionWorld;
  const glm::dvec3 still = model.scene.lights[1].positionWorld;
  model.animateLights(1.0);
  const glm::dvec3 after = model.scene.lights[0].positionWorld;
  EXPECT_GT(glm::length(after - before), 0.1);
  EXPECT_NEAR(after.y, before.y, 1e-12);
  EXPECT_NEAR(glm::length(after - centre), glm::length(before - centre), 1e-9);
  EXPECT_EQ(model.scene.lights[1].positionWorld, still);
}

TEST(ViewModel, OneProgramKeepsTheCameraAndAComparisonFramesItsContent) {
  ViewModel model(defaultScene());
  const Viewport wide{0, 0, 1280, 720}, pane{0, 0, 640, 223};
  EXPECT_EQ(model.paneView(wide).yfov, model.camera().yfov);
  model.settings.layout = Layout::Grid;
  EXPECT_LT(model.paneView(pane).yfov, model.camera().yfov) << "the grid's panes zoom in";
  model.orbit().zoom(1.0);
  EXPECT_TRUE(model.orbitCamera);
  EXPECT_NE(model.camera().worldFromCamera, model.sceneView.worldFromCamera);
}

TEST(ViewModel, NewMeshesBringNewBounds) {
  ViewModel model(defaultScene());
  const Bounds before = model.bounds;
  Scene bigger = defaultScene();
  for (Mesh& mesh : bigger.meshes)
    for (glm::vec3& p : mesh.positions) p *= 2.0f;
  model.replaceMeshes(bigger.meshes);
  EXPECT_GT(glm::length(model.bounds.max - model.bounds.min),
            1.5 * glm::length(before.max - before.min));
}

}  // namespace
}  // namespace illum
