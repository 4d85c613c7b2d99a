// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

namespace illum {

// This process's resident set size in KiB (Linux /proc/self/statm), 0 where unknown.
std::size_t residentKiB();

// How many more bytes this process can expect to allocate: the smaller of what the address
// space limit (RLIMIT_AS) leaves and the system's MemAvailable. nullopt where neither is known.
std::optional<std::uint64_t> allocatableBytes();

}  // namespace illum
