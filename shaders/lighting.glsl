// SPDX-License-Identifier: MIT
//
// illum's lighting library: the Phong and Blinn-Phong illumination model as pure functions.
// It declares no uniforms, attributes or outputs and has no #version line, so it can be
// pasted into any GLSL 330 core, GLSL ES 300 or GLSL 450 shader (three.js chunks included).
// Every global name starts with illum, Illum or ILLUM_, so it does not clash with host code.
//
// Before it, define the number of point lights (0..16), compiled in:
//   #define ILLUM_LIGHT_COUNT 4
// The light array's size, ILLUM_LIGHT_ARRAY_SIZE, follows from it (GLSL has no empty arrays).
// Two readings of the model may be switched on the same way, both off unless defined. Every
// switch is a number, 0 or 1, tested with #if (a define with no value, as -DILLUM_X, is 1):
//   #define ILLUM_BLINN_FACTOR_EXACT 1  // Blinn's factor (10e), exact, instead of (10)
//   #define ILLUM_SPECULAR_TIMES_NOL 1  // (4b) S times N.L: no hard edge at the terminator
//
// Space: every position and direction handed to these functions is in one space whose origin
// is the eye, view space in illum (the camera at the origin, looking down -Z). Units: colours
// and intensities are linear RGB, no distance falloff (the lecture notes' model has none)
// except through illumIlluminateShaped(), which lights as glTF's KHR_lights_punctual does.
// Results are linear and unclamped: clamp once when storing them, and encode with
// illumLinearToSrgb() if the target expects sRGB.
// Each function's comment states the equation it implements. The numbers (1)..(13) are
// those of illum's specification (docs/model.md in illum's repository). Every float it
// declares is highp: inside a mediump shader (common on mobile) the lobe would lose its peak
// (fp16 holds 11 bits: max(R.V, 0)^256 falls to 0.88 one step below 1). In GLSL 330 and 450
// the qualifier changes nothing.

#ifndef ILLUM_LIGHT_COUNT
#error "illum: #define ILLUM_LIGHT_COUNT (the number of point lights, 0..16) before this library"
#endif
#ifndef ILLUM_LIGHT_ARRAY_SIZE
#if (0 - ILLUM_LIGHT_COUNT - 1) == 1  // true only for a define with no value
#error "illum: ILLUM_LIGHT_COUNT needs a value, the number of point lights (0..16)"
#elif ILLUM_LIGHT_COUNT < 0 || ILLUM_LIGHT_COUNT > 16
#error "illum: ILLUM_LIGHT_COUNT must be 0..16, the most lights illum's programs take"
#endif
#if ILLUM_LIGHT_COUNT > 0
#define ILLUM_LIGHT_ARRAY_SIZE ILLUM_LIGHT_COUNT
#else
#define ILLUM_LIGHT_ARRAY_SIZE 1
#endif
#endif
#ifndef ILLUM_BLINN_FACTOR_EXACT
#define ILLUM_BLINN_FACTOR_EXACT 0
#elif (0 - ILLUM_BLINN_FACTOR_EXACT - 1) == 1  // defined with no value: on
#undef ILLUM_BLINN_FACTOR_EXACT
#define ILLUM_BLINN_FACTOR_EXACT 1
#endif
#ifndef ILLUM_SPECULAR_TIMES_NOL
#define ILLUM_SPECULAR_TIMES_NOL 0
#elif (0 - ILLUM_SPECULAR_TIMES_NOL - 1) == 1
#undef ILLUM_SPECULAR_TIMES_NOL
#define ILLUM_SPECULAR_TIMES_NOL 1
#endif

const highp float ILLUM_PI = 3.14159265358979323846;

// Below these squared lengths a direction does not exist: a zero normal, a light on the
// shaded point, L + V = 0. Never hand such a vector to normalize(): normalize(0) is NaN.
const highp float ILLUM_MIN_DIRECTION_LENGTH2 = 1e-12;
const highp float ILLUM_MIN_HALFWAY_LENGTH2 = 1e-6;

