// SPDX-License-Identifier: MIT
// Hostile files and file kinds: every past crash replayed with its exact outcome, the GLB and
// JSON pre-checks, robust normals, one warning per kind, special files and the compile-log
// parser on untrusted text.
#include "core/atomic_file.h"
#include "core/file_read.h"
#include "render/shader_library.h"
#include "scene/gltf_guard.h"
#include "scene/gltf_loader.h"
#include "test_support.h"
#include "viewer/actions.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

namespace illum {
namespace {

const std::filesystem::path kRegressions = test::sourceDir() / "tests/fuzz/regressions";

Expected<Scene> loadRegression(const std::string& name) {
  return parseGltfScene(test::fileBytes(kRegressions / name), kRegressions, "input");
}

// expected.tsv (in a folder of regressions): each file and its outcome; for scenes "loads" or
// the error message after "input: ", for --actions scripts "parses" or "refused".
std::map<std::string, std::string> expectedOutcomes(const std::filesystem::path& folder) {
  std::map<std::string, std::string> outcomes;
  std::ifstream in(folder / "expected.tsv");
  for (std::string line; std::getline(in, line);)
    if (const auto tab = line.find('\t'); tab != std::string::npos)
      outcomes[line.substr(0, tab)] = line.substr(tab + 1);
  return outcomes;
}

std::vector<std::string> namesOf(const std::map<std::string, std::string>& outcomes) {
  std::vector<std::string> names;
  for (const auto& [name, outcome] : outcomes) names.push_back(name);
  return names;
}

// Every file of a folder has its row, and every row its file.
void expectRowsMatchFiles(const std::filesystem::path& folder) {
  const auto outcomes = expectedOutcomes(folder);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name == "README.md" || name == "expected.tsv" || entry.is_directory()) continue;
    ++files;
    EXPECT_EQ(outcomes.count(name), 1u) << name << " has no row in expected.tsv";
  }
  EXPECT_EQ(files, outcomes.size()) << folder << "/expected.tsv names files that are not there";
}

TEST(FuzzRegressions, EveryFileHasItsExpectedOutcome) {
  expectRowsMatchFiles(kRegressions);
  expectRowsMatchFiles(kRegressions / "actions");
}

// One CTest entry per input that ever crashed a fuzz target, in both builds.
class SceneRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(SceneRegression, GivesItsExpectedOutcome) {
  const std::string& name = GetParam();
  const std::string expected = expectedOutcomes(kRegressions).at(name);
  auto scene = loadRegression(name);
  if (expected == "loads") {
    EXPECT_TRUE(scene) << name << ": " << scene.error().line();
  } else {
    ASSERT_FALSE(scene) << name << " loaded; expected: " << expected;
    EXPECT_EQ(exitCodeFor(scene.error().kind), 2) << name;
    EXPECT_EQ(scene.error().line(), "illum: error: input: " + expected) << name;
  }
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(FuzzRegressions, SceneRegression,
                         ::testing::ValuesIn(namesOf(expectedOutcomes(kRegressions))), testName);

class ActionsRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(ActionsRegression, ParsesOrGivesOneBoundedPrintableLine) {
  const std::string& name = GetParam();
  const std::string expected = expectedOutcomes(kRegressions / "actions").at(name);
  auto parsed = parseActions(test::fileBytes(kRegressions / "actions" / name));
  if (expected == "parses") {
    EXPECT_TRUE(parsed) << name << ": " << parsed.error().line();
    return;
  }
  ASSERT_FALSE(parsed) << name << " parsed; expected a refusal";
  const std::string line = parsed.error().line();
  EXPECT_EQ(parsed.error().kind, ErrorKind::BadOption);
  EXPECT_EQ(line.rfind("illum: error: --actions: action ", 0), 0u) << line;
  EXPECT_LE(line.size(), 600u);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  for (char c : line) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20) << "a control byte";
}

INSTANTIATE_TEST_SUITE_P(FuzzRegressions, ActionsRegression,
                         ::testing::ValuesIn(namesOf(expectedOutcomes(kRegressions / "actions"))),
                         testName);

TEST(HostileScenes, ATenThousandLevelHierarchyIsWalkedWithoutRecursion) {
  auto scene = loadRegression("deep-node-hierarchy.gltf");
  ASSERT_TRUE(scene) << scene.error().line();
  ASSERT_EQ(scene->draws.size(), 1u);
  EXPECT_EQ(scene->draws[0].worldFromLocal, glm::dmat4(1.0));
}

