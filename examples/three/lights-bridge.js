// SPDX-License-Identifier: MIT
//
// illum's lighting library lit by three.js's own lights: a ShaderMaterial with `lights: true`
// whose fragment stage hands three's point lights and ambient light to illumIlluminate().
// Copy it as it is; `library` is the text of `illum export-shaders --target three --part
// library` (illum_lighting.glsl).
//
// What maps: each PointLight's view-space position (three's pointLights[j].position) and its
// colour times intensity (pointLights[j].color) become an IllumPointLight. The sum of the
// AmbientLights (ambientLightColor) is I_a. What does not: the lecture model has no falloff, so
// a PointLight's `decay` and `distance` are ignored; directional, spot, hemisphere and area
// lights, light probes and shadows are not read. The output goes through three's
// linearToOutputTexel(), so it follows renderer.outputColorSpace and render targets.

const vertexShader = /* glsl */ `
out vec3 illumPositionView;  // view space
out vec3 illumNormalView;    // view space, unit length at the vertices, as illum's programs
void main() {
  vec4 positionView = modelViewMatrix * vec4(position, 1.0);
  illumPositionView = positionView.xyz;
  // Unit length at each vertex, so a scaled mesh interpolates as illum's programs do; a zero
  // normal stays zero, and illumShadingNormal() makes it face the eye.
  vec3 normalView = normalMatrix * normal;
  illumNormalView = dot(normalView, normalView) > 0.0 ? normalize(normalView) : normalView;
  gl_Position = projectionMatrix * positionView;
}
`;

const fragmentMain = /* glsl */ `
uniform IllumMaterial illumMaterial;
in vec3 illumPositionView;
in vec3 illumNormalView;
layout(location = 0) out highp vec4 illumFragColor;
void main() {
  IllumPointLight lights[ILLUM_LIGHT_ARRAY_SIZE];
#if NUM_POINT_LIGHTS > 0
  for (int j = 0; j < NUM_POINT_LIGHTS; ++j)
    lights[j] = IllumPointLight(pointLights[j].position, pointLights[j].color);
#endif
  vec3 V = illumViewDirection(illumPositionView);
  vec3 N = illumShadingNormal(illumNormalView, V);
  vec3 color = illumIlluminate(illumMaterial, ambientLightColor, lights, N, V,
                               illumPositionView, ILLUM_LOBE);
  illumFragColor = linearToOutputTexel(vec4(color, 1.0));
}
`;

// material: { baseColor: [r, g, b], kAmbient, kDiffuse, kSpecular, shininess, normalized },
// linear; lobe: 'phong' or 'blinn'.
export function illumLitMaterial(THREE, library, material, lobe = 'phong') {
  return new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    lights: true,
    defines: { ILLUM_LOBE: lobe === 'blinn' ? 'ILLUM_LOBE_BLINN' : 'ILLUM_LOBE_PHONG' },
    uniforms: THREE.UniformsUtils.merge([THREE.UniformsLib.lights, {
      illumMaterial: { value: { ...material, baseColor: new THREE.Vector3(...material.baseColor) } },
    }]),
    vertexShader,
    // three writes its light counts into the material's own source, not into `defines`.
    fragmentShader: '#include <common>\n#include <lights_pars_begin>\n' +
                    '#define ILLUM_LIGHT_COUNT NUM_POINT_LIGHTS\n' + library + fragmentMain,
  });
}
