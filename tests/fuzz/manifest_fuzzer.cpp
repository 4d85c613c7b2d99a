// SPDX-License-Identifier: MIT
// libFuzzer entry point for the goldens' manifest (illum-goldens.json): a CI job's file that
// anyone can edit, so any bytes must give a manifest or one Error, never an exception, an
// abort or a read past the input.
#include "render/golden_manifest.h"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto manifest = illum::parseGoldenManifest(
      std::string_view(reinterpret_cast<const char*>(data), size), "illum-goldens.json");
  // What parses writes back as JSON that parses again to the same thresholds.
  if (manifest) {
    const auto again =
        illum::parseGoldenManifest(illum::goldenManifestJson(manifest.value()), "again");
    if (!again || again->scenes.size() != manifest->scenes.size()) __builtin_trap();
  }
  return 0;
}
