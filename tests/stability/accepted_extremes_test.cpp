// SPDX-License-Identifier: MIT
// "No NaN or Inf reaches a pixel for any input the loader accepts", as a property: every field
// that reaches the GPU, set to the extremes of float and of illum's own limits in a real scene
// file, is either refused as bad input or renders finite with every program (in an RGBA32F
// target, which would keep a NaN or an Inf that an 8-bit one hides).
#include "gl_support.h"
#include "scene/gltf_loader.h"
#include "scene/scene.h"
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>

namespace illum {
namespace {

using Json = nlohmann::json;

struct Extreme {
  std::string field;  // what the test names on failure
  std::function<void(Json&, double)> set;
};

std::vector<Extreme> extremes() {
  const auto illumOf = [](Json& gltf) -> Json& { return gltf["materials"][0]["extras"]["illum"]; };
  const auto lightOf = [](Json& gltf) -> Json& {
    return gltf["extensions"]["KHR_lights_punctual"]["lights"][0];
  };
  const auto perspective = [](Json& gltf) -> Json& { return gltf["cameras"][0]["perspective"]; };
  return {
      {"k_ambient", [=](Json& g, double v) { illumOf(g)["k_ambient"] = v; }},
      {"k_diffuse", [=](Json& g, double v) { illumOf(g)["k_diffuse"] = v; }},
      {"k_specular", [=](Json& g, double v) { illumOf(g)["k_specular"] = v; }},
      {"shininess", [=](Json& g, double v) { illumOf(g)["shininess"] = v; }},
      {"ambient",
       [](Json& g, double v) {
         g["scenes"][0]["extras"]["illum"]["ambient"] = {v, v, v};
       }},
      {"light intensity", [=](Json& g, double v) { lightOf(g)["intensity"] = v; }},
      {"light colour",
       [=](Json& g, double v) {
         lightOf(g)["color"] = {v, v, v};
       }},
      {"light position",
       [](Json& g, double v) {
         g["nodes"][1]["translation"] = {v, v, v};
       }},
      {"light position, negative",
       [](Json& g, double v) {
         g["nodes"][1]["translation"] = {-v, -v, -v};
       }},
      {"mesh scale",
       [](Json& g, double v) {
         g["nodes"][0]["scale"] = {v, v, v};
       }},
      {"mesh translation",
       [](Json& g, double v) {
         g["nodes"][0]["translation"] = {0, 0, -v};
       }},
      {"camera position", [](Json& g, double v) { g["nodes"][2]["matrix"][14] = v; }},
      {"camera yfov", [=](Json& g, double v) { perspective(g)["yfov"] = v; }},
      {"camera znear", [=](Json& g, double v) { perspective(g)["znear"] = v; }},
      {"camera zfar", [=](Json& g, double v) { perspective(g)["zfar"] = v; }},
      // Products, each factor within its own limit: what the shaders multiply together.
      {"k_specular times a bright light",
       [=](Json& g, double v) {
         lightOf(g)["intensity"] = 1e20;
         illumOf(g)["k_specular"] = v;
       }},
      {"k_ambient times a bright ambient",
       [=](Json& g, double v) {
         g["scenes"][0]["extras"]["illum"]["ambient"] = {1e20, 1e20, 1e20};
         illumOf(g)["k_ambient"] = v;
       }},
      {"shininess under a large k_specular",
       [=](Json& g, double v) {
         illumOf(g)["k_specular"] = 1e29;
         illumOf(g)["shininess"] = v;
       }},
  };
}

// Float's edges and illum's limits, both sides of each, and the small end.
const double kValues[] = {0.0,  1e-45, 1e-38, 1e-30, 1e-7,   1e7,    1e18, 1e19,
                          1e30, 1e31,  1e37,  1e38,  3.4e38, 3.5e38, 1e39, 1e300};

class AcceptedExtremes : public ::testing::TestWithParam<int> {};

TEST_P(AcceptedExtremes, AreRefusedOrRenderFinite) {
  const Extreme extreme = extremes()[std::size_t(GetParam())];
  const Json base = Json::parse(test::fileBytes(test::sourceDir() / "assets/coarse-sphere.gltf"));
  std::size_t accepted = 0;
  for (double value : kValues) {
    Json gltf = base;
    extreme.set(gltf, value);
    auto scene = parseGltfScene(gltf.dump(), test::sourceDir() / "assets", "extreme.gltf");
    if (!scene) {
      // Refused: as bad input, with one line naming the file.
      const ErrorKind kind = scene.error().kind;
      EXPECT_TRUE(kind == ErrorKind::BadValue || kind == ErrorKind::BadScene)
          << extreme.field << " = " << value << ": " << scene.error().line();
      continue;
    }
    ++accepted;
    const Camera camera = sceneCamera(*scene);
    for (ShadingModel model : kAllShadingModels) {
      const std::vector<float> pixels = test::renderRgba32F(*scene, camera, model, 33, 25);
      std::size_t nonFinite = 0;
      for (float v : pixels) nonFinite += std::isfinite(v) ? 0 : 1;
      EXPECT_EQ(nonFinite, 0u) << extreme.field << " = " << value << " was accepted, and "
                               << nameOf(model) << " drew " << nonFinite << " non-finite values";
    }
  }
  EXPECT_GT(accepted, 0u) << extreme.field << ": no value was accepted, so nothing was tested";
}

INSTANTIATE_TEST_SUITE_P(EveryField, AcceptedExtremes, ::testing::Range(0, int(extremes().size())),
                         [](const auto& test) {
                           std::string name = extremes()[std::size_t(test.param)].field;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace illum
