// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace illum {

// A program's source as PlayCanvas's own preprocessor reads it. That preprocessor takes
// `#if X` for "X is defined", compares values as text and refuses + and - in an #if: so each
// switch is defined (on) or left undefined (off) and tested with #ifdef, and the arithmetic
// that catches a define with no value is left out.
std::string inPlayCanvasForm(const std::string& source);

}  // namespace illum
