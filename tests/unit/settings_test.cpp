// SPDX-License-Identifier: MIT
// What the viewer's panel settings do to the scene the programs draw.
#include "ui/settings.h"
#include "scene/default_scene.h"

#include <gtest/gtest.h>

namespace illum {
namespace {

TEST(ViewerSettings, TermViewsIsolateOneTerm) {
  const Scene scene = defaultScene();
  ViewerSettings settings;
  settings.term = Term::Specular;
  const Scene specularScene = sceneToDraw(scene, settings, ShadingModel::Phong);
  const auto& specular = specularScene.materials[1].constants;
  EXPECT_EQ(specular.kAmbient, 0.0);
  EXPECT_EQ(specular.kDiffuse, 0.0);
  EXPECT_EQ(specular.kSpecular, scene.materials[1].constants.kSpecular);
  settings.term = Term::Diffuse;
  const Scene diffuseScene = sceneToDraw(scene, settings, ShadingModel::Phong);
  const auto& diffuse = diffuseScene.materials[1].constants;
  EXPECT_EQ(diffuse.kAmbient + diffuse.kSpecular, 0.0);
  EXPECT_EQ(diffuse.kDiffuse, scene.materials[1].constants.kDiffuse);
}

// Found by looking at the viewer: a glTF scene's spot drew without its falloff, since the
// scene the panes draw did not carry it.
TEST(ViewerSettings, TheDrawnSceneKeepsHowItsLightsFallOff) {
  Scene scene = defaultScene();
  for (LightFalloff falloff : {LightFalloff::Gltf, LightFalloff::Lecture}) {
    scene.lightFalloff = falloff;
    EXPECT_EQ(sceneToDraw(scene, ViewerSettings(), ShadingModel::Phong).lightFalloff, falloff);
  }
}

TEST(ViewerSettings, MatchPhongQuadruplesOnlyTheBlinnExponent) {
  const Scene scene = defaultScene();
  ViewerSettings settings;
  settings.matchPhong = true;
  const double n = scene.materials[1].constants.shininess;
  EXPECT_EQ(sceneToDraw(scene, settings, ShadingModel::Blinn).materials[1].constants.shininess,
            4 * n);
  EXPECT_EQ(
      sceneToDraw(scene, settings, ShadingModel::GouraudBlinn).materials[1].constants.shininess,
      4 * n);
  EXPECT_EQ(sceneToDraw(scene, settings, ShadingModel::Phong).materials[1].constants.shininess, n);
}

// The caption says what the picture alone would not: the exponent Blinn really uses under
// "match Phong", a missing normalization, the one term shown.
TEST(ViewerSettings, ThePanesStateIsWhatTheDefaultsAreNot) {
  Scene scene = defaultScene();
  ViewerSettings settings;
  settings.material = 1;  // shiny, n = 64
  EXPECT_EQ(paneState(scene, settings, ShadingModel::Blinn), "");
  settings.matchPhong = true;
  EXPECT_EQ(paneState(scene, settings, ShadingModel::Blinn), "n = 256 (4n)");
  EXPECT_EQ(paneState(scene, settings, ShadingModel::Phong), "");
  settings.term = Term::Specular;
  scene.materials[1].constants.normalized = false;
  EXPECT_EQ(paneState(scene, settings, ShadingModel::GouraudBlinn),
            "n = 256 (4n), not normalized, specular only");
  EXPECT_EQ(paneState(scene, settings, ShadingModel::Gouraud), "not normalized, specular only");
  settings = ViewerSettings();
  settings.exposureStops = -1.5f;
  settings.markOverOne = true;
  EXPECT_EQ(paneState(scene, settings, ShadingModel::Phong), "exposure -1.5 stops, cyan: above 1");
}

TEST(ViewerSettings, DisabledLightsAreNotDrawnAndMeshesStayOnTheGpu) {
  const Scene scene = defaultScene();
  ViewerSettings settings;
  settings.lights.resize(scene.lights.size());
  settings.lights[0].enabled = false;
  const Scene drawn = sceneToDraw(scene, settings, ShadingModel::Phong);
  ASSERT_EQ(drawn.lights.size(), 1u);
  EXPECT_EQ(drawn.lights[0].name, "warm");
  EXPECT_TRUE(drawn.meshes.empty());
  EXPECT_EQ(drawn.draws.size(), scene.draws.size());
}

TEST(ViewerSettings, KeepWithinTheConstraintLowersTheOtherConstant) {
  lighting::MaterialConstants c;
  c.kDiffuse = 0.9;
  c.kSpecular = 0.5;
  keepWithinConstraint(c, true);  // k_d was just raised
  EXPECT_DOUBLE_EQ(c.kSpecular, 0.1);
  EXPECT_EQ(c.kDiffuse, 0.9);
  c.kSpecular = 0.7;
  keepWithinConstraint(c, false);
  EXPECT_DOUBLE_EQ(c.kDiffuse, 0.3);
}

}  // namespace
}  // namespace illum
