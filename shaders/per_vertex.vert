// SPDX-License-Identifier: MIT
// Gouraud shading: the model is evaluated at each vertex and the colour interpolated
// (perspective-correct) across the triangle. Highlights that fall between vertices are lost:
// that is the method, not a bug.

layout(location = 0) in vec3 illumPosition;  // vertex position, local (object) space
layout(location = 1) in vec3 illumNormal;    // vertex normal, local space, any length

uniform mat4 illumClipFromLocal;        // P * V * M: local space to clip space
uniform mat4 illumViewFromLocal;        // V * M: local space to view space (eye at the origin)
uniform mat3 illumNormalViewFromLocal;  // inverse transpose of V * M's 3x3: right under any scale
uniform IllumMaterial illumMaterial;                     // see IllumMaterial
uniform vec3 illumAmbientIntensity;                      // I_a, linear RGB
uniform IllumPointLight illumLights[ILLUM_LIGHT_ARRAY_SIZE];  // positions in view space

// Linear and unclamped, so that clamping happens once, at output.
out vec3 illumColorFront;
out vec3 illumColorBack;  // lit with -N for the back faces of double-sided materials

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
