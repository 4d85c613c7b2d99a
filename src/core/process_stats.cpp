// SPDX-License-Identifier: MIT
#include "core/process_stats.h"

#include <cstdio>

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

}  // namespace illum
