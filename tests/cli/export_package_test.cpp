// SPDX-License-Identifier: MIT
// `illum export-shaders --target npm`: the package's modules hold, byte for byte, the files each
// target's own export writes, Node.js imports them as a bundler would, and package.json says
// what npm and TypeScript need. (example_npm_* install it into a project and draw with it.)
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>

namespace illum {
namespace {

TEST(ExportPackage, EveryModuleHoldsWhatItsTargetExports) {
  test::ScratchDir scratch;
  const auto package = test::runIllum({"export-shaders", "--target", "npm", "--lights", "3",
                                       "--out", (scratch / "package").string()});
  ASSERT_EQ(package.exitCode, 0) << package.output;
  EXPECT_NE(package.output.find("wrote the npm package illum-shaders"), std::string::npos);
  for (const char* target : {"glsl330", "es300", "three", "playcanvas", "vulkan"})
    for (const char* part : {"programs", "library"}) {
      const auto result =
          test::runIllum({"export-shaders", "--target", target, "--part", part, "--lights", "3",
                          "--out", (scratch / target / part).string()});
      ASSERT_EQ(result.exitCode, 0) << result.output;
    }
  // Node.js reads the package through its package.json, as a bundler resolves it.
  const std::filesystem::path check = scratch / "check.mjs";
  std::ofstream(check) << R"(
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
const [packageDir, exportsDir] = process.argv.slice(2);
const manifest = JSON.parse(readFileSync(`${packageDir}/package.json`, 'utf8'));
const shaders = await import(`${packageDir}/${manifest.exports['.'].default}`);
const problems = [];
let compared = 0;
for (const [target, module] of Object.entries(shaders))
  for (const [name, program] of Object.entries(module.programs)) {
    for (const [stage, extension] of [['vertex', 'vert'], ['fragment', 'frag']]) {
      const file = readFileSync(`${exportsDir}/${target}/programs/${name}.${extension}`, 'utf8');
      if (program[stage] !== file) problems.push(`${target} ${name} ${stage}`);
      ++compared;
    }
    if (module.library !== readFileSync(`${exportsDir}/${target}/library/illum_lighting.glsl`, 'utf8'))
      problems.push(`${target} library`);
  }
console.log(`${manifest.name} ${manifest.version} ${manifest.type} types=${manifest.types}`);
console.log(`targets=${Object.keys(shaders).sort().join(',')} compared=${compared}`);
console.log(problems.length ? `differ: ${problems.join('; ')}` : 'all equal');
)";
  const auto result =
      test::runCommand(std::string(ILLUM_NODE) + " '" + check.string() + "' '" +
                       (scratch / "package").string() + "' '" + scratch.path().string() + "'");
  ASSERT_EQ(result.exitCode, 0) << result.output;
  EXPECT_NE(result.output.find("illum-shaders"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find(" module types=index.d.ts"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("targets=es300,glsl330,playcanvas,three,vulkan compared=50"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("all equal"), std::string::npos) << result.output;
  // The typings name every program and every target the modules export.
  const std::string typings = test::fileBytes(scratch / "package" / "index.d.ts");
  for (const char* name :
       {"gouraudBlinn: IllumProgram", "phongUnnormalized: IllumProgram", "'phong-unnormalized'",
        "const playcanvas: IllumTarget", "const vulkan: IllumTarget", "library: string"})
    EXPECT_NE(typings.find(name), std::string::npos) << name << "\n" << typings;
}

// A name the package needs that is taken by something other than a file (here a folder) fails
// the whole export before anything is written.
TEST(ExportPackage, AnOccupiedNameWritesNothing) {
  test::ScratchDir scratch;
  const std::filesystem::path out = scratch / "package";
  std::filesystem::create_directories(out / "package.json");
  const auto result = test::runIllum({"export-shaders", "--target", "npm", "--out", out.string()});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("package.json"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(out / "index.js"));
  EXPECT_FALSE(std::filesystem::exists(out / "es300.js"));
}

}  // namespace
}  // namespace illum
