// SPDX-License-Identifier: MIT
// The glTF schema as docs/model.md (section 7) fixes it: extras.illum constants, ambient,
// lights, cameras, node transforms, and the errors that name file and element.
#include "scene/gltf_loader.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <fstream>

namespace illum {
namespace {

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t chunk = std::uint32_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) chunk |= std::uint32_t(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) chunk |= bytes[i + 2];
    out += alphabet[(chunk >> 18) & 63];
    out += alphabet[(chunk >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(chunk >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[chunk & 63] : '=';
  }
  return out;
}

// One triangle in the XY plane facing +Z, positions then normals in one buffer.
std::string triangleBuffer() {
  const float data[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  std::vector<std::uint8_t> bytes(sizeof data);
  std::memcpy(bytes.data(), data, sizeof data);
  return "data:application/octet-stream;base64," + base64(bytes);
}

struct Parts {
  std::string material = R"({"name": "m"})";
  std::string node = R"("mesh": 0)";
  std::string extraNodes;
  std::string sceneExtras;
  std::string top;
};

std::string gltf(const Parts& parts) {
  return R"({"asset": {"version": "2.0"}, "scene": 0,
  "scenes": [{"nodes": [0)" +
         std::string(parts.extraNodes.empty() ? "" : ", 1") + "]" + parts.sceneExtras + R"(}],
  "nodes": [{)" +
         parts.node + "}" + parts.extraNodes + R"(],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "material": 0}]}],
  "materials": [)" +
         parts.material + R"(],
  "buffers": [{"byteLength": 72, "uri": ")" +
         triangleBuffer() + R"("}],
  "bufferViews": [{"buffer": 0, "byteLength": 72}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 0, "byteOffset": 36, "componentType": 5126, "count": 3, "type": "VEC3"}]
  )" + parts.top +
         "}";
}

class GltfSchema : public ::testing::Test {
 protected:
  Expected<Scene> load(const std::string& text) {
    const auto path = scratch_ / "scene.gltf";
    std::ofstream(path) << text;
    return loadGltfScene(path);
  }
  void expectError(const std::string& text, ErrorKind kind, const std::string& messagePart) {
    auto scene = load(text);
    ASSERT_FALSE(scene) << "accepted:\n" << text;
    EXPECT_EQ(scene.error().kind, kind) << scene.error().line();
    EXPECT_EQ(scene.error().subject, (scratch_ / "scene.gltf").string());
    EXPECT_NE(scene.error().message.find(messagePart), std::string::npos) << scene.error().line();
  }
  test::ScratchDir scratch_;
};

TEST_F(GltfSchema, ReadsATriangleWithDefaults) {
  auto scene = load(gltf({}));
  ASSERT_TRUE(scene) << scene.error().line();
  ASSERT_EQ(scene->draws.size(), 1u);
  const Mesh& mesh = scene->meshes[scene->draws[0].mesh];
  EXPECT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(mesh.normals[1], glm::vec3(0, 0, 1));
  // No extras.illum: glTF's default material, metallic 1 and roughness 1, a rough white metal.
  const lighting::MaterialConstants& c = scene->materials[0].constants;
  EXPECT_EQ(c.kAmbient, lighting::MaterialConstants().kAmbient);
  EXPECT_EQ(c.kDiffuse, 0.0);
  EXPECT_NEAR(c.kSpecular, 1.0, 1e-12);
  EXPECT_EQ(c.shininess, 0.0);
  EXPECT_TRUE(c.normalized);
  EXPECT_TRUE(c.form.specularTimesNoL);
  EXPECT_EQ(scene->materials[0].derivation, "from glTF PBR: roughness 1.00, metallic 1.00");
  EXPECT_EQ(scene->ambient, glm::dvec3(1.0));
  EXPECT_FALSE(scene->camera);
  EXPECT_TRUE(scene->warnings.empty());
}

// docs/model.md, section 7: the mapping from pbrMetallicRoughness, for each of its cases.
TEST_F(GltfSchema, MaterialsWithoutExtrasAreDerivedFromTheirPbrParameters) {
  const auto derived = [&](const std::string& pbr) {
    Parts parts;
    parts.material = R"({"pbrMetallicRoughness": )" + pbr + "}";
    auto scene = load(gltf(parts));
    EXPECT_TRUE(scene) << scene.error().line();
    return scene ? scene->materials[0] : Material{};
  };
  const Material plastic = derived(R"({"metallicFactor": 0, "roughnessFactor": 0.5})");
  EXPECT_NEAR(plastic.constants.kDiffuse, 1.0 / lighting::kPi, 1e-12);  // Lambert: C / pi
  EXPECT_NEAR(plastic.constants.kSpecular, 0.04, 1e-12);                // a dielectric's F0
  EXPECT_NEAR(plastic.constants.shininess, 30.0, 1e-9);  // alpha = 0.25, n = 2 / alpha^2 - 2
  EXPECT_EQ(plastic.reference, lighting::Lobe::Blinn);
  EXPECT_EQ(plastic.derivation, "from glTF PBR: roughness 0.50, metallic 0.00");
  const Material gold = derived(
      R"({"baseColorFactor": [1, 0.8, 0.3, 1], "metallicFactor": 1, "roughnessFactor": 0.3})");
  EXPECT_EQ(gold.constants.kDiffuse, 0.0);
  EXPECT_NEAR(gold.constants.kSpecular, 0.2126 + 0.7152 * 0.8 + 0.0722 * 0.3, 1e-12);
  EXPECT_NEAR(gold.constants.shininess, 2.0 / (0.09 * 0.09) - 2.0, 1e-9);
  EXPECT_EQ(derived(R"({"roughnessFactor": 0})").constants.shininess, kMaxPbrShininess);
  // A material with extras.illum keeps exactly what it says.
  Parts parts;
  parts.material =
      R"({"pbrMetallicRoughness": {"roughnessFactor": 0.1}, "extras": {"illum": {"shininess": 7}}})";
  auto scene = load(gltf(parts));
  ASSERT_TRUE(scene) << scene.error().line();
  EXPECT_EQ(scene->materials[0].constants.shininess, 7.0);
  EXPECT_EQ(scene->materials[0].constants.kDiffuse, lighting::MaterialConstants().kDiffuse);
  EXPECT_TRUE(scene->materials[0].derivation.empty());
}

TEST_F(GltfSchema, ReadsExtrasIllumAndBaseColor) {
  Parts parts;
  parts.material = R"({"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 1]},
    "doubleSided": true,
    "extras": {"illum": {"k_ambient": 0.3, "k_diffuse": 0.4, "k_specular": 0.5,
                         "shininess": 128, "normalize": false, "reference": "blinn",
                         "blinn_factor": "exact", "specular_form": "brdf"}}})";
  parts.sceneExtras = R"(, "extras": {"illum": {"ambient": [0.1, 0.2, 0.3]}})";
  auto scene = load(gltf(parts));
  ASSERT_TRUE(scene) << scene.error().line();
  const Material& m = scene->materials[0];
  EXPECT_EQ(m.constants.baseColor, glm::dvec3(0.5, 0.25, 1.0));
  EXPECT_TRUE(m.doubleSided);
  EXPECT_EQ(m.constants.kAmbient, 0.3);
  EXPECT_EQ(m.constants.kDiffuse, 0.4);
  EXPECT_EQ(m.constants.kSpecular, 0.5);
  EXPECT_EQ(m.constants.shininess, 128.0);
  EXPECT_FALSE(m.constants.normalized);
  EXPECT_EQ(m.reference, lighting::Lobe::Blinn);
  EXPECT_TRUE(m.constants.form.exactBlinnFactor);
  EXPECT_TRUE(m.constants.form.specularTimesNoL);
  EXPECT_EQ(scene->ambient, glm::dvec3(0.1, 0.2, 0.3));
}

