// SPDX-License-Identifier: MIT
#pragma once

#include "core/error.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace illum {

// Writes bytes to an unnamed file in path's folder (Linux O_TMPFILE), then links it into
// place: a reader sees either the old file or the whole new one, and a failed or killed run
// (SIGKILL included) leaves nothing behind. Where the file system refuses O_TMPFILE, a named
// temporary beside path is renamed into place instead. An existing character device
// (/dev/null) is written in place, a FIFO only while something reads it; other kinds of file
// are refused by name.
//
// No fsync: the promise covers illum failing or being killed (SIGKILL included), not the
// machine losing power, after which the newest files may be lost (never torn by illum).
Status writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);
Status writeFileAtomically(const std::filesystem::path& path,
                           const std::vector<std::uint8_t>& bytes);

// writeFileAtomically, with path's folder (and its parents) made first: for the reports a CI
// job names in a folder of its own (--junit out/reports/junit.xml).
Status writeFileMakingFolder(const std::filesystem::path& path, std::string_view bytes);

// For tests, a deterministic full disk: with a value, every later write fails with ENOSPC
// once that many bytes of the file are written; nullopt restores real writes.
void failWritesAfterBytesForTesting(std::optional<std::size_t> bytes);

// Gives a file opened with O_TMPFILE (written whole by then) its name, replacing what is there
// atomically. nullopt: /proc/self/fd is not mounted, and the file cannot be linked.
std::optional<Status> linkUnnamedFile(int fd, const std::filesystem::path& path);

struct NamedFile {
  std::string name;  // inside the folder
  std::string bytes;
};

// Writes every file into folder (made first, with its parents), each atomically, after checking
// that every name is free or a regular file: a plan that cannot be carried out whole writes
// nothing. An occupied name is a BadOption of `option`.
Status writeFileSet(const std::filesystem::path& folder, const std::vector<NamedFile>& files,
                    const std::string& option);

}  // namespace illum
