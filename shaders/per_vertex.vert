// SPDX-License-Identifier: MIT
// Gouraud shading: the model is evaluated at each vertex and the colour interpolated
// (perspective-correct) across the triangle. Highlights that fall between vertices are lost:
// that is the method, not a bug.

// Its inputs, uniforms and output are declared before it, for each target, from one
// description of the program's interface in illum.
void main() {
  vec3 positionView = (illumViewFromLocal * vec4(illumPosition, 1.0)).xyz;
  vec3 V = illumViewDirection(positionView);
  vec3 N = illumShadingNormal(illumNormalViewFromLocal * illumNormal, V);
  illumColorFront = illumIlluminate(illumMaterial, illumAmbientIntensity, illumLights, N, V,
                                    positionView, ILLUM_LOBE);
  illumColorBack = ILLUM_DOUBLE_SIDED
      ? illumIlluminate(illumMaterial, illumAmbientIntensity, illumLights, -N, V, positionView,
                        ILLUM_LOBE)
      : illumColorFront;
  gl_Position = illumClipFromLocal * vec4(illumPosition, 1.0);
}