TEST_F(GltfSchema, AmbientMayBeOneNumber) {
  Parts parts;
  parts.sceneExtras = R"(, "extras": {"illum": {"ambient": 0.25}})";
  auto scene = load(gltf(parts));
  ASSERT_TRUE(scene) << scene.error().line();
  EXPECT_EQ(scene->ambient, glm::dvec3(0.25));
}

TEST_F(GltfSchema, ConstantsBeyondTheLectureNotesAdviceWarn) {
  Parts parts;
  parts.material = R"({"extras": {"illum": {"k_diffuse": 0.8, "k_specular": 0.5}}})";
  auto scene = load(gltf(parts));
  ASSERT_TRUE(scene) << scene.error().line();
  ASSERT_EQ(scene->warnings.size(), 1u);
  EXPECT_NE(scene->warnings[0].find("k_diffuse + k_specular > 1"), std::string::npos);
}

TEST_F(GltfSchema, TransparencyIsSaidToBeDrawnOpaque) {
  for (const char* mode : {"BLEND", "MASK"}) {
    Parts parts;
    parts.material = std::string(R"({"alphaMode": ")") + mode + R"("})";
    auto scene = load(gltf(parts));
    ASSERT_TRUE(scene) << scene.error().line();
    ASSERT_EQ(scene->warnings.size(), 1u) << mode;
    EXPECT_NE(scene->warnings[0].find(std::string("alphaMode ") + mode + " is not in the model"),
              std::string::npos)
        << scene->warnings[0];
  }
  Parts opaque;
  opaque.material = R"({"alphaMode": "OPAQUE"})";
  auto scene = load(gltf(opaque));
  ASSERT_TRUE(scene) << scene.error().line();
  EXPECT_TRUE(scene->warnings.empty());
}

TEST_F(GltfSchema, AMisspeltKeyIsNamedNotIgnored) {
  Parts parts;
  parts.material = R"({"extras": {"illum": {"refrence": "blinn"}}})";
  auto scene = load(gltf(parts));
  ASSERT_TRUE(scene) << scene.error().line();
  ASSERT_EQ(scene->warnings.size(), 1u);
  EXPECT_NE(scene->warnings[0].find("materials[0].extras.illum: unknown key 'refrence', ignored"),
            std::string::npos)
      << scene->warnings[0];
  EXPECT_EQ(scene->materials[0].reference, lighting::Lobe::Phong);
}

TEST_F(GltfSchema, AMisspeltSceneKeyIsNamedToo) {
  Parts parts;
  parts.sceneExtras = R"(, "extras": {"illum": {"ambiant": 0.3}})";
  auto scene = load(gltf(parts));
  ASSERT_TRUE(scene) << scene.error().line();
  ASSERT_EQ(scene->warnings.size(), 1u);
  EXPECT_NE(scene->warnings[0].find("scenes[0].extras.illum: unknown key 'ambiant', ignored"),
            std::string::npos)
      << scene->warnings[0];
}

TEST_F(GltfSchema, WrongTypesAndNegativeValuesAreErrors) {
  Parts parts;
  parts.material = R"({"extras": {"illum": {"shininess": "high"}}})";
  expectError(gltf(parts), ErrorKind::BadScene,
              "materials[0].extras.illum.shininess: expected a number");
  parts.material = R"({"extras": {"illum": {"shininess": -4}}})";
  expectError(gltf(parts), ErrorKind::BadValue,
              "materials[0].extras.illum.shininess: must not be negative");
  parts.material = R"({"extras": {"illum": {"k_diffuse": -0.1}}})";
  expectError(gltf(parts), ErrorKind::BadValue, "k_diffuse: must not be negative");
  parts.material = R"({"extras": {"illum": {"normalize": 1}}})";
  expectError(gltf(parts), ErrorKind::BadScene, "normalize: expected true or false");
  parts.material = R"({"extras": {"illum": {"reference": "gouraud"}}})";
  expectError(
      gltf(parts), ErrorKind::BadScene,
      R"(materials[0].extras.illum.reference: expected "phong", "blinn" or "either", got "gouraud")");
  parts.material = R"({"extras": {"illum": {"blinn_factor": "giesen"}}})";
  expectError(
      gltf(parts), ErrorKind::BadScene,
      R"(materials[0].extras.illum.blinn_factor: expected "approximate" or "exact", got "giesen")");
  parts.material = R"({"extras": {"illum": {"specular_form": "pbr"}}})";
  expectError(
      gltf(parts), ErrorKind::BadScene,
      R"(materials[0].extras.illum.specular_form: expected "lecture" or "brdf", got "pbr")");
  parts.material = R"({"extras": {"illum": {"specular_form": true}}})";
  expectError(gltf(parts), ErrorKind::BadScene,
              "materials[0].extras.illum.specular_form: expected a string");
  parts.material = R"({"extras": {"illum": [1, 2]}})";
  expectError(gltf(parts), ErrorKind::BadScene, "extras.illum: expected an object");
  parts = {};
  parts.sceneExtras = R"(, "extras": {"illum": {"ambient": [1, 2]}})";
  expectError(gltf(parts), ErrorKind::BadScene, "ambient: expected a number or an array of 3");
}

TEST_F(GltfSchema, NodeTransformsComposeAndTrsFollowsTheSpec) {
  Parts parts;
  parts.node = R"("children": [1], "translation": [1, 2, 3])";
  parts.extraNodes = R"(, {"mesh": 0, "rotation": [0, 0.7071067811865476, 0, 0.7071067811865476],
                          "scale": [2, 2, 2]})";
  // Node 1 is a child of node 0 here, so the scene lists only node 0.
  std::string text = gltf(parts);
  text.replace(text.find("[0, 1]"), 6, "[0]");
  auto scene = load(text);
  ASSERT_TRUE(scene) << scene.error().line();
  ASSERT_EQ(scene->draws.size(), 1u);
  // T * R(90 degrees about Y) * S(2): local +X goes to world -Z, doubled, then shifted.
  const glm::dvec3 x = scene->draws[0].worldFromLocal * glm::dvec4(1, 0, 0, 1);
  EXPECT_NEAR(x.x, 1.0, 1e-9);
  EXPECT_NEAR(x.y, 2.0, 1e-9);
  EXPECT_NEAR(x.z, 1.0, 1e-9);
}

