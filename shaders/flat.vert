// SPDX-License-Identifier: MIT
// One colour, no lighting: light markers, the wireframe overlay, and the benchmark's floor.

layout(location = 0) in vec3 position;

uniform mat4 clipFromLocal;

void main() {
  gl_Position = clipFromLocal * vec4(position, 1.0);
}
