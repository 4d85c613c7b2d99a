// SPDX-License-Identifier: MIT
// The exported programs' switches, as a host sets them: every switch is a number, 0 or 1, tested
// with #if, in every target. Each is compiled from outside as 0, as 1, with no value (as
// `glslc -DILLUM_X` gives it) and not at all; glslang's preprocessor output shows that 0 and 1
// make different programs, that leaving it out is the file's own value and that no value is 1.
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace illum {
namespace {

struct Exported {
  std::filesystem::path path;
  std::string text;
};

std::vector<Exported> exportPrograms(const std::string& target, const std::filesystem::path& out) {
  const auto result = test::runIllum(
      {"export-shaders", "--target", target, "--lights", "2", "--out", out.string()});
  EXPECT_EQ(result.exitCode, 0) << result.output;
  std::vector<Exported> files;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    const auto extension = entry.path().extension();
    if (extension == ".vert" || extension == ".frag")
      files.push_back({entry.path(), test::fileBytes(entry.path())});
  }
  std::sort(files.begin(), files.end(),
            [](const Exported& a, const Exported& b) { return a.path < b.path; });
  return files;
}

// The switches of a file: the names whose guard turns a define with no value into 1.
std::vector<std::pair<std::string, std::string>> switchesWithDefaults(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> found;
  const std::regex guard(
      R"(#ifndef (ILLUM_\w+)\n#define \1 (\S+)[^\n]*\n#elif \(0 - \1 - 1\) == 1)");
  // The first guard of a name is the file's value (three's RawShaderMaterial sets its own
  // before the library's).
  std::set<std::string> names;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), guard);
       it != std::sregex_iterator(); ++it)
    if (names.insert((*it)[1]).second) found.push_back({(*it)[1], (*it)[2]});
  return found;
}

// A host's line where an engine puts it: after the version line, or first where three.js
// writes the version itself.
std::string withLine(const std::string& target, const std::string& text, const std::string& line) {
  if (target == "three") return "#version 300 es\n" + line + "\n" + text;
  const std::size_t first = text.find('\n') + 1;
  return text.substr(0, first) + line + "\n" + text.substr(first);
}

struct Compiled {
  int exitCode;
  std::string output;
};

Compiled compile(const std::filesystem::path& scratch, const std::string& target,
                 const std::filesystem::path& original, const std::string& source,
                 const std::string& flags) {
  const std::filesystem::path file = scratch / ("try" + original.extension().string());
  std::ofstream(file) << source;
  const std::string vulkan = target == "vulkan" && flags != "-E" ? " -V" : "";
  const auto result =
      test::runCommand(ILLUM_GLSLANG_VALIDATOR + vulkan + " " + flags + " '" + file.string() + "'");
  return {result.exitCode, result.output};
}

class Switches : public ::testing::TestWithParam<std::string> {};

TEST_P(Switches, EachIsANumberSetAsZeroOneNoValueOrLeftOut) {
  const std::string target = GetParam();
  test::ScratchDir scratch;
  // The Vulkan and three.js targets have no glTF inputs: those switches say so when set to 1.
  const bool gltfInputs = target != "vulkan" && target != "three";
  std::set<std::string> seen;
  std::size_t tried = 0;
  for (const Exported& file : exportPrograms(target, scratch.path() / "out")) {
    const std::string where = target + " " + file.path.filename().string();
    for (const auto& [name, fileValue] : switchesWithDefaults(file.text)) {
      seen.insert(name);
      EXPECT_TRUE(fileValue == "0" || fileValue == "1")
          << where << ": " << name << " " << fileValue;
      const auto preprocessed = [&](const std::string& line) {
        return compile(scratch.path(), target, file.path, withLine(target, file.text, line), "-E");
      };
      const Compiled off = preprocessed("#define " + name + " 0");
      const Compiled on = preprocessed("#define " + name + " 1");
      const Compiled noValue = preprocessed("#define " + name);
      const Compiled leftOut = preprocessed("// nothing defined here");
      const Compiled asFile = preprocessed("#define " + name + " " + fileValue);
      const bool refused =
          !gltfInputs && (name == "ILLUM_SHAPED_LIGHTS" || name == "ILLUM_BASE_COLOR_INPUTS");
      ASSERT_EQ(off.exitCode, 0) << where << " with " << name << " 0:\n" << off.output;
      ASSERT_EQ(leftOut.exitCode, 0) << where << ":\n" << leftOut.output;
      // Preprocessed programs are long: a failure names the case, not the text.
      EXPECT_TRUE(leftOut.output == asFile.output) << where << ": left out is not " << fileValue;
      if (refused) {
        for (const Compiled* set : {&on, &noValue}) {
          EXPECT_NE(set->exitCode, 0) << where << " with " << name << " on";
          EXPECT_NE(set->output.find("target has no " + name + ": define it 0"), std::string::npos)
              << where << ":\n"
              << set->output;
        }
        continue;
      }
      ASSERT_EQ(on.exitCode, 0) << where << " with " << name << " 1:\n" << on.output;
      EXPECT_TRUE(off.output != on.output) << where << ": " << name << " 0 and 1 are one program";
      EXPECT_TRUE(noValue.output == on.output)
          << where << ": " << name << " with no value is not 1";
      // And the value that is not the file's compiles whole, not only through the preprocessor.
      const std::string other = fileValue == "0" ? " 1" : " 0";
      const Compiled whole = compile(scratch.path(), target, file.path,
                                     withLine(target, file.text, "#define " + name + other),
                                     target == "vulkan" ? "-o /dev/null" : "");
      EXPECT_EQ(whole.exitCode, 0) << where << " with " << name << other << ":\n" << whole.output;
      ++tried;
    }
  }
  std::set<std::string> expected = {"ILLUM_BLINN_FACTOR_EXACT", "ILLUM_SPECULAR_TIMES_NOL",
                                    "ILLUM_SHAPED_LIGHTS",      "ILLUM_UNIT_NORMAL",
                                    "ILLUM_BASE_COLOR_INPUTS",  "ILLUM_DOUBLE_SIDED",
                                    "ILLUM_OUTPUT_SRGB"};
  EXPECT_EQ(seen, expected);
  EXPECT_GT(tried, 30u);
}

