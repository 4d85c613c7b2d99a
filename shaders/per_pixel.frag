// SPDX-License-Identifier: MIT
// Per-pixel (Phong) shading: the model is evaluated at every fragment with the interpolated
// normal, renormalized, since interpolation shortens it and flattens the highlight. With
// ILLUM_UNIT_NORMAL false it is used as it is: the phong-unnormalized program shows that
// mistake.

in vec3 illumPositionView;  // view space
in vec3 illumNormalView;    // view space, interpolated

uniform IllumMaterial illumMaterial;                     // see IllumMaterial
uniform vec3 illumAmbientIntensity;                      // I_a, linear RGB
uniform IllumPointLight illumLights[ILLUM_LIGHT_ARRAY_SIZE];  // positions in view space

layout(location = 0) out vec4 illumFragColor;  // linear, or sRGB under ILLUM_OUTPUT_SRGB

void main() {
  vec3 V = illumViewDirection(illumPositionView);
  vec3 N = ILLUM_UNIT_NORMAL ? illumShadingNormal(illumNormalView, V) : illumNormalView;
  if (ILLUM_DOUBLE_SIDED && !gl_FrontFacing) N = -N;
  vec3 color = illumIlluminate(illumMaterial, illumAmbientIntensity, illumLights, N, V,
                               illumPositionView, ILLUM_LOBE);
  illumFragColor = illumEncodeOutput(color);
}
