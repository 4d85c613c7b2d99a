// SPDX-License-Identifier: MIT
// The resident size the viewer's `report` prints: in KiB, so between what this process holds
// at least and what the machine has.
#include "core/process_stats.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace illum {
namespace {

std::size_t memTotalKiB() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::size_t value = 0;
  while (meminfo >> key >> value)
    if (key == "MemTotal:") return value;
  return 0;
}

TEST(ProcessStats, TheResidentSizeIsInKiB) {
  const std::size_t total = memTotalKiB();
  ASSERT_GT(total, 0u);
  const std::size_t before = residentKiB();
  EXPECT_GT(before, 512u);  // a test binary with GoogleTest holds more than half a MiB
  EXPECT_LT(before, total);
  // 64 MiB touched page by page shows as at least 60 MiB more.
  std::vector<char> block(std::size_t(64) << 20);
  for (std::size_t i = 0; i < block.size(); i += 4096) block[i] = char(i);
  const std::size_t after = residentKiB();
  EXPECT_GE(after, before + 60 * 1024) << before << " -> " << after;
  EXPECT_LT(after, before + 80 * 1024) << before << " -> " << after;
  EXPECT_NE(block[4096], 1);
}

}  // namespace
}  // namespace illum
