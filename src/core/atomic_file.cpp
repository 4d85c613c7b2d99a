// SPDX-License-Identifier: MIT
#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace illum {

namespace {

// 0 on success, else the errno of the failed write.
int writeAll(int fd, std::string_view bytes) {
  for (std::size_t written = 0; written < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : ENOSPC;
    written += std::size_t(n);
  }
  return 0;
}

// A device or pipe given as the output (/dev/null, /dev/full, a FIFO) is written in place:
// renaming over it would replace the device node itself.
Status writeInPlace(const std::string& name, std::string_view bytes) {
  const int fd = ::open(name.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return Error{ErrorKind::OutputFailed, name, std::strerror(errno)};
  int error = writeAll(fd, bytes);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) return Error{ErrorKind::OutputFailed, name, std::strerror(error)};
  return success();
}

}  // namespace

Status writeFileAtomically(const std::filesystem::path& path, std::string_view bytes) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    if (std::filesystem::is_directory(status))
      return Error{ErrorKind::OutputFailed, name, "is a folder"};
    return writeInPlace(name, bytes);
  }
  std::string temporary = name + ".partial-XXXXXX";
  const int fd = mkstemp(temporary.data());
  if (fd < 0) return Error{ErrorKind::OutputFailed, name, std::strerror(errno)};
  const auto fail = [&](int error) -> Status {
    ::close(fd);
    std::remove(temporary.c_str());
    return Error{ErrorKind::OutputFailed, name, std::strerror(error)};
  };
  if (int error = writeAll(fd, bytes)) return fail(error);
  // mkstemp creates 0600; an image should be as readable as any file the user writes.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(fd, 0666 & ~mask) != 0) return fail(errno);
  if (::close(fd) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    return Error{ErrorKind::OutputFailed, name, std::strerror(error)};
  }
  if (std::rename(temporary.c_str(), name.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    return Error{ErrorKind::OutputFailed, name, std::strerror(error)};
  }
  return success();
}

Status writeFileAtomically(const std::filesystem::path& path,
                           const std::vector<std::uint8_t>& bytes) {
  return writeFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace illum
