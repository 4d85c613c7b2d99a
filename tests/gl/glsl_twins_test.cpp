// SPDX-License-Identifier: MIT
// Each function of lighting.glsl, evaluated by the GL on a table of inputs, one pixel of an
// RGBA32F strip per input, against its C++ twin in double precision. A failure names the
// function and the input. The last test evaluates a deliberately altered library and checks
// that the comparison reports the altered function and nothing else.
#include "gl_support.h"
#include "glsl_signatures.h"
#include "lighting/lighting.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>

namespace illum {
namespace {

using glm::dvec3;
using glm::dvec4;
namespace L = lighting;

// One input: four vec3 slots a, b, c, d (w unused; the loader has glUniform3fv); each
// function reads what it needs.
struct Input {
  dvec4 a, b, c, d;
};

struct Twin {
  std::string name;
  std::string glsl;  // statements that set `result` from a, b, c, d
  std::function<dvec4(const Input&)> cpp;
};

dvec3 unit(dvec3 v) {
  return glm::normalize(v);
}

// N, L, V in a, b, c (xyz); n in d.x, the lobe in d.y. Ordinary points, then the guarded ones.
std::vector<Input> inputs() {
  std::vector<Input> list;
  const dvec3 N(0, 0, 1);
  for (double n : {0.0, 1.0, 8.0, 32.0, 128.0})
    for (dvec3 l : {dvec3(0.3, 0.2, 1), dvec3(-0.6, 0.1, 0.5), dvec3(0.1, 0.1, -1)})
      for (double lobe : {0.0, 1.0})
        list.push_back(
            {dvec4(N, 0), dvec4(unit(l), 0), dvec4(unit({-0.2, 0.3, 1}), 0), dvec4(n, lobe, 0, 0)});
  list.push_back({dvec4(N, 0), dvec4(N, 0), dvec4(-N, 0), dvec4(16, 1, 0, 0)});    // V = -L
  list.push_back({dvec4(0.0), dvec4(N, 0), dvec4(N, 0), dvec4(16, 0, 0, 0)});      // zero N
  list.push_back({dvec4(N, 0), dvec4(N, 0), dvec4(N, 0), dvec4(0.001, 0, 0, 0)});  // n -> 0
  return list;
}

L::MaterialConstants materialFor(const Input& in, const L::ModelForm& form) {
  L::MaterialConstants m;
  m.form = form;
  m.baseColor = {0.8, 0.25, 0.2};
  m.shininess = in.d.x;
  return m;
}

// The rows for the model's form `form`, which the GLSL side compiles in.
std::vector<Twin> twins(const L::ModelForm& form = {}) {
  const auto v3 = [](dvec3 v) { return dvec4(v, 0.0); };
  const auto f1 = [](double x) { return dvec4(x, 0, 0, 0); };
  const auto lobe = [](const Input& in) { return L::Lobe(int(in.d.y)); };
  // The GLSL side of illuminate: the same material and two lights as materialFor/lightsFor.
  const std::string scene =
      "IllumMaterial m = IllumMaterial(vec3(0.8, 0.25, 0.2), 0.1, 0.6, 0.3, d.x, true);\n"
      "IllumPointLight lights[ILLUM_LIGHT_ARRAY_SIZE] = IllumPointLight[ILLUM_LIGHT_ARRAY_SIZE](\n"
      "    IllumPointLight(b.xyz * 3.0, vec3(1.0)), IllumPointLight(vec3(-2, 1, 2), vec3(0.5, 0.4, "
      "0.3)));\n";
  const auto lights = [](const Input& in) {
    return std::vector<L::PointLight>{{dvec3(in.b) * 3.0, dvec3(1.0)},
                                      {dvec3(-2, 1, 2), dvec3(0.5, 0.4, 0.3)}};
  };
  // glTF's shapes, as the GLSL side builds them below: a point with falloff and a range of 4,
  // a spot (cones 0.3 and 0.6 rad) pointing between the light and the normal, a directional
  // light shining along -V. Ranges, cones and the floor of (14) all bite somewhere in inputs().
  const double coneScale = 1.0 / (std::cos(0.3) - std::cos(0.6)),
               coneOffset = -std::cos(0.6) * coneScale;
  const std::string shapes =
      "float coneScale = 1.0 / (cos(0.3) - cos(0.6)), coneOffset = -cos(0.6) * coneScale;\n"
      "IllumLightShape point = IllumLightShape(ILLUM_LIGHT_POINT, true, vec3(0, 0, -1), 4.0, "
      "0.0, 0.0);\n"
      "IllumLightShape spot = IllumLightShape(ILLUM_LIGHT_SPOT, true, normalize(-b.xyz - 0.6 * "
      "a.xyz + vec3(0, 0, 1e-3)), 0.0, coneScale, coneOffset);\n"
      "IllumLightShape sun = IllumLightShape(ILLUM_LIGHT_DIRECTIONAL, false, -c.xyz, 0.0, 0.0, "
      "0.0);\n"
      "vec3 p = vec3(0.2, -0.1, -2.0);\n";
  const auto shapesFor = [=](const Input& in) {
    L::LightShape point, spot, sun;
    point.inverseSquare = true;
    point.range = 4.0;
    spot.type = L::LightType::Spot;
    spot.inverseSquare = true;
    spot.direction = glm::normalize(-dvec3(in.b) - 0.6 * dvec3(in.a) + dvec3(0, 0, 1e-3));
    spot.coneScale = coneScale;
    spot.coneOffset = coneOffset;
    sun.type = L::LightType::Directional;
    sun.direction = -dvec3(in.c);
    return std::array<L::LightShape, 3>{point, spot, sun};
  };
  return {
      {"illumAmbientTerm", "result.xyz = illumAmbientTerm(a.xyz, d.x * 0.01, c.xyz);",
       [=](const Input& in) { return v3(L::ambientTerm(in.a, in.d.x * 0.01, in.c)); }},
      {"illumDiffuseTerm", "result.xyz = illumDiffuseTerm(dot(a.xyz, b.xyz), 0.6, c.xyz);",
       [=](const Input& in) {
         return v3(L::diffuseTerm(glm::dot(dvec3(in.a), dvec3(in.b)), 0.6, in.c));
       }},
      {"illumPhongNormalization", "result.x = illumPhongNormalization(d.x);",
       [=](const Input& in) { return f1(L::phongNormalization(in.d.x)); }},
      {"illumBlinnNormalization", "result.x = illumBlinnNormalization(d.x);",
       [=](const Input& in) { return f1(L::blinnNormalization(in.d.x)); }},
      {"illumBlinnNormalizationExact", "result.x = illumBlinnNormalizationExact(d.x);",
       [=](const Input& in) { return f1(L::blinnNormalizationExact(in.d.x)); }},
      {"illumPowGuarded", "result.x = illumPowGuarded(dot(b.xyz, c.xyz), d.x);",
       [=](const Input& in) {
         return f1(L::powGuarded(glm::dot(dvec3(in.b), dvec3(in.c)), in.d.x));
       }},
      {"illumPhongLobe", "result.x = illumPhongLobe(a.xyz, b.xyz, c.xyz, d.x);",
       [=](const Input& in) { return f1(L::phongLobe(in.a, in.b, in.c, in.d.x)); }},
      {"illumBlinnLobe", "result.x = illumBlinnLobe(a.xyz, b.xyz, c.xyz, d.x);",
       [=](const Input& in) { return f1(L::blinnLobe(in.a, in.b, in.c, in.d.x)); }},
      {"illumSpecularLobe",
       "float factor; result.x = illumSpecularLobe(int(d.y), a.xyz, b.xyz, c.xyz, d.x, factor);"
       " result.y = factor;",
       [=](const Input& in) {
         double factor = 0.0;
         const double value = L::specularLobe(lobe(in), in.a, in.b, in.c, in.d.x, factor, form);
         return dvec4(value, factor, 0, 0);
       }},
      {"illumSpecularTerm",
       "result.x = illumSpecularTerm(a.xyz, b.xyz, c.xyz, d.x, true, int(d.y));"
       " result.y = illumSpecularTerm(a.xyz, b.xyz, c.xyz, d.x, false, int(d.y));",
       [=](const Input& in) {
         return dvec4(L::specularTerm(in.a, in.b, in.c, in.d.x, true, lobe(in), form),
                      L::specularTerm(in.a, in.b, in.c, in.d.x, false, lobe(in), form), 0, 0);
       }},
      {"illumSafeNormalize", "result.xyz = illumSafeNormalize(a.xyz * d.x, c.xyz);",
       [=](const Input& in) { return v3(L::safeNormalize(dvec3(in.a) * in.d.x, in.c)); }},
      {"illumViewDirection", "result.xyz = illumViewDirection(b.xyz * d.x);",
       [=](const Input& in) { return v3(L::viewDirection(dvec3(in.b) * in.d.x)); }},
      {"illumShadingNormal", "result.xyz = illumShadingNormal(a.xyz, c.xyz);",
       [=](const Input& in) { return v3(L::shadingNormal(in.a, in.c)); }},
      {"illumIlluminate",
       scene + "vec3 p = vec3(0.2, -0.1, -2.0);\n"
               "result.xyz = illumIlluminate(m, vec3(1.0), lights, illumShadingNormal(a.xyz, "
               "illumViewDirection(p)),"
               " illumViewDirection(p), p, int(d.y));",
       [=](const Input& in) {
         const dvec3 p(0.2, -0.1, -2.0);
         const dvec3 V = L::viewDirection(p);
         return v3(L::illuminate(materialFor(in, form), dvec3(1.0), lights(in),
                                 L::shadingNormal(in.a, V), V, p, lobe(in)));
       }},
      {"illumLightAttenuation",
       shapes +
           "vec3 L;\n"
           "result.x = illumLightAttenuation(point, p + b.xyz * d.x * 0.05, p, a.xyz, L);\n"
           "result.y = illumLightAttenuation(spot, p + b.xyz * 2.0, p, a.xyz, L);\n"
           "result.z = dot(L, vec3(0.3, 0.5, 0.7));\n"
           "result.w = illumLightAttenuation(sun, p, p, a.xyz, L) + dot(L, vec3(0.3, 0.5, 0.7));",
       [=](const Input& in) {
         const auto [point, spot, sun] = shapesFor(in);
         const dvec3 p(0.2, -0.1, -2.0), weights(0.3, 0.5, 0.7);
         dvec3 L;
         dvec4 out;
         out.x = L::lightAttenuation(point, p + dvec3(in.b) * in.d.x * 0.05, p, in.a, L);
         out.y = L::lightAttenuation(spot, p + dvec3(in.b) * 2.0, p, in.a, L);
         out.z = glm::dot(L, weights);
         out.w = L::lightAttenuation(sun, p, p, in.a, L);
         out.w += glm::dot(L, weights);
         return out;
       }},
      {"illumLightTerm",
       scene +
           "result.xyz = illumLightTerm(m, vec3(0.9, 0.8, 0.7), b.xyz, a.xyz, c.xyz, int(d.y));",
       [=](const Input& in) {
         return v3(
             L::lightTerm(materialFor(in, form), dvec3(0.9, 0.8, 0.7), in.b, in.a, in.c, lobe(in)));
       }},
      {"illumIlluminateShaped",
       scene + shapes +
           "IllumLightShape shapes[ILLUM_LIGHT_ARRAY_SIZE] = "
           "IllumLightShape[ILLUM_LIGHT_ARRAY_SIZE](spot, sun);\n"
           "result.xyz = illumIlluminateShaped(m, vec3(1.0), lights, shapes, "
           "illumShadingNormal(a.xyz, illumViewDirection(p)), illumViewDirection(p), p, "
           "int(d.y));",
       [=](const Input& in) {
         const auto [point, spot, sun] = shapesFor(in);
         const dvec3 p(0.2, -0.1, -2.0);
         const dvec3 V = L::viewDirection(p);
         return v3(L::illuminateShaped(materialFor(in, form), dvec3(1.0), lights(in), {spot, sun},
                                       L::shadingNormal(in.a, V), V, p, lobe(in)));
       }},
  };
}

std::string describe(const Input& in) {
  std::ostringstream out;
  out << "N " << in.a.x << "," << in.a.y << "," << in.a.z << "  L " << in.b.x << "," << in.b.y
      << "," << in.b.z << "  V " << in.c.x << "," << in.c.y << "," << in.c.z << "  n " << in.d.x
      << "  lobe " << in.d.y;
  return out.str();
}

// Evaluates every twin on every input through the GL, with the model's form as the lecture notes
// have it and with both switches on, and returns one line per disagreement.
std::vector<std::string> disagreements(const std::string& library) {
  const std::vector<Input> table = inputs();
  const int count = int(table.size());
  std::vector<float> packed;
  for (const Input& in : table)
    for (const dvec4& slot : {in.a, in.b, in.c, in.d})
      for (int k = 0; k < 3; ++k) packed.push_back(float(slot[k]));

  auto target = gl::RenderTarget::create(count, 1, gl::ColorFormat::Rgba32F);
  if (!target) return {"render target: " + target.error().line()};
  const gl::VertexArray vertexArray = gl::VertexArray::create();
  const std::string vertex =
      "#version 330 core\nvoid main() {\n"
      "  vec2 corner = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);\n"
      "  gl_Position = vec4(corner, 0.0, 1.0);\n}\n";
  std::vector<std::string> lines;
  for (const L::ModelForm form : {L::ModelForm{}, L::ModelForm{true, true}})
    for (const Twin& twin : twins(form)) {
      const std::string switches =
          form == L::ModelForm{} ? "" : " (ILLUM_BLINN_FACTOR_EXACT 1, ILLUM_SPECULAR_TIMES_NOL 1)";
      const std::string fragment =
          "#version 330 core\n#define ILLUM_LIGHT_COUNT 2\n#define ILLUM_BLINN_FACTOR_EXACT " +
          std::to_string(int(form.exactBlinnFactor)) + "\n#define ILLUM_SPECULAR_TIMES_NOL " +
          std::to_string(int(form.specularTimesNoL)) + "\n" + library + "\nuniform vec3 inputs[" +
          std::to_string(4 * count) +
          "];\nlayout(location = 0) out vec4 result;\nvoid main() {\n"
          "  int i = int(gl_FragCoord.x);\n"
          "  vec3 a = inputs[4 * i], b = inputs[4 * i + 1], c = inputs[4 * i + 2], d = inputs[4 * "
          "i "
          "+ 3];\n"
          "  result = vec4(0.0);\n" +
          twin.glsl + "\n}\n";
      auto program = gl::Program::link(twin.name, vertex, fragment);
      if (!program) {
        lines.push_back(twin.name + ": " + program.error().line());
        continue;
      }
      target->bind();
      // The state this pass needs, whatever earlier tests left: every pixel of the strip written
      // as the shader computed it (a leftover scissor or depth test would keep the old pixel).
      for (GLenum capability : {GL_DEPTH_TEST, GL_SCISSOR_TEST, GL_BLEND, GL_CULL_FACE})
        glDisable(capability);
      glClearColor(-12345.0f, -12345.0f, -12345.0f, -12345.0f);  // an unwritten pixel fails
      glClear(GL_COLOR_BUFFER_BIT);
      glUseProgram(program->id());
      glUniform3fv(program->uniform("inputs"), 4 * count, packed.data());
      glBindVertexArray(vertexArray.id());
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glBindVertexArray(0);
      glUseProgram(0);
      const std::vector<float> pixels = target->readRgba32F();
      for (int i = 0; i < count; ++i) {
        // The inputs the GL saw are floats: the C++ side takes the same floats.
        Input seen = table[std::size_t(i)];
        for (dvec4* slot : {&seen.a, &seen.b, &seen.c, &seen.d})
          for (int k = 0; k < 4; ++k) (*slot)[k] = double(float((*slot)[k]));
        const dvec4 expected = twin.cpp(seen);
        for (int k = 0; k < 4; ++k) {
          const double actual = pixels[std::size_t(4 * i + k)];
          // fp32 against float64 (pow(x, 128) multiplies x's rounding by 128): the profile's
          // relative bound, 3e-5 on llvmpipe where 8.9e-6 is seen.
          const double bound = test::tolerances().twinRelative;
          if (!(std::abs(actual - expected[k]) <= bound * std::max(1.0, std::abs(expected[k])))) {
            std::ostringstream line;
            line << twin.name << switches << " at input " << i << " (" << describe(seen)
                 << "), component " << k << ": GLSL " << actual << ", C++ " << expected[k];
            lines.push_back(line.str());
            break;
          }
        }
      }
    }
  return lines;
}

std::string library() {
  for (const ShaderFile& file : embeddedShaderFiles())
    if (file.name == "lighting.glsl") return file.text;
  return {};
}

TEST(GlslTwinsOnTheGl, EveryFunctionOfTheLibraryIsEvaluated) {
  std::set<std::string> evaluated;
  for (const Twin& twin : twins()) evaluated.insert(twin.name);
  for (const test::Signature& signature : test::readSignatures(library(), 0))
    EXPECT_EQ(evaluated.count(signature.name), 1u) << signature.name << " has no row in twins()";
}

TEST(GlslTwinsOnTheGl, EveryFunctionAgreesWithItsCppTwinOnEveryInput) {
  const std::vector<std::string> lines = disagreements(library());
  for (const std::string& line : lines) ADD_FAILURE() << line << " on " << test::glDescription();
}

TEST(GlslTwinsOnTheGl, AnAlteredFunctionIsReportedByNameAndInput) {
  std::string altered = library();
  const std::string from = "return (n + 2.0) / (2.0 * ILLUM_PI);",
                    to = "return (n + 1.0) / (2.0 * ILLUM_PI);";
  ASSERT_NE(altered.find(from), std::string::npos);
  altered.replace(altered.find(from), from.size(), to);
  const std::vector<std::string> lines = disagreements(altered);
  ASSERT_FALSE(lines.empty());
  // f_P feeds the Phong lobe's factor: phongNormalization itself, and what uses it.
  for (const std::string& line : lines) {
    const std::string name = line.substr(0, line.find(' '));
    EXPECT_TRUE(name == "illumPhongNormalization" || name == "illumSpecularLobe" ||
                name == "illumSpecularTerm" || name == "illumLightTerm" ||
                name == "illumIlluminate" || name == "illumIlluminateShaped")
        << line;
  }
  EXPECT_EQ(lines.front().rfind("illumPhongNormalization at input 0 (", 0), 0u) << lines.front();
}

}  // namespace
}  // namespace illum
