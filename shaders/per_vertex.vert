// SPDX-License-Identifier: MIT
// Gouraud shading: the model is evaluated at each vertex and the colour interpolated
// (perspective-correct) across the triangle. Highlights that fall between vertices are lost;
// that is the method, not a bug.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 clipFromLocal;
uniform mat4 viewFromLocal;
uniform mat3 normalViewFromLocal;  // inverse transpose of viewFromLocal: right under any scale
uniform Material material;
uniform vec3 ambientIntensity;
uniform PointLight lights[LIGHT_ARRAY_SIZE];

// Unclamped, so that clamping happens once, at output.
out vec3 colorFront;
out vec3 colorBack;  // lit with -N for the back faces of double-sided materials

void main() {
  vec3 positionView = (viewFromLocal * vec4(position, 1.0)).xyz;
  vec3 V = viewDirection(positionView);
  vec3 N = shadingNormal(normalViewFromLocal * normal, V);
  colorFront = illuminate(material, ambientIntensity, lights, N, V, positionView, LOBE);
  colorBack = DOUBLE_SIDED
      ? illuminate(material, ambientIntensity, lights, -N, V, positionView, LOBE)
      : colorFront;
  gl_Position = clipFromLocal * vec4(position, 1.0);
}
