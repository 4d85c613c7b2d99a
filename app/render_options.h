// SPDX-License-Identifier: MIT
//
// The checks of `illum render`'s options that look at more than one of them.
#pragma once

#include "core/error.h"
#include "render/render_job.h"

#include <string>

namespace illum {

// The checks across options, once all are parsed (--update needs --check, EXR is linear, ...).
Status checkCiRenderOptions(RenderJob& job);

}  // namespace illum
