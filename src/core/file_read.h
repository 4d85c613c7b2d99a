// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace illum {

// Reads a whole regular file of at most maxBytes. The file is opened without blocking and
// checked with fstat on the open descriptor, so a FIFO, a device such as /dev/zero or a
// folder is refused by name instead of blocking or reading without end. Errors name the path
// and the real cause (ENAMETOOLONG, EACCES, ...); a file over maxBytes is kind tooLargeKind.
Expected<std::string> readRegularFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                                      ErrorKind tooLargeKind = ErrorKind::FileUnreadable);

// What a file-system object is, for messages: "a folder", "a FIFO", "a block device", ...
std::string describeFileType(unsigned mode);

// "8 MiB", "512 KiB", "300 bytes": limits in messages.
std::string describeByteCount(std::uintmax_t bytes);

}  // namespace illum
