// SPDX-License-Identifier: MIT
// Gouraud shading, fragment stage: only picks the interpolated colour of the visible side.

// Its inputs, uniforms and output are declared before it, for each target, from one
// description of the program's interface in illum.
void main() {
#if ILLUM_DOUBLE_SIDED
  bool back = !gl_FrontFacing;
#else
  bool back = false;
#endif
  vec3 color = back ? illumColorBack : illumColorFront;
#if ILLUM_BASE_COLOR_INPUTS
  color = color * texture(illumBaseColorMap, illumUv).rgb +
          (back ? illumSpecularBack : illumSpecularFront);
#endif
  illumFragColor = illumEncodeOutput(color);
}
