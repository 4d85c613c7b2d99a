// SPDX-License-Identifier: MIT
// Per-pixel (Phong) shading: the model is evaluated at every fragment with the interpolated
// normal, renormalized, since interpolation shortens it and flattens the highlight. With
// ILLUM_UNIT_NORMAL 0 it is used as it is: the phong-unnormalized program shows that mistake.

// Its inputs, uniforms and output are declared before it, for each target, from one
// description of the program's interface in illum.
void main() {
  vec3 V = illumViewDirection(illumPositionView);
#if ILLUM_UNIT_NORMAL
  vec3 N = illumShadingNormal(illumNormalView, V);
#else
  vec3 N = illumNormalView;
#endif
#if ILLUM_DOUBLE_SIDED
  if (!gl_FrontFacing) N = -N;
#endif
  IllumMaterial material = illumMaterial;
#if ILLUM_BASE_COLOR_INPUTS
  // glTF's base colour: the factor times COLOR_0 times the texture, here at the pixel.
  material.baseColor *= illumVertexColor.rgb * texture(illumBaseColorMap, illumUv).rgb;
#endif
#if ILLUM_SHAPED_LIGHTS
  vec3 color = illumIlluminateShaped(material, illumAmbientIntensity, illumLights,
                                     illumLightShapes, N, V, illumPositionView, ILLUM_LOBE);
#else
  vec3 color = illumIlluminate(material, illumAmbientIntensity, illumLights, N, V,
                               illumPositionView, ILLUM_LOBE);
#endif
  illumFragColor = illumEncodeOutput(color);
}
