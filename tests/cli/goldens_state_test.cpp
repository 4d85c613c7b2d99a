// SPDX-License-Identifier: MIT
// What illum keeps between CI runs: the goldens' manifest is never replaced when it cannot be
// read nor rewritten by an update that stopped short, a number beyond double is bad input, and
// a scene's own thresholds and the frame count mean the same named alone or in a batch.
#include "cli_support.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <fstream>

#include <sys/stat.h>
#include <sys/wait.h>

namespace illum {
namespace {

namespace fs = std::filesystem;

using test::contains;

const fs::path kAssets = test::sourceDir() / "assets";

std::vector<std::string> render(const std::vector<std::string>& extra) {
  std::vector<std::string> arguments = {"render", "--size", "64x48", "--model", "phong"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return arguments;
}

class GoldensState : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy_file(kAssets / "torus.gltf", scratch_ / "torus.gltf");
    const auto made = update();
    ASSERT_EQ(made.exitCode, 0) << made.output;
  }
  test::ProcessResult update(std::vector<std::string> extra = {}) {
    extra.insert(extra.begin(), {scene(), "--check", goldens(), "--update", "--out", out()});
    return test::runIllum(render(extra));
  }
  test::ProcessResult check(std::vector<std::string> extra = {}) {
    extra.insert(extra.begin(), {scene(), "--check", goldens(), "--out", out()});
    return test::runIllum(render(extra));
  }
  std::string scene() const { return (scratch_ / "torus.gltf").string(); }
  std::string goldens() const { return (scratch_ / "goldens").string(); }
  std::string out() const { return (scratch_ / "out").string(); }
  fs::path manifest() const { return scratch_ / "goldens" / "illum-goldens.json"; }
  void writeManifest(const std::string& text) const { std::ofstream(manifest()) << text; }
  test::ScratchDir scratch_;
};

TEST_F(GoldensState, ANumberBeyondDoubleIsBadInputNamingTheManifest) {
  for (const char* text :
       {R"({"thresholds": {"max": 1e400}})", R"({"frames": 1e400})", R"({"size": [-1e309, 48]})",
        R"({"scenes": {"torus": {"mean": 1e999}}})"}) {
    writeManifest(text);
    const auto result = check();
    EXPECT_EQ(result.exitCode, 2) << text << "\n" << result.output;
    EXPECT_TRUE(contains(result.output, "illum-goldens.json: holds a number beyond the range"))
        << text << "\n"
        << result.output;
  }
}

TEST_F(GoldensState, AnUpdateNeverReplacesAManifestItCannotRead) {
  for (const char* text : {R"({"thresholds": {"max": 2,}})", R"({"thresholds": {"max": "2"}})",
                           R"({"thresold": {}})", R"({"thresholds": {"max": 1e400}})"}) {
    writeManifest(text);
    const auto goldenBefore = test::fileBytes(scratch_ / "goldens" / "phong.png");
    const auto result = update({"--size", "32x24"});
    EXPECT_EQ(result.exitCode, 2) << text << "\n" << result.output;
    EXPECT_EQ(test::fileBytes(manifest()), text) << "the manifest was replaced:\n" << result.output;
    EXPECT_EQ(test::fileBytes(scratch_ / "goldens" / "phong.png"), goldenBefore)
        << "a golden was written though the manifest could not be read";
  }
}

TEST_F(GoldensState, AnInterruptedUpdateLeavesTheManifestAsItWas) {
  const std::string before = test::fileBytes(manifest());
  // 400 frames at another size, stopped once the first few goldens are on disk.
  const int status =
      test::interruptIllumAfter(render({scene(), "--check", goldens(), "--update", "--out", out(),
                                        "--frames", "400", "--size", "32x24"}),
                                "of 400 frames", 1, SIGTERM);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_EQ(test::fileBytes(manifest()), before)
      << "the manifest describes goldens the update never wrote";
  // The next check of the goldens as they were made reads the manifest without a false word.
  const auto result = check();
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_FALSE(contains(result.output, "warning:")) << result.output;
}

TEST_F(GoldensState, AScenesOwnThresholdsApplyWhenItIsNamedAlone) {
  std::string torus = test::fileBytes(scene());
  const auto at = torus.find("\"shininess\"");
  ASSERT_NE(at, std::string::npos);
  torus.replace(at, torus.find_first_of(",}", at) - at, "\"shininess\": 3");
  std::ofstream(scene()) << torus;
  ASSERT_EQ(check().exitCode, 1);
  std::string text = test::fileBytes(manifest());
  text.replace(text.find("\"scenes\": {}"), 12,
               R"("scenes": {"torus": {"max": 255, "mean": 255}})");
  writeManifest(text);
  const auto lenient = check();
  EXPECT_EQ(lenient.exitCode, 0) << lenient.output;
  EXPECT_TRUE(contains(lenient.output, "torus by the manifest's")) << lenient.output;
}

TEST_F(GoldensState, AnotherFrameCountIsWarnedAboutLikeAnotherSize) {
  ASSERT_EQ(update({"--frames", "3"}).exitCode, 0);
  const auto result = check({"--frames", "4"});
  EXPECT_TRUE(contains(result.output,
                       "illum-goldens.json: the goldens are of 3 frame(s) a "
                       "program, this run renders 4 (give --frames 3)"))
      << result.output;
}

TEST_F(GoldensState, AGoldenOfAnotherSizeIsRefusedFromItsHeaderWithoutDecoding) {
  // A header claiming 16384x16384 and nothing after it: decoding it would allocate a gigabyte.
  const unsigned char header[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0,
                                  13,   'I', 'H', 'D', 'R',  0,    0,    0x40, 0, 0, 0,
                                  0x40, 0,   8,   6,   0,    0,    0,    0,    0, 0, 0};
  std::ofstream(scratch_ / "goldens" / "phong.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(header), sizeof header);
  const auto result = check();
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_TRUE(contains(result.output, "phong.png: is 16384x16384 but ")) << result.output;
}

TEST_F(GoldensState, SceneNamesThatAreIllumsOwnFilesAreRefusedUpFront) {
  for (const char* name : {"check-report.json.gltf", "illum-goldens.json.gltf"}) {
    test::ScratchDir scenes;
    fs::copy_file(kAssets / "torus.gltf", scenes / "torus.gltf");
    fs::copy_file(kAssets / "torus.gltf", scenes / name);
    const auto result = test::runIllum(
        render({scenes.path().string(), "--check", goldens(), "--update", "--out", out() + "2"}));
    EXPECT_EQ(result.exitCode, 2) << name << "\n" << result.output;
    EXPECT_TRUE(contains(result.output, "the name of illum's own file beside them"))
        << result.output;
    EXPECT_FALSE(fs::exists(out() + "2")) << name;
  }
}

TEST_F(GoldensState, AnUpdateSaysWhatIsNewWhatChangedAndByHowMuch) {
  const auto same = update({"--model", "phong,blinn"});
  EXPECT_TRUE(contains(same.output, "(1 new, 0 changed, 1 unchanged)")) << same.output;
  std::string torus = test::fileBytes(scene());
  const auto at = torus.find("\"shininess\"");
  ASSERT_NE(at, std::string::npos);
  torus.replace(at, torus.find_first_of(",}", at) - at, "\"shininess\": 3");
  std::ofstream(scene()) << torus;
  const auto drifted = update({"--model", "phong,blinn"});
  EXPECT_TRUE(contains(drifted.output, "(0 new, 2 changed, 0 unchanged)")) << drifted.output;
  EXPECT_TRUE(contains(drifted.output, "changed " + goldens() + "/phong.png: max "))
      << drifted.output;
}

TEST_F(GoldensState, UpdateMissingAddsOnlyTheGoldensThatAreNotThere) {
  const std::string phong = test::fileBytes(scratch_ / "goldens" / "phong.png");
  const std::string manifestBefore = test::fileBytes(manifest());
  // The scene drifts; --update-missing adds Blinn's golden and leaves Phong's as it was.
  std::string torus = test::fileBytes(scene());
  const auto at = torus.find("\"shininess\"");
  torus.replace(at, torus.find_first_of(",}", at) - at, "\"shininess\": 3");
  std::ofstream(scene()) << torus;
  const auto result = update({"--model", "phong,blinn", "--update-missing"});
  ASSERT_EQ(result.exitCode, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "(1 new, 0 changed, 1 kept)")) << result.output;
  EXPECT_TRUE(fs::exists(scratch_ / "goldens" / "blinn.png"));
  EXPECT_EQ(test::fileBytes(scratch_ / "goldens" / "phong.png"), phong);
  EXPECT_EQ(test::fileBytes(manifest()), manifestBefore);
}

TEST_F(GoldensState, AnUpdateWritesTheReportItIsAskedFor) {
  const fs::path report = scratch_ / "reports" / "update.json";
  const auto result = update({"--report", report.string()});
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_TRUE(contains(test::fileBytes(report), "phong.png")) << test::fileBytes(report);
}

// The --max-error cache ($XDG_CACHE_HOME/illum/): only regular files are read or replaced.
class MaxErrorCache : public ::testing::Test {
 protected:
  test::ProcessResult pick(const std::string& environment) {
    return test::runIllum(
        {"render", "--max-error", "0.02", "--size", "64x48", "--out", (scratch_ / "out").string()},
        environment + " timeout -s KILL 120");
  }
  std::string cacheHome() const { return "XDG_CACHE_HOME='" + (scratch_ / "cache").string() + "'"; }
  fs::path cache(const char* name) const { return scratch_ / "cache" / "illum" / name; }
  test::ScratchDir scratch_;
};

TEST_F(MaxErrorCache, AFifoAFolderOrADeviceThereIsPassedOverNeverBlockingOrAborting) {
  fs::create_directories(scratch_ / "cache" / "illum");
  ASSERT_EQ(mkfifo(cache("cost-model.csv").c_str(), 0600), 0);
  fs::create_directory(cache("choice.csv"));
  const auto result = pick(cacheHome());
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "the --max-error cache is passed over")) << result.output;
  EXPECT_FALSE(contains(result.output, "cached in")) << "it says it cached what it did not";
  EXPECT_TRUE(fs::is_fifo(cache("cost-model.csv")));
  EXPECT_TRUE(fs::is_directory(cache("choice.csv")));
  fs::remove(cache("cost-model.csv"));
  fs::create_symlink("/dev/zero", cache("cost-model.csv"));
  const auto zero = pick(cacheHome());
  EXPECT_EQ(zero.exitCode, 0) << zero.output;
  EXPECT_EQ(fs::read_symlink(cache("cost-model.csv")), "/dev/zero");
}

