// SPDX-License-Identifier: MIT
// Gouraud shading, fragment stage: only picks the interpolated colour of the visible side.

// Its inputs, uniforms and output are declared before it, for each target, from one
// description of the program's interface in illum.
void main() {
  vec3 color = (ILLUM_DOUBLE_SIDED && !gl_FrontFacing) ? illumColorBack : illumColorFront;
  illumFragColor = illumEncodeOutput(color);
}
