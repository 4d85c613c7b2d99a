// SPDX-License-Identifier: MIT
//
// illum's version, from the project's CMake version. Defined in one generated source
// (core/version.cpp.in), so a version bump recompiles one file, not every file.
#pragma once

namespace illum {

const char* illumVersion();

}  // namespace illum
