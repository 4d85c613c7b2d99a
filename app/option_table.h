// SPDX-License-Identifier: MIT
//
// One table per command: the parser reads it, and every command's --help, the top-level help
// and docs/command-line.md's option tables are printed from it (a test keeps the README equal to
// it), so what is accepted and what is documented cannot drift apart.
#pragma once

#include "options.h"

#include <functional>
#include <string>
#include <vector>

namespace illum {

struct OptionRow {
  std::string name;       // "--size"
  std::string value;      // "WxH"; empty: a flag, which takes no value
  std::string meaning;    // `code` in backticks, which the terminal help leaves out
  std::string byDefault;  // empty: no default worth naming
  std::function<Status(CommandLine&, const std::string& value)> apply;
};

struct CommandRow {
  CommandLine::Command command;
  std::string word;         // "render", as typed after illum
  std::string synopsis;     // "illum render [SCENE...] [options]"
  std::string summary;      // its line in the top-level help
  std::string description;  // what its --help says before the options
  std::vector<OptionRow> options;
};

// Every command, in the order the top-level help lists them.
const std::vector<CommandRow>& commandTable();
const CommandRow& commandRow(CommandLine::Command command);
// Null when the command has no such option.
const OptionRow* findOption(const CommandRow& command, const std::string& name);

// The markdown of the README's and docs' generated blocks (<!-- generated: KEY --> ... ):
// KEY is "options WORD" for a command's options, "commands" or "exit codes". Empty for an
// unknown KEY.
std::string generatedMarkdown(const std::string& key);

}  // namespace illum
