// SPDX-License-Identifier: MIT
// glTF's base colour inputs as the reader takes them (docs/model.md, section 7): the texture's
// image from a data URI, a file beside the scene or a bufferView, PNG or JPEG, its sampler,
// TEXCOORD_n and COLOR_0; the writer keeps them; and each broken or oversized one is refused
// with the element named, within the budgets.
#include "image/png.h"
#include "scene/gltf_loader.h"
#include "scene/gltf_writer.h"
#include "scene/shapes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <jpeglib.h>
#include <cstdio>

#include <algorithm>
#include <fstream>
#include <regex>

namespace illum {
namespace {

// A 2x2 texture: red, green, blue, white, as sRGB bytes.
Texture smallTexture() {
  Texture texture;
  texture.width = texture.height = 2;
  texture.rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  texture.magFilter = 0x2600;  // NEAREST
  texture.minFilter = 0x2601;  // LINEAR
  texture.wrapS = 0x812F;      // CLAMP_TO_EDGE
  texture.wrapT = 0x8370;      // MIRRORED_REPEAT
  return texture;
}

Scene texturedScene() {
  Scene scene;
  scene.textures.push_back(smallTexture());
  Mesh quad = grid(2.0, 1);
  for (const glm::vec3& p : quad.positions) {
    quad.texCoords.push_back({(p.x + 1.0f) / 2.0f, (p.z + 1.0f) / 2.0f});
    quad.colors.push_back({0.25f, 0.5f, 1.0f, 1.0f});
  }
  scene.meshes.push_back(quad);
  Material material;
  material.name = "textured";
  material.baseColorTexture = 0;
  scene.materials.push_back(material);
  scene.draws.push_back({0, 0, glm::dmat4(1.0)});
  return scene;
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// The scene's glTF with its one image's data URI replaced by `uri`.
std::string withImageUri(const std::string& gltf, const std::string& uri) {
  return std::regex_replace(gltf, std::regex(R"("uri": "data:image/png;base64,[^"]*")"),
                            "\"uri\": \"" + uri + "\"");
}

// A JPEG of noise (so that its scan is long enough to be cut inside), or of one value.
struct JpegKind {
  J_COLOR_SPACE space = JCS_RGB;
  int components = 3;
  bool progressive = false;
  bool noise = false;
};

std::vector<std::uint8_t> encodeJpeg(int width, int height, std::uint8_t value,
                                     JpegKind kind = {}) {
  jpeg_compress_struct info;
  jpeg_error_mgr errors;
  info.err = jpeg_std_error(&errors);
  jpeg_create_compress(&info);
  unsigned char* out = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&info, &out, &size);
  info.image_width = JDIMENSION(width);
  info.image_height = JDIMENSION(height);
  info.input_components = kind.components;
  info.in_color_space = kind.space;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, 100, TRUE);
  if (kind.progressive) jpeg_simple_progression(&info);
  jpeg_start_compress(&info, TRUE);
  std::vector<std::uint8_t> row(std::size_t(width) * kind.components, value);
  std::uint32_t state = 7;
  while (info.next_scanline < info.image_height) {
    if (kind.noise)
      for (std::uint8_t& sample : row)
        sample = std::uint8_t((state = state * 1664525u + 1013904223u) >> 24);
    JSAMPROW pointer = row.data();
    jpeg_write_scanlines(&info, &pointer, 1);
  }
  jpeg_finish_compress(&info);
  std::vector<std::uint8_t> bytes(out, out + size);
  jpeg_destroy_compress(&info);
  std::free(out);
  return bytes;
}

class GltfTextures : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(writeGltfScene(scratch_ / "scene.gltf", texturedScene(), "test"));
    text_ = readText(scratch_ / "scene.gltf");
  }
  Expected<Scene> loadText(const std::string& text, const std::string& name = "t.gltf") {
    std::ofstream(scratch_ / name) << text;
    return loadGltfScene(scratch_ / name);
  }
  std::string refusal(const std::string& text) {
    auto scene = loadText(text);
    return scene ? std::string("accepted") : scene.error().message;
  }
  test::ScratchDir scratch_;
  std::string text_;
};