TEST_F(GltfSchema, MatrixIsColumnMajor) {
  Parts parts;
  parts.node = R"("mesh": 0, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 4,5,6,1])";
  auto scene = load(gltf(parts));
  ASSERT_TRUE(scene) << scene.error().line();
  EXPECT_EQ(glm::dvec3(scene->draws[0].worldFromLocal[3]), glm::dvec3(4, 5, 6));
}

TEST_F(GltfSchema, PunctualLightsAndCamerasComeFromTheirNodes) {
  Parts parts;
  // Node 3 turns its -Z to world -Y: a spot pointing straight down.
  parts.extraNodes = R"(, {"children": [2, 3, 4, 5]},
    {"translation": [0, 4, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}},
    {"translation": [1, 2, 3], "rotation": [-0.7071067811865476, 0, 0, 0.7071067811865476],
     "extensions": {"KHR_lights_punctual": {"light": 1}}},
    {"translation": [0, 0, 5], "camera": 0},
    {"extensions": {"KHR_lights_punctual": {"light": 2}}})";
  parts.top = R"(, "extensionsUsed": ["KHR_lights_punctual"],
    "extensions": {"KHR_lights_punctual": {"lights": [
      {"type": "point", "color": [1, 0.5, 0.25], "intensity": 3, "range": 2},
      {"type": "spot", "spot": {"innerConeAngle": 0.2}},
      {"type": "directional", "intensity": 2, "range": 7}]}},
    "cameras": [{"type": "perspective",
                 "perspective": {"yfov": 0.5, "znear": 0.1, "zfar": 100, "aspectRatio": 1}}])";
  auto scene = load(gltf(parts));
  ASSERT_TRUE(scene) << scene.error().line();
  // A file that does not say how its lights fall off is lit as KHR_lights_punctual says.
  EXPECT_EQ(scene->lightFalloff, LightFalloff::Gltf);
  ASSERT_EQ(scene->lights.size(), 3u);
  const Light &point = scene->lights[0], &spot = scene->lights[1], &sun = scene->lights[2];
  EXPECT_EQ(point.type, lighting::LightType::Point);
  EXPECT_EQ(point.positionWorld, glm::dvec3(0, 4, 0));
  EXPECT_EQ(point.radiance(), glm::dvec3(3, 1.5, 0.75));
  EXPECT_EQ(point.range, 2.0);
  EXPECT_EQ(spot.type, lighting::LightType::Spot);
  EXPECT_EQ(spot.positionWorld, glm::dvec3(1, 2, 3));
  EXPECT_NEAR(glm::distance(spot.directionWorld, glm::dvec3(0, -1, 0)), 0.0, 1e-12);
  EXPECT_EQ(spot.innerConeAngle, 0.2);
  EXPECT_NEAR(spot.outerConeAngle, lighting::kPi / 4.0, 1e-9);  // the extension's default
  EXPECT_FALSE(spot.range);
  EXPECT_EQ(sun.type, lighting::LightType::Directional);
  EXPECT_EQ(sun.directionWorld, glm::dvec3(0, 0, -1));
  EXPECT_FALSE(sun.range) << "a directional light has no range";
  EXPECT_TRUE(scene->warnings.empty()) << scene->warnings[0];
  ASSERT_TRUE(scene->camera);
  EXPECT_EQ(scene->camera->yfov, 0.5);
  EXPECT_EQ(*scene->camera->zfar, 100.0);
  EXPECT_EQ(glm::dvec3(scene->camera->worldFromCamera[3]), glm::dvec3(0, 0, 5));
}

