// SPDX-License-Identifier: MIT
// Per-pixel (Phong) shading, vertex stage: passes the view-space position and normal on for
// interpolation. The lighting is in the fragment stage.

layout(location = 0) in vec3 illumPosition;  // vertex position, local (object) space
layout(location = 1) in vec3 illumNormal;    // vertex normal, local space, any length

uniform mat4 illumClipFromLocal;        // P * V * M: local space to clip space
uniform mat4 illumViewFromLocal;        // V * M: local space to view space (eye at the origin)
uniform mat3 illumNormalViewFromLocal;  // inverse transpose of V * M's 3x3: right under any scale

out vec3 illumPositionView;  // view space
out vec3 illumNormalView;    // view space, unit length at the vertices

void main() {
  illumPositionView = (illumViewFromLocal * vec4(illumPosition, 1.0)).xyz;
  illumNormalView = illumShadingNormal(illumNormalViewFromLocal * illumNormal,
                                       illumViewDirection(illumPositionView));
  gl_Position = illumClipFromLocal * vec4(illumPosition, 1.0);
}
