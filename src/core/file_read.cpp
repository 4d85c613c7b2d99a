// SPDX-License-Identifier: MIT
#include "core/file_read.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace illum {

std::string describeFileType(unsigned mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISREG(mode)) return "a regular file";
  return "not a regular file";
}

std::string describeByteCount(std::uintmax_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

Expected<std::string> readRegularFile(const std::filesystem::path& path, std::uintmax_t maxBytes,
                                      ErrorKind tooLargeKind) {
  const std::string name = path.string();
  const int fd = ::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int error = errno;
    if (error == ENOENT) return Error{ErrorKind::FileNotFound, name, "no such file"};
    if (error == ENAMETOOLONG) return Error{ErrorKind::FileUnreadable, name, "file name too long"};
    return Error{ErrorKind::FileUnreadable, name, std::strerror(error)};
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) return Error{ErrorKind::FileUnreadable, name, std::strerror(errno)};
  if (!S_ISREG(info.st_mode))
    return Error{ErrorKind::FileUnreadable, name,
                 "is " + describeFileType(info.st_mode) + ", not a regular file"};
  const auto tooLarge = [&] {
    return Error{tooLargeKind, name, "larger than illum's limit of " + describeByteCount(maxBytes)};
  };
  if (std::uintmax_t(info.st_size) > maxBytes) return tooLarge();
  // The file may grow or shrink between fstat and read: read until end of file, never past
  // maxBytes + 1.
  std::string bytes;
  bytes.reserve(std::size_t(std::min<std::uintmax_t>(maxBytes + 1, info.st_size + 4096)));
  bytes.resize(std::size_t(info.st_size));
  std::size_t used = 0;
  for (;;) {
    if (used == bytes.size()) {
      if (bytes.size() > maxBytes) return tooLarge();
      bytes.resize(std::min<std::uintmax_t>(maxBytes + 1, bytes.size() + 4096));
    }
    const ssize_t n = ::read(fd, bytes.data() + used, bytes.size() - used);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Error{ErrorKind::FileUnreadable, name, std::strerror(errno)};
    if (n == 0) break;
    used += std::size_t(n);
  }
  if (used > maxBytes) return tooLarge();
  bytes.resize(used);
  return bytes;
}

}  // namespace illum
