// SPDX-License-Identifier: MIT
//
// How a linear result is stored. illum's programs write linear values by default, as
// illum render stores them. Define ILLUM_OUTPUT_SRGB to 1 before the programs for a target
// that expects sRGB-encoded values (a canvas, an UNORM swapchain). A target with hardware
// encoding (GL_FRAMEBUFFER_SRGB, an *_SRGB format) wants linear. An engine with an output
// encoding of its own names its vec4 -> vec4 function in ILLUM_OUTPUT_FUNCTION (three.js's
// linearToOutputTexel, which the three target sets for a ShaderMaterial) and it is used instead:
// the function must be declared before this file.

#ifndef ILLUM_OUTPUT_SRGB
#define ILLUM_OUTPUT_SRGB 0
#elif (0 - ILLUM_OUTPUT_SRGB - 1) == 1  // defined with no value (-DILLUM_OUTPUT_SRGB): on
#undef ILLUM_OUTPUT_SRGB
#define ILLUM_OUTPUT_SRGB 1
#endif

// (13) The sRGB transfer function of one linear value in [0, 1]:
//   e(x) = 12.92 x                   for x <= 0.0031308
//          1.055 x^(1/2.4) - 0.055   otherwise
// The argument is clamped to [0, 1] first, as storing it in an 8-bit target would.
highp vec3 illumLinearToSrgb(highp vec3 linear) {
  highp vec3 x = clamp(linear, 0.0, 1.0);
  highp vec3 low = 12.92 * x;
  highp vec3 high = 1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055;
  return mix(high, low, vec3(lessThanEqual(x, vec3(0.0031308))));
}

// The value a program's fragment stage writes: linear, sRGB-encoded under ILLUM_OUTPUT_SRGB, or
// whatever ILLUM_OUTPUT_FUNCTION makes of it.
highp vec4 illumEncodeOutput(highp vec3 linear) {
#if defined(ILLUM_OUTPUT_FUNCTION)
  return ILLUM_OUTPUT_FUNCTION(vec4(linear, 1.0));
#elif ILLUM_OUTPUT_SRGB
  return vec4(illumLinearToSrgb(linear), 1.0);
#else
  return vec4(linear, 1.0);  // unclamped: the framebuffer clamps, once
#endif
}
