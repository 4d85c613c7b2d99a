// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"

#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace illum {

// Writes bytes to a temporary file beside path, then renames it into place: a reader sees
// either the old file or the whole new one, and a failed write leaves nothing behind.
Status writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);
Status writeFileAtomically(const std::filesystem::path& path,
                           const std::vector<std::uint8_t>& bytes);

}  // namespace illum
