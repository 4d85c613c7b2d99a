// SPDX-License-Identifier: MIT
// Gouraud shading, fragment stage: only picks the interpolated colour of the visible side.

in vec3 illumColorFront;  // linear, unclamped
in vec3 illumColorBack;

layout(location = 0) out vec4 illumFragColor;  // linear, or sRGB under ILLUM_OUTPUT_SRGB

void main() {
  vec3 color = (ILLUM_DOUBLE_SIDED && !gl_FrontFacing) ? illumColorBack : illumColorFront;
  illumFragColor = illumEncodeOutput(color);
}
