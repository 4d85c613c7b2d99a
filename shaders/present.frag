// SPDX-License-Identifier: MIT
// Shows the unclamped frame the programs drew: clamped once, as a PNG would store it, or
// the difference from per-pixel Phong as a heat map, non-finite pixels painted magenta.

uniform sampler2D frame;
uniform sampler2D reference;    // per-pixel Phong, for the difference view
uniform bool showDifference;
uniform float differenceScale;  // the difference at the top of the heat scale
uniform bool markNonFinite;
uniform float exposure;  // the frame times this before the clamp
uniform bool markOverOne;  // a channel above 1 (cut by the clamp) in cyan

layout(location = 0) out vec4 fragColor;

// Black, red, yellow, white as t goes 0 to 1. The panel draws its legend the same way.
vec3 heat(float t) {
  return clamp(vec3(3.0 * t, 3.0 * t - 1.0, 3.0 * t - 2.0), 0.0, 1.0);
}

void main() {
  // Texel for pixel, whatever the viewport: one pane can be presented over the window's frame.
  vec2 uv = gl_FragCoord.xy / vec2(textureSize(frame, 0));
  vec3 color = texture(frame, uv).rgb;
  // An 8-bit framebuffer would store NaN as 0 and Inf as 1 (docs/stability.md F15): look first.
  if (markNonFinite && (any(isnan(color)) || any(isinf(color)))) {
    fragColor = vec4(1.0, 0.0, 1.0, 1.0);
    return;
  }
  color *= exposure;
  if (markOverOne && max(color.r, max(color.g, color.b)) > 1.0) {
    fragColor = vec4(0.0, 1.0, 1.0, 1.0);
    return;
  }
  color = clamp(color, 0.0, 1.0);
  if (showDifference) {
    vec3 difference = abs(color - clamp(exposure * texture(reference, uv).rgb, 0.0, 1.0));
    float largest = max(difference.r, max(difference.g, difference.b));
    color = heat(largest / differenceScale);
  }
  fragColor = vec4(color, 1.0);
}
