// SPDX-License-Identifier: MIT
// `illum compare` as users run it: every exit code, the one-line errors, the reports and the
// diff images, folder matching and --allow-missing.
#include "cli_support.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace illum {
namespace {

namespace fs = std::filesystem;

const fs::path kFrames = test::sourceDir() / "tests" / "data" / "flip";

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t found = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++found;
  return found;
}

// Two folders: phong.png equal on both sides, gouraud.png different (Phong against Gouraud).
struct Folders {
  test::ScratchDir scratch;
  fs::path reference = scratch / "reference", test = scratch / "test";
  Folders() {
    fs::create_directories(reference);
    fs::create_directories(test);
    fs::copy_file(kFrames / "default-phong.png", reference / "phong.png");
    fs::copy_file(kFrames / "default-phong.png", test / "phong.png");
    fs::copy_file(kFrames / "default-phong.png", reference / "gouraud.png");
    fs::copy_file(kFrames / "default-gouraud.png", test / "gouraud.png");
  }
};

TEST(CompareCli, EqualFramesPassWithZeroFigures) {
  const auto result =
      test::runIllum({"compare", (kFrames / "default-phong.png").string(),
                      (kFrames / "default-phong.png").string(), "--max", "0", "--flip", "0"});
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_NE(result.output.find("default-phong.png: max 0  mean 0.000  rmse 0.000  p99 0  bad "
                               "0.000%  flip 0.0000 (weighted median 0.0000)  ok"),
            std::string::npos)
      << result.output;
}