TEST_F(GltfSchema, TheSceneSaysHowItsLightsFallOff) {
  for (auto [value, expected] :
       {std::pair{"lecture", LightFalloff::Lecture}, {"gltf", LightFalloff::Gltf}}) {
    Parts parts;
    parts.sceneExtras = std::string(R"(, "extras": {"illum": {"lights": ")") + value + R"("}})";
    auto scene = load(gltf(parts));
    ASSERT_TRUE(scene) << scene.error().line();
    EXPECT_EQ(scene->lightFalloff, expected) << value;
  }
  // A scene with extras.illum but no "lights" was saved by illum before the key existed.
  Parts older;
  older.sceneExtras = R"(, "extras": {"illum": {"ambient": 0.5}})";
  auto saved = load(gltf(older));
  ASSERT_TRUE(saved) << saved.error().line();
  EXPECT_EQ(saved->lightFalloff, LightFalloff::Lecture);
  Parts parts;
  parts.sceneExtras = R"(, "extras": {"illum": {"lights": "physical"}})";
  auto refused = load(gltf(parts));
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message,
            "scenes[0].extras.illum.lights: expected \"lecture\" or "
            "\"gltf\", got \"physical\"");
}

TEST_F(GltfSchema, BrokenLightsAreRefusedWithTheElementNamed) {
  const auto refusal = [&](const std::string& light, const std::string& nodeExtra = "") {
    Parts parts;
    parts.extraNodes =
        R"(, {)" + nodeExtra + R"("extensions": {"KHR_lights_punctual": {"light": 0}}})";
    parts.top = R"(, "extensionsUsed": ["KHR_lights_punctual"],
      "extensions": {"KHR_lights_punctual": {"lights": [)" +
                light + "]}}";
    auto scene = load(gltf(parts));
    return scene ? std::string("accepted") : scene.error().message;
  };
  EXPECT_EQ(refusal(R"({"type": "spot", "spot": {"innerConeAngle": 0.5, "outerConeAngle": 0.5}})"),
            "lights[0].spot: innerConeAngle must be less than outerConeAngle");
  EXPECT_EQ(refusal(R"({"type": "area"})"),
            "lights[0].type: expected \"point\", \"spot\" or "
            "\"directional\", got \"area\"");
  EXPECT_EQ(refusal(R"({"type": "directional"})", R"("scale": [1, 1, 0], )"),
            "nodes[1].extensions.KHR_lights_punctual: the node's transform "
            "is singular, so the light has no direction");
  EXPECT_NE(refusal(R"({"type": "spot", "spot": {"outerConeAngle": 2}})").find("outerConeAngle"),
            std::string::npos);
  // Members glTF requires, named as the rest are (tinygltf's own words name no light).
  EXPECT_EQ(refusal(R"({"type": "spot"})"),
            "extensions.KHR_lights_punctual.lights[0]: a spot light needs its spot object");
  EXPECT_EQ(refusal(R"({"intensity": 2})"),
            "extensions.KHR_lights_punctual.lights[0]: has no type");
  // glTF: range > 0. tinygltf reads an absent range as 0, so a written 0 must be caught first.
  EXPECT_EQ(refusal(R"({"type": "point", "range": 0})"),
            "extensions.KHR_lights_punctual.lights[0].range: expected a number > 0, got 0");
}

TEST_F(GltfSchema, OrthographicCamera) {
  Parts parts;
  parts.extraNodes = R"(, {"camera": 0, "translation": [0, 0, 4]})";
  parts.top = R"(, "cameras": [{"type": "orthographic",
                 "orthographic": {"xmag": 3, "ymag": 2, "znear": 0.5, "zfar": 9}}])";
  auto scene = load(gltf(parts));
  ASSERT_TRUE(scene) << scene.error().line();
  ASSERT_TRUE(scene->camera);
  EXPECT_EQ(scene->camera->projection, Camera::Projection::Orthographic);
  EXPECT_EQ(scene->camera->ymag, 2.0);
  EXPECT_EQ(scene->camera->znear, 0.5);
  EXPECT_EQ(*scene->camera->zfar, 9.0);
}

