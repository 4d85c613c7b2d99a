// SPDX-License-Identifier: MIT
//
// illum never writes to a file it reads, and never outside the folder it was given. Each
// command lists every path it will read and every path it will write in one OutputPlan, after
// its options are parsed and before anything is written (before the GL context, too); check()
// refuses a plan in which a write could land on an input. Paths are compared by their real
// path (symbolic links followed) and, where the file exists, by device and inode (hard links).
#pragma once

#include "core/error.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace illum {

class OutputPlan {
 public:
  // Says whether a path relative to a written folder may be one of the files written there.
  using NamePattern = std::function<bool(const std::filesystem::path& relative)>;

  // A file the command reads; `role` names it in a refusal: "the scene", "a golden (--check)".
  void read(const std::filesystem::path& file, std::string role);
  // A file the command writes, named by the option that asked for it ("--junit").
  void write(const std::filesystem::path& file, std::string option);
  // A folder the command writes into, with the names it may write there.
  void writeInto(const std::filesystem::path& folder, std::string option, NamePattern mayWrite);

  // The whole plan: no write on a read file (the same real path or the same inode), no written
  // file that is a folder, no two writes to the same file. A refusal is a BadOption (exit 2)
  // naming the option and both paths.
  Status check() const;

  // One more write, checked against the reads (the viewer's screenshots and saves, whose names
  // come while it runs).
  Status checkWrite(const std::filesystem::path& file, const std::string& option) const;
  // One more read, checked against the writes (a scene's buffers, known once it is parsed).
  Status checkRead(const std::filesystem::path& file, const std::string& role) const;

  // A path as the plan compares it, resolved once when it is added.
  struct Resolved {
    std::filesystem::path real;  // symbolic links of the existing part followed
    std::optional<std::pair<std::uint64_t, std::uint64_t>> inode;  // device, inode
    bool folder = false;
  };
  static Resolved resolve(const std::filesystem::path& path);

 private:
  struct Entry {
    std::filesystem::path path;
    std::string label;  // a read's role, a write's option
    NamePattern mayWrite;
    Resolved resolved;
  };
  std::vector<Entry> reads_, writes_, folders_;
};

// True when `inner` is `outer` or lies inside it, after both are resolved to real paths.
bool isSameOrInside(const std::filesystem::path& inner, const std::filesystem::path& outer);

}  // namespace illum
