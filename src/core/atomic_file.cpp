// SPDX-License-Identifier: MIT
#include "core/atomic_file.h"

#include "core/file_read.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <random>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace illum {

namespace {

std::optional<std::size_t> gFailAfterBytes;

// 0 on success, else the errno of the failed write.
int writeAll(int fd, std::string_view bytes) {
  for (std::size_t written = 0; written < bytes.size();) {
    std::size_t chunk = bytes.size() - written;
    if (gFailAfterBytes) {
      if (written >= *gFailAfterBytes) return ENOSPC;
      chunk = std::min(chunk, *gFailAfterBytes - written);
    }
    const ssize_t n = ::write(fd, bytes.data() + written, chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : ENOSPC;
    written += std::size_t(n);
  }
  return 0;
}

Error failure(const std::string& name, int error) {
  if (error == ENAMETOOLONG) return Error{ErrorKind::OutputFailed, name, "file name too long"};
  return Error{ErrorKind::OutputFailed, name, std::strerror(error)};
}

// A character device given as the output (/dev/null, /dev/full) is written in place: renaming
// over it would replace the device node. A FIFO is written only when a process is reading it
// (opened without blocking, so a FIFO nobody reads is an error, not a hang).
Status writeInPlace(const std::string& name, unsigned mode, std::string_view bytes) {
  if (!S_ISCHR(mode) && !S_ISFIFO(mode))
    return Error{ErrorKind::OutputFailed, name,
                 "is " + describeFileType(mode) + "; illum writes regular files"};
  const int fd = ::open(name.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    if (errno == ENXIO) return Error{ErrorKind::OutputFailed, name, "is a FIFO that nothing reads"};
    return failure(name, errno);
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  int error = writeAll(fd, bytes);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) return failure(name, error);
  return success();
}

std::string uniqueSibling(const std::string& name) {
  static std::minstd_rand random(std::random_device{}());
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "%08x", unsigned(random()));
  return name + ".partial-" + suffix;
}

// The file behind fd, written whole and still unnamed, linked under path (replacing what is
// there). nullopt: /proc/self/fd is missing.
std::optional<Status> linkIntoPlace(int fd, const std::filesystem::path& path) {
  const std::string name = path.string();
  char self[64];
  std::snprintf(self, sizeof self, "/proc/self/fd/%d", fd);
  if (::linkat(AT_FDCWD, self, AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) return success();
  if (errno != EEXIST) {
    if (errno == ENOENT && ::access("/proc/self/fd", F_OK) != 0) return std::nullopt;
    return failure(name, errno);
  }
  // An existing file is replaced by rename, the only atomic replacement: the data is linked
  // under a sibling name for the instant between link and rename.
  for (int attempt = 0; attempt < 16; ++attempt) {
    const std::string sibling = uniqueSibling(name);
    if (::linkat(AT_FDCWD, self, AT_FDCWD, sibling.c_str(), AT_SYMLINK_FOLLOW) != 0) {
      if (errno == EEXIST) continue;
      return failure(name, errno);
    }
    if (std::rename(sibling.c_str(), name.c_str()) != 0) {
      const int error = errno;
      std::remove(sibling.c_str());
      return failure(name, error);
    }
    return success();
  }
  return failure(name, EEXIST);
}

// The whole file is written before it gets a name (O_TMPFILE), so even SIGKILL leaves
// nothing behind. nullopt: the file system has no O_TMPFILE; the caller falls back.
std::optional<Status> writeUnnamedThenLink(const std::filesystem::path& path,
                                           std::string_view bytes) {
  const std::string name = path.string();
  const std::filesystem::path parent = path.has_parent_path() ? path.parent_path() : ".";
  // 0666 less the umask, as for any file the user writes.
  const int fd = ::open(parent.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd < 0) {
    if (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL) return std::nullopt;
    return failure(name, errno);
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  if (int error = writeAll(fd, bytes)) return failure(name, error);
  return linkIntoPlace(fd, path);
}

// Where O_TMPFILE is refused: a named temporary beside the file, renamed into place.
Status writeNamedThenRename(const std::string& name, std::string_view bytes) {
  std::string temporary = name + ".partial-XXXXXX";
  const int fd = mkstemp(temporary.data());
  if (fd < 0) return failure(name, errno);
  const auto fail = [&](int error) -> Status {
    ::close(fd);
    std::remove(temporary.c_str());
    return failure(name, error);
  };
  if (int error = writeAll(fd, bytes)) return fail(error);
  // mkstemp creates 0600; an image should be as readable as any file the user writes.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, 0666 & ~mask) != 0) return fail(errno);
  if (::close(fd) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    return failure(name, error);
  }
  if (std::rename(temporary.c_str(), name.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    return failure(name, error);
  }
  return success();
}

}  // namespace

std::optional<Status> linkUnnamedFile(int fd, const std::filesystem::path& path) {
  return linkIntoPlace(fd, path);
}

Status writeFileMakingFolder(const std::filesystem::path& path, std::string_view bytes) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec)
    return Error{ErrorKind::OutputFailed, path.string(),
                 "cannot create its folder (" + ec.message() + ")"};
  return writeFileAtomically(path, bytes);
}

Status writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  const std::string name = path.string();
  struct stat info {};
  if (::stat(name.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode)) return Error{ErrorKind::OutputFailed, name, "is a folder"};
    if (!S_ISREG(info.st_mode)) return writeInPlace(name, info.st_mode, bytes);
  } else if (errno == ENAMETOOLONG) {
    return failure(name, errno);
  }
  if (auto written = writeUnnamedThenLink(path, bytes)) return *written;
  return writeNamedThenRename(name, bytes);
}

void failWritesAfterBytesForTesting(std::optional<std::size_t> bytes) {
  gFailAfterBytes = bytes;
}

Status writeFileSet(const std::filesystem::path& folder, const std::vector<NamedFile>& files,
                    const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(folder, ec)) && !fs::is_directory(folder, ec))
    return Error{ErrorKind::BadOption, option,
                 "'" + folder.string() + "' is " +
                     (fs::exists(folder, ec) ? "not a folder" : "a symbolic link to nothing") +
                     "; nothing was written"};
  for (const NamedFile& file : files) {
    const fs::path path = folder / file.name;
    const fs::file_status status = fs::symlink_status(path, ec);
    if (fs::exists(status) && !fs::is_regular_file(status))
      return Error{ErrorKind::BadOption, option,
                   "'" + path.string() + "' is " +
                       (fs::is_directory(status) ? "a folder"
                        : fs::is_symlink(status) ? "a symbolic link"
                                                 : "not a regular file") +
                       ", where illum would write a file; nothing was written"};
  }
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder, ec))
    return Error{ErrorKind::OutputFailed, folder.string(),
                 "cannot create the output folder (" +
                     (ec ? ec.message() : std::string("a file of that name is there")) + ")"};
  for (const NamedFile& file : files)
    if (Status status = writeFileAtomically(folder / file.name, file.bytes); !status) return status;
  return success();
}

Status writeFileAtomically(const std::filesystem::path& path,
                           const std::vector<std::uint8_t>& bytes) {
  return writeFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace illum
