// SPDX-License-Identifier: MIT
// Per-pixel (Phong) shading: the model is evaluated at every fragment with the interpolated
// normal, renormalized, since interpolation shortens it and flattens the highlight. With
// UNIT_NORMAL false it is used as it is: the phong-unnormalized program shows that mistake.

in vec3 positionView;
in vec3 normalView;

uniform Material material;
uniform vec3 ambientIntensity;
uniform PointLight lights[LIGHT_ARRAY_SIZE];

layout(location = 0) out vec4 fragColor;

void main() {
  vec3 V = viewDirection(positionView);
  vec3 N = UNIT_NORMAL ? shadingNormal(normalView, V) : normalView;
  if (DOUBLE_SIDED && !gl_FrontFacing) N = -N;
  vec3 color = illuminate(material, ambientIntensity, lights, N, V, positionView, LOBE);
  fragColor = vec4(color, 1.0);  // unclamped: the framebuffer clamps, once
}
