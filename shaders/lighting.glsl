// SPDX-License-Identifier: MIT
//
// illum's lighting model as pure GLSL functions: no #version, no uniforms, no in/out.
// Valid in GLSL 330 core and GLSL ES 300. Paste it into your own shader after defining
//   #define LIGHT_COUNT n        (the number of point lights, 0..16)
//   #define LIGHT_ARRAY_SIZE m   (max(n, 1): GLSL has no empty arrays)
// All vectors are in one space with the eye at the origin (view space in illum).
// src/lighting/lighting.cpp is the same model in double precision, function for function.
// Equation numbers are those of docs/model.md, section 2.

const float PI = 3.14159265358979323846;

// Below these squared lengths a direction does not exist: a zero normal, a light on the
// shaded point, L + V = 0. Never hand such a vector to normalize(): normalize(0) is NaN.
const float MIN_DIRECTION_LENGTH2 = 1e-12;
const float MIN_HALFWAY_LENGTH2 = 1e-6;

// The specular lobes, as specularLobe() names them; src/lighting/lighting.h has the same
// values as enum class Lobe.
const int ILLUM_LOBE_PHONG = 0;
const int ILLUM_LOBE_BLINN = 1;

struct Material {
  vec3 baseColor;   // C, glTF baseColorFactor; tints ambient and diffuse, not specular
  float kAmbient;   // k_a
  float kDiffuse;   // k_d
  float kSpecular;  // k_s
  float shininess;  // n >= 0, finite
  bool normalized;  // multiply the lobe by f(n); false gives the unnormalized equations
};

struct PointLight {
  vec3 position;   // same space as the shaded point
  vec3 intensity;  // I_in = color * intensity
};

// (2) Ambient: I_a k_a C
vec3 ambientTerm(vec3 ambientIntensity, float kAmbient, vec3 baseColor) {
  return ambientIntensity * kAmbient * baseColor;
}

// (3) Lambert diffuse: k_d C max(N.L, 0)
vec3 diffuseTerm(float NoL, float kDiffuse, vec3 baseColor) {
  return kDiffuse * baseColor * max(NoL, 0.0);
}

// (9) Phong normalization: f_P(n) = (n + 2) / (2 pi)
float phongNormalization(float n) {
  return (n + 2.0) / (2.0 * PI);
}

// (10) Blinn normalization: f_B(n) = (n + 8) / (8 pi), so that f_B(4n) = f_P(n)
float blinnNormalization(float n) {
  return (n + 8.0) / (8.0 * PI);
}

// (11) max(x, 0)^n with x^0 = 1.
// GLSL leaves pow(x < 0, n) and pow(0, 0) undefined, and drivers disagree on both.
float powGuarded(float x, float n) {
  if (n == 0.0) return 1.0;
  return pow(max(x, 0.0), n);
}

// (5) Phong lobe: max(R.V, 0)^n with (6) R = 2 (N.L) N - L, the mirror direction of L
float phongLobe(vec3 N, vec3 L, vec3 V, float n) {
  vec3 R = 2.0 * dot(N, L) * N - L;
  return powGuarded(dot(R, V), n);
}

// (7) Blinn lobe: max(N.H, 0)^n with (8) H = normalize(L + V), the halfway vector
float blinnLobe(vec3 N, vec3 L, vec3 V, float n) {
  vec3 halfway = L + V;
  float length2 = dot(halfway, halfway);
  if (length2 < MIN_HALFWAY_LENGTH2) return 0.0;  // V = -L: H does not exist
  float NoH = dot(N, halfway) * inversesqrt(length2);  // H itself is never needed
  return powGuarded(NoH, n);
}

// The lobe named by `lobe` (an ILLUM_LOBE_* identifier): (5) or (7), with its normalization
// factor f(n), (9) or (10). The one place that chooses a lobe; a new one is a case here.
float specularLobe(int lobe, vec3 N, vec3 L, vec3 V, float n, out float factor) {
  if (lobe == ILLUM_LOBE_BLINN) {
    factor = blinnNormalization(n);
    return blinnLobe(N, L, V, n);
  }
  factor = phongNormalization(n);
  return phongLobe(N, L, V, n);
}

// (4) Specular: S = f(n) lobe, with f = f_P or f_B when normalized and 1 otherwise;
// S = 0 where N.L <= 0, so no highlight comes from a light behind the surface.
float specularTerm(vec3 N, vec3 L, vec3 V, float n, bool normalized, int lobe) {
  if (dot(N, L) <= 0.0) return 0.0;
  float factor;
  float value = specularLobe(lobe, N, L, V, n, factor);
  if (value <= 0.0) return 0.0;  // a huge f(n) times a zero lobe stays exactly zero
  return (normalized ? factor : 1.0) * value;
}

// normalize(v), or fallback where v has no direction.
vec3 safeNormalize(vec3 v, vec3 fallback) {
  float length2 = dot(v, v);
  return length2 > MIN_DIRECTION_LENGTH2 ? v * inversesqrt(length2) : fallback;
}

// The unit vector from the shaded point to the eye at the origin. The eye's own position
// has none; it is taken to look down -Z, as a view-space camera does.
vec3 viewDirection(vec3 positionView) {
  return safeNormalize(-positionView, vec3(0.0, 0.0, 1.0));
}

// The unit normal to shade with. Interpolation can cancel a normal out and a file can hold a
// zero one; such a point is shaded as if it faced the eye (N = V) rather than turning NaN.
vec3 shadingNormal(vec3 normal, vec3 V) {
  return safeNormalize(normal, V);
}

// (1) The sum over lights, with the eye at the origin, N and V = viewDirection(positionView)
// of unit length:
//   I_out = I_a k_a C + sum_j I_in_j (k_d C max(N.L_j, 0) + k_s S_j)
// The result is not clamped: clamping happens once, when the frame stores it.
vec3 illuminate(Material material, vec3 ambientIntensity, PointLight lights[LIGHT_ARRAY_SIZE],
                vec3 N, vec3 V, vec3 positionView, int lobe) {
  vec3 result = ambientTerm(ambientIntensity, material.kAmbient, material.baseColor);
  for (int j = 0; j < LIGHT_COUNT; ++j) {
    // A light exactly on the point has no direction; treat it as straight above.
    vec3 L = safeNormalize(lights[j].position - positionView, N);
    float NoL = dot(N, L);
    float S = specularTerm(N, L, V, material.shininess, material.normalized, lobe);
    result += lights[j].intensity *
              (diffuseTerm(NoL, material.kDiffuse, material.baseColor) + material.kSpecular * S);
  }
  return result;
}
