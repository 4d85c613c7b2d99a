// SPDX-License-Identifier: MIT
//
// How a linear result is stored. illum's programs write linear values by default, as
// `illum render` stores them; define ILLUM_OUTPUT_SRGB to 1 before the programs for a target
// that expects sRGB-encoded values (a canvas, three.js's default output, an UNORM swapchain).
// A target with hardware encoding (GL_FRAMEBUFFER_SRGB, an *_SRGB format) wants linear.

#ifndef ILLUM_OUTPUT_SRGB
#define ILLUM_OUTPUT_SRGB 0
#endif

// (13) The sRGB transfer function of one linear value in [0, 1]:
//   e(x) = 12.92 x                   for x <= 0.0031308
//          1.055 x^(1/2.4) - 0.055   otherwise
// The argument is clamped to [0, 1] first, as storing it in an 8-bit target would.
vec3 illumLinearToSrgb(vec3 linear) {
  vec3 x = clamp(linear, 0.0, 1.0);
  vec3 low = 12.92 * x;
  vec3 high = 1.055 * pow(x, vec3(1.0 / 2.4)) - 0.055;
  return mix(high, low, vec3(lessThanEqual(x, vec3(0.0031308))));
}

// The value a program's fragment stage writes: linear, or sRGB-encoded under
// ILLUM_OUTPUT_SRGB.
vec4 illumEncodeOutput(vec3 linear) {
#if ILLUM_OUTPUT_SRGB
  return vec4(illumLinearToSrgb(linear), 1.0);
#else
  return vec4(linear, 1.0);  // unclamped: the framebuffer clamps, once
#endif
}
