// SPDX-License-Identifier: MIT
// illum never writes to a file it reads, and never outside the folder it was given: outputs
// that alias inputs (by name, through links), names that would leave their folder, the video
// path, all-or-nothing exports and reports that agree with the exit code. Every run goes
// through test::runIllum, which also checks that no input file changed.
#include "cli_support.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <random>

namespace illum {
namespace {

namespace fs = std::filesystem;

using test::contains;
using test::tinyRender;
const auto run = [](const std::vector<std::string>& arguments, const std::string& env = "") {
  return test::runBounded(arguments, env);
};

const fs::path kScene = test::sourceDir() / "assets" / "coarse-sphere.gltf";

// goldens/phong-0000.png and phong-0001.png of the built-in scene.
fs::path makeGoldens(const test::ScratchDir& scratch) {
  const fs::path goldens = scratch / "goldens";
  const auto made = run(tinyRender({"--frames", "2", "--check", goldens.string(), "--update",
                                    "--out", (scratch / "made").string()}));
  EXPECT_EQ(made.exitCode, 0) << made.output;
  return goldens;
}

TEST(DataSafety, FramesNeverOverwriteTheGoldensTheyAreCheckedAgainst) {
  test::ScratchDir scratch;
  const fs::path goldens = makeGoldens(scratch);
  const auto result =
      run(tinyRender({"--frames", "2", "--check", goldens.string(), "--out", goldens.string()}));
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_TRUE(contains(result.output, "illum: error: --out: '" + goldens.string() +
                                          "' and the goldens folder '" + goldens.string() +
                                          "' (--check) overlap"))
      << result.output;
  EXPECT_FALSE(contains(result.output, "EGL")) << "refused only after the context was made";
  const auto nested = run(tinyRender(
      {"--frames", "2", "--check", goldens.string(), "--out", (goldens / "new").string()}));
  EXPECT_EQ(nested.exitCode, 2) << nested.output;
}

TEST(DataSafety, ReportsNeverOverwriteAGoldenOrTheScene) {
  test::ScratchDir scratch;
  const fs::path goldens = makeGoldens(scratch);
  const fs::path golden = goldens / "phong-0000.png";
  const fs::path scene = scratch / "scene.gltf";  // a copy: a regression must not hit the repo
  fs::copy_file(kScene, scene);
  for (const fs::path& victim : {golden, scene}) {
    const auto result =
        run(tinyRender({scene.string(), "--frames", "2", "--check", goldens.string(), "--out",
                        (scratch / "out").string(), "--junit", victim.string()}));
    EXPECT_EQ(result.exitCode, 2) << result.output;
    EXPECT_TRUE(contains(result.output, "illum: error: --junit: '" + victim.string() + "' is "))
        << result.output;
    EXPECT_TRUE(contains(result.output, "it never writes to a file it reads")) << result.output;
  }
}

TEST(DataSafety, ALinkToAnInputIsTheInput) {
  test::ScratchDir scratch;
  fs::copy_file(kScene, scratch / "scene.gltf");
  fs::create_symlink(scratch / "scene.gltf", scratch / "v.mp4");
  const auto video =
      run(tinyRender({(scratch / "scene.gltf").string(), "--video", (scratch / "v.mp4").string()}));
  EXPECT_EQ(video.exitCode, 2) << video.output;
  EXPECT_TRUE(contains(video.output, "(through a symbolic link)")) << video.output;
  ASSERT_EQ(::link((scratch / "scene.gltf").c_str(), (scratch / "hard.xml").c_str()), 0);
  const auto junit = run(tinyRender(
      {(scratch / "scene.gltf").string(), "--check", (scratch / "g").string(), "--update", "--out",
       (scratch / "o").string(), "--junit", (scratch / "hard.xml").string()}));
  EXPECT_EQ(junit.exitCode, 2) << junit.output;
  EXPECT_TRUE(contains(junit.output, "(a hard link of it)")) << junit.output;
  EXPECT_EQ(test::fileBytes(scratch / "scene.gltf"), test::fileBytes(kScene));
}

TEST(DataSafety, CompareNeverWritesOverAFrameItCompares) {
  test::ScratchDir scratch;
  const fs::path goldens = makeGoldens(scratch);
  const std::string a = (goldens / "phong-0000.png").string();
  const std::string b = (goldens / "phong-0001.png").string();
  for (const char* option : {"--report", "--junit"})
    for (const std::string& victim : {a, b}) {
      const auto result = run({"compare", a, b, option, victim});
      EXPECT_EQ(result.exitCode, 2) << option << " " << victim << "\n" << result.output;
    }
  // Folder mode: a report inside a compared folder under a compared name.
  const auto folder = run({"compare", goldens.string(), goldens.string(), "--report", a});
  EXPECT_EQ(folder.exitCode, 2) << folder.output;
}

TEST(DataSafety, DiffImagesNeverLandInAComparedFolderOrOnAFrame) {
  test::ScratchDir scratch;
  const fs::path goldens = makeGoldens(scratch);
  fs::create_directories(scratch / "test");
  fs::copy_file(goldens / "phong-0000.png", scratch / "test" / "phong-0000.png");
  fs::copy_file(goldens / "phong-0001.png", scratch / "test" / "phong-0001.png");
  const auto intoTest = run({"compare", goldens.string(), (scratch / "test").string(), "--diff",
                             (scratch / "test").string()});
  EXPECT_EQ(intoTest.exitCode, 2) << intoTest.output;
  EXPECT_TRUE(contains(intoTest.output, "its diff images would become frames")) << intoTest.output;
  // A reference named like the diff image of the test frame.
  fs::copy_file(goldens / "phong-0000.png", scratch / "x.diff.png");
  fs::copy_file(goldens / "phong-0001.png", scratch / "x.png");
  const auto onFrame = run({"compare", (scratch / "x.diff.png").string(),
                            (scratch / "x.png").string(), "--diff", scratch.path().string()});
  EXPECT_EQ(onFrame.exitCode, 2) << onFrame.output;
  EXPECT_TRUE(contains(onFrame.output, "--diff: would write '")) << onFrame.output;
}

TEST(DataSafety, SceneNamesThatWouldLeaveTheirFolderAreRefused) {
  test::ScratchDir scratch;
  fs::create_directories(scratch / "scenes" / "inner");
  for (const char* name : {"...gltf", "..gltf"}) {
    fs::remove_all(scratch / "scenes" / "inner");
    fs::create_directories(scratch / "scenes" / "inner");
    fs::copy_file(kScene, scratch / "scenes" / "inner" / name);
    fs::copy_file(kScene, scratch / "scenes" / "inner" / "b.gltf");
    const auto result = run(tinyRender({(scratch / "scenes" / "inner").string(), "--out",
                                        (scratch / "scenes" / "inner" / "out").string()}));
    EXPECT_EQ(result.exitCode, 2) << name << "\n" << result.output;
    EXPECT_TRUE(contains(result.output, "its name gives no folder of its own")) << result.output;
    EXPECT_FALSE(fs::exists(scratch / "scenes" / "inner" / "out")) << name;
    EXPECT_FALSE(fs::exists(scratch / "scenes" / "inner" / "phong-0000.png")) << name;
  }
}

TEST(DataSafety, APerSceneFolderThatLinksOutOfOutIsRefused) {
  test::ScratchDir scratch;
  fs::create_directories(scratch / "scenes");
  fs::create_directories(scratch / "elsewhere");
  fs::create_directories(scratch / "out");
  fs::copy_file(kScene, scratch / "scenes" / "a.gltf");
  fs::copy_file(kScene, scratch / "scenes" / "b.gltf");
  fs::create_directory_symlink(scratch / "elsewhere", scratch / "out" / "a");
  const auto result =
      run(tinyRender({(scratch / "scenes").string(), "--out", (scratch / "out").string()}));
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_TRUE(contains(result.output, "is a symbolic link that leads out of")) << result.output;
  EXPECT_TRUE(fs::is_empty(scratch / "elsewhere"));
}

// coarse-sphere.gltf with its buffer moved out to `uri` beside it.
void sceneWithExternalBuffer(const fs::path& scene, const std::string& uri) {
  std::string text = test::fileBytes(kScene);
  const auto start = text.find("data:application/octet-stream;base64,");
  ASSERT_NE(start, std::string::npos);
  const auto end = text.find('"', start);
  const std::string base64 = text.substr(start + 37, end - start - 37);
  std::string bytes;
  int bits = 0;
  unsigned value = 0;
  for (char c : base64) {
    const auto at =
        std::string("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/").find(c);
    if (at == std::string::npos) continue;
    value = (value << 6 | unsigned(at)) & 0xffffu;  // never more than 14 bits are pending
    if ((bits += 6) >= 8) bytes += char((value >> (bits -= 8)) & 0xffu);
  }
  fs::create_directories((scene.parent_path() / uri).parent_path());
  std::ofstream(scene.parent_path() / uri, std::ios::binary) << bytes;
  std::ofstream(scene) << text.substr(0, start) + uri + text.substr(end);
}

TEST(DataSafety, AScenesBuffersAreInputsKnownBeforeAnythingIsWritten) {
  test::ScratchDir scratch;
  const fs::path goldens = makeGoldens(scratch);
  const fs::path scene = scratch / "b.gltf";
  sceneWithExternalBuffer(scene, "buf.bin");
  const std::string buffer = test::fileBytes(scratch / "buf.bin");
  const auto junit =
      run(tinyRender({scene.string(), "--frames", "2", "--check", goldens.string(), "--out",
                      (scratch / "o").string(), "--junit", (scratch / "buf.bin").string()}));
  EXPECT_EQ(junit.exitCode, 2) << junit.output;
  EXPECT_TRUE(contains(junit.output, "is a file of the scene")) << junit.output;
  EXPECT_EQ(test::fileBytes(scratch / "buf.bin"), buffer)
      << "the JUnit file was written over a buffer";
  EXPECT_FALSE(fs::exists(scratch / "o")) << "frames written after a refusal";
  // One scene's frame over another scene's buffer, in a batch.
  fs::create_directories(scratch / "x");
  fs::copy_file(test::sourceDir() / "assets" / "torus.gltf", scratch / "x" / "t.gltf");
  sceneWithExternalBuffer(scratch / "x" / "a.gltf", "o/t/phong-0000.png");
  const std::string aBuffer = test::fileBytes(scratch / "x" / "o" / "t" / "phong-0000.png");
  const auto batch =
      run(tinyRender({(scratch / "x" / "a.gltf").string(), (scratch / "x" / "t.gltf").string(),
                      "--out", (scratch / "x" / "o").string()}));
  EXPECT_EQ(batch.exitCode, 2) << batch.output;
  EXPECT_EQ(test::fileBytes(scratch / "x" / "o" / "t" / "phong-0000.png"), aBuffer)
      << "a frame of t.gltf was written over a buffer of a.gltf";
}

TEST(DataSafety, ABindMountOfTheGoldensIsTheGoldens) {
  test::ScratchDir scratch;
  const fs::path goldens = makeGoldens(scratch);
  fs::create_directories(scratch / "bound");
  if (test::runCommand("mount --bind '" + goldens.string() + "' '" + (scratch / "bound").string() +
                       "'")
          .exitCode != 0)
    GTEST_SKIP() << "no bind mounts here";
  const auto result = run(tinyRender(
      {"--frames", "2", "--check", goldens.string(), "--out", (scratch / "bound").string()}));
  test::runCommand("umount '" + (scratch / "bound").string() + "'");
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_TRUE(contains(result.output, "overlap")) << result.output;
}

TEST(DataSafety, UpdateWritesItsJunitAndStaysInsideTheGoldens) {
  test::ScratchDir scratch;
  fs::create_directories(scratch / "in");
  fs::create_directories(scratch / "outside");
  fs::create_directories(scratch / "g");
  fs::copy_file(kScene, scratch / "in" / "t.gltf");
  fs::copy_file(kScene, scratch / "in" / "b.gltf");
  const auto junit = scratch / "j.xml";
  const auto updated =
      run(tinyRender({(scratch / "in").string(), "--check", (scratch / "g").string(), "--update",
                      "--out", (scratch / "o").string(), "--junit", junit.string()}));
  EXPECT_EQ(updated.exitCode, 0) << updated.output;
  EXPECT_TRUE(contains(test::fileBytes(junit), "tests=\"2\" failures=\"0\" errors=\"0\""))
      << test::fileBytes(junit);
  fs::remove_all(scratch / "g" / "t");
  fs::create_directory_symlink(scratch / "outside", scratch / "g" / "t");
  const auto linked =
      run(tinyRender({(scratch / "in").string(), "--check", (scratch / "g").string(), "--update",
                      "--out", (scratch / "o").string()}));
  EXPECT_EQ(linked.exitCode, 2) << linked.output;
  EXPECT_TRUE(contains(linked.output, "--check: '")) << linked.output;
  EXPECT_TRUE(fs::is_empty(scratch / "outside")) << "a golden was written outside the goldens";
}

TEST(DataSafety, AFileWhereAFolderGoesIsBadInputNamingTheOption) {
  test::ScratchDir scratch;
  std::ofstream(scratch / "file") << "not a folder";
  const auto render = run(tinyRender({"--out", (scratch / "file").string()}));
  EXPECT_EQ(render.exitCode, 2) << render.output;
  EXPECT_TRUE(contains(render.output, "illum: error: --out: '")) << render.output;
  const auto update = run(tinyRender(
      {"--check", (scratch / "file").string(), "--update", "--out", (scratch / "o").string()}));
  EXPECT_EQ(update.exitCode, 2) << update.output;
  EXPECT_FALSE(fs::exists(scratch / "o")) << "frames written before the bad --check was seen";
  const auto exported = run({"export-shaders", "--out", (scratch / "file").string()});
  EXPECT_EQ(exported.exitCode, 2) << exported.output;
  const auto goldens = makeGoldens(scratch);
  const auto diff =
      run({"compare", (goldens / "phong-0000.png").string(), (goldens / "phong-0001.png").string(),
           "--diff", (scratch / "file").string()});
  EXPECT_EQ(diff.exitCode, 2) << diff.output;
}

TEST(DataSafety, CompareChecksEveryDiffNameBeforeWritingAndNamesAFifo) {
  test::ScratchDir scratch;
  const fs::path goldens = makeGoldens(scratch);
  fs::create_directories(scratch / "d" / "phong-0001.flip.png");
  const auto result =
      run({"compare", goldens.string(), goldens.string(), "--diff", (scratch / "d").string()});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_EQ(test::entryCount(scratch / "d"), 1u) << "diff images written before the refusal";
  fs::create_directories(scratch / "t");
  fs::copy_file(goldens / "phong-0000.png", scratch / "t" / "phong-0000.png");
  ASSERT_EQ(::mkfifo((scratch / "t" / "phong-0001.png").c_str(), 0600), 0);
  const auto fifo = run({"compare", goldens.string(), (scratch / "t").string()});
  EXPECT_EQ(fifo.exitCode, 2) << fifo.output;
  EXPECT_TRUE(contains(fifo.output, "phong-0001.png: is a FIFO")) << fifo.output;
}

TEST(DataSafety, ExportWritesEveryFileOrNone) {
  test::ScratchDir scratch;
  fs::create_directories(scratch / "out" / "blinn.frag");  // a folder where a file goes
  const auto result = run({"export-shaders", "--out", (scratch / "out").string()});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_TRUE(contains(result.output, "blinn.frag' is a folder")) << result.output;
  EXPECT_EQ(test::entryCount(scratch / "out"), 1u) << "half the files were written";
  const auto proc = run({"export-shaders", "--out", "/proc/illum-x"});
  EXPECT_EQ(proc.exitCode, 3) << proc.output;
  EXPECT_TRUE(contains(proc.output, "cannot create the output folder (")) << proc.output;
}

TEST(DataSafety, AMissingGoldenIsAnErrorInEveryReport) {
  test::ScratchDir scratch;
  const fs::path goldens = makeGoldens(scratch);
  fs::remove(goldens / "phong-0001.png");
  const fs::path junit = scratch / "reports" / "deep" / "junit.xml";
  const auto result = run(tinyRender({"--frames", "2", "--check", goldens.string(), "--out",
                                      (scratch / "out").string(), "--junit", junit.string()}));
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_TRUE(contains(result.output, "1 passed, 0 failed, 1 error")) << result.output;
  EXPECT_FALSE(contains(result.output, "all within the thresholds")) << result.output;
  const std::string xml = test::fileBytes(junit);
  EXPECT_TRUE(contains(xml, "failures=\"0\" errors=\"1\"")) << xml;
  EXPECT_TRUE(contains(xml, "<error type=\"input\" message=\"")) << xml;
  const std::string json = test::fileBytes(scratch / "out" / "check-report.json");
  EXPECT_TRUE(contains(json, "\"counts\": {\"passed\": 1, \"failed\": 0, \"errors\": 1}")) << json;
}

TEST(DataSafety, NamesThatAreNotUtf8AreEscapedInReportsAndErrors) {
  test::ScratchDir scratch;
  fs::create_directories(scratch / "scenes");
  fs::copy_file(kScene, scratch / "scenes" / "ok.gltf");
  std::ofstream(scratch / "scenes" / "bad\xff.gltf") << "{";
  const fs::path junit = scratch / "junit.xml";
  const auto result =
      run(tinyRender({(scratch / "scenes").string(), "--check", (scratch / "g").string(),
                      "--update", "--out", (scratch / "out").string()}));
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_TRUE(contains(result.output, "bad\\xff.gltf")) << result.output;
  EXPECT_FALSE(contains(result.output, "bad\xff")) << "a raw byte that is not UTF-8 printed";
  const auto checked =
      run(tinyRender({(scratch / "scenes").string(), "--check", (scratch / "g").string(), "--out",
                      (scratch / "out").string(), "--junit", junit.string()}));
  EXPECT_EQ(checked.exitCode, 2) << checked.output;
  const std::string xml = test::fileBytes(junit);
  EXPECT_TRUE(contains(xml, "bad\\xff.gltf")) << xml;
  EXPECT_FALSE(contains(xml, "\xff")) << "JUnit XML with a byte that is not UTF-8";
  EXPECT_TRUE(contains(xml, "errors=\"1\"")) << xml;
}

TEST(DataSafety, ADecodeThatRunsOutOfMemoryIsExitThree) {
#if defined(ILLUM_SANITIZED)
  GTEST_SKIP() << "address-space limits mean nothing under ASan";
#endif
  test::ScratchDir scratch;
  // A valid header declaring 16384 x 16384 pixels (1 GiB decoded) and an empty IDAT.
  const unsigned char header[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0,    0, 0,    13,
                                  'I',  'H', 'D', 'R', 0,    0,    0x40, 0,    0,    0, 0x40, 0,
                                  8,    6,   0,   0,   0,    0xa9, 0xc8, 0x10, 0x84, 0, 0,    0,
                                  0,    'I', 'D', 'A', 'T',  0x35, 0xaf, 0x06, 0x1e};
  std::ofstream(scratch / "big.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(header), sizeof header);
  const auto result = test::runCommand("ulimit -v 400000; '" + test::executable().string() +
                                       "' compare '" + (scratch / "big.png").string() + "' '" +
                                       (scratch / "big.png").string() + "'");
  EXPECT_EQ(result.exitCode, 3) << result.output;
  EXPECT_TRUE(contains(result.output, "ran out of memory")) << result.output;
}

class ViewerWrites : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::canStartDisplays()) GTEST_SKIP() << "no Xvfb: scripts/setup --tests installs it";
  }
  test::ProcessResult view(std::vector<std::string> extra) {
    std::vector<std::string> arguments = {"view", "--size", "320x180"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return run(arguments);
  }
};

TEST_F(ViewerWrites, AFailedScriptedWriteIsExitThreeWithOneLine) {
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--actions", "screenshot /nonexistent/y.png; quit"},
        {"--screenshot", "/nonexistent/y.png"},
        {"--actions", "save /proc/illum.gltf; quit"},
        {"--actions", "record /dev/full; wait 2; record stop; quit"}}) {
    const auto result = view(extra);
    EXPECT_EQ(result.exitCode, 3) << extra[1] << "\n" << result.output;
    EXPECT_FALSE(contains(result.output, "illum: illum:")) << result.output;
    EXPECT_TRUE(contains(result.output, "illum: error: ")) << result.output;
  }
}

