// SPDX-License-Identifier: MIT
// Hostile environments, from outside as a user meets them: special files where illum reads
// or writes, a killed run, a broken Mesa setting, too little memory, untrusted driver text,
// numbers at the edges of float.
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>

#include <csignal>
#include <fstream>
#include <iterator>

namespace illum {
namespace {

// Every run here is bounded: a hang is a failure with exit 124, not a stuck suite.
test::ProcessResult runBounded(const std::vector<std::string>& arguments,
                               const std::string& environment = "") {
  return test::runIllum(arguments,
                        environment + (environment.empty() ? "" : " ") + "timeout -s KILL 60");
}

std::filesystem::path copyOfShaders(const test::ScratchDir& scratch) {
  const auto folder = scratch / "shaders";
  std::filesystem::create_directories(folder);
  for (const auto& entry : std::filesystem::directory_iterator(test::sourceDir() / "shaders"))
    std::filesystem::copy_file(entry.path(), folder / entry.path().filename());
  return folder;
}

std::string renderWithShaders(const std::filesystem::path& folder, const test::ScratchDir& out,
                              int expectedExit) {
  const auto result = runBounded({"render", "--model", "phong", "--size", "32x32", "--shader-dir",
                                  folder.string(), "--out", (out / "o").string()});
  EXPECT_EQ(result.exitCode, expectedExit) << result.output;
  EXPECT_FALSE(std::filesystem::exists(out / "o")) << "frames written with a bad shader folder";
  return result.output;
}

TEST(HostileFiles, AFifoAtAnOutputPathIsAnErrorNotAHang) {
  test::ScratchDir out;
  ASSERT_EQ(::mkfifo((out / "phong-0000.png").c_str(), 0600), 0);
  const auto result =
      runBounded({"render", "--model", "phong", "--size", "32x32", "--out", out.path().string()});
  EXPECT_EQ(result.exitCode, 3) << result.output;
  EXPECT_NE(result.output.find("illum: error: " + (out / "phong-0000.png").string() +
                               ": is a FIFO that nothing reads"),
            std::string::npos)
      << result.output;
}

TEST(HostileFiles, ShaderFilesThatAreNotRegularFilesAreNamed) {
  test::ScratchDir scratch;
  const auto folder = copyOfShaders(scratch);
  const auto fragment = folder / "per_pixel.frag";
  std::filesystem::remove(fragment);
  ASSERT_EQ(::mkfifo(fragment.c_str(), 0600), 0);
  EXPECT_NE(renderWithShaders(folder, scratch, 2)
                .find("illum: error: " + fragment.string() + ": is a FIFO, not a regular file"),
            std::string::npos);
  std::filesystem::remove(fragment);
  std::filesystem::create_symlink("/dev/zero", fragment);
  EXPECT_NE(renderWithShaders(folder, scratch, 2)
                .find("illum: error: " + fragment.string() +
                      ": is a character device, not a regular file"),
            std::string::npos);
  std::filesystem::remove(fragment);
  std::filesystem::create_directory(fragment);
  EXPECT_NE(renderWithShaders(folder, scratch, 2)
                .find("illum: error: " + fragment.string() + ": is a folder, not a regular file"),
            std::string::npos);
  std::filesystem::remove(fragment);
  std::ofstream(fragment) << "\n  \n";
  EXPECT_NE(renderWithShaders(folder, scratch, 2)
                .find("illum: error: " + fragment.string() + ": is empty"),
            std::string::npos);
  std::ofstream(fragment) << std::string((1 << 20) + 1, ' ');
  EXPECT_NE(
      renderWithShaders(folder, scratch, 2)
          .find("illum: error: " + fragment.string() + ": larger than illum's limit of 1 MiB"),
      std::string::npos);
}

TEST(HostileFiles, ALinkErrorQuotingAHugeIdentifierIsOneBoundedLine) {
  test::ScratchDir scratch;
  const auto folder = copyOfShaders(scratch);
  const auto fragment = folder / "per_pixel.frag";
  std::ifstream in(fragment);
  std::string text{std::istreambuf_iterator<char>(in), {}};
  in.close();
  // A function declared and called but never defined: a link error that names it.
  const std::string name = "f" + std::string(100000, 'x');
  const auto main = text.find("void main()");
  ASSERT_NE(main, std::string::npos);
  text.insert(main, "float " + name + "();\n");
  const auto body = text.find('{', main + name.size());
  text.insert(body + 1, "\n  if (" + name + "() > 2.0) discard;\n");
  std::ofstream(fragment) << text;
  const std::string output = renderWithShaders(folder, scratch, 2);
  const auto error = output.find("illum: error: ");
  ASSERT_NE(error, std::string::npos) << output.substr(0, 300);
  const std::string line = output.substr(error, output.find('\n', error) - error);
  EXPECT_LE(line.size(), 500u) << line.substr(0, 200);
  EXPECT_NE(line.find("fxxxx"), std::string::npos) << line.substr(0, 200);
}

TEST(HostileFiles, ATooLongNameSaysSo) {
  const std::string name = "/tmp/" + std::string(300, 'x') + ".gltf";
  const auto result = runBounded({"render", name});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("illum: error: " + name + ": file name too long"), std::string::npos)
      << result.output;
}

TEST(HostileFiles, AFolderThatCannotBeCreatedIsNamedWithTheRealCause) {
  const auto result = runBounded({"make-assets", "--out", "/proc/illum-assets"});
  EXPECT_EQ(result.exitCode, 3) << result.output;
  EXPECT_NE(
      result.output.find("illum: error: /proc/illum-assets: cannot create the output folder ("),
      std::string::npos)
      << result.output;
}

TEST(HostileEnvironment, SigkillMidRunLeavesOnlyWholeFrames) {
  test::ScratchDir out;
  const int status = test::interruptIllumAfter(
      {"render", "--frames", "5000", "--size", "640x360", "--out", out.path().string()},
      "of 5000 frames", 1, SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status)) << "expected it killed, status " << status;
  std::size_t frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out.path())) {
    EXPECT_EQ(entry.path().extension(), ".png") << entry.path() << " left behind";
    EXPECT_TRUE(test::readPng(entry.path())) << entry.path() << " is not a whole PNG";
    ++frames;
  }
  EXPECT_GE(frames, 3u);
}

