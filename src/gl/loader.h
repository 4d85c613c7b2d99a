// SPDX-License-Identifier: MIT
// Kept apart from gl.h so that a file which must include a platform's GL header (osmesa.h)
// can still load illum's entry points.
#pragma once

namespace illum::gl {

using ProcAddressFunction = void* (*)(const char* name);

// Loads every entry point through getProcAddress. Returns the name of the first one missing,
// or nullptr when all were found. Call with the context current.
const char* loadFunctions(ProcAddressFunction getProcAddress);

}  // namespace illum::gl
