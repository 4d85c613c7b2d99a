// SPDX-License-Identifier: MIT
// Files a run reads are never written, named as the user would name them: the goldens'
// manifest, a golden, an image of the scene inside the goldens folder; and a report aimed at
// a folder is refused for what it is. Each case once let a generated mutant through.
#include "cli_support.h"

#include <gtest/gtest.h>

#include <fstream>

namespace illum {
namespace {

namespace fs = std::filesystem;
using test::contains;

constexpr const char* kManifest = "illum-goldens.json";

fs::path makeGoldens(const fs::path& scratch) {
  const fs::path goldens = scratch / "goldens";
  const auto made = test::runBounded(test::tinyRender(
      {"--check", goldens.string(), "--update", "--out", (scratch / "made").string()}));
  EXPECT_EQ(made.exitCode, 0) << made.output;
  return goldens;
}

TEST(DataSafety, NoReportOverwritesTheGoldensManifestOrAGolden) {
  test::ScratchDir scratch;
  const fs::path goldens = makeGoldens(scratch.path());
  const std::string manifest = test::fileBytes(goldens / kManifest);
  const std::string golden = test::fileBytes(goldens / "phong.png");
  ASSERT_FALSE(manifest.empty());
  ASSERT_FALSE(golden.empty());
  for (const char* option : {"--report", "--junit"})
    for (const auto& [victim, what] :
         {std::pair{goldens / kManifest, "the goldens' manifest (--check)"},
          std::pair{goldens / "phong.png", "a golden (--check)"}}) {
      const auto result =
          test::runBounded(test::tinyRender({"--check", goldens.string(), "--out",
                                             (scratch / "out").string(), option, victim.string()}));
      EXPECT_EQ(result.exitCode, 2) << result.output;
      EXPECT_TRUE(contains(result.output, std::string("illum: error: ") + option + ": '" +
                                              victim.string() + "' is " + what))
          << result.output;
    }
  EXPECT_EQ(test::fileBytes(goldens / kManifest), manifest);
  EXPECT_EQ(test::fileBytes(goldens / "phong.png"), golden);
}

TEST(DataSafety, AReportNamingAFolderIsRefusedForWhatItIs) {
  test::ScratchDir scratch;
  const fs::path goldens = makeGoldens(scratch.path());
  const fs::path folder = scratch / "reports";
  fs::create_directories(folder);
  const auto result =
      test::runBounded(test::tinyRender({"--check", goldens.string(), "--out",
                                         (scratch / "out").string(), "--report", folder.string()}));
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_TRUE(contains(result.output, "illum: error: --report: '" + folder.string() +
                                          "' is a folder; expected a file name"))
      << result.output;
  EXPECT_TRUE(fs::is_empty(folder));
  EXPECT_FALSE(fs::exists(scratch / "out"));
}

// A scene kept in its goldens folder whose texture is named like the golden --update writes
// there: the texture is read, so it is never overwritten.
TEST(DataSafety, UpdateNeverWritesOverAnImageTheSceneReads) {
  test::ScratchDir scratch;
  const fs::path goldens = scratch / "goldens";
  fs::create_directories(goldens);
  const fs::path texture = goldens / "phong.png";
  ASSERT_EQ(test::runIllum({"render", "--size", "8x8", "--model", "gouraud", "--out",
                            (scratch / "image").string()})
                .exitCode,
            0);
  fs::copy_file(scratch / "image" / "gouraud-0000.png", texture);
  std::string scene = test::fileBytes(test::sourceDir() / "tests/data/three/textured.gltf");
  const std::size_t uri = scene.find("\"data:image/png;base64,");
  ASSERT_NE(uri, std::string::npos);
  scene.replace(uri, scene.find('"', uri + 1) + 1 - uri, "\"phong.png\"");
  std::ofstream(goldens / "scene.gltf") << scene;
  const std::string before = test::fileBytes(texture);
  const auto result = test::runBounded({"render", (goldens / "scene.gltf").string(), "--model",
                                        "phong", "--size", "32x24", "--check", goldens.string(),
                                        "--update", "--out", (scratch / "out").string()});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_TRUE(contains(result.output, "illum: error: --update: would write '" + texture.string() +
                                          "', which is a file of the scene"))
      << result.output;
  EXPECT_EQ(test::fileBytes(texture), before);
  EXPECT_FALSE(fs::exists(goldens / kManifest));
}

}  // namespace
}  // namespace illum
