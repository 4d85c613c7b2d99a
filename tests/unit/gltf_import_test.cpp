// SPDX-License-Identifier: MIT
// Hand-made glTF files for each accessor form, GLB, external buffers, every path-escape
// attempt, normal repair, and the writer's round trip.
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"
#include "scene/gltf_writer.h"
#include "scene/lecture_assets.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

namespace illum {
namespace {

// Builds a glTF with one triangle primitive whose accessors are described by the test.
class GltfBuilder {
 public:
  // Appends raw bytes (padded to 4), returns the bufferView index.
  int view(const void* data, std::size_t length, std::size_t stride = 0) {
    const std::size_t offset = bytes_.size();
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + length);
    while (bytes_.size() % 4) bytes_.push_back(0);
    views_.push_back(R"({"buffer": 0, "byteOffset": )" + std::to_string(offset) +
                     R"(, "byteLength": )" + std::to_string(length) +
                     (stride ? R"(, "byteStride": )" + std::to_string(stride) : "") + "}");
    return int(views_.size()) - 1;
  }
  int accessor(const std::string& json) {
    accessors_.push_back(json);
    return int(accessors_.size()) - 1;
  }
  std::string primitive;  // the primitive object

  std::string json(const std::string& bufferUri = "") const {
    std::string out = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "scene": 0,
      "nodes": [{"mesh": 0}], "meshes": [{"primitives": [)" +
                      primitive + "]}]";
    out += R"(, "buffers": [{"byteLength": )" + std::to_string(bytes_.size()) +
           (bufferUri.empty() ? std::string() : R"(, "uri": ")" + bufferUri + "\"") + "}]";
    out += R"(, "bufferViews": [)" + list(views_) + "]";
    out += R"(, "accessors": [)" + list(accessors_) + "]}";
    return out;
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  static std::string list(const std::vector<std::string>& items) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
    return out;
  }
  std::vector<std::uint8_t> bytes_;
  std::vector<std::string> views_, accessors_;
};

class GltfImport : public ::testing::Test {
 protected:
  // Writes builder's JSON with its buffer in model.bin beside it.
  Expected<Scene> load(const GltfBuilder& builder) {
    std::ofstream(scratch_ / "model.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(builder.bytes().data()),
               std::streamsize(builder.bytes().size()));
    std::ofstream(scratch_ / "model.gltf") << builder.json("model.bin");
    return loadGltfScene(scratch_ / "model.gltf");
  }
  test::ScratchDir scratch_;
};

const float kTriangle[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};

void expectTriangle(const Scene& scene) {
  ASSERT_EQ(scene.meshes.size(), 1u);
  const Mesh& mesh = scene.meshes[0];
  ASSERT_EQ(mesh.positions.size(), 3u);
  EXPECT_EQ(mesh.positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(mesh.positions[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST_F(GltfImport, EveryIndexComponentType) {
  for (int componentType : {5121, 5123, 5125}) {
    GltfBuilder b;
    const int positions = b.view(kTriangle, sizeof kTriangle);
    const std::uint8_t u8[] = {0, 1, 2};
    const std::uint16_t u16[] = {0, 1, 2};
    const std::uint32_t u32[] = {0, 1, 2};
    const int indices = componentType == 5121   ? b.view(u8, 3)
                        : componentType == 5123 ? b.view(u16, 6)
                                                : b.view(u32, 12);
    b.accessor(R"({"bufferView": )" + std::to_string(positions) +
               R"(, "componentType": 5126, "count": 3, "type": "VEC3"})");
    b.accessor(R"({"bufferView": )" + std::to_string(indices) + R"(, "componentType": )" +
               std::to_string(componentType) + R"(, "count": 3, "type": "SCALAR"})");
    b.primitive = R"({"attributes": {"POSITION": 0}, "indices": 1})";
    auto scene = load(b);
    ASSERT_TRUE(scene) << componentType << ": " << scene.error().line();
    expectTriangle(*scene);
  }
}

TEST_F(GltfImport, NoIndicesAndNormalizedIntegerPositions) {
  GltfBuilder b;
  // Normalized signed bytes: 127 -> 1, and -128 clamps to -1 as the spec says.
  const std::int8_t positions[] = {0, 0, 0, 0, 127, 0, 0, 0, 0, 127, 0, 0, -128, 0, 0, 0};
  b.view(positions, sizeof positions, 4);
  b.accessor(
      R"({"bufferView": 0, "componentType": 5120, "normalized": true, "count": 4, "type": "VEC3"})");
  b.primitive = R"({"attributes": {"POSITION": 0}, "mode": 4})";
  auto scene = load(b);
  ASSERT_TRUE(scene) << scene.error().line();
  const Mesh& mesh = scene->meshes[0];
  EXPECT_EQ(mesh.positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(mesh.positions[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(mesh.positions[3], glm::vec3(-1, 0, 0));
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));  // the 4th vertex is no triangle
}

// Position, normal, position, normal, ... with an unused float after each pair: 28 bytes a
// vertex.
std::vector<float> interleavedTriangle() {
  std::vector<float> interleaved;
  for (int v = 0; v < 3; ++v) {
    interleaved.insert(interleaved.end(), kTriangle + 3 * v, kTriangle + 3 * v + 3);
    interleaved.insert(interleaved.end(), {0.0f, 0.0f, 1.0f, 99.0f});
  }
  return interleaved;
}

TEST_F(GltfImport, InterleavedAttributesWithAByteStride) {
  GltfBuilder b;
  const std::vector<float> interleaved = interleavedTriangle();
  b.view(interleaved.data(), interleaved.size() * 4, 28);
  b.accessor(R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"})");
  b.accessor(
      R"({"bufferView": 0, "byteOffset": 12, "componentType": 5126, "count": 3, "type": "VEC3"})");
  b.primitive = R"({"attributes": {"POSITION": 0, "NORMAL": 1}})";
  auto scene = load(b);
  ASSERT_TRUE(scene) << scene.error().line();
  expectTriangle(*scene);
  EXPECT_EQ(scene->meshes[0].normals[2], glm::vec3(0, 0, 1));
  EXPECT_TRUE(scene->warnings.empty());
}

// The bound of an interleaved accessor is in strides: 3 vertices of 28 bytes hold 3 elements,
// not the 6 that 84 / 12 would allow (reading the 4th from 12 bytes past the view).
TEST_F(GltfImport, AnInterleavedAccessorMustEndInsideItsViewCountedInStrides) {
  GltfBuilder b;
  const std::vector<float> interleaved = interleavedTriangle();
  b.view(interleaved.data(), interleaved.size() * 4, 28);
  const float more[] = {5, 5, 5, 5, 5, 5, 5};  // what an over-read would find next
  b.view(more, sizeof more);
  b.accessor(R"({"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"})");
  b.primitive = R"({"attributes": {"POSITION": 0}})";
  auto scene = load(b);
  ASSERT_FALSE(scene) << "an accessor of 4 strided elements was read from a view of 3";
  EXPECT_NE(scene.error().message.find("accessors[0]: 4 elements exceed bufferViews[0]"),
            std::string::npos)
      << scene.error().line();
}

TEST_F(GltfImport, SparseAccessorOverridesAndReplacesAZeroBase) {
  GltfBuilder b;
  const float base[] = {0, 0, 0, 5, 5, 5, 0, 1, 0};
  const std::uint16_t sparseIndices[] = {1};
  const float sparseValues[] = {1, 0, 0};
  b.view(base, sizeof base);
  b.view(sparseIndices, sizeof sparseIndices);
  b.view(sparseValues, sizeof sparseValues);
  b.accessor(R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
    "sparse": {"count": 1, "indices": {"bufferView": 1, "componentType": 5123},
               "values": {"bufferView": 2}}})");
  b.primitive = R"({"attributes": {"POSITION": 0}})";
  auto scene = load(b);
  ASSERT_TRUE(scene) << scene.error().line();
  expectTriangle(*scene);
}

TEST_F(GltfImport, StripsAndFansBecomeCounterClockwiseTriangles) {
  const float square[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  for (auto [mode, expected] : {std::pair{5, std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}},
                                {6, std::vector<std::uint32_t>{0, 1, 3, 0, 3, 2}}}) {
    GltfBuilder b;
    b.view(square, sizeof square);
    const std::uint16_t order[] = {0, 1, 3, 2};  // a fan around the square
    const std::uint16_t strip[] = {0, 1, 2, 3};
    b.view(mode == 6 ? order : strip, 8);
    b.accessor(R"({"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"})");
    b.accessor(R"({"bufferView": 1, "componentType": 5123, "count": 4, "type": "SCALAR"})");
    b.primitive =
        R"({"attributes": {"POSITION": 0}, "indices": 1, "mode": )" + std::to_string(mode) + "}";
    auto scene = load(b);
    ASSERT_TRUE(scene) << scene.error().line();
    EXPECT_EQ(scene->meshes[0].indices, expected) << "mode " << mode;
    for (const glm::vec3& n : scene->meshes[0].normals) EXPECT_EQ(n, glm::vec3(0, 0, 1)) << mode;
  }
}

TEST_F(GltfImport, PointsAndLinesAreSkippedWithAWarning) {
  GltfBuilder b;
  b.view(kTriangle, sizeof kTriangle);
  b.accessor(R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"})");
  b.primitive = R"({"attributes": {"POSITION": 0}, "mode": 1})";
  auto scene = load(b);
  ASSERT_TRUE(scene) << scene.error().line();
  EXPECT_TRUE(scene->draws.empty());
  EXPECT_NE(scene->warnings[0].find("points and lines are not lit surfaces; skipped"),
            std::string::npos);
}

TEST_F(GltfImport, DegenerateNormalsAreRepairedFromTheFaces) {
  GltfBuilder b;
  // Two triangles sharing an edge, one of them with zero area; the zero normals must be
  // recomputed, and the zero-area face must not tilt them.
  const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0};
  const float normals[] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const std::uint16_t indices[] = {0, 1, 2, 0, 1, 3};
  b.view(positions, sizeof positions);
  b.view(normals, sizeof normals);
  b.view(indices, sizeof indices);
  b.accessor(R"({"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"})");
  b.accessor(R"({"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"})");
  b.accessor(R"({"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"})");
  b.primitive = R"({"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2})";
  auto scene = load(b);
  ASSERT_TRUE(scene) << scene.error().line();
  const Mesh& mesh = scene->meshes[0];
  EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(mesh.normals[1], glm::vec3(0, 0, 1));
  EXPECT_EQ(mesh.normals[3], glm::vec3(0, 0, 0));  // only on the degenerate face: no direction
  EXPECT_NE(scene->warnings[0].find("zero or non-finite normals; recomputed"), std::string::npos);
}

TEST_F(GltfImport, NonFinitePositionsAreRejected) {
  GltfBuilder b;
  const float positions[] = {0, 0, 0, 1, 0, 0, 0, std::numeric_limits<float>::infinity(), 0};
  b.view(positions, sizeof positions);
  b.accessor(R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"})");
  b.primitive = R"({"attributes": {"POSITION": 0}})";
  auto scene = load(b);
  ASSERT_FALSE(scene);
  EXPECT_EQ(scene.error().message, "accessors[0]: position is not finite");
}

TEST_F(GltfImport, OutOfRangeIndexNamesTheAccessor) {
  GltfBuilder b;
  b.view(kTriangle, sizeof kTriangle);
  const std::uint16_t indices[] = {0, 1, 3};
  b.view(indices, sizeof indices);
  b.accessor(R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"})");
  b.accessor(R"({"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"})");
  b.primitive = R"({"attributes": {"POSITION": 0}, "indices": 1})";
  auto scene = load(b);
  ASSERT_FALSE(scene);
  EXPECT_EQ(scene.error().message, "accessors[1]: index 3 at 2 exceeds the vertex count 3");
}

TEST_F(GltfImport, GlbWithItsBinaryChunk) {
  GltfBuilder b;
  b.view(kTriangle, sizeof kTriangle);
  b.accessor(R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"})");
  b.primitive = R"({"attributes": {"POSITION": 0}})";
  std::string json = b.json();
  while (json.size() % 4) json += ' ';
  std::vector<std::uint8_t> glb;
  const auto put32 = [&glb](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) glb.push_back(std::uint8_t(v >> (8 * i)));
  };
  const std::vector<std::uint8_t>& bin = b.bytes();
  put32(0x46546C67);  // "glTF"
  put32(2);
  put32(std::uint32_t(12 + 8 + json.size() + 8 + bin.size()));
  put32(std::uint32_t(json.size()));
  put32(0x4E4F534A);  // "JSON"
  glb.insert(glb.end(), json.begin(), json.end());
  put32(std::uint32_t(bin.size()));
  put32(0x004E4942);  // "BIN"
  glb.insert(glb.end(), bin.begin(), bin.end());
  std::ofstream(scratch_ / "model.glb", std::ios::binary)
      .write(reinterpret_cast<const char*>(glb.data()), std::streamsize(glb.size()));
  auto scene = loadGltfScene(scratch_ / "model.glb");
  ASSERT_TRUE(scene) << scene.error().line();
  expectTriangle(*scene);
}

class PathEscape : public GltfImport {
 protected:
  void expectRefused(const std::string& uri, const std::string& messagePart) {
    GltfBuilder b;
    b.view(kTriangle, sizeof kTriangle);
    b.accessor(R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"})");
    b.primitive = R"({"attributes": {"POSITION": 0}})";
    std::filesystem::create_directories(scratch_ / "model");
    std::ofstream(scratch_ / "model" / "scene.gltf") << b.json(uri);
    auto scene = loadGltfScene(scratch_ / "model" / "scene.gltf");
    ASSERT_FALSE(scene) << uri << " was read";
    EXPECT_EQ(exitCodeFor(scene.error().kind), 2);
    EXPECT_NE(scene.error().message.find(messagePart), std::string::npos)
        << uri << ": " << scene.error().line();
  }
  void SetUp() override {
    std::ofstream(scratch_ / "secret.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(kTriangle), sizeof kTriangle);
  }
};

TEST_F(PathEscape, DotDotIsRefused) {
  expectRefused("../secret.bin", "outside the model's folder");
}

TEST_F(PathEscape, DotDotInsideAPathIsRefused) {
  std::filesystem::create_directories(scratch_ / "model" / "sub");
  expectRefused("sub/../../secret.bin", "outside the model's folder");
}

TEST_F(PathEscape, AbsolutePathIsRefused) {
  expectRefused((scratch_ / "secret.bin").string(), "");
}

TEST_F(PathEscape, SymbolicLinkOutIsRefused) {
  std::filesystem::create_directories(scratch_ / "model");
  std::filesystem::create_symlink(scratch_ / "secret.bin", scratch_ / "model" / "link.bin");
  expectRefused("link.bin", "outside the model's folder");
}

TEST_F(PathEscape, HomeExpansionIsNotPerformed) {
  expectRefused("~/secret.bin", "not found");
}

TEST_F(PathEscape, DataUriWithTheWrongLengthIsRefused) {
  expectRefused("data:application/octet-stream;base64,AAAA", "");
}

TEST_F(GltfImport, ExternalBufferInsideTheFolderIsRead) {
  GltfBuilder b;
  b.view(kTriangle, sizeof kTriangle);
  b.accessor(R"({"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"})");
  b.primitive = R"({"attributes": {"POSITION": 0}})";
  auto scene = load(b);  // model.bin beside model.gltf
  ASSERT_TRUE(scene) << scene.error().line();
  expectTriangle(*scene);
}

TEST(GltfWriter, RoundTripsEveryValueExactly) {
  test::ScratchDir scratch;
  Scene scene = defaultScene();
  scene.ambient = {0.1, 0.2, 0.30000000000000004};
  scene.materials[1].constants.shininess = 1.0 / 3.0;
  scene.materials[1].constants.normalized = false;
  scene.materials[0].doubleSided = true;
  scene.materials[0].reference.reset();  // "either"; materials[1] keeps the default, Phong
  scene.materials[0].constants.form = {true, false};
  scene.materials[1].constants.form = {false, true};
  scene.lights[1].intensity = 0.1 + 0.2;
  scene.lights[1].range = 7.5;
  scene.lightFalloff = LightFalloff::Gltf;
  Light spot("spot", {1, 2, 3}, {1, 1, 1}, 2.0);
  spot.type = lighting::LightType::Spot;
  spot.directionWorld = glm::normalize(glm::dvec3(0.3, -1.0, 0.2));
  spot.innerConeAngle = 0.1;
  spot.outerConeAngle = 0.7;
  Light sun("sun", {0, 0, 0}, {1, 0.9, 0.8}, 3.0);
  sun.type = lighting::LightType::Directional;
  sun.directionWorld = {0.0, 0.0, 1.0};  // opposite the node's -Z: the rotation's hard case
  scene.lights.push_back(spot);
  scene.lights.push_back(sun);
  ASSERT_TRUE(writeGltfScene(scratch / "s.gltf", scene, "test"));
  auto loaded = loadGltfScene(scratch / "s.gltf");
  ASSERT_TRUE(loaded) << loaded.error().line();
  EXPECT_TRUE(loaded->warnings.empty()) << loaded->warnings[0];
  EXPECT_EQ(loaded->ambient, scene.ambient);
  ASSERT_EQ(loaded->materials.size(), scene.materials.size());
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const auto &a = scene.materials[i], &b = loaded->materials[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.doubleSided, b.doubleSided);
    EXPECT_EQ(a.constants.baseColor, b.constants.baseColor);
    EXPECT_EQ(a.constants.kAmbient, b.constants.kAmbient);
    EXPECT_EQ(a.constants.kDiffuse, b.constants.kDiffuse);
    EXPECT_EQ(a.constants.kSpecular, b.constants.kSpecular);
    EXPECT_EQ(a.constants.shininess, b.constants.shininess);
    EXPECT_EQ(a.constants.normalized, b.constants.normalized);
    EXPECT_TRUE(a.constants.form == b.constants.form);
    EXPECT_EQ(a.reference, b.reference);
  }
  ASSERT_EQ(loaded->lights.size(), scene.lights.size());
  for (std::size_t j = 0; j < scene.lights.size(); ++j) {
    EXPECT_EQ(loaded->lights[j].name, scene.lights[j].name);
    EXPECT_EQ(loaded->lights[j].positionWorld, scene.lights[j].positionWorld);
    EXPECT_EQ(loaded->lights[j].color, scene.lights[j].color);
    EXPECT_EQ(loaded->lights[j].intensity, scene.lights[j].intensity);
    EXPECT_EQ(loaded->lights[j].type, scene.lights[j].type);
    EXPECT_EQ(loaded->lights[j].range, scene.lights[j].range);
    EXPECT_EQ(loaded->lights[j].innerConeAngle, scene.lights[j].innerConeAngle);
    EXPECT_EQ(loaded->lights[j].outerConeAngle, scene.lights[j].outerConeAngle);
    EXPECT_NEAR(glm::distance(loaded->lights[j].directionWorld, scene.lights[j].directionWorld),
                0.0, 1e-12)
        << scene.lights[j].name;
  }
  EXPECT_EQ(loaded->lightFalloff, LightFalloff::Gltf);
  ASSERT_EQ(loaded->draws.size(), scene.draws.size());
  for (std::size_t d = 0; d < scene.draws.size(); ++d) {
    EXPECT_EQ(loaded->draws[d].worldFromLocal, scene.draws[d].worldFromLocal);
    const Mesh &a = scene.meshes[scene.draws[d].mesh], &b = loaded->meshes[loaded->draws[d].mesh];
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.indices, b.indices);
  }
  ASSERT_TRUE(loaded->camera);
  EXPECT_EQ(loaded->camera->yfov, scene.camera->yfov);
  EXPECT_EQ(loaded->camera->znear, scene.camera->znear);
  EXPECT_EQ(loaded->camera->zfar, scene.camera->zfar);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(loaded->camera->worldFromCamera[c][r], scene.camera->worldFromCamera[c][r],
                  1e-15);
}

TEST(LectureAssets, RegeneratingReproducesTheCommittedFiles) {
  const auto assets = lectureAssets();
  EXPECT_EQ(assets.size(), 6u);
  for (const LectureAsset& asset : assets) {
    const auto committed = test::sourceDir() / "assets" / asset.fileName;
    ASSERT_TRUE(std::filesystem::exists(committed)) << committed << ": run illum make-assets";
    EXPECT_TRUE(gltfText(asset.scene, "illum make-assets") == test::fileBytes(committed))
        << asset.fileName << " differs from what `illum make-assets` writes now";
  }
  EXPECT_TRUE(lectureAssetsReadme() == test::fileBytes(test::sourceDir() / "assets/README.md"));
}

}  // namespace
}  // namespace illum