INSTANTIATE_TEST_SUITE_P(EveryTarget, Switches,
                         ::testing::Values("glsl330", "es300", "three", "vulkan"));

// Every Vulkan program passes glslc with warnings as errors, as exported and with a switch
// given on glslc's command line with no value.
TEST(Switches, EveryVulkanProgramIsGlslcWerrorClean) {
  test::ScratchDir scratch;
  std::size_t files = 0;
  for (const Exported& file : exportPrograms("vulkan", scratch.path() / "out")) {
    ++files;
    for (const char* define : {"", " -DILLUM_OUTPUT_SRGB", " -DILLUM_DOUBLE_SIDED=1"}) {
      const auto result = test::runCommand(std::string(ILLUM_GLSLC) + " -Werror" + define +
                                           " -o /dev/null '" + file.path.string() + "'");
      EXPECT_EQ(result.exitCode, 0) << file.path.filename() << define << ":\n" << result.output;
    }
  }
  EXPECT_EQ(files, 10u);
}

// docs/shaders.md's recipe for an engine's own output encoding, in an ES fragment shader: the
// function comes after the version line, before the file's precision statement, so it says
// highp itself.
TEST(Switches, TheOutputFunctionRecipeCompilesInEs) {
  test::ScratchDir scratch;
  std::size_t tried = 0;
  for (const Exported& file : exportPrograms("es300", scratch.path() / "out")) {
    if (file.path.extension() != ".frag") continue;
    ++tried;
    const std::string recipe =
        "highp vec4 myEncode(highp vec4 linear) { return vec4(sqrt(linear.rgb), linear.a); }\n"
        "#define ILLUM_OUTPUT_FUNCTION myEncode";
    const std::string source = withLine("es300", file.text, recipe);
    const Compiled whole = compile(scratch.path(), "es300", file.path, source, "");
    EXPECT_EQ(whole.exitCode, 0) << file.path.filename() << ":\n" << whole.output;
    const Compiled preprocessed = compile(scratch.path(), "es300", file.path, source, "-E");
    EXPECT_NE(preprocessed.output.find("return myEncode(vec4(linear, 1.0))"), std::string::npos)
        << file.path.filename() << ": the host's function is not the output";
  }
  EXPECT_EQ(tried, 5u);
}

// The PlayCanvas target in the form PlayCanvas's own preprocessor reads: it takes `#if X` for
// "X is defined" and refuses + and - in an #if, so no #if holds either, no switch is defined
// off (ILLUM_LOBE is a number, not a switch), and a switch defined as
// material.setDefine(name, true) writes it is on.
TEST(Switches, PlayCanvasSwitchesAreDefinedOrNot) {
  test::ScratchDir scratch;
  std::size_t tried = 0;
  for (const Exported& file : exportPrograms("playcanvas", scratch.path() / "out")) {
    const std::string where = "playcanvas " + file.path.filename().string();
    std::istringstream lines(file.text);
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("#if", 0) == 0 || line.rfind("#elif", 0) == 0) {
        EXPECT_EQ(line.find_first_of("+-"), std::string::npos) << where << ": " << line;
      }
      EXPECT_FALSE(
          std::regex_search(line, std::regex(R"(^#define ILLUM_(?!LOBE )\w+ (0|false)\b)")))
          << where << ": " << line;
    }
    // PlayCanvas writes its version line first; glslang's preprocessor then does what
    // PlayCanvas's does with #ifdef.
    const auto preprocessed = [&](const std::string& line) {
      return compile(scratch.path(), "playcanvas", file.path,
                     "#version 300 es\n" + line + "\n" + file.text, "-E");
    };
    const Compiled leftOut = preprocessed("// nothing defined here");
    ASSERT_EQ(leftOut.exitCode, 0) << where << ":\n" << leftOut.output;
    for (const char* name : {"ILLUM_BLINN_FACTOR_EXACT", "ILLUM_SPECULAR_TIMES_NOL",
                             "ILLUM_DOUBLE_SIDED", "ILLUM_OUTPUT_SRGB"}) {
      if (file.text.find(std::string("defined(") + name + ")") == std::string::npos &&
          file.text.find(std::string("#ifdef ") + name) == std::string::npos)
        continue;
      ++tried;
      const Compiled on = preprocessed(std::string("#define ") + name + " true");
      ASSERT_EQ(on.exitCode, 0) << where << " with " << name << ":\n" << on.output;
      EXPECT_TRUE(on.output != leftOut.output) << where << ": " << name << " on changes nothing";
    }
  }
  EXPECT_GT(tried, 25u);
}

}  // namespace
}  // namespace illum
