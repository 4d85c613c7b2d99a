// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>

namespace illum {

// This process's resident set size in KiB (Linux /proc/self/statm), 0 where unknown.
std::size_t residentKiB();

}  // namespace illum
