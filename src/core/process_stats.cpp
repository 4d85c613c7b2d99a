// SPDX-License-Identifier: MIT
#include "core/process_stats.h"

#include <algorithm>
#include <cstdio>

#include <sys/resource.h>

#include <unistd.h>

namespace illum {

std::size_t residentKiB() {
  std::FILE* file = std::fopen("/proc/self/statm", "r");
  if (file == nullptr) return 0;
  unsigned long size = 0, resident = 0;
  const int read = std::fscanf(file, "%lu %lu", &size, &resident);
  std::fclose(file);
  return read == 2 ? resident * std::size_t(sysconf(_SC_PAGESIZE)) / 1024 : 0;
}

namespace {

std::optional<std::uint64_t> memAvailableBytes() {
  std::FILE* file = std::fopen("/proc/meminfo", "r");
  if (file == nullptr) return std::nullopt;
  std::optional<std::uint64_t> result;
  char line[256];
  while (std::fgets(line, sizeof line, file))
    if (unsigned long long kib = 0; std::sscanf(line, "MemAvailable: %llu kB", &kib) == 1)
      result = std::uint64_t(kib) * 1024;
  std::fclose(file);
  return result;
}

std::optional<std::uint64_t> addressSpaceLeft() {
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return std::nullopt;
  std::FILE* file = std::fopen("/proc/self/statm", "r");
  if (file == nullptr) return std::nullopt;
  unsigned long pages = 0;
  const int read = std::fscanf(file, "%lu", &pages);
  std::fclose(file);
  if (read != 1) return std::nullopt;
  const std::uint64_t used = std::uint64_t(pages) * std::uint64_t(sysconf(_SC_PAGESIZE));
  return used >= limit.rlim_cur ? 0 : limit.rlim_cur - used;
}

}  // namespace

std::optional<std::uint64_t> allocatableBytes() {
  const auto available = memAvailableBytes();
  const auto addressSpace = addressSpaceLeft();
  if (available && addressSpace) return std::min(*available, *addressSpace);
  return available ? available : addressSpace;
}

}  // namespace illum
