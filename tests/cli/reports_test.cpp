// SPDX-License-Identifier: MIT
// The reports a CI job reads: the JUnit file of every kind of run holds to the rules of Jenkins'
// strict schemas (tests/data/junit/jenkins-strict.xsd, checked with xmllint), and a run that
// stops before rendering still writes it.
#include "cli_support.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>

namespace illum {
namespace {

namespace fs = std::filesystem;

using test::contains;

const fs::path kSchema = test::sourceDir() / "tests" / "data" / "junit" / "jenkins-strict.xsd";
const fs::path kFrames = test::sourceDir() / "tests" / "data" / "flip";

test::ProcessResult validate(const fs::path& xml) {
  return test::runCommand("'" ILLUM_XMLLINT "' --noout --schema '" + kSchema.string() + "' '" +
                          xml.string() + "'");
}

std::vector<std::string> render(const std::vector<std::string>& extra) {
  std::vector<std::string> arguments = {"render", "--size", "64x48", "--model", "phong"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return arguments;
}

TEST(Reports, TheSchemaRefusesWhatStrictJenkinsRefuses) {
  test::ScratchDir scratch;
  for (
      const char* bad :
      {R"(<testsuites skipped="0"><testsuite name="a" tests="0" failures="0" errors="0"/></testsuites>)",
       R"(<testsuites><testsuite name="a" tests="0" failures="0" errors="0" time="0.1234567"/></testsuites>)",
       R"(<testsuites><testsuite name="a" tests="1" failures="0"><testcase name="x"/></testsuite></testsuites>)"}) {
    std::ofstream(scratch / "bad.xml") << bad;
    EXPECT_NE(validate(scratch / "bad.xml").exitCode, 0) << bad;
  }
}

TEST(Reports, EveryJunitFileHoldsToTheStrictJenkinsRules) {
  test::ScratchDir scratch;
  const fs::path goldens = scratch / "goldens", out = scratch / "out";
  const auto junit = [&](const std::string& name) { return (scratch / "reports" / name).string(); };
  const auto run = [&](std::vector<std::string> arguments, int exitCode) {
    const auto result = test::runIllum(arguments);
    EXPECT_EQ(result.exitCode, exitCode) << result.output;
  };
  run(render({"--check", goldens.string(), "--update", "--out", out.string(), "--junit",
              junit("update.xml")}),
      0);
  run(render({"--check", goldens.string(), "--out", out.string(), "--junit", junit("pass.xml")}),
      0);
  run(render({"--model", "blinn", "--check", goldens.string(), "--out", out.string(), "--junit",
              junit("missing.xml")}),
      2);
  fs::copy_file(kFrames / "default-phong.png", goldens / "phong.png",
                fs::copy_options::overwrite_existing);
  run(render({"--check", goldens.string(), "--out", out.string(), "--junit", junit("size.xml")}),
      2);
  // Before anything is rendered: the goldens folder is not there.
  run(render({"--check", (scratch / "none").string(), "--out", out.string(), "--junit",
              junit("early.xml"), "--report", junit("early.json")}),
      2);
  EXPECT_TRUE(contains(test::fileBytes(junit("early.xml")), "no such folder of goldens"));
  EXPECT_TRUE(contains(test::fileBytes(junit("early.json")), "no such folder of goldens"));
  fs::create_directories(scratch / "a");
  fs::create_directories(scratch / "b");
  fs::copy_file(kFrames / "default-phong.png", scratch / "a" / "phong.png");
  fs::copy_file(kFrames / "default-gouraud.png", scratch / "b" / "phong.png");
  fs::copy_file(kFrames / "default-blinn.png", scratch / "b" / "blinn.png");
  run({"compare", (scratch / "a").string(), (scratch / "b").string(), "--allow-missing", "--junit",
       junit("compare.xml")},
      1);
  // A comparison that cannot happen still writes the reports asked for.
  fs::create_directories(scratch / "c");
  fs::copy_file(kFrames / "default-blinn.png", scratch / "c" / "blinn.png");
  run({"compare", (scratch / "a").string(), (scratch / "c").string(), "--allow-missing", "--junit",
       junit("nothing.xml"), "--report", junit("nothing.json")},
      2);
  EXPECT_TRUE(contains(test::fileBytes(junit("nothing.json")), "nothing was compared"));
  for (const char* name : {"update.xml", "pass.xml", "missing.xml", "size.xml", "early.xml",
                           "compare.xml", "nothing.xml"}) {
    ASSERT_TRUE(fs::exists(junit(name))) << name << " was not written";
    const auto checked = validate(junit(name));
    EXPECT_EQ(checked.exitCode, 0) << name << "\n"
                                   << checked.output << test::fileBytes(junit(name));
  }
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t found = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++found;
  return found;
}

TEST(Reports, TheJsonNamesDiffImagesMissingGoldensAndTheRendererAndEachErrorIsOneLine) {
  test::ScratchDir scratch;
  const fs::path goldens = scratch / "goldens", out = scratch / "out";
  ASSERT_EQ(test::runIllum(render({"--check", goldens.string(), "--update", "--out", out.string()}))
                .exitCode,
            0);
  // phong drifts (its golden is Gouraud's frame); blinn has no golden.
  ASSERT_TRUE(test::driftPhongsGolden(goldens, scratch.path()));
  const auto result = test::runIllum({"render", "--size", "64x48", "--model", "phong,blinn",
                                      "--check", goldens.string(), "--out", out.string()});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_EQ(count(result.output, "no golden for"), 1u) << "an error said twice:\n" << result.output;
  EXPECT_TRUE(
      contains(result.output, "diff images beside the failed frames, under " + out.string()))
      << result.output;
  const std::string json = test::fileBytes(out / "check-report.json");
  EXPECT_TRUE(contains(json, "\"diff_images\": [\"" + (out / "phong-0000.diff.png").string()))
      << json;
  EXPECT_TRUE(contains(
      json, "\"only_in\": \"test\", \"golden\": \"" + (goldens / "blinn.png").string() + "\""))
      << json;
  EXPECT_TRUE(contains(json, "\"renderer\": \"")) << json;
}

}  // namespace
}  // namespace illum