TEST(CompareCli, AFrameOverAThresholdExitsWith1AndSaysWhich) {
  const auto result = test::runIllum({"compare", (kFrames / "default-phong.png").string(),
                                      (kFrames / "default-gouraud.png").string(), "--flip", "0.01",
                                      "--mean", "100", "--max", "255"});
  EXPECT_EQ(result.exitCode, 1) << result.output;
  EXPECT_NE(result.output.find("default-gouraud.png: "), std::string::npos);
  EXPECT_NE(result.output.find("FAILED: flip 0.04113 > 0.01"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("1 outside the thresholds"), std::string::npos);
}

// As ImageMagick's `compare -metric AE` and jest-image-snapshot do, two different frames fail
// unless the user says how different they may be; a threshold given adds to the defaults.
TEST(CompareCli, WithoutThresholdsTheDefaultsFailDifferentFrames) {
  const std::string phong = (kFrames / "default-phong.png").string();
  const std::string gouraud = (kFrames / "default-gouraud.png").string();
  const auto different = test::runIllum({"compare", phong, gouraud});
  EXPECT_EQ(different.exitCode, 1) << different.output;
  EXPECT_NE(different.output.find("FAILED: max 149 > 2; mean 1.943 > 0.01"), std::string::npos)
      << different.output;
  EXPECT_NE(different.output.find("with thresholds max 2, mean 0.01: 1 outside"), std::string::npos)
      << different.output;
  const auto same = test::runIllum({"compare", phong, phong});
  EXPECT_EQ(same.exitCode, 0) << same.output;
  const auto flipAdded = test::runIllum({"compare", phong, gouraud, "--flip", "0.5"});
  EXPECT_EQ(flipAdded.exitCode, 1) << "--flip 0.5 dropped the default max and mean";
  EXPECT_NE(flipAdded.output.find("thresholds max 2, mean 0.01, flip 0.5"), std::string::npos)
      << flipAdded.output;
  const auto only =
      test::runIllum({"compare", phong, gouraud, "--flip", "0.5", "--thresholds-only"});
  EXPECT_EQ(only.exitCode, 0) << only.output;
  EXPECT_NE(only.output.find("with thresholds flip 0.5:"), std::string::npos) << only.output;
  const auto none = test::runIllum({"compare", phong, gouraud, "--thresholds-only"});
  EXPECT_EQ(none.exitCode, 2) << none.output;
}

TEST(CompareCli, FoldersAreMatchedByNameAndReported) {
  Folders folders;
  const fs::path report = folders.scratch / "out" / "report.json";
  const fs::path junit = folders.scratch / "out" / "junit.xml";
  const fs::path diff = folders.scratch / "diff";
  fs::create_directories(report.parent_path());
  const auto result =
      test::runIllum({"compare", folders.reference.string(), folders.test.string(), "--max", "10",
                      "--bad-share", "0.5", "--thresholds-only", "--report", report.string(),
                      "--junit", junit.string(), "--diff", diff.string()});
  EXPECT_EQ(result.exitCode, 1) << result.output;
  // Name order: gouraud before phong.
  EXPECT_LT(result.output.find("gouraud.png: max"), result.output.find("phong.png: max"));

  const std::string json = test::fileBytes(report);
  EXPECT_NE(json.find("\"passed\": false"), std::string::npos) << json;
  EXPECT_NE(json.find("\"ppd\": 67"), std::string::npos);
  EXPECT_NE(json.find("\"name\": \"gouraud.png\""), std::string::npos);
  EXPECT_NE(json.find("{\"figure\": \"max\", \"value\": 149, \"threshold\": 10}"),
            std::string::npos)
      << json;
  EXPECT_EQ(count(json, "\"failures\": []"), 1u);  // phong.png's
  // The run's thresholds and each frame's, under the keys the goldens' manifest uses.
  EXPECT_EQ(count(json, "\"thresholds\": {\"max\": 10, \"bad_share\": 0.5}"), 3u) << json;
  EXPECT_EQ(count(json, "{"), count(json, "}"));

  const std::string xml = test::fileBytes(junit);
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0), 0u);
  EXPECT_EQ(count(xml, "<testsuites "), 1u);
  EXPECT_EQ(count(xml, "</testsuites>"), 1u);
  EXPECT_EQ(count(xml, "<testcase "), 2u);
  EXPECT_EQ(count(xml, "<failure type=\"threshold\" message=\"max 149 &gt; 10\">"), 1u) << xml;
  EXPECT_NE(xml.find("tests=\"2\" failures=\"1\""), std::string::npos);

  for (const char* name : {"gouraud.flip.png", "phong.flip.png"}) {
    const auto image = test::readPng(diff / name);
    ASSERT_TRUE(image) << name;
    EXPECT_EQ(image->width, 320);
    EXPECT_EQ(image->height, 240);
  }
  // The heat image has its scale in a strip below the frame; the composite holds reference,
  // test and that image side by side, 2 px apart, under a row of labels.
  for (const char* name : {"gouraud.diff.png", "phong.diff.png"}) {
    const auto image = test::readPng(diff / name);
    ASSERT_TRUE(image) << name;
    EXPECT_EQ(image->width, 320);
    EXPECT_EQ(image->height, 240 + 4 + 8 + 6);
  }
  const auto composite = test::readPng(diff / "gouraud.compare.png");
  ASSERT_TRUE(composite);
  EXPECT_EQ(composite->width, 3 * 320 + 2 * 2);
  EXPECT_EQ(composite->height, 12 + 240 + 18);
  // Equal frames paint the bottom of both scales everywhere: black, and magma's darkest.
  const auto equalHeat = test::readPng(diff / "phong.diff.png");
  EXPECT_EQ(std::vector<std::uint8_t>(equalHeat->rgba.begin(), equalHeat->rgba.begin() + 4),
            (std::vector<std::uint8_t>{0, 0, 0, 255}));
  const auto equalFlip = test::readPng(diff / "phong.flip.png");
  EXPECT_EQ(std::vector<std::uint8_t>(equalFlip->rgba.begin(), equalFlip->rgba.begin() + 4),
            (std::vector<std::uint8_t>{0, 0, 4, 255}));
}

