// SPDX-License-Identifier: MIT
// Per-pixel (Phong) shading: the model is evaluated at every fragment with the interpolated
// normal, renormalized, since interpolation shortens it and flattens the highlight. With
// ILLUM_UNIT_NORMAL false it is used as it is: the phong-unnormalized program shows that
// mistake.

// Its inputs, uniforms and output are declared before it, for each target, from one
// description of the program's interface in illum.
void main() {
  vec3 V = illumViewDirection(illumPositionView);
  vec3 N = ILLUM_UNIT_NORMAL ? illumShadingNormal(illumNormalView, V) : illumNormalView;
  if (ILLUM_DOUBLE_SIDED && !gl_FrontFacing) N = -N;
#if ILLUM_SHAPED_LIGHTS
  vec3 color = illumIlluminateShaped(illumMaterial, illumAmbientIntensity, illumLights,
                                     illumLightShapes, N, V, illumPositionView, ILLUM_LOBE);
#else
  vec3 color = illumIlluminate(illumMaterial, illumAmbientIntensity, illumLights, N, V,
                               illumPositionView, ILLUM_LOBE);
#endif
  illumFragColor = illumEncodeOutput(color);
}