TEST_F(MaxErrorCache, CoefficientsThatMakeNoSenseAreMeasuredAgain) {
  ASSERT_EQ(pick(cacheHome()).exitCode, 0);
  const std::string row = test::fileBytes(cache("cost-model.csv"));
  ASSERT_EQ(std::count(row.begin(), row.end(), ','), 7) << row;
  const std::string fields = row.substr(0, row.find(',', row.find(',') + 1));  // key, when
  // Four coefficients (a cost is never free), the floor frame's milliseconds, the spread.
  for (const char* numbers :
       {"-1,-1,-1,-1,1,0", "1e308,1e308,1e308,1e308,1,0", "nan,1e-5,1e-5,1e-5,1,0", "0,0,0,0,1,0",
        "1e-5,1e-5,1e-5,1e-5,0,0", "1e-5,1e-5,1e-5,1e-5,1,-1", "1e-5,1e-5,1e-5,1e-5,1"}) {
    std::ofstream(cache("cost-model.csv")) << fields << "," << numbers << "\n";
    const auto result = pick(cacheHome());
    EXPECT_EQ(result.exitCode, 0) << result.output;
    EXPECT_TRUE(contains(result.output, "cost model measured ")) << numbers << "\n"
                                                                 << result.output;
    EXPECT_FALSE(contains(result.output, "nan ms")) << result.output;
  }
}

