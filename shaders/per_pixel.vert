// SPDX-License-Identifier: MIT
// Per-pixel (Phong) shading, vertex stage: passes the view-space position and normal on for
// interpolation. The lighting is in the fragment stage.

// Its inputs, uniforms and output are declared before it, for each target, from one
// description of the program's interface in illum.
void main() {
  illumPositionView = (illumViewFromLocal * vec4(illumPosition, 1.0)).xyz;
  illumNormalView = illumShadingNormal(illumNormalViewFromLocal * illumNormal,
                                       illumViewDirection(illumPositionView));
#if ILLUM_BASE_COLOR_INPUTS
  illumVertexColor = illumColor;
  illumUv = illumTexCoord;
#endif
  gl_Position = illumClipFromLocal * vec4(illumPosition, 1.0);
}