TEST(HostileScenes, NormalsNearFloatMaxAreScaledBeforeTheyAreNormalized) {
  auto scene = loadRegression("normals-near-float-max.gltf");
  ASSERT_TRUE(scene) << scene.error().line();
  for (const glm::vec3& normal : scene->meshes[0].normals) {
    EXPECT_NEAR(normal.x, 1.0 / std::sqrt(3.0), 1e-7);
    EXPECT_NEAR(glm::length(glm::dvec3(normal)), 1.0, 1e-7);
  }
  EXPECT_TRUE(scene->warnings.empty()) << scene->warnings[0];
}

TEST(HostileScenes, TenThousandLightsGiveOneWarningForTheSkippedOnes) {
  auto scene = loadRegression("ten-thousand-lights.gltf");
  ASSERT_TRUE(scene) << scene.error().line();
  EXPECT_EQ(scene->lights.size(), kMaxLights);
  std::size_t aboutLights = 0;
  for (const std::string& warning : scene->warnings)
    if (warning.find("lights; skipped") != std::string::npos) {
      ++aboutLights;
      EXPECT_EQ(warning, "lights[16]: more than 16 lights; skipped (and 9983 more like it)");
    }
  EXPECT_EQ(aboutLights, 1u);
}

TEST(GltfGuard, NestingCountsOnlyBracketsOutsideStrings) {
  EXPECT_EQ(jsonTextFault(R"({"a": "[[[[\"[[{{", "b": [[1]]})", 3), "");
  EXPECT_EQ(jsonTextFault(R"({"a": "\\", "b": [[[1]]]})", 3),
            "JSON nested deeper than illum's limit of 3 levels (at byte 19)");
  EXPECT_EQ(jsonTextFault(std::string(100000, '['), kMaxJsonDepth),
            "JSON nested deeper than illum's limit of 64 levels (at byte 64)");
  // A NUL would cut "y.bin\u0000.txt" to y.bin inside tinygltf; an escaped backslash is not one.
  EXPECT_EQ(jsonTextFault(R"({"uri": "y.bin\u0000.txt"})", 3),
            "a JSON string holds a NUL character (\\u0000, at byte 14), which no name or URI may");
  EXPECT_EQ(jsonTextFault(R"({"uri": "y\\u0000"})", 3), "");
}

std::string glb(std::string_view json, std::uint32_t declaredLength) {
  std::string bytes = "glTF";
  const auto u32 = [&bytes](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes += char((v >> (8 * i)) & 0xFF);
  };
  u32(2);
  u32(declaredLength);
  u32(std::uint32_t(json.size()));
  u32(0x4E4F534A);
  bytes += json;
  return bytes;
}

TEST(GltfGuard, AGlbIsCheckedAgainstItsRealSize) {
  const std::string json = R"({"asset":{"version":"2.0"}}     )";  // 32 bytes, padded
  const std::string file = glb(json, 52);
  auto chunk = glbJsonChunk(file);  // a view into file
  ASSERT_TRUE(chunk) << chunk.error().line();
  EXPECT_EQ(*chunk, json);
  EXPECT_EQ(glbJsonChunk(glb(json, 60)).error().message,
            "GLB: the header's length is 60 bytes, the file has 52");
  EXPECT_EQ(glbJsonChunk(glb(json, 52).substr(0, 16)).error().message,
            "GLB: the file has 16 bytes, fewer than a header and one chunk");
  std::string wrongVersion = glb(json, 52);
  wrongVersion[4] = 1;
  EXPECT_EQ(glbJsonChunk(wrongVersion).error().message, "GLB: version is 1, illum reads version 2");
}

TEST(GltfGuard, CoreTypesAreCheckedWithTheElementNamed) {
  const auto check = [](const std::string& json) {
    Status status = checkGltfBytes(json, "s.gltf");
    return status ? std::string("ok") : status.error().line();
  };
  EXPECT_EQ(check(R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 0}]})"), "ok");
  EXPECT_EQ(check(R"({"asset": {"version": "2.0"}, "nodes": [{}, {"mesh": -1}]})"),
            "illum: error: s.gltf: nodes[1].mesh: expected an index (an integer from 0 to "
            "2147483647), got -1");
  // tinygltf would take 1.0 for no mesh at all, and cut 2^32 + 1 down to 1.
  EXPECT_EQ(check(R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 1.0}]})"),
            "illum: error: s.gltf: nodes[0].mesh: expected an index (an integer from 0 to "
            "2147483647), got 1.0");
  EXPECT_EQ(check(R"({"asset": {"version": "2.0"}, "nodes": [{"mesh": 4294967297}]})"),
            "illum: error: s.gltf: nodes[0].mesh: 4294967297 is beyond the 32-bit integers glTF "
            "readers use");
  EXPECT_EQ(check(R"({"asset": {"version": "2.0"}, "accessors": [{"count": 2.5}]})"),
            "illum: error: s.gltf: accessors[0].count: expected an integer >= 1, got 2.5");
  EXPECT_EQ(check(R"({"asset": {"version": "2.0"}, "nodes": {"mesh": 0}})"),
            "illum: error: s.gltf: nodes: expected an array, got an object");
  EXPECT_EQ(
      check(R"({"asset": {"version": "2.0"}, "extensionsRequired": ["KHR_lights_punctual"]})"),
      "ok");
  EXPECT_EQ(check("[1, 2]"), "illum: error: s.gltf: the JSON is an array of 2, not an object");
  EXPECT_EQ(check("{\"asset\": "),
            "illum: error: s.gltf: not valid JSON: parse error at line 1, column 10: syntax error "
            "while parsing value - unexpected end of input; expected '[', '{', or a literal");
}