TEST_F(MaxErrorCache, ACacheFileThatTheSceneReadsIsNeverWritten) {
  // The scene keeps its triangle in cache/illum/choice.csv: the cache's own name.
  const fs::path folder = scratch_ / "cache" / "illum";
  fs::create_directories(folder);
  const float triangle[] = {-1, -1, 0, 1, -1, 0, 0, 1, 0};
  std::ofstream(folder / "choice.csv", std::ios::binary)
      .write(reinterpret_cast<const char*>(triangle), sizeof triangle);
  std::ofstream(folder / "s.gltf") << R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
"nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
"accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
"min": [-1, -1, 0], "max": [1, 1, 0]}], "bufferViews": [{"buffer": 0, "byteLength": 36}],
"buffers": [{"uri": "choice.csv", "byteLength": 36}]})";
  const std::string before = test::fileBytes(folder / "choice.csv");
  const auto result = test::runIllum({"render", (folder / "s.gltf").string(), "--max-error", "0.02",
                                      "--size", "64x48", "--out", (scratch_ / "out").string()},
                                     cacheHome() + " timeout -s KILL 120");
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_TRUE(contains(result.output, "the --max-error cache is passed over")) << result.output;
  EXPECT_EQ(test::fileBytes(folder / "choice.csv"), before) << "the cache wrote over a buffer";
}

TEST_F(MaxErrorCache, AHomeThatIsGoneIsNotCreated) {
  const fs::path gone = scratch_ / "gone";
  const auto result = pick("env -u XDG_CACHE_HOME HOME='" + gone.string() + "'");
  EXPECT_EQ(result.exitCode, 0) << result.output;
  EXPECT_FALSE(fs::exists(gone)) << "illum made a folder outside the cache root";
}

}  // namespace
}  // namespace illum
