// SPDX-License-Identifier: MIT
// Per-pixel (Phong) shading, vertex stage: passes position and normal on for interpolation.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 clipFromLocal;
uniform mat4 viewFromLocal;
uniform mat3 normalViewFromLocal;  // inverse transpose of viewFromLocal: right under any scale

out vec3 positionView;
out vec3 normalView;

void main() {
  positionView = (viewFromLocal * vec4(position, 1.0)).xyz;
  normalView = shadingNormal(normalViewFromLocal * normal, viewDirection(positionView));
  gl_Position = clipFromLocal * vec4(position, 1.0);
}