// A drift of 2 levels is white on the heat image, not the near black of a fixed 64-level scale.
TEST(CompareCli, TheHeatScaleEndsAtTheFramesLargestDifference) {
  test::ScratchDir scratch;
  Image reference{8, 8, std::vector<std::uint8_t>(8 * 8 * 4, 100)};
  Image test = reference;
  test.rgba[0] = 102;  // pixel (0, 0), red, 2 levels up
  test.rgba[4] = 101;  // pixel (1, 0), 1 level
  ASSERT_TRUE(writePng(scratch / "reference.png", reference, true));
  ASSERT_TRUE(writePng(scratch / "test.png", test, true));
  const auto result =
      test::runIllum({"compare", (scratch / "reference.png").string(),
                      (scratch / "test.png").string(), "--diff", (scratch / "diff").string()});
  EXPECT_EQ(result.exitCode, 1) << result.output;  // max 2 is within, mean 3/64 is not
  const auto heat = test::readPng(scratch / "diff" / "test.diff.png");
  ASSERT_TRUE(heat);
  EXPECT_EQ(std::vector<std::uint8_t>(heat->rgba.begin(), heat->rgba.begin() + 3),
            (std::vector<std::uint8_t>{255, 255, 255}))
      << "the largest difference is the top of the scale";
  EXPECT_EQ(std::vector<std::uint8_t>(heat->rgba.begin() + 4, heat->rgba.begin() + 7),
            (std::vector<std::uint8_t>{255, 128, 0}))
      << "half of it is half way up: red to yellow";
}

// A CI job names its reports in a folder of its own: compare makes it, as render --check does.
TEST(CompareCli, ReportsGoIntoFoldersThatDoNotExistYet) {
  Folders folders;
  const fs::path junit = folders.scratch / "new" / "reports" / "junit.xml";
  const fs::path report = folders.scratch / "other" / "report.json";
  const auto result = test::runIllum({"compare", folders.reference.string(), folders.test.string(),
                                      "--junit", junit.string(), "--report", report.string()});
  EXPECT_EQ(result.exitCode, 1) << result.output;  // gouraud.png differs: the check, not a write
  EXPECT_NE(test::fileBytes(junit).find("<testsuites "), std::string::npos) << result.output;
  EXPECT_NE(test::fileBytes(report).find("\"frames\""), std::string::npos) << result.output;
}

TEST(CompareCli, AFrameOnOneSideIsBadInputUnlessAllowed) {
  Folders folders;
  fs::copy_file(kFrames / "default-blinn.png", folders.test / "blinn.png");
  const auto refused =
      test::runIllum({"compare", folders.reference.string(), folders.test.string()});
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_EQ(refused.output, "illum: error: " + (folders.reference / "blinn.png").string() +
                                ": missing: the test folder has it (--allow-missing skips such "
                                "frames)\n");

  const fs::path junit = folders.scratch / "junit.xml";
  const auto allowed = test::runIllum({"compare", folders.reference.string(), folders.test.string(),
                                       "--allow-missing", "--max", "255", "--mean", "255",
                                       "--junit", junit.string()});
  EXPECT_EQ(allowed.exitCode, 0) << allowed.output;
  EXPECT_NE(allowed.output.find("warning: blinn.png: only in the test folder, skipped"),
            std::string::npos);
  EXPECT_NE(test::fileBytes(junit).find("<skipped message=\"only in the test folder\"/>"),
            std::string::npos);
}

TEST(CompareCli, ARendersOutputFolderIsCheckedAgainstItsGoldens) {
  test::ScratchDir scratch;
  const fs::path goldens = scratch / "goldens", out = scratch / "out";
  const std::vector<std::string> render = {"render", "--size", "64x48",     "--model",
                                           "phong",  "--out",  out.string()};
  std::vector<std::string> update = render;
  update.insert(update.end(), {"--check", goldens.string(), "--update"});
  ASSERT_EQ(test::runIllum(update).exitCode, 0);
  // The golden is phong.png, the frame phong-0000.png: one frame of one program.
  const auto same = test::runIllum({"compare", goldens.string(), out.string()});
  EXPECT_EQ(same.exitCode, 0) << same.output;
  EXPECT_EQ(count(same.output, "phong-0000.png: max 0"), 1u) << same.output;
  // A check that fails leaves its diff images beside the frames; compare does not take them
  // for frames.
  ASSERT_TRUE(test::driftPhongsGolden(goldens, scratch.path()));
  std::vector<std::string> check = render;
  check.insert(check.end(), {"--check", goldens.string()});
  ASSERT_EQ(test::runIllum(check).exitCode, 1);
  ASSERT_TRUE(fs::exists(out / "phong-0000.diff.png"));
  const auto failed = test::runIllum({"compare", goldens.string(), out.string()});
  EXPECT_EQ(failed.exitCode, 1) << failed.output;
  EXPECT_EQ(count(failed.output, ".diff.png"), 0u) << failed.output;
  EXPECT_EQ(count(failed.output, "phong-0000.png: max"), 1u) << failed.output;
}