// The specular lobes, the values of the lobe argument of illumSpecularLobe() and
// illumIlluminate().
const int ILLUM_LOBE_PHONG = 0;
const int ILLUM_LOBE_BLINN = 1;

// A material's constants: all unitless.
struct IllumMaterial {
  highp vec3 baseColor;   // C, linear RGB (glTF baseColorFactor), tints ambient and diffuse
  highp float kAmbient;   // k_a >= 0
  highp float kDiffuse;   // k_d >= 0
  highp float kSpecular;  // k_s >= 0
  highp float shininess;  // n >= 0, finite, the lobe's exponent
  bool normalized;  // true: the lobe times f(n), (9) or (10), false: the unnormalized model
};

// A point light.
struct IllumPointLight {
  highp vec3 position;   // in the shaded point's space (view space: the eye at the origin)
  highp vec3 intensity;  // I_in = colour * intensity, linear RGB, no falloff with distance
};

// The values of IllumLightShape.type.
const int ILLUM_LIGHT_POINT = 0;
const int ILLUM_LIGHT_SPOT = 1;
const int ILLUM_LIGHT_DIRECTIONAL = 2;

// What a light is beyond a point, for illumIlluminateShaped(): glTF's KHR_lights_punctual
// lights and their falloff. All zero is the lecture notes' light, a point with no falloff.
struct IllumLightShape {
  highp int type;          // ILLUM_LIGHT_POINT, _SPOT or _DIRECTIONAL
  bool inverseSquare;      // true: (14) intensity / d^2 times the window (15), false: none
  highp vec3 direction;    // spot, directional: where the light points, unit, the same space
  highp float range;       // > 0: the window (15) ends at this distance, 0: no window
  highp float coneScale;   // spot (16): 1 / max(cos(inner) - cos(outer), 0.001)
  highp float coneOffset;  // spot (16): -cos(outer) * coneScale
};

// Below this squared distance an inverse-square light stops brightening (as in three.js).
const highp float ILLUM_MIN_FALLOFF_DISTANCE2 = 0.01;

// (2) Ambient: I_a k_a C
highp vec3 illumAmbientTerm(highp vec3 ambientIntensity, highp float kAmbient,
                            highp vec3 baseColor) {
  return ambientIntensity * kAmbient * baseColor;
}

// (3) Lambert diffuse: k_d C max(N.L, 0)
highp vec3 illumDiffuseTerm(highp float NoL, highp float kDiffuse, highp vec3 baseColor) {
  return kDiffuse * baseColor * max(NoL, 0.0);
}

// (9) Phong normalization: f_P(n) = (n + 2) / (2 pi)
highp float illumPhongNormalization(highp float n) {
  return (n + 2.0) / (2.0 * ILLUM_PI);
}

// (10) Blinn normalization: f_B(n) = (n + 8) / (8 pi), so that f_B(4n) = f_P(n)
highp float illumBlinnNormalization(highp float n) {
  return (n + 8.0) / (8.0 * ILLUM_PI);
}

// (10e) Blinn normalization, exact: f_B(n) = (n + 2) (n + 4) / (8 pi (2^(-n/2) + n)).
// Factored so that a huge n divides before it multiplies: (n + 2) (n + 4) overflows first.
highp float illumBlinnNormalizationExact(highp float n) {
  return (n + 2.0) / (8.0 * ILLUM_PI) * ((n + 4.0) / (exp2(-0.5 * n) + n));
}

// (11) max(x, 0)^n with x^0 = 1.
// GLSL leaves pow(x < 0, n) and pow(0, 0) undefined, and drivers disagree on both.
highp float illumPowGuarded(highp float x, highp float n) {
  if (n == 0.0) return 1.0;
  return pow(max(x, 0.0), n);
}

