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

Status writeFileAtomically(const std::filesystem::path& path,
                           const std::vector<std::uint8_t>& bytes) {
  const std::string name = path.string();
  std::string temporary = name + ".partial-XXXXXX";
  const int fd = mkstemp(temporary.data());
  if (fd < 0) return Error{ErrorKind::OutputFailed, name, std::strerror(errno)};
  const auto fail = [&](int error) -> Status {
    ::close(fd);
    std::remove(temporary.c_str());
    return Error{ErrorKind::OutputFailed, name, std::strerror(error)};
  };
  for (std::size_t written = 0; written < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return fail(n < 0 ? errno : ENOSPC);
    written += std::size_t(n);
  }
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

}  // namespace illum
