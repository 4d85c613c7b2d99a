// SPDX-License-Identifier: MIT
#include "core/output_plan.h"

#include <optional>
#include <utility>

#include <sys/stat.h>

namespace illum {
namespace {

namespace fs = std::filesystem;

using Resolved = OutputPlan::Resolved;

bool sameFile(const Resolved& a, const Resolved& b) {
  return a.real == b.real || (a.inode && b.inode && *a.inode == *b.inode);
}

// The path below `outer`, or nullopt when `inner` is not inside it. Both are real paths; a
// folder of `inner` counts as `outer` when it is the same folder by device and inode, so a
// bind mount of a folder is that folder.
std::optional<fs::path> below(const fs::path& inner, const fs::path& outer) {
  if (const fs::path relative = inner.lexically_relative(outer);
      !relative.empty() && *relative.begin() != "..")
    return relative;
  struct stat target {};
  if (::stat(outer.c_str(), &target) != 0) return std::nullopt;
  fs::path tail;
  for (fs::path folder = inner;; folder = folder.parent_path()) {
    struct stat info {};
    if (::stat(folder.c_str(), &info) == 0 && info.st_dev == target.st_dev &&
        info.st_ino == target.st_ino)
      return tail.empty() ? fs::path(".") : tail;
    if (folder == folder.parent_path()) return std::nullopt;
    tail = tail.empty() ? folder.filename() : folder.filename() / tail;
  }
}

std::string quoted(const fs::path& path) {
  return "'" + path.string() + "'";
}

Error refusal(const std::string& option, const std::string& message) {
  return Error{ErrorKind::BadOption, option, message};
}

}  // namespace

OutputPlan::Resolved OutputPlan::resolve(const fs::path& path) {
  std::error_code ec;
  Resolved resolved;
  resolved.real = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) resolved.real = fs::absolute(path, ec).lexically_normal();
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0) {
    resolved.inode = std::pair<std::uint64_t, std::uint64_t>{info.st_dev, info.st_ino};
    resolved.folder = S_ISDIR(info.st_mode);
  }
  return resolved;
}

bool isSameOrInside(const fs::path& inner, const fs::path& outer) {
  return below(OutputPlan::resolve(inner).real, OutputPlan::resolve(outer).real).has_value();
}

void OutputPlan::read(const fs::path& file, std::string role) {
  reads_.push_back({file, std::move(role), nullptr, resolve(file)});
}

void OutputPlan::write(const fs::path& file, std::string option) {
  writes_.push_back({file, std::move(option), nullptr, resolve(file)});
}

void OutputPlan::writeInto(const fs::path& folder, std::string option, NamePattern mayWrite) {
  folders_.push_back({folder, std::move(option), std::move(mayWrite), resolve(folder)});
}

Status OutputPlan::checkWrite(const fs::path& file, const std::string& option) const {
  const Resolved written = resolve(file);
  for (const Entry& read : reads_) {
    const Resolved& input = read.resolved;
    if (!sameFile(written, input)) continue;
    const bool sameName =
        fs::absolute(file).lexically_normal() == fs::absolute(read.path).lexically_normal();
    const std::string how = sameName                     ? ""
                            : written.real == input.real ? " (through a symbolic link)"
                                                         : " (a hard link of it)";
    return refusal(option, quoted(file) + " is " + read.label +
                               (sameName ? "" : " " + quoted(read.path) + how) +
                               ", which illum reads; it never writes to a file it reads");
  }
  if (written.folder) return refusal(option, quoted(file) + " is a folder; expected a file name");
  return success();
}

Status OutputPlan::checkRead(const fs::path& file, const std::string& role) const {
  OutputPlan late = *this;
  late.reads_ = {{file, role, nullptr, resolve(file)}};
  return late.check();
}

Status OutputPlan::check() const {
  for (std::size_t w = 0; w < writes_.size(); ++w) {
    if (Status status = checkWrite(writes_[w].path, writes_[w].label); !status) return status;
    for (std::size_t other = 0; other < w; ++other)
      if (sameFile(writes_[w].resolved, writes_[other].resolved))
        return refusal(writes_[w].label, quoted(writes_[w].path) + " is also the file of " +
                                             writes_[other].label +
                                             "; give each output its own file");
  }
  for (const Entry& folder : folders_) {
    const fs::path& real = folder.resolved.real;
    for (const Entry& read : reads_)
      if (auto relative = below(read.resolved.real, real); relative && folder.mayWrite(*relative))
        return refusal(folder.label, "would write " + quoted(folder.path / *relative) +
                                         ", which is " + read.label + " " + quoted(read.path) +
                                         "; illum never writes to a file it reads");
    for (const Entry& write : writes_)
      if (auto relative = below(write.resolved.real, real); relative && folder.mayWrite(*relative))
        return refusal(write.label, quoted(write.path) + " is also a file that " + folder.label +
                                        " writes; give it another name");
  }
  return success();
}

}  // namespace illum
