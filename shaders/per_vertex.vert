// SPDX-License-Identifier: MIT
// Gouraud shading: the model is evaluated at each vertex and the colour interpolated
// (perspective-correct) across the triangle. Highlights that fall between vertices are lost:
// that is the method, not a bug.

// Its inputs, uniforms and output are declared before it, for each target, from one
// description of the program's interface in illum.
vec3 illumLit(vec3 N, vec3 V, vec3 positionView) {
#if ILLUM_SHAPED_LIGHTS
  return illumIlluminateShaped(illumMaterial, illumAmbientIntensity, illumLights, illumLightShapes,
                               N, V, positionView, ILLUM_LOBE);
#else
  return illumIlluminate(illumMaterial, illumAmbientIntensity, illumLights, N, V, positionView,
                         ILLUM_LOBE);
#endif
}

void main() {
  vec3 positionView = (illumViewFromLocal * vec4(illumPosition, 1.0)).xyz;
  vec3 V = illumViewDirection(positionView);
  vec3 N = illumShadingNormal(illumNormalViewFromLocal * illumNormal, V);
  illumColorFront = illumLit(N, V, positionView);
  illumColorBack = ILLUM_DOUBLE_SIDED ? illumLit(-N, V, positionView) : illumColorFront;
  gl_Position = illumClipFromLocal * vec4(illumPosition, 1.0);
}
