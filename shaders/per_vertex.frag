// SPDX-License-Identifier: MIT
// Gouraud shading, fragment stage: only picks the interpolated colour of the visible side.

// Its inputs, uniforms and output are declared before it, for each target, from one
// description of the program's interface in illum.
void main() {
  bool back = ILLUM_DOUBLE_SIDED && !gl_FrontFacing;
  vec3 color = back ? illumColorBack : illumColorFront;
#if ILLUM_BASE_COLOR_INPUTS
  color = color * texture(illumBaseColorMap, illumUv).rgb +
          (back ? illumSpecularBack : illumSpecularFront);
#endif
  illumFragColor = illumEncodeOutput(color);
}
