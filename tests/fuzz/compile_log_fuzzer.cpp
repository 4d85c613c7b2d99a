// SPDX-License-Identifier: MIT
// libFuzzer entry point for the compile-log parser: a driver's log is untrusted text (it
// quotes identifiers from the shader), so any bytes must give a bounded description.
#include "render/shader_library.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string log(reinterpret_cast<const char*>(data), size);
  const std::string described = illum::describeCompileLog(log, "per_pixel.frag");
  // Every line is cut, and there are at most kMaxCompileLogLines of them.
  if (described.size() > illum::kMaxCompileLogLines * (illum::kMaxCompileLogLineLength + 4) +
                             illum::kMaxCompileLogLines)
    __builtin_trap();
  return 0;
}
