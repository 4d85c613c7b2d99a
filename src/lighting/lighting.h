// SPDX-License-Identifier: MIT
//
// The CPU reference of illum's lighting model, in double precision.
// Every function mirrors the one of the same name in shaders/lighting.glsl, with the same
// arguments in the same order, so the two can be read side by side. Equation numbers are
// those of docs/model.md, section 2, as in the headers in lighting.glsl.
#pragma once

#include <glm/vec3.hpp>

#include <vector>

namespace illum::lighting {

using glm::dvec3;

inline constexpr double kPi = 3.14159265358979323846;

// Below this squared length a direction does not exist (zero normal, light on the point,
// L + V = 0). The GLSL uses the same thresholds, so both sides take the same branch.
inline constexpr double kMinDirectionLength2 = 1e-12;
inline constexpr double kMinHalfwayLength2 = 1e-6;

// The specular lobes. shaders/lighting.glsl names the same values ILLUM_LOBE_PHONG and
// ILLUM_LOBE_BLINN; a test holds the two sides equal. A new lobe is an enumerator here, an
// identifier there, and one case in specularLobe on each side.
enum class Lobe { Phong = 0, Blinn = 1 };

// Two readings of the model that the lecture notes leave open (docs/model.md, section 3). The
// defaults are the notes' own. GLSL compiles them in, as ILLUM_BLINN_FACTOR_EXACT and
// ILLUM_SPECULAR_TIMES_NOL, so a host's uniforms do not change with them.
struct ModelForm {
  bool exactBlinnFactor = false;  // (10e) instead of (10)
  bool specularTimesNoL = false;  // (4b) instead of (4): no edge at the terminator

  bool operator==(const ModelForm& other) const {
    return exactBlinnFactor == other.exactBlinnFactor && specularTimesNoL == other.specularTimesNoL;
  }
};

struct MaterialConstants {
  dvec3 baseColor{1.0};
  double kAmbient = 0.1;
  double kDiffuse = 0.6;
  double kSpecular = 0.3;
  double shininess = 32.0;
  bool normalized = true;
  ModelForm form;
};

// What a light is beyond a point: glTF's KHR_lights_punctual shapes, and the falloff glTF
// gives them. The defaults are the lecture notes' light: a point that loses nothing with
// distance. lighting.glsl's IllumLightShape holds the same members in the same order.
enum class LightType { Point = 0, Spot = 1, Directional = 2 };
struct LightShape {
  LightType type = LightType::Point;
  bool inverseSquare = false;       // (14) I / d^2 times the range window (15); false: none
  dvec3 direction{0.0, 0.0, -1.0};  // spot and directional: where the light points, unit
  double range = 0.0;               // > 0: the window (15) ends there; 0: no window
  double coneScale = 0.0;           // spot (16): 1 / max(cos(inner) - cos(outer), 0.001)
  double coneOffset = 0.0;          // spot (16): -cos(outer) coneScale
};

// A point light in the space the shading happens in (view space in illum).
struct PointLight {
  dvec3 position{0.0};
  dvec3 intensity{1.0};  // I_in = color * intensity, before a shape's attenuation
};

// Below this squared distance an inverse-square light stops brightening (three.js's floor):
// a surface through the light stays finite.
inline constexpr double kMinFalloffDistance2 = 0.01;

// (2) I_a k_a C
dvec3 ambientTerm(dvec3 ambientIntensity, double kAmbient, dvec3 baseColor);
// (3) k_d C max(N.L, 0)
dvec3 diffuseTerm(double NoL, double kDiffuse, dvec3 baseColor);
// (9) f_P(n) = (n + 2) / (2 pi)
double phongNormalization(double n);
// (10) f_B(n) = (n + 8) / (8 pi)
double blinnNormalization(double n);
// (10e) f_B(n) = (n + 2) (n + 4) / (8 pi (2^(-n/2) + n)), Giesen's exact factor
double blinnNormalizationExact(double n);
// (11) max(x, 0)^n with x^0 = 1
double powGuarded(double x, double n);
// (5) max(R.V, 0)^n, (6) R = 2 (N.L) N - L
double phongLobe(dvec3 N, dvec3 L, dvec3 V, double n);
// (7) max(N.H, 0)^n, (8) H = normalize(L + V); 0 where L + V vanishes
double blinnLobe(dvec3 N, dvec3 L, dvec3 V, double n);
// The lobe named by `lobe`, (5) or (7), with its normalization factor f(n), (9), (10) or
// (10e): the one place that chooses a lobe.
double specularLobe(Lobe lobe, dvec3 N, dvec3 L, dvec3 V, double n, double& factor,
                    const ModelForm& form = ModelForm());
// (4) S = f(n) lobe, 0 where N.L <= 0; (4b) times N.L
double specularTerm(dvec3 N, dvec3 L, dvec3 V, double n, bool normalized, Lobe lobe,
                    const ModelForm& form = ModelForm());
// normalize(v), or fallback where v has no direction
dvec3 safeNormalize(dvec3 v, dvec3 fallback);
// The unit vector to the eye at the origin; at the eye itself, +Z.
dvec3 viewDirection(dvec3 positionView);
// The unit normal to shade with; a normal with no direction faces the eye (N = V).
dvec3 shadingNormal(dvec3 normal, dvec3 V);
// (14)-(16) The share of a light's intensity that reaches positionView: 1 for the lecture
// notes' point light, (14) 1 / max(d^2, 0.01) times the range window (15) with glTF's falloff,
// times the cone (16) for a spot. L is set to the unit vector towards the light (a point on the
// light itself: N; a directional light: -direction).
double lightAttenuation(const LightShape& shape, dvec3 lightPosition, dvec3 positionView, dvec3 N,
                        dvec3& L);
// One light's term of (1): I_in (k_d C max(N.L, 0) + k_s S), L the unit vector to the light.
dvec3 lightTerm(const MaterialConstants& material, dvec3 intensity, dvec3 L, dvec3 N, dvec3 V,
                Lobe lobe);
// (1) I_out = I_a k_a C + sum_j I_in_j (k_d C max(N.L_j, 0) + k_s S_j), at positionView with
// the eye at the origin. N and V = viewDirection(positionView) must be unit length.
dvec3 illuminate(const MaterialConstants& material, dvec3 ambientIntensity,
                 const std::vector<PointLight>& lights, dvec3 N, dvec3 V, dvec3 positionView,
                 Lobe lobe);
// (1) with each I_in_j times lightAttenuation() of shapes[j] (one shape per light): glTF's
// lights. With default shapes it is illuminate().
dvec3 illuminateShaped(const MaterialConstants& material, dvec3 ambientIntensity,
                       const std::vector<PointLight>& lights, const std::vector<LightShape>& shapes,
                       dvec3 N, dvec3 V, dvec3 positionView, Lobe lobe);

}  // namespace illum::lighting
