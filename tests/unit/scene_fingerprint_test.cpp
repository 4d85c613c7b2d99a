// SPDX-License-Identifier: MIT
//
// The loss cache's key is the scene: an edit of any value a frame depends on is another key, so
// --max-error never answers for a scene from another scene's losses.
#include "choice/model_choice.h"

#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <utility>

namespace illum::choice {
namespace {

Scene everything() {
  Scene scene;
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.indices = {0, 1, 2};
  mesh.colors = {{1, 1, 1, 1}, {1, 0.5f, 1, 1}, {1, 1, 1, 1}};
  mesh.texCoords = {{0, 0}, {1, 0}, {0, 1}};
  scene.meshes.push_back(mesh);
  Texture texture;
  texture.width = texture.height = 1;
  texture.rgba = {200, 100, 50, 255};
  scene.textures.push_back(texture);
  Material material;
  material.baseColorTexture = 0;
  scene.materials.push_back(material);
  scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  Light spot("spot", {0, 0, 3}, {1, 1, 1}, 2.0);
  spot.type = lighting::LightType::Spot;
  spot.range = 10.0;
  scene.lights.push_back(spot);
  Camera camera;
  camera.worldFromCamera[3] = glm::dvec4(0, 0, 4, 1);
  scene.camera = camera;
  return scene;
}

using Edit = std::pair<const char*, std::function<void(Scene&)>>;

const std::vector<Edit> kEdits = {
    {"a position", [](Scene& s) { s.meshes[0].positions[1].x = 1.5f; }},
    {"a normal",
     [](Scene& s) {
       s.meshes[0].normals[0] = {0, 1, 0};
     }},
    {"the indices",
     [](Scene& s) {
       s.meshes[0].indices = {0, 2, 1};
     }},
    {"COLOR_0", [](Scene& s) { s.meshes[0].colors[1].g = 0.25f; }},
    {"COLOR_0 dropped", [](Scene& s) { s.meshes[0].colors.clear(); }},
    {"a texture coordinate", [](Scene& s) { s.meshes[0].texCoords[2].y = 0.5f; }},
    {"a texel", [](Scene& s) { s.textures[0].rgba[0] = 201; }},
    {"the texture's size", [](Scene& s) { s.textures[0].width = 2, s.textures[0].rgba.resize(8); }},
    {"the magnification filter", [](Scene& s) { s.textures[0].magFilter = 0x2600; }},
    {"the minification filter", [](Scene& s) { s.textures[0].minFilter = 0x2601; }},
    {"wrap S", [](Scene& s) { s.textures[0].wrapS = 0x812F; }},
    {"wrap T", [](Scene& s) { s.textures[0].wrapT = 0x8370; }},
    {"the base colour", [](Scene& s) { s.materials[0].constants.baseColor.b = 0.5; }},
    {"k_a", [](Scene& s) { s.materials[0].constants.kAmbient = 0.2; }},
    {"k_d", [](Scene& s) { s.materials[0].constants.kDiffuse = 0.5; }},
    {"k_s", [](Scene& s) { s.materials[0].constants.kSpecular = 0.4; }},
    {"n", [](Scene& s) { s.materials[0].constants.shininess = 33.0; }},
    {"normalization", [](Scene& s) { s.materials[0].constants.normalized = false; }},
    {"the Blinn factor", [](Scene& s) { s.materials[0].constants.form.exactBlinnFactor = true; }},
    {"the specular form", [](Scene& s) { s.materials[0].constants.form.specularTimesNoL = true; }},
    {"double-sided", [](Scene& s) { s.materials[0].doubleSided = true; }},
    {"the reference", [](Scene& s) { s.materials[0].reference = lighting::Lobe::Blinn; }},
    {"the reference either", [](Scene& s) { s.materials[0].reference = std::nullopt; }},
    {"the texture unbound", [](Scene& s) { s.materials[0].baseColorTexture = std::nullopt; }},
    {"a draw's transform", [](Scene& s) { s.draws[0].worldFromLocal[3].x = 0.1; }},
    {"a second draw", [](Scene& s) { s.draws.push_back(s.draws[0]); }},
    {"a light's position", [](Scene& s) { s.lights[0].positionWorld.y = 0.1; }},
    {"a light's colour", [](Scene& s) { s.lights[0].color.r = 0.9; }},
    {"a light's intensity", [](Scene& s) { s.lights[0].intensity = 2.5; }},
    {"a light's type", [](Scene& s) { s.lights[0].type = lighting::LightType::Point; }},
    {"a light's direction",
     [](Scene& s) {
       s.lights[0].directionWorld = {0, -1, 0};
     }},
    {"a light's range", [](Scene& s) { s.lights[0].range = 11.0; }},
    {"a light's range dropped", [](Scene& s) { s.lights[0].range = std::nullopt; }},
    {"the inner cone", [](Scene& s) { s.lights[0].innerConeAngle = 0.1; }},
    {"the outer cone", [](Scene& s) { s.lights[0].outerConeAngle = 0.5; }},
    {"a second light", [](Scene& s) { s.lights.push_back(s.lights[0]); }},
    {"the falloff", [](Scene& s) { s.lightFalloff = LightFalloff::Gltf; }},
    {"the camera's place", [](Scene& s) { s.camera->worldFromCamera[3].z = 5.0; }},
    {"the projection", [](Scene& s) { s.camera->projection = Camera::Projection::Orthographic; }},
    {"the field of view", [](Scene& s) { s.camera->yfov = 0.8; }},
    {"ymag", [](Scene& s) { s.camera->ymag = 2.0; }},
    {"znear", [](Scene& s) { s.camera->znear = 0.1; }},
    {"zfar", [](Scene& s) { s.camera->zfar = 100.0; }},
    {"the ambient light", [](Scene& s) { s.ambient = glm::dvec3(0.5); }},
    {"the background", [](Scene& s) { s.background = glm::dvec3(0.2); }},
};

TEST(SceneFingerprint, EveryEditOfWhatAFrameReadsIsAnotherKey) {
  const Scene base = everything();
  const std::uint64_t before = sceneFingerprint(base);
  EXPECT_EQ(sceneFingerprint(everything()), before) << "the same scene, another key";
  std::set<std::uint64_t> keys = {before};
  for (const auto& [what, edit] : kEdits) {
    Scene edited = base;
    edit(edited);
    const std::uint64_t after = sceneFingerprint(edited);
    EXPECT_NE(after, before) << what << " edited, and the key stayed";
    EXPECT_TRUE(keys.insert(after).second) << what << " gives another edit's key";
  }
}

TEST(SceneFingerprint, NamesAndWarningsAreNotTheScene) {
  const Scene base = everything();
  Scene renamed = base;
  renamed.materials[0].name = "another";
  renamed.lights[0].name = "another";
  renamed.textures[0].name = "another";
  renamed.warnings.push_back("read but not used");
  EXPECT_EQ(sceneFingerprint(renamed), sceneFingerprint(base));
}

}  // namespace
}  // namespace illum::choice
