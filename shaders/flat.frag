// SPDX-License-Identifier: MIT

uniform vec3 illumColor;  // linear RGB

layout(location = 0) out vec4 illumFragColor;

void main() {
  illumFragColor = vec4(illumColor, 1.0);
}
