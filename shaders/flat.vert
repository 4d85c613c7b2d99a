// SPDX-License-Identifier: MIT
// One colour, no lighting: light markers, the wireframe overlay, and the benchmark's floor.

layout(location = 0) in vec3 illumPosition;  // local space

uniform mat4 illumClipFromLocal;  // P * V * M

void main() {
  gl_Position = illumClipFromLocal * vec4(illumPosition, 1.0);
}