TEST_F(GltfTextures, TheWriterKeepsTextureSamplerCoordinatesAndColours) {
  auto scene = loadGltfScene(scratch_ / "scene.gltf");
  ASSERT_TRUE(scene) << scene.error().line();
  EXPECT_TRUE(scene->warnings.empty()) << scene->warnings[0];
  ASSERT_EQ(scene->textures.size(), 1u);
  const Texture &read = scene->textures[0], expected = smallTexture();
  EXPECT_EQ(read.width, 2);
  EXPECT_EQ(read.height, 2);
  EXPECT_EQ(read.rgba, expected.rgba);
  EXPECT_EQ(read.magFilter, expected.magFilter);
  EXPECT_EQ(read.minFilter, expected.minFilter);
  EXPECT_EQ(read.wrapS, expected.wrapS);
  EXPECT_EQ(read.wrapT, expected.wrapT);
  ASSERT_EQ(scene->materials.size(), 1u);
  EXPECT_EQ(scene->materials[0].baseColorTexture, std::optional<std::size_t>(0));
  const Mesh &mesh = scene->meshes[0], original = texturedScene().meshes[0];
  EXPECT_EQ(mesh.texCoords, original.texCoords);
  EXPECT_EQ(mesh.colors, original.colors);
}

TEST_F(GltfTextures, AnImageFileBesideTheSceneIsRead) {
  writeBytes(scratch_ / "checker.png", encodePng({2, 2, smallTexture().rgba}, true));
  auto scene = loadText(withImageUri(text_, "checker.png"));
  ASSERT_TRUE(scene) << scene.error().line();
  ASSERT_EQ(scene->textures.size(), 1u);
  EXPECT_EQ(scene->textures[0].rgba, smallTexture().rgba);
}