TEST_F(GltfSchema, HugeCountsAreRefusedBeforeAnyAllocation) {
  std::string text = gltf({});
  text.replace(text.find(R"("count": 3, "type": "VEC3",)"), 10, R"("count": 999999999)");
  expectError(text, ErrorKind::BadScene,
              "meshes[0].primitives[0]: the scene exceeds illum's limit of 16777216 vertices");
}

TEST_F(GltfSchema, FilesAboveTheSizeLimitAreRefusedUnread) {
  const auto path = scratch_ / "huge.gltf";
  std::ofstream(path) << "{";
  std::filesystem::resize_file(path, kMaxSceneFileBytes + 1);  // sparse: costs no disk
  auto scene = loadGltfScene(path);
  ASSERT_FALSE(scene);
  EXPECT_EQ(scene.error().line(),
            "illum: error: " + path.string() + ": larger than illum's limit of 512 MiB");
}

TEST_F(GltfSchema, MissingNormalsAreComputedWithAWarning) {
  std::string text = gltf({});
  text.replace(text.find(R"(, "NORMAL": 1)"), 13, "");
  auto scene = load(text);
  ASSERT_TRUE(scene) << scene.error().line();
  EXPECT_EQ(scene->meshes[0].normals[0], glm::vec3(0, 0, 1));
  ASSERT_EQ(scene->warnings.size(), 1u);
  EXPECT_NE(scene->warnings[0].find("has no normals; computed from the faces"), std::string::npos);
}