TEST(HostileEnvironment, ABrokenGalliumDriverIsExitThreeNamingEachAttempt) {
#ifndef ILLUM_HAVE_OSMESA
  GTEST_SKIP() << "built without OSMesa";
#endif
  test::ScratchDir out;
  const auto result =
      runBounded({"render", "--size", "16x16", "--out", (out / "o").string()},
                 // Mesa unloads the driver that failed, so LeakSanitizer attributes its
                 // never-freed bytes to whatever is mapped there later and cannot suppress
                 // them; leaks are checked by every other test.
                 "GALLIUM_DRIVER=nosuch ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\"");
  EXPECT_EQ(result.exitCode, 3) << result.output;
  EXPECT_NE(result.output.find("illum: error: --backend: no OpenGL 3.3 context could be created ("),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("EGL surfaceless: "), std::string::npos) << result.output;
  // Killed by SIGSEGV; under ASan, by its report (an exit status, or SIGABRT with
  // abort_on_error).
  EXPECT_NE(result.output.find("OSMesa: Mesa crashed creating a context ("), std::string::npos)
      << result.output;
  EXPECT_FALSE(std::filesystem::exists(out / "o"));
}

// ASan reserves terabytes of address space for its shadow, so an address-space limit is
// meaningless under it.
#if defined(ILLUM_SANITIZED)
#define ILLUM_UNDER_ASAN 1
#else
#define ILLUM_UNDER_ASAN 0
#endif

