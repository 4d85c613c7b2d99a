// SPDX-License-Identifier: MIT
// The reference equations against values worked out by hand from docs/model.md. Gn are its
// guarded cases (section 4), Fn the failure cases of docs/stability.md.
#include "lighting/lighting.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace illum::lighting {
namespace {

constexpr double kTolerance = 1e-12;
const double s = 1.0 / std::sqrt(2.0);  // cos 45 degrees

TEST(Lighting, AmbientIsIntensityTimesConstantTimesBaseColor) {
  const dvec3 result = ambientTerm({1.0, 0.5, 0.25}, 0.2, {0.5, 1.0, 1.0});
  EXPECT_NEAR(result.r, 0.1, kTolerance);
  EXPECT_NEAR(result.g, 0.1, kTolerance);
  EXPECT_NEAR(result.b, 0.05, kTolerance);
}

TEST(Lighting, DiffuseIsLambertAndZeroFacingAway) {
  EXPECT_NEAR(diffuseTerm(0.5, 0.6, dvec3(1.0)).g, 0.3, kTolerance);
  EXPECT_EQ(diffuseTerm(-0.5, 0.6, dvec3(1.0)), dvec3(0.0));
}

TEST(Lighting, NormalizationFactors) {
  EXPECT_NEAR(phongNormalization(0.0), 1.0 / kPi, kTolerance);
  EXPECT_NEAR(phongNormalization(8.0), 5.0 / kPi, kTolerance);
  EXPECT_NEAR(blinnNormalization(0.0), 1.0 / kPi, kTolerance);
  // f_B(4n) = f_P(n): the reason "match Phong" uses 4n.
  for (double n : {0.0, 1.0, 7.5, 32.0, 1000.0})
    EXPECT_NEAR(blinnNormalization(4.0 * n), phongNormalization(n), kTolerance) << n;
}

TEST(Lighting, PowGuardedDefinesTheUndefinedCases) {
  EXPECT_EQ(powGuarded(0.0, 0.0), 1.0);  // G1, F2: x^0 = 1
  EXPECT_EQ(powGuarded(-0.5, 0.0), 1.0);
  EXPECT_EQ(powGuarded(-0.5, 2.0), 0.0);  // F1: the base is clamped first
  EXPECT_EQ(powGuarded(0.0, 3.0), 0.0);
  EXPECT_NEAR(powGuarded(0.5, 2.0), 0.25, kTolerance);
}

TEST(Lighting, PhongLobeUsesTheMirrorDirection) {
  const dvec3 N(0, 0, 1), L(s, 0, s);
  EXPECT_NEAR(phongLobe(N, L, {-s, 0, s}, 50.0), 1.0, kTolerance);  // V = R
  EXPECT_NEAR(phongLobe(N, L, {0, 0, 1}, 2.0), 0.5, kTolerance);    // R.V = cos 45
  EXPECT_EQ(phongLobe(N, L, {s, 0, -s}, 2.0), 0.0);                 // R.V < 0
}

TEST(Lighting, BlinnLobeUsesTheHalfwayVector) {
  const dvec3 N(0, 0, 1), L(s, 0, s);
  // H is 22.5 degrees from N: cos^2(22.5) = (1 + cos 45) / 2.
  EXPECT_NEAR(blinnLobe(N, L, {0, 0, 1}, 2.0), (1.0 + s) / 2.0, kTolerance);
  EXPECT_EQ(blinnLobe(N, L, -L, 2.0), 0.0);  // F3: V = -L, H does not exist
}

TEST(Lighting, SpecularIsZeroBehindTheSurface) {
  // The mirror direction would point straight at the eye, but the light is behind (F6).
  const dvec3 N(0, 0, 1), L(0, 0, -1), V(0, 0, -1);
  EXPECT_NEAR(phongLobe(N, L, V, 8.0), 1.0, kTolerance);
  EXPECT_EQ(specularTerm(N, L, V, 8.0, true, Lobe::Phong), 0.0);
  EXPECT_EQ(specularTerm(N, L, V, 8.0, true, Lobe::Blinn), 0.0);
}

TEST(Lighting, SpecularNormalizationSwitch) {
  const dvec3 N(0, 0, 1);
  EXPECT_NEAR(specularTerm(N, N, N, 8.0, true, Lobe::Phong), 5.0 / kPi, kTolerance);
  EXPECT_NEAR(specularTerm(N, N, N, 8.0, false, Lobe::Phong), 1.0, kTolerance);
  EXPECT_NEAR(specularTerm(N, N, N, 32.0, true, Lobe::Blinn), 40.0 / (8.0 * kPi), kTolerance);
}

TEST(Lighting, HugeShininessStaysFinite) {
  const dvec3 N(0, 0, 1), L(s, 0, s);
  // F8: a lobe that underflows to 0 keeps the huge factor out.
  EXPECT_EQ(specularTerm(N, L, {0, 0, 1}, 1e6, true, Lobe::Phong), 0.0);
  const double peak = specularTerm(N, N, N, 1e300, true, Lobe::Phong);
  EXPECT_TRUE(std::isfinite(peak));
  EXPECT_NEAR(peak / phongNormalization(1e300), 1.0, kTolerance);
}

TEST(Lighting, SafeNormalizeFallsBack) {
  EXPECT_EQ(safeNormalize(dvec3(0.0), dvec3(1, 0, 0)), dvec3(1, 0, 0));
  EXPECT_NEAR(safeNormalize(dvec3(0, 3, 4), dvec3(1, 0, 0)).y, 0.6, kTolerance);
  // F4: a zero normal is shaded as facing the eye.
  EXPECT_EQ(shadingNormal(dvec3(0.0), viewDirection({0, 0, -2})), dvec3(0, 0, 1));
  EXPECT_EQ(shadingNormal(dvec3(0.0), viewDirection({3, 0, 4})), dvec3(-0.6, 0, -0.8));
  EXPECT_EQ(viewDirection(dvec3(0.0)), dvec3(0, 0, 1));  // at the eye itself
}

MaterialConstants handMaterial() {
  MaterialConstants m;
  m.baseColor = {1.0, 0.5, 0.25};
  m.kAmbient = 0.1;
  m.kDiffuse = 0.6;
  m.kSpecular = 0.3;
  m.shininess = 8.0;
  m.normalized = true;
  return m;
}

TEST(Lighting, IlluminateSumsAmbientDiffuseAndSpecular) {
  // Eye, light and normal all aligned: N.L = R.V = 1, so
  // I_out = 0.1 C + 2 (0.6 C + 0.3 * 5/pi) = 1.3 C + 3/pi.
  const std::vector<PointLight> lights = {{{0, 0, 0}, dvec3(2.0)}};
  const dvec3 result =
      illuminate(handMaterial(), dvec3(1.0), lights, {0, 0, 1}, {0, 0, 1}, {0, 0, -2}, Lobe::Phong);
  EXPECT_NEAR(result.r, 1.3 * 1.0 + 3.0 / kPi, kTolerance);
  EXPECT_NEAR(result.g, 1.3 * 0.5 + 3.0 / kPi, kTolerance);
  EXPECT_NEAR(result.b, 1.3 * 0.25 + 3.0 / kPi, kTolerance);
}

TEST(Lighting, LightOnThePointShinesAlongTheNormal) {
  // F10: L = 0 would be NaN; it is treated as L = N, the same as the aligned case above.
  const std::vector<PointLight> lights = {{{0, 0, -2}, dvec3(2.0)}};
  const dvec3 result =
      illuminate(handMaterial(), dvec3(1.0), lights, {0, 0, 1}, {0, 0, 1}, {0, 0, -2}, Lobe::Blinn);
  EXPECT_NEAR(result.r, 1.3 + 2.0 * 0.3 * blinnNormalization(8.0), kTolerance);
}

TEST(Lighting, LightBehindLeavesOnlyAmbient) {
  const std::vector<PointLight> lights = {{{0, 0, -5}, dvec3(1.0)}};
  for (Lobe lobe : {Lobe::Phong, Lobe::Blinn}) {
    const dvec3 result =
        illuminate(handMaterial(), dvec3(1.0), lights, {0, 0, 1}, {0, 0, 1}, {0, 0, -2}, lobe);
    EXPECT_NEAR(result.r, 0.1, kTolerance);
    EXPECT_NEAR(result.b, 0.025, kTolerance);
  }
}

TEST(Lighting, NoLightsIsAmbientOnly) {
  const dvec3 result = illuminate(handMaterial(), {0.5, 0.5, 0.5}, {}, {0, 0, 1}, {0, 0, 1},
                                  {0, 0, -2}, Lobe::Phong);
  EXPECT_NEAR(result.g, 0.025, kTolerance);
}

// What mediump would cost the lobe, which is why the GLSL library is highp throughout: fp16
// keeps 11 significant bits, so the largest R.V below 1 it holds is 1 - 2^-11, and near the
// peak every step loses a fixed share of a sharp lobe.
double toHalfPrecision(double x) {
  int exponent = 0;
  const double significand = std::frexp(x, &exponent);  // in [0.5, 1)
  return std::ldexp(std::round(std::ldexp(significand, 11)), exponent - 11);
}

TEST(Lighting, AMediumpLobeLosesItsPeak) {
  const double belowOne = toHalfPrecision(1.0 - std::ldexp(1.0, -12) - 1e-9);
  EXPECT_EQ(belowOne, 1.0 - std::ldexp(1.0, -11));
  // The library's comment and the README say 0.88 for n = 256.
  EXPECT_NEAR(powGuarded(belowOne, 256.0), 0.8825, 0.0005);
  EXPECT_NEAR(powGuarded(belowOne, 64.0), 0.9692, 0.0005);
  // At highp (fp32: 24 bits) the same step costs nothing visible.
  EXPECT_GT(powGuarded(1.0 - std::ldexp(1.0, -24), 256.0), 0.99998);
}

// The README's words on Blinn's factor: (n+8)/(8 pi) is an approximation of the exact
// normalization of (N.H)^n N.L (Giesen's), 7.5% high at n = 8 and 4.6% at n = 32, closer as n
// grows; and it makes the 4n rule exact: f_B(4n) = f_P(n).
TEST(Lighting, BlinnsFactorIsTheUsualApproximation) {
  const auto exact = blinnNormalizationExact;
  EXPECT_NEAR(blinnNormalization(8.0) / exact(8.0), 1.075, 0.0005);
  EXPECT_NEAR(blinnNormalization(32.0) / exact(32.0), 1.046, 0.0005);
  EXPECT_NEAR(blinnNormalization(128.0) / exact(128.0), 1.014, 0.0005);
  // docs/model.md: the gap is 0 at n = 0 and largest, 7.5%, near n = 9.
  EXPECT_NEAR(blinnNormalization(0.0) / exact(0.0), 1.0, 1e-12);
  double worstN = 0.0, worst = 0.0;
  for (double n = 0.0; n <= 64.0; n += 0.05)
    if (blinnNormalization(n) / exact(n) > worst)
      worst = blinnNormalization(n) / exact(n), worstN = n;
  EXPECT_NEAR(worstN, 9.0, 0.5);
  EXPECT_NEAR(worst, 1.075, 0.001);
  EXPECT_LT(blinnNormalization(512.0) / exact(512.0), blinnNormalization(32.0) / exact(32.0));
  for (double n : {1.0, 8.0, 64.0, 512.0})
    EXPECT_NEAR(blinnNormalization(4.0 * n), phongNormalization(n), 1e-12) << n;
}

// (10e) as docs/model.md derives it: the factor that makes (N.H)^n reflect exactly what arrives
// at normal incidence (the integral of f (N.H)^n cos(theta) over the hemisphere is 1), 1/pi at
// n = 0, (n + 6) / (8 pi) for large n, and finite where (n + 2) (n + 4) is not.
TEST(Lighting, BlinnsExactFactorNormalizesTheLobeAtNormalIncidence) {
  EXPECT_NEAR(blinnNormalizationExact(0.0), 1.0 / kPi, kTolerance);
  for (double n : {1.0, 8.0, 32.0, 256.0}) {
    // With L = N, N.H = cos(theta / 2): a one-dimensional integral over theta in [0, pi/2].
    const int steps = 200000;
    double integral = 0.0;
    for (int i = 0; i < steps; ++i) {
      const double theta = (i + 0.5) / steps * 0.5 * kPi;
      integral += std::pow(std::cos(0.5 * theta), n) * std::cos(theta) * std::sin(theta);
    }
    integral *= 2.0 * kPi * (0.5 * kPi / steps);
    EXPECT_NEAR(blinnNormalizationExact(n) * integral, 1.0, 1e-6) << n;
  }
  EXPECT_NEAR(8.0 * kPi * blinnNormalizationExact(1e6) - 1e6, 6.0, 1e-3);
  EXPECT_TRUE(std::isfinite(blinnNormalizationExact(1e30)));
  EXPECT_NEAR(blinnNormalizationExact(1e30) / (1e30 / (8.0 * kPi)), 1.0, 1e-12);
}

// The form switches: (10e) replaces only Blinn's factor, (4b) multiplies S by N.L and so
// meets 0 at the terminator instead of jumping there.
TEST(Lighting, TheModelFormSwitchesChangeWhatTheySay) {
  const dvec3 N(0, 0, 1), L = glm::normalize(dvec3(0.6, 0, 0.8)),
                          V = glm::normalize(dvec3(-0.6, 0, 0.8));
  const ModelForm exact{true, false}, brdf{false, true};
  EXPECT_EQ(specularTerm(N, L, V, 32.0, true, Lobe::Phong, exact),
            specularTerm(N, L, V, 32.0, true, Lobe::Phong));
  EXPECT_NEAR(specularTerm(N, L, V, 32.0, true, Lobe::Blinn, exact) /
                  specularTerm(N, L, V, 32.0, true, Lobe::Blinn),
              blinnNormalizationExact(32.0) / blinnNormalization(32.0), kTolerance);
  EXPECT_NEAR(specularTerm(N, L, V, 32.0, false, Lobe::Blinn, exact),
              specularTerm(N, L, V, 32.0, false, Lobe::Blinn), kTolerance);
  for (Lobe lobe : {Lobe::Phong, Lobe::Blinn})
    EXPECT_NEAR(specularTerm(N, L, V, 32.0, true, lobe, brdf),
                0.8 * specularTerm(N, L, V, 32.0, true, lobe), kTolerance);
  // Grazing light seen along its mirror direction: (4) keeps the peak, (4b) goes to 0 with N.L.
  const dvec3 grazing = glm::normalize(dvec3(1, 0, 1e-4)),
              mirror = glm::normalize(dvec3(-1, 0, 1e-4));
  EXPECT_GT(specularTerm(N, grazing, mirror, 32.0, true, Lobe::Phong), 5.0);
  EXPECT_LT(specularTerm(N, grazing, mirror, 32.0, true, Lobe::Phong, brdf), 1e-3);
}

}  // namespace
}  // namespace illum::lighting