TEST_F(GltfSchema, BrokenReferencesNameTheElement) {
  std::string text = gltf({});
  text.replace(text.find(R"("NORMAL": 1)"), 11, R"("NORMAL": 7)");
  expectError(text, ErrorKind::BadScene, "accessors[7]: does not exist");
  text = gltf({});
  text.replace(text.find(R"("count": 3, "type": "VEC3",)"), 10, R"("count": 9)");
  expectError(text, ErrorKind::BadScene, "accessors[0]: 9 elements exceed bufferViews[0]");
}

TEST_F(GltfSchema, FileLevelErrors) {
  EXPECT_EQ(loadGltfScene(scratch_ / "missing.gltf").error().kind, ErrorKind::FileNotFound);
  expectError("", ErrorKind::BadJson, "file is empty");
  expectError("not json at all", ErrorKind::BadJson, "");
  const std::string whole = gltf({});
  expectError(whole.substr(0, whole.size() / 2), ErrorKind::BadJson, "");
  expectError(R"({"asset": {"version": "1.0"}})", ErrorKind::BadScene, "asset.version is '1.0'");
}

// Data safety: what the glTF spec and RFC 3986 say a file means, or a refusal naming the
// element; never a silent default or a different file.

std::string withBufferUri(const std::string& uri) {
  std::string text = gltf({});
  const auto start = text.find("data:application");
  const auto end = text.find('"', start);
  return text.substr(0, start) + uri + text.substr(end);
}

void writeTriangleBuffer(const std::filesystem::path& path) {
  const float data[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), sizeof data);
}