TEST(SpecialFiles, AFifoIsRefusedWithoutBlocking) {
  test::ScratchDir scratch;
  const auto fifo = scratch / "scene.gltf";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto read = readRegularFile(fifo, 1024);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().line(),
            "illum: error: " + fifo.string() + ": is a FIFO, not a regular file");
  Status written = writeFileAtomically(fifo, std::string_view("x"));
  ASSERT_FALSE(written);
  EXPECT_EQ(written.error().message, "is a FIFO that nothing reads");
}

TEST(SpecialFiles, DevicesFoldersLongNamesAndSizesAreNamedForWhatTheyAre) {
  EXPECT_EQ(readRegularFile("/dev/zero", 1024).error().message,
            "is a character device, not a regular file");
  EXPECT_EQ(readRegularFile("/tmp", 1024).error().message, "is a folder, not a regular file");
  EXPECT_EQ(readRegularFile("/tmp/" + std::string(300, 'x'), 1024).error().message,
            "file name too long");
  EXPECT_EQ(readRegularFile("/nonexistent-illum", 1024).error().kind, ErrorKind::FileNotFound);
  test::ScratchDir scratch;
  std::ofstream(scratch / "big") << std::string(2048, 'x');
  auto big = readRegularFile(scratch / "big", 1024, ErrorKind::BadScene);
  EXPECT_EQ(big.error().kind, ErrorKind::BadScene);
  EXPECT_EQ(big.error().message, "larger than illum's limit of 1 KiB");
  EXPECT_EQ(readRegularFile(scratch / "big", 2048)->size(), 2048u);
}

TEST(SpecialFiles, WritesLeaveNoTemporaryBehindAndReplaceWhole) {
  test::ScratchDir scratch;
  const auto path = scratch / "frame.png";
  ASSERT_TRUE(writeFileAtomically(path, std::string_view("first")));
  ASSERT_TRUE(writeFileAtomically(path, std::string_view("second")));
  EXPECT_EQ(test::fileBytes(path), "second");
  EXPECT_EQ(test::entryCount(scratch.path()), 1u);
  struct stat info {};
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(info.st_mode & 0777, 0666u & ~mask);
  EXPECT_TRUE(writeFileAtomically("/dev/null", std::string_view("x")));
  EXPECT_EQ(writeFileAtomically(scratch.path(), std::string_view("x")).error().message,
            "is a folder");
}

TEST(CompileLog, UntrustedLogsAreParsedInBoundedLinearTime) {
  // A link error quoting a megabyte-long identifier once made std::regex recurse until the
  // stack overflowed.
  const std::string identifier(1 << 20, 'a');
  const std::string described =
      describeCompileLog("error: unresolved function " + identifier + "\n", "per_pixel.frag");
  EXPECT_EQ(described.rfind("per_pixel.frag: unresolved function aaaa", 0), 0u)
      << described.substr(0, 80);
  EXPECT_LE(described.size(), kMaxCompileLogLineLength + 3);
  std::string manyLines;
  for (int i = 0; i < 10000; ++i) manyLines += "2:" + std::to_string(i) + "(1): error: x\n";
  const std::string cut = describeCompileLog(manyLines, "per_pixel.frag");
  EXPECT_EQ(std::count(cut.begin(), cut.end(), '\n') + 1, std::ptrdiff_t(kMaxCompileLogLines));
  EXPECT_EQ(cut.substr(0, 30), "per_pixel.frag:0(1): error: x\n");
  EXPECT_EQ(describeCompileLog("ERROR: 1:42: 'x' : undeclared", "f"),
            "ERROR: lighting.glsl:42: 'x' : undeclared");
}

}  // namespace
}  // namespace illum
