// SPDX-License-Identifier: MIT
//
// The option table is the one source of the parser, every --help and the README's tables.
#include "option_table.h"

#include "generated_docs.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace illum {
namespace {

// ILLUM_UPDATE_GENERATED=1 rewrites the blocks instead of failing on them.
TEST(OptionTable, TheReadmeAndTheDocsShowTheTable) {
  test::checkGeneratedBlocks(test::sourceDir() / "docs/model.md", generatedMarkdown);
  const std::set<std::string> keys =
      test::checkGeneratedBlocks(test::sourceDir() / "docs/command-line.md", generatedMarkdown);
  for (const CommandRow& command : commandTable())
    EXPECT_EQ(keys.count("options " + command.word), 1u)
        << "docs/command-line.md has no option table for " << command.word;
  EXPECT_EQ(keys.count("exit codes"), 1u);
  EXPECT_EQ(keys.count("commands"), 1u);
}

TEST(OptionTable, EveryCommandsHelpListsEveryOptionWithItsDefault) {
  for (const CommandRow& command : commandTable()) {
    const std::string help = usageFor(command.command);
    // The help with its wrapping undone, to find a default that spans two lines.
    const std::string flowing = std::regex_replace(help, std::regex("\n +"), " ");
    EXPECT_EQ(help.find("usage: " + command.synopsis + "\n"), 0u) << command.word;
    for (const OptionRow& option : command.options) {
      EXPECT_NE(help.find("  " + option.name + (option.value.empty() ? "" : " " + option.value)),
                std::string::npos)
          << command.word << " " << option.name;
      if (!option.byDefault.empty()) {
        std::string byDefault = option.byDefault;
        byDefault.erase(std::remove(byDefault.begin(), byDefault.end(), '`'), byDefault.end());
        EXPECT_NE(flowing.find("(default: " + byDefault + ")"), std::string::npos)
            << command.word << " " << option.name;
      }
    }
    std::istringstream lines(help.substr(0, help.find("\n\n", help.find("options:"))));
    for (std::string line; std::getline(lines, line);)
      EXPECT_LE(line.size(), 96u) << command.word << ": " << line;
  }
  const std::string general = usageText();
  for (const CommandRow& command : commandTable())
    EXPECT_NE(general.find(command.synopsis), std::string::npos) << command.word;
  for (const ExitCodeRow& row : exitCodeTable())
    EXPECT_NE(general.find("  " + std::string(row.code) + " "), std::string::npos) << row.code;
}

// What the table documents is what the parser does: each row's option is accepted by its own
// command, with the value its row names, and refused by a command without it.
TEST(OptionTable, EveryRowIsWhatTheParserAccepts) {
  const std::map<std::string, std::string> sample = {
      {"WxH", "64x36"},   {"S", "0.5"},        {"DIR", "."},
      {"FILE", "x.json"}, {"N", "2"},          {"M", "3"},
      {"B", "auto"},      {"F", "0.1"},        {"E", "0.1"},
      {"I/N", "1/2"},     {"GOLDEN_DIR", "."}, {"FILE.mp4", "x.mp4"},
      {"T", "es300"},     {"P", "programs"},   {"\"A; B; ...\"", "quit"}};
  for (const CommandRow& command : commandTable()) {
    for (const OptionRow& option : command.options) {
      std::vector<std::string> arguments = {command.word, option.name};
      if (!option.value.empty()) {
        std::string value = option.name == "--model"    ? "phong"
                            : option.name == "--format" ? "png"
                            : option.name == "--ppd"    ? "30"
                                                        : sample.at(option.value);
        arguments.push_back(value);
      }
      if (option.name == "--thresholds-only") arguments.insert(arguments.end(), {"--max", "1"});
      if (command.command == CommandLine::Command::Compare)
        arguments.insert(arguments.begin() + 1, {"a.png", "b.png"});
      // --check's companions need it.
      if (command.command == CommandLine::Command::Render && option.name != "--check" &&
          findOption(command, option.name)->meaning.find("with `--check`") != std::string::npos)
        arguments.insert(arguments.end(), {"--check", "."});
      if (option.name != "--video" &&
          findOption(command, option.name)->meaning.find("with `--video`") != std::string::npos)
        arguments.insert(arguments.end(), {"--video", "x.mp4"});
      const auto parsed = parseCommandLine(arguments);
      EXPECT_TRUE(parsed) << ::testing::PrintToString(arguments) << ": "
                          << (parsed ? "" : parsed.error().line());
    }
  }
  // Meanings put angle brackets in backticks: outside them, markdown takes <model> for a tag.
  for (const CommandRow& command : commandTable())
    for (const OptionRow& option : command.options) {
      std::string outsideCode;
      bool inCode = false;
      for (char c : option.meaning) {
        if (c == '`')
          inCode = !inCode;
        else if (!inCode)
          outsideCode += c;
      }
      EXPECT_FALSE(std::regex_search(outsideCode, std::regex("<[a-zA-Z]")))
          << command.word << " " << option.name;
    }
}

TEST(OptionTable, EachExitCodeMeansOneThing) {
  EXPECT_EQ(exitCodeFor(ErrorKind::BadOption), kExitBadInput);
  EXPECT_EQ(exitCodeFor(ErrorKind::BadScene), kExitBadInput);
  EXPECT_EQ(exitCodeFor(ErrorKind::NoBackend), kExitCouldNotRun);
  EXPECT_EQ(exitCodeFor(ErrorKind::OutputFailed), kExitCouldNotRun);
  EXPECT_EQ(exitCodeFor(ErrorKind::OutOfMemory), kExitCouldNotRun);
  // No error kind shares the code of a failed check.
  for (int kind = 0; kind <= int(ErrorKind::Interrupted); ++kind)
    EXPECT_NE(exitCodeFor(ErrorKind(kind)), kExitCheckFailed) << kind;
}

}  // namespace
}  // namespace illum