TEST_F(GltfSchema, PercentEncodedUrisDecodeAsRfc3986Says) {
  writeTriangleBuffer(scratch_ / "ok.bin");
  expectError(withBufferUri("ok.bin%00.evil"), ErrorKind::BadScene,
              "buffers[0].uri: '%00' at character 6 decodes to a NUL");
  expectError(withBufferUri("ok.bin%zz"), ErrorKind::BadScene,
              "buffers[0].uri: '%' at character 6 is not followed by two hex digits");
  auto encoded = load(withBufferUri("o%6b.bin"));
  EXPECT_TRUE(encoded) << encoded.error().line();
}

TEST_F(GltfSchema, APlusInAUriIsAPlusNotASpace) {
  writeTriangleBuffer(scratch_ / "a+b.bin");
  auto plus = load(withBufferUri("a+b.bin"));
  ASSERT_TRUE(plus) << plus.error().line();
  ASSERT_EQ(plus->externalFiles.size(), 1u);
  EXPECT_EQ(plus->externalFiles[0].filename(), "a+b.bin");
  std::filesystem::rename(scratch_ / "a+b.bin", scratch_ / "a b.bin");
  auto space = load(withBufferUri("a+b.bin"));
  EXPECT_FALSE(space) << "read 'a b.bin' for the URI 'a+b.bin'";
}

TEST_F(GltfSchema, NullIsNoDefault) {
  Parts parts;
  parts.material = R"({"extras": {"illum": {"k_diffuse": null}}})";
  expectError(gltf(parts), ErrorKind::BadScene,
              "materials[0].extras.illum.k_diffuse: expected a number <= 1e+30, got null");
}

TEST_F(GltfSchema, IllumExtrasOfTheWrongTypeAreRefused) {
  Parts parts;
  parts.sceneExtras = R"(, "extras": {"illum": "bright"})";
  expectError(gltf(parts), ErrorKind::BadScene,
              "scenes[0].extras.illum: expected an object, got a string");
  parts.sceneExtras = R"(, "extras": "a note from the exporter")";
  auto note = load(gltf(parts));
  EXPECT_TRUE(note) << "extras may be any JSON value: " << note.error().line();
}

TEST_F(GltfSchema, AccessorBoundsHaveOneNumberPerComponent) {
  std::string text = gltf({});
  const std::string bounds = R"("min": [0, 0, 0])";
  text.replace(text.find(bounds), bounds.size(), R"("min": [0, 0])");
  expectError(text, ErrorKind::BadScene,
              "accessors[0].min: expected an array of 3 numbers for a VEC3, got an array of 2");
}

// Finite in double, infinite in float: refused where the file says it, before a shader sees it.
TEST_F(GltfSchema, NumbersBeyondFloatAreRefusedWithTheElementNamed) {
  Parts parts;
  parts.material = R"({"extras": {"illum": {"shininess": 1e39}}})";
  expectError(gltf(parts), ErrorKind::BadScene, "materials[0].extras.illum.shininess: expected");
  parts.material = R"({"name": "m"})";
  parts.sceneExtras = R"(, "extras": {"illum": {"ambient": [1e39, 0, 0]}})";
  expectError(gltf(parts), ErrorKind::BadScene, "scenes[0].extras.illum.ambient: expected");
  parts.sceneExtras.clear();
  parts.extraNodes =
      R"(, {"translation": [0, 4, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}})";
  parts.top = R"(, "extensions": {"KHR_lights_punctual": {"lights": [
      {"type": "point", "intensity": 1e39}]}})";
  expectError(gltf(parts), ErrorKind::BadValue, "light 0 (''): colour times intensity is 1e+39");
  parts.extraNodes =
      R"(, {"translation": [1e39, 4, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}})";
  parts.top = R"(, "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point"}]}})";
  expectError(gltf(parts), ErrorKind::BadValue, "light 0 (''): its position has a coordinate");
  // Each value in range, their product not: k_s f(n) I_in overflows float.
  parts.extraNodes =
      R"(, {"translation": [0, 4, 0], "extensions": {"KHR_lights_punctual": {"light": 0}}})";
  parts.top = R"(, "extensions": {"KHR_lights_punctual": {"lights": [
      {"type": "point", "intensity": 1e30}]}})";
  parts.material = R"({"extras": {"illum": {"k_specular": 1, "shininess": 1e20}}})";
  expectError(gltf(parts), ErrorKind::BadValue, "materials[0]: its brightest value");
}

}  // namespace
}  // namespace illum