// (5) Phong lobe: max(R.V, 0)^n with (6) R = 2 (N.L) N - L, the mirror direction of L.
// N, L, V: unit vectors (normal, towards the light, towards the eye).
highp float illumPhongLobe(highp vec3 N, highp vec3 L, highp vec3 V, highp float n) {
  highp vec3 R = 2.0 * dot(N, L) * N - L;
  return illumPowGuarded(dot(R, V), n);
}

// (7) Blinn lobe: max(N.H, 0)^n with (8) H = normalize(L + V), the halfway vector
highp float illumBlinnLobe(highp vec3 N, highp vec3 L, highp vec3 V, highp float n) {
  highp vec3 halfway = L + V;
  highp float length2 = dot(halfway, halfway);
  if (length2 < ILLUM_MIN_HALFWAY_LENGTH2) return 0.0;  // V = -L: H does not exist
  highp float NoH = dot(N, halfway) * inversesqrt(length2);  // H itself is never needed
  return illumPowGuarded(NoH, n);
}

// The lobe named by the lobe argument (an ILLUM_LOBE_* value): (5) or (7), with its normalization
// factor f(n), (9), (10) or (10e). The one place that chooses a lobe: a new one is a case here.
highp float illumSpecularLobe(int lobe, highp vec3 N, highp vec3 L, highp vec3 V, highp float n,
                              out highp float factor) {
  if (lobe == ILLUM_LOBE_BLINN) {
#if ILLUM_BLINN_FACTOR_EXACT
    factor = illumBlinnNormalizationExact(n);
#else
    factor = illumBlinnNormalization(n);
#endif
    return illumBlinnLobe(N, L, V, n);
  }
  factor = illumPhongNormalization(n);
  return illumPhongLobe(N, L, V, n);
}

// (4) Specular: S = f(n) lobe, with f = f_P or f_B when normalized and 1 otherwise,
// S = 0 where N.L <= 0, so no highlight comes from a light behind the surface.
// (4b), with ILLUM_SPECULAR_TIMES_NOL: S times N.L, which fades the highlight out at the
// terminator instead of cutting it off there.
highp float illumSpecularTerm(highp vec3 N, highp vec3 L, highp vec3 V, highp float n,
                              bool normalized, int lobe) {
  highp float NoL = dot(N, L);
  if (NoL <= 0.0) return 0.0;
  highp float factor;
  highp float value = illumSpecularLobe(lobe, N, L, V, n, factor);
  if (value <= 0.0) return 0.0;  // a huge f(n) times a zero lobe stays exactly zero
  highp float specular = (normalized ? factor : 1.0) * value;
#if ILLUM_SPECULAR_TIMES_NOL
  specular *= NoL;
#endif
  return specular;
}

// normalize(v), or fallback where v has no direction.
highp vec3 illumSafeNormalize(highp vec3 v, highp vec3 fallback) {
  highp float length2 = dot(v, v);
  return length2 > ILLUM_MIN_DIRECTION_LENGTH2 ? v * inversesqrt(length2) : fallback;
}

// The unit vector from the shaded point (view space) to the eye at the origin. The eye's own
// position has none: it is taken to look down -Z, as a view-space camera does.
highp vec3 illumViewDirection(highp vec3 positionView) {
  return illumSafeNormalize(-positionView, vec3(0.0, 0.0, 1.0));
}

// The unit normal to shade with. Interpolation can cancel a normal out and a file can hold a
// zero one: such a point is shaded as if it faced the eye (N = V) rather than turning NaN.
highp vec3 illumShadingNormal(highp vec3 normal, highp vec3 V) {
  return illumSafeNormalize(normal, V);
}