TEST_F(ViewerWrites, TheViewerNeverWritesOverItsSceneAndSavesOnlyWhatLoads) {
  test::ScratchDir scratch;
  fs::copy_file(kScene, scratch / "scene.gltf");
  const std::string scene = (scratch / "scene.gltf").string();
  const auto over = view({scene, "--actions", "save " + scene + "; quit"});
  EXPECT_EQ(over.exitCode, 2) << over.output;
  EXPECT_TRUE(contains(over.output, "illum: error: --actions: action 1 ('save " + scene + "'): '" +
                                        scene + "' is the scene"))
      << over.output;
  const auto shot = view({scene, "--screenshot", scene});
  EXPECT_EQ(shot.exitCode, 2) << shot.output;
  const auto negative =
      view({"--actions", "set k_diffuse -1; save " + (scratch / "x.gltf").string() + "; quit"});
  EXPECT_EQ(negative.exitCode, 2) << negative.output;
  EXPECT_TRUE(contains(negative.output, "k_diffuse must be from 0 to 1e30")) << negative.output;
  const fs::path saved = scratch / "saved.gltf";
  const auto good =
      view({scene, "--actions", "set k_diffuse 0.3; save " + saved.string() + "; quit"});
  EXPECT_EQ(good.exitCode, 0) << good.output;
  const auto rendered = run(tinyRender({saved.string(), "--out", (scratch / "o").string()}));
  EXPECT_EQ(rendered.exitCode, 0) << "the viewer saved what illum render refuses:\n"
                                  << rendered.output;
}

