// SPDX-License-Identifier: MIT
// Gouraud shading: the model is evaluated at each vertex and the colour interpolated
// (perspective-correct) across the triangle. Highlights that fall between vertices are lost:
// that is the method, not a bug.

// Its inputs, uniforms and output are declared before it, for each target, from one
// description of the program's interface in illum.
vec3 illumLit(IllumMaterial material, vec3 N, vec3 V, vec3 positionView) {
#if ILLUM_SHAPED_LIGHTS
  return illumIlluminateShaped(material, illumAmbientIntensity, illumLights, illumLightShapes, N,
                               V, positionView, ILLUM_LOBE);
#else
  return illumIlluminate(material, illumAmbientIntensity, illumLights, N, V, positionView,
                         ILLUM_LOBE);
#endif
}

void main() {
  vec3 positionView = (illumViewFromLocal * vec4(illumPosition, 1.0)).xyz;
  vec3 V = illumViewDirection(positionView);
  vec3 N = illumShadingNormal(illumNormalViewFromLocal * illumNormal, V);
#if ILLUM_BASE_COLOR_INPUTS
  // A texture has no value at a vertex. Ambient and diffuse are C times what arrives, so they
  // are lit here with C = factor times COLOR_0 and tinted by the texture per pixel, and the
  // highlight has no C, so it is lit apart and added untinted (glTF's order, and the
  // fixed-function pipeline's separate specular colour).
  IllumMaterial tinted = illumMaterial;
  tinted.baseColor *= illumColor.rgb;
  tinted.kSpecular = 0.0;
  IllumMaterial shine = illumMaterial;
  shine.kAmbient = 0.0;
  shine.kDiffuse = 0.0;
  illumColorFront = illumLit(tinted, N, V, positionView);
  illumSpecularFront = illumLit(shine, N, V, positionView);
#if ILLUM_DOUBLE_SIDED
  illumColorBack = illumLit(tinted, -N, V, positionView);
  illumSpecularBack = illumLit(shine, -N, V, positionView);
#else
  illumColorBack = illumColorFront;
  illumSpecularBack = illumSpecularFront;
#endif
  illumUv = illumTexCoord;
#else
  illumColorFront = illumLit(illumMaterial, N, V, positionView);
#if ILLUM_DOUBLE_SIDED
  illumColorBack = illumLit(illumMaterial, -N, V, positionView);
#else
  illumColorBack = illumColorFront;
#endif
#endif
  gl_Position = illumClipFromLocal * vec4(illumPosition, 1.0);
}