TEST(CompareCli, NothingComparedIsNoPassEvenWithAllowMissing) {
  Folders folders;
  fs::remove(folders.test / "phong.png");
  fs::remove(folders.test / "gouraud.png");
  fs::copy_file(kFrames / "default-blinn.png", folders.test / "blinn.png");
  const auto result = test::runIllum(
      {"compare", folders.reference.string(), folders.test.string(), "--allow-missing"});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("nothing was compared, which is no pass"), std::string::npos)
      << result.output;
}

TEST(CompareCli, BadInputExitsWith2AndOneLine) {
  test::ScratchDir scratch;
  const std::string phong = (kFrames / "default-phong.png").string();
  std::ofstream(scratch / "broken.png") << "not a png";
  test::ScratchDir small;
  ASSERT_TRUE(writePng(small / "small.png", Image{2, 2, std::vector<std::uint8_t>(16, 0)}, true));
  const std::string broken = (scratch / "broken.png").string();
  const std::string smallPng = (small / "small.png").string();
  const std::string folder = scratch.path().string();
  struct Case {
    std::vector<std::string> arguments;
    std::string line;
  };
  const std::vector<Case> cases = {
      {{"compare", phong},
       "compare: needs REFERENCE and TEST: two PNG files or two folders of them"},
      {{"compare", phong, phong, phong},
       phong + ": unexpected argument (compare takes REFERENCE and TEST)"},
      {{"compare", phong, "/nonexistent.png"}, "/nonexistent.png: no such file"},
      {{"compare", phong, broken}, broken + ": not a PNG file"},
      {{"compare", phong, smallPng},
       smallPng + ": is 2x2 but the reference " + phong + " is 320x240"},
      {{"compare", folder, phong},
       phong + ": is a file but " + folder + " is a folder (give two PNG files or two folders)"},
      {{"compare", phong, phong, "--max", "-1"}, "--max: expected levels from 0 to 255, got '-1'"},
      {{"compare", phong, phong, "--bad-share", "2"},
       "--bad-share: expected a fraction from 0 to 1, got '2'"},
      {{"compare", phong, phong, "--flip", "x"},
       "--flip: expected a fraction from 0 to 1, got 'x'"},
      {{"compare", phong, phong, "--ppd", "0"},
       "--ppd: expected pixels per degree, above 0, got '0'"},
      {{"compare", phong, phong, "--report"}, "--report: needs a value"},
      {{"compare", phong, phong, "--frames", "2"}, "--frames: unknown option for 'illum compare'"},
  };
  for (const Case& c : cases) {
    const auto result = test::runIllum(c.arguments);
    EXPECT_EQ(result.exitCode, 2) << c.line;
    EXPECT_EQ(result.output, "illum: error: " + c.line + "\n");
  }
}

TEST(CompareCli, HelpListsTheCompareOptions) {
  const auto result = test::runIllum({"compare", "--help"});
  EXPECT_EQ(result.exitCode, 0);
  for (const char* option : {"--max", "--mean", "--p99", "--bad-share", "--flip", "--ppd", "--diff",
                             "--report", "--junit", "--allow-missing"})
    EXPECT_NE(result.output.find(option), std::string::npos) << option;
}

}  // namespace
}  // namespace illum
