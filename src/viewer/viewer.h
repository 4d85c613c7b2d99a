// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"
#include "scene/scene.h"

namespace illum {

// Opens the viewer window on the scene and returns when it is closed. Without a display it
// fails at once with a NoBackend error that points to `illum render`.
Status runViewer(const Scene& scene);

}  // namespace illum