TEST(HostileEnvironment, AFrameThatCannotFitInMemoryIsRefusedBeforeAllocating) {
  if (ILLUM_UNDER_ASAN) GTEST_SKIP() << "address-space limits do not apply under ASan";
  test::ScratchDir out;
  const auto result = test::runCommand("ulimit -v 3000000; '" + test::executable().string() +
                                       "' render --model phong --size 16384x16384 --out '" +
                                       (out / "o").string() + "'");
  EXPECT_EQ(result.exitCode, 3) << result.output;
  EXPECT_NE(result.output.find("illum: error: --size: 16384x16384 needs about 6144 MiB for its "
                               "frame, more than the "),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(std::filesystem::exists(out / "o"));
}

TEST(HostileEnvironment, RunningOutOfMemoryIsExitThreeWithAMessage) {
  if (ILLUM_UNDER_ASAN) GTEST_SKIP() << "address-space limits do not apply under ASan";
  // A valid scene of 4 Mi vertices (a 48 MiB GLB, within every budget) under a 400 MB address
  // space: the loader's allocations fail, and that is a runtime failure, not a crash.
  test::ScratchDir scratch;
  const std::uint32_t vertices = 4u << 20, binLength = 12 * vertices;
  std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": )" +
                     std::to_string(vertices) + R"(, "type": "VEC3"}],
    "bufferViews": [{"buffer": 0, "byteLength": )" +
                     std::to_string(binLength) + R"(}], "buffers": [{"byteLength": )" +
                     std::to_string(binLength) + "}]}";
  while (json.size() % 4) json += ' ';
  std::string glb = "glTF";
  const auto u32 = [&glb](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) glb += char((v >> (8 * i)) & 0xFF);
  };
  u32(2);
  u32(std::uint32_t(12 + 8 + json.size() + 8 + binLength));
  u32(std::uint32_t(json.size()));
  u32(0x4E4F534A);
  glb += json;
  u32(binLength);
  u32(0x004E4942);
  glb.append(binLength, '\0');
  std::ofstream(scratch / "big.glb", std::ios::binary) << glb;
  const auto result = test::runCommand("ulimit -v 400000; '" + test::executable().string() +
                                       "' render '" + (scratch / "big.glb").string() + "' --out '" +
                                       (scratch / "o").string() + "'");
  EXPECT_EQ(result.exitCode, 3) << result.output;
  EXPECT_NE(result.output.find("ran out of memory"), std::string::npos) << result.output;
  EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
  EXPECT_FALSE(std::filesystem::exists(scratch / "o"));
}

TEST(HostileNumbers, NormalsNearFloatMaxShadeLikeUnitNormals) {
  test::ScratchDir scratch;
  const auto scene = [&](const std::string& normal, const std::string& name) {
    // One quad facing +Z, the camera and a light in front of it.
    std::string normals;
    for (int i = 0; i < 4; ++i) normals += normal;  // 12 bytes: 16 characters, no padding
    std::ofstream(scratch / name) << R"({"asset": {"version": "2.0"},
      "scenes": [{"nodes": [0, 1, 2]}],
      "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0, 0, 3]},
                {"translation": [0.3, 0.2, 1], "extensions": {"KHR_lights_punctual": {"light": 0}}}],
      "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
      "extensionsUsed": ["KHR_lights_punctual"],
      "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 1}]}},
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5125, "count": 6, "type": "SCALAR"}],
      "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 1, "byteLength": 48},
                      {"buffer": 2, "byteLength": 24}],
      "buffers": [{"byteLength": 48, "uri": "data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAACAPwAAgD8AAAAAAACAvwAAgD8AAAAA"},
                  {"byteLength": 48, "uri": "data:application/octet-stream;base64,)" +
                                         normals + R"("},
                  {"byteLength": 24, "uri": "data:application/octet-stream;base64,AAAAAAEAAAACAAAAAAAAAAIAAAADAAAA"}]})";
  };
  scene("AAAAAAAAAAAAAIA/", "unit.gltf");  // (0, 0, 1)
  scene("AAAAAAAAAAD//39/", "huge.gltf");  // (0, 0, FLT_MAX)
  for (const char* name : {"unit", "huge"}) {
    const auto result =
        runBounded({"render", (scratch / (std::string(name) + ".gltf")).string(), "--model",
                    "phong", "--size", "64x48", "--out", (scratch / name).string()});
    ASSERT_EQ(result.exitCode, 0) << result.output;
  }
  const auto unit = test::readPng(scratch / "unit" / "phong-0000.png");
  const auto huge = test::readPng(scratch / "huge" / "phong-0000.png");
  ASSERT_TRUE(unit && huge);
  int worst = 0;
  for (std::size_t i = 0; i < unit->rgba.size(); ++i)
    worst = std::max(worst, std::abs(int(unit->rgba[i]) - int(huge->rgba[i])));
  EXPECT_LE(worst, 1) << "levels between the frames";
  EXPECT_GT(*std::max_element(unit->rgba.begin(), unit->rgba.end()), 100) << "the quad is lit";
}

}  // namespace
}  // namespace illum

namespace illum {
namespace {

TEST(HostileFiles, AFifoGivenToCompareIsRefusedWithoutBlocking) {
  test::ScratchDir scratch;
  ASSERT_EQ(::mkfifo((scratch / "test.png").c_str(), 0600), 0);
  const auto result =
      runBounded({"compare", (test::sourceDir() / "tests/golden/phong.png").string(),
                  (scratch / "test.png").string()});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  EXPECT_NE(result.output.find("illum: error: " + (scratch / "test.png").string() +
                               ": is a FIFO, not a PNG file"),
            std::string::npos)
      << result.output;
}

TEST(HostileFiles, AnErrorQuotingUntrustedTextIsOneBoundedPrintableLine) {
  test::ScratchDir scratch;
  // A buffer URI with ESC, BEL and 5,000 more characters: tinygltf quotes it whole.
  std::ofstream(scratch / "s.gltf")
      << R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 4,
      "uri": "a\u001b[31mred\u0007)" +
             std::string(5000, 'x') + R"(.bin"}]})";
  const auto result = runBounded({"render", (scratch / "s.gltf").string()});
  EXPECT_EQ(result.exitCode, 2) << result.output;
  ASSERT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
  EXPECT_LE(result.output.size(), 1005u);
  EXPECT_EQ(result.output.find('\x1b'), std::string::npos);
  EXPECT_EQ(result.output.find('\a'), std::string::npos);
  EXPECT_NE(result.output.find("a\\x1b[31mred\\x07xxx"), std::string::npos)
      << result.output.substr(0, 200);
}

}  // namespace
}  // namespace illum