TEST_F(GltfTextures, AJpegInABufferViewIsDecoded) {
  // The JPEG in a second buffer, through a bufferView after the writer's own, as an exporter
  // that packs images into its .bin lays it out.
  const std::vector<std::uint8_t> jpeg = encodeJpeg(16, 8, 200);
  writeBytes(scratch_ / "image.bin", jpeg);
  std::smatch views;
  ASSERT_TRUE(std::regex_search(text_, views, std::regex(R"re("bufferViews": \[([^\]]*)\])re")));
  const std::size_t viewCount = std::size_t(std::count(views[1].first, views[1].second, '{'));
  std::string text = std::regex_replace(
      text_, std::regex(R"re("uri": "data:image/png;base64,[^"]*")re"),
      "\"bufferView\": " + std::to_string(viewCount) + ", \"mimeType\": \"image/jpeg\"");
  text = std::regex_replace(
      text, std::regex(R"re("bufferViews": \[)re"),
      "\"bufferViews\": [{\"buffer\": 1, \"byteLength\": " + std::to_string(jpeg.size()) + "},");
  // ... which must come last: move the new view to the end of the list.
  const std::string added = "{\"buffer\": 1, \"byteLength\": " + std::to_string(jpeg.size()) + "},";
  const std::size_t at = text.find(added);
  ASSERT_NE(at, std::string::npos);
  text.erase(at, added.size());
  const std::size_t close = text.find("]", text.find("\"bufferViews\""));
  text.insert(close, ", " + added.substr(0, added.size() - 1));
  text = std::regex_replace(text, std::regex(R"re("buffers": \[(\{[^\]]*\}))re"),
                            "\"buffers\": [$1, {\"byteLength\": " + std::to_string(jpeg.size()) +
                                ", \"uri\": \"image.bin\"}");
  auto scene = loadText(text);
  ASSERT_TRUE(scene) << scene.error().line() << "\n" << text.substr(0, 2000);
  ASSERT_EQ(scene->textures.size(), 1u);
  EXPECT_EQ(scene->textures[0].width, 16);
  EXPECT_EQ(scene->textures[0].height, 8);
  EXPECT_NEAR(scene->textures[0].rgba[0], 200, 1);  // quality 100
  EXPECT_EQ(scene->textures[0].rgba[3], 255);
  // A view beyond its buffer is refused, not read past the end.
  const std::string tooLong = std::regex_replace(
      text, std::regex("\"byteLength\": " + std::to_string(jpeg.size()) + "\\}\\]"),
      "\"byteLength\": " + std::to_string(jpeg.size() + 100) + "}]");
  ASSERT_NE(tooLong, text);
  EXPECT_EQ(refusal(tooLong),
            "images[0]: bufferViews[" + std::to_string(viewCount) + "] lies outside its buffer");
}

TEST_F(GltfTextures, BrokenImagesAreRefusedWithTheImageNamed) {
  std::vector<std::uint8_t> png = encodePng({2, 2, smallTexture().rgba}, true);
  png.resize(png.size() / 2);
  writeBytes(scratch_ / "cut.png", png);
  EXPECT_EQ(refusal(withImageUri(text_, "cut.png")).rfind("images[0]: corrupt PNG: ", 0), 0u)
      << refusal(withImageUri(text_, "cut.png"));
  writeBytes(scratch_ / "text.png", {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'});
  EXPECT_EQ(refusal(withImageUri(text_, "text.png")),
            "images[0]: neither a PNG nor a JPEG (glTF allows only these)");
  std::vector<std::uint8_t> jpeg = encodeJpeg(8, 8, 100);
  jpeg.resize(40);
  writeBytes(scratch_ / "cut.jpg", jpeg);
  EXPECT_EQ(refusal(withImageUri(text_, "cut.jpg")).rfind("images[0]: corrupt JPEG: ", 0), 0u)
      << refusal(withImageUri(text_, "cut.jpg"));
  EXPECT_EQ(refusal(withImageUri(text_, "missing.png")).rfind("images[0]: no image data", 0), 0u)
      << refusal(withImageUri(text_, "missing.png"));
}

TEST_F(GltfTextures, AJpegCutInsideItsScanIsRefusedLikeACutPng) {
  for (const JpegKind kind : {JpegKind{JCS_RGB, 3, false, true}, JpegKind{JCS_RGB, 3, true, true},
                              JpegKind{JCS_GRAYSCALE, 1, false, true}}) {
    std::vector<std::uint8_t> jpeg = encodeJpeg(64, 64, 0, kind);
    jpeg.resize(jpeg.size() * 3 / 5);
    writeBytes(scratch_ / "cut.jpg", jpeg);
    EXPECT_EQ(refusal(withImageUri(text_, "cut.jpg")),
              "images[0]: corrupt JPEG: cut short: the data ends before the image does")
        << "progressive " << kind.progressive << ", components " << kind.components;
  }
  writeBytes(scratch_ / "cmyk.jpg", encodeJpeg(8, 8, 100, JpegKind{JCS_CMYK, 4}));
  EXPECT_EQ(refusal(withImageUri(text_, "cmyk.jpg"))
                .rfind("images[0]: a CMYK JPEG, which illum "
                       "does not decode",
                       0),
            0u)
      << refusal(withImageUri(text_, "cmyk.jpg"));
}

TEST_F(GltfTextures, AnImageBeyondTheTexelBudgetIsRefusedBeforeItIsDecoded) {
  // 8192 x 8192 = 64 Mi texels, twice the budget; only the header is read, so the test is quick
  // and nothing of that size is ever allocated.
  std::vector<std::uint8_t> bytes = encodeJpeg(8, 8, 100);
  for (std::size_t i = 2; i + 9 < bytes.size(); ++i)
    if (bytes[i] == 0xff && bytes[i + 1] == 0xc0) {  // the baseline frame header
      bytes[i + 5] = 0x20, bytes[i + 6] = 0x00;      // height 8192
      bytes[i + 7] = 0x20, bytes[i + 8] = 0x00;      // width 8192
      break;
    }
  writeBytes(scratch_ / "huge.jpg", bytes);
  EXPECT_EQ(refusal(withImageUri(text_, "huge.jpg")),
            "images[0]: 8192x8192 pixels, more than the 33554432 texels left of illum's budget "
            "of 33554432 per scene");
}

TEST_F(GltfTextures, SamplersAndCoordinateSetsAreChecked) {
  EXPECT_EQ(refusal(std::regex_replace(text_, std::regex(R"("magFilter": 9728)"),
                                       R"("magFilter": 1234)")),
            "samplers[0].magFilter: 1234 is not a value glTF allows");
  EXPECT_EQ(refusal(std::regex_replace(text_, std::regex(R"("wrapS": 33071)"), R"("wrapS": 7)")),
            "samplers[0].wrapS: 7 is not a value glTF allows");
  EXPECT_EQ(refusal(std::regex_replace(text_, std::regex(R"("baseColorTexture": \{"index": 0\})"),
                                       R"("baseColorTexture": {"index": 0, "texCoord": 1})")),
            "meshes[0].primitives[0]: its material's baseColorTexture reads TEXCOORD_1, which the "
            "primitive does not have");
  EXPECT_EQ(refusal(std::regex_replace(text_, std::regex(R"("baseColorTexture": \{"index": 0\})"),
                                       R"("baseColorTexture": {"index": 3})")),
            "materials[0].pbrMetallicRoughness.baseColorTexture: texture 3 does not exist");
}

// Found by an outside tester: each of these was accepted, and the texture silently dropped or
// read from another set.
TEST_F(GltfTextures, TexturePropertiesOfTheWrongTypeAreRefused) {
  const auto with = [&](const std::string& from, const std::string& to) {
    const std::string text = std::regex_replace(text_, std::regex(from), to);
    EXPECT_NE(text, text_) << from;
    return refusal(text);
  };
  const std::string info = R"re("baseColorTexture": \{"index": 0\})re";
  EXPECT_EQ(with(info, R"("baseColorTexture": {"index": 0, "texCoord": -1})"),
            "materials[0].pbrMetallicRoughness.baseColorTexture.texCoord: expected an index (an "
            "integer from 0 to 2147483647), got -1");
  EXPECT_EQ(with(info, R"("baseColorTexture": {"index": 0, "texCoord": 1.5})"),
            "materials[0].pbrMetallicRoughness.baseColorTexture.texCoord: expected an index (an "
            "integer from 0 to 2147483647), got 1.5");
  EXPECT_EQ(with(info, R"("baseColorTexture": {"index": -1})"),
            "materials[0].pbrMetallicRoughness.baseColorTexture.index: expected an index (an "
            "integer from 0 to 2147483647), got -1");
  EXPECT_EQ(with(info, R"("baseColorTexture": "x")"),
            "materials[0].pbrMetallicRoughness.baseColorTexture: expected an object, got a string");
  EXPECT_EQ(with(R"("magFilter": 9728)", R"("magFilter": "nearest")"),
            "samplers[0].magFilter: expected an integer, got a string");
}

TEST_F(GltfTextures, AnImageNeedsAUriOrABufferViewAndItsMimeType) {
  const auto image = std::regex(R"re(\{"uri": "data:image/png;base64,[^"]*"\})re");
  EXPECT_EQ(refusal(std::regex_replace(text_, image, "{}")),
            "images[0]: needs either a uri or a bufferView");
  EXPECT_EQ(refusal(std::regex_replace(text_, image, R"({"bufferView": 0})")),
            "images[0]: an image in a bufferView needs its mimeType");
}

TEST_F(GltfTextures, AnImageOutsideTheFolderSaysWhyItWasNotRead) {
  test::ScratchDir outside;
  writeBytes(outside / "elsewhere.png", encodePng({2, 2, smallTexture().rgba}, true));
  const std::string message = refusal(withImageUri(text_, (outside / "elsewhere.png").string()));
  EXPECT_EQ(message.rfind("images[0]: no image data ('", 0), 0u) << message;
  EXPECT_NE(message.find("was not read): it is outside the model's folder"), std::string::npos)
      << message;
}

TEST_F(GltfTextures, ColoursOutsideZeroToOneAreRefused) {
  // The writer's accessors: POSITION, NORMAL, COLOR_0, TEXCOORD_0, then the indices.
  Scene scene = texturedScene();
  scene.meshes[0].colors[2].g = 1.5f;
  ASSERT_TRUE(writeGltfScene(scratch_ / "bright.gltf", scene, "test"));
  auto loaded = loadGltfScene(scratch_ / "bright.gltf");
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().message,
            "accessors[2]: a COLOR_0 value is outside 0..1 (an integer colour must be normalized)");
}

}  // namespace
}  // namespace illum
