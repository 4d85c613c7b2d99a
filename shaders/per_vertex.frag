// SPDX-License-Identifier: MIT
// Gouraud shading, fragment stage: only picks the interpolated colour of the visible side.

in vec3 colorFront;
in vec3 colorBack;

layout(location = 0) out vec4 fragColor;

void main() {
  vec3 color = (DOUBLE_SIDED && !gl_FrontFacing) ? colorBack : colorFront;
  fragColor = vec4(color, 1.0);
}