// (14)-(16) The share of a light's intensity that reaches positionView: 1 for a point light
// without falloff, (14) 1 / max(d^2, 0.01) times the range window
// (15) clamp(1 - (d / range)^4, 0, 1) with glTF's falloff, times the cone
// (16) clamp(cos(angle) * coneScale + coneOffset, 0, 1)^2 for a spot, as KHR_lights_punctual
// recommends. Sets L to the unit vector towards the light (-direction for a directional one).
highp float illumLightAttenuation(IllumLightShape shape, highp vec3 lightPosition,
                                  highp vec3 positionView, highp vec3 N, out highp vec3 L) {
  if (shape.type == ILLUM_LIGHT_DIRECTIONAL) {
    L = -shape.direction;
    return 1.0;
  }
  highp vec3 toLight = lightPosition - positionView;
  // A light exactly on the point has no direction: treat it as straight above.
  L = illumSafeNormalize(toLight, N);
  highp float attenuation = 1.0;
  if (shape.inverseSquare) {
    highp float distance2 = dot(toLight, toLight);
    attenuation = 1.0 / max(distance2, ILLUM_MIN_FALLOFF_DISTANCE2);
    if (shape.range > 0.0) {
      highp float ratio2 = distance2 / (shape.range * shape.range);
      attenuation *= clamp(1.0 - ratio2 * ratio2, 0.0, 1.0);
    }
  }
  if (shape.type == ILLUM_LIGHT_SPOT) {
    highp float cone = clamp(dot(shape.direction, -L) * shape.coneScale + shape.coneOffset, 0.0,
                             1.0);
    attenuation *= cone * cone;
  }
  return attenuation;
}

// One light's term of (1): I_in (k_d C max(N.L, 0) + k_s S), L the unit vector to the light.
highp vec3 illumLightTerm(IllumMaterial material, highp vec3 intensity, highp vec3 L,
                          highp vec3 N, highp vec3 V, int lobe) {
  highp float S = illumSpecularTerm(N, L, V, material.shininess, material.normalized, lobe);
  return intensity *
         (illumDiffuseTerm(dot(N, L), material.kDiffuse, material.baseColor) + material.kSpecular * S);
}

// (1) The sum over the first ILLUM_LIGHT_COUNT lights, with the eye at the origin, N and
// V = illumViewDirection(positionView) of unit length, positionView in view space:
//   I_out = I_a k_a C + sum_j I_in_j (k_d C max(N.L_j, 0) + k_s S_j)
// ambientIntensity is I_a, linear RGB. The result is linear and not clamped: clamping
// happens once, when the frame stores it.
highp vec3 illumIlluminate(IllumMaterial material, highp vec3 ambientIntensity,
                           IllumPointLight lights[ILLUM_LIGHT_ARRAY_SIZE], highp vec3 N,
                           highp vec3 V, highp vec3 positionView, int lobe) {
  highp vec3 result = illumAmbientTerm(ambientIntensity, material.kAmbient, material.baseColor);
  for (int j = 0; j < ILLUM_LIGHT_COUNT; ++j) {
    // A light exactly on the point has no direction: treat it as straight above.
    highp vec3 L = illumSafeNormalize(lights[j].position - positionView, N);
    result += illumLightTerm(material, lights[j].intensity, L, N, V, lobe);
  }
  return result;
}

// (1) with each I_in_j times illumLightAttenuation() of shapes[j]: glTF's point lights with
// their falloff, spots and directional lights. With every shape all zero it is illumIlluminate().
highp vec3 illumIlluminateShaped(IllumMaterial material, highp vec3 ambientIntensity,
                                 IllumPointLight lights[ILLUM_LIGHT_ARRAY_SIZE],
                                 IllumLightShape shapes[ILLUM_LIGHT_ARRAY_SIZE], highp vec3 N,
                                 highp vec3 V, highp vec3 positionView, int lobe) {
  highp vec3 result = illumAmbientTerm(ambientIntensity, material.kAmbient, material.baseColor);
  for (int j = 0; j < ILLUM_LIGHT_COUNT; ++j) {
    highp vec3 L;
    highp float attenuation =
        illumLightAttenuation(shapes[j], lights[j].position, positionView, N, L);
    // Outside the range or the cone nothing arrives: skipped, never 0 times a huge term.
    if (attenuation > 0.0)
      result += attenuation * illumLightTerm(material, lights[j].intensity, L, N, V, lobe);
  }
  return result;
}
