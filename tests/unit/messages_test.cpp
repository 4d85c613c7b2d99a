// SPDX-License-Identifier: MIT
// Pieces of illum's messages: the list of programs an error offers, and which names are shown
// as they are (valid UTF-8, up to U+10FFFF) rather than escaped.
#include "core/error.h"
#include "lighting/shading_model.h"

#include <gtest/gtest.h>

namespace illum {
namespace {

TEST(Messages, TheProgramListNamesEachProgramOnceWithCommas) {
  std::string expected;
  for (std::size_t i = 0; i < kPrograms.size(); ++i)
    expected += std::string(i == 0                      ? ""
                            : i + 1 == kPrograms.size() ? " or "
                                                        : ", ") +
                std::string(kPrograms[i].name);
  EXPECT_EQ(programNameList(" or "), expected);
}

TEST(Messages, FourByteUtf8UpToTheLastCodePointIsShownAsItIs) {
  for (const std::string text : {"\xF0\x9F\x98\x80", "\xF3\xA0\x80\x81", "\xF4\x8F\xBF\xBF"})
    EXPECT_EQ(displayText(text), text);
  // Past U+10FFFF is not UTF-8.
  EXPECT_NE(displayText("\xF4\x90\x80\x80"), "\xF4\x90\x80\x80");
}

}  // namespace
}  // namespace illum
