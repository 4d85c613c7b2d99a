// SPDX-License-Identifier: MIT
//
// Built-in meshes with exact normals, for the default scene, the assets and the tests.
#pragma once

#include "scene/scene.h"

namespace illum {

// A UV sphere of the given radius about the origin: `segments` around +Y, `rings` from pole to
// pole; normals are the exact sphere normals. segments >= 3, rings >= 2.
Mesh uvSphere(double radius, int segments, int rings);

// A square in the XZ plane, centred at the origin, facing +Y, split into cells x cells quads.
Mesh grid(double size, int cells);

// A torus about +Y: the tube of radius minorRadius runs around a circle of majorRadius.
// Its inner half is concave, where highlights bend the other way. segments, sides >= 3.
Mesh torus(double majorRadius, double minorRadius, int segments, int sides);

}  // namespace illum
