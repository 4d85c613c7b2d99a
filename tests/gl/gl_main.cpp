// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cstring>

namespace illum {
extern bool gUpdateGoldens;
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--update-goldens") == 0) illum::gUpdateGoldens = true;
  return RUN_ALL_TESTS();
}