// Random option combinations over a small tree of files and links: whatever is refused or
// written, no input changes (test::runIllum checks every file it was given).
TEST(DataSafety, RandomPlansNeverChangeAnInput) {
  test::ScratchDir scratch;
  const fs::path goldens = makeGoldens(scratch);
  fs::copy_file(kScene, scratch / "scene.gltf");
  fs::create_symlink(scratch / "scene.gltf", scratch / "link.gltf");
  fs::create_symlink(goldens / "phong-0000.png", scratch / "golden-link.png");
  fs::create_symlink(goldens, scratch / "goldens-link");
  const std::vector<std::string> paths = {(scratch / "scene.gltf").string(),
                                          (scratch / "link.gltf").string(),
                                          (goldens / "phong-0000.png").string(),
                                          (scratch / "golden-link.png").string(),
                                          goldens.string(),
                                          (scratch / "goldens-link").string(),
                                          scratch.path().string(),
                                          (scratch / "new" / "x.png").string()};
  std::mt19937 random(17);
  const auto pick = [&] { return paths[random() % paths.size()]; };
  for (int round = 0; round < 24; ++round) {
    std::vector<std::string> arguments;
    if (random() % 2) {
      arguments = tinyRender({(scratch / "scene.gltf").string(), "--frames", "2", "--check",
                              goldens.string(), "--out", pick()});
      if (random() % 2) arguments.insert(arguments.end(), {"--junit", pick()});
    } else {
      arguments = {"compare", (goldens / "phong-0000.png").string(),
                   (goldens / "phong-0001.png").string()};
      for (const char* option : {"--report", "--junit", "--diff"})
        if (random() % 2) arguments.insert(arguments.end(), {option, pick()});
    }
    const auto result = run(arguments);
    EXPECT_TRUE(result.exitCode >= 0 && result.exitCode <= 3) << result.exitCode << "\n"
                                                              << result.output;
  }
}

}  // namespace
}  // namespace illum
