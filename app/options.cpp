// SPDX-License-Identifier: MIT
#include "options.h"

#include "option_table.h"
#include "render_options.h"

#include <algorithm>

namespace illum {
namespace {

// Walks the arguments, splitting "--name=value" and fetching separate values.
class ArgumentCursor {
 public:
  explicit ArgumentCursor(const std::vector<std::string>& arguments) : arguments_(arguments) {}

  bool done() const { return index_ >= arguments_.size(); }

  // The next argument; for "--name=value" the name, with the value kept for value().
  std::string next() {
    std::string argument = arguments_[index_++];
    inlineValue_.reset();
    if (argument.rfind("--", 0) == 0) {
      if (const auto equals = argument.find('='); equals != std::string::npos) {
        inlineValue_ = argument.substr(equals + 1);
        argument.resize(equals);
      }
    }
    return argument;
  }

  Expected<std::string> value(const std::string& option) {
    if (inlineValue_) return *std::exchange(inlineValue_, std::nullopt);
    // "--frames --out x" means the value was forgotten, not that it is "--out".
    if (done() || arguments_[index_].rfind("--", 0) == 0) return badOption(option, "needs a value");
    return arguments_[index_++];
  }

  bool hasInlineValue() const { return inlineValue_.has_value(); }

 private:
  const std::vector<std::string>& arguments_;
  std::size_t index_ = 0;
  std::optional<std::string> inlineValue_;
};

Status parseOption(const std::string& option, ArgumentCursor& cursor, CommandLine& line) {
  const CommandRow& command = commandRow(line.command);
  const OptionRow* row = findOption(command, option);
  if (!row) return badOption(option, "unknown option for 'illum " + command.word + "'");
  if (row->value.empty()) {
    if (cursor.hasInlineValue()) return badOption(option, "takes no value");
    return row->apply(line, "");
  }
  auto value = cursor.value(option);
  if (!value) return value.error();
  return row->apply(line, *value);
}

}  // namespace

Expected<CommandLine> parseCommandLine(const std::vector<std::string>& arguments) {
  CommandLine result;
  ArgumentCursor cursor(arguments);
  std::optional<std::filesystem::path>* scene = &result.view.scene;
  // A first word that is no option names the command; without one, the viewer's options or
  // a scene file may follow directly ("illum scene.gltf", "illum --size 800x600").
  const bool commandGiven = !arguments.empty() && arguments[0].rfind("-", 0) != 0;
  const std::string first = arguments.empty() ? "" : arguments[0];
  if (first == "--help" || first == "-h" || first == "help") {
    result.command = CommandLine::Command::Help;
    return result;
  }
  if (first == "--version") {
    result.command = CommandLine::Command::Version;
    return result;
  }
  if (commandGiven) {
    cursor.next();
    const auto named = std::find_if(commandTable().begin(), commandTable().end(),
                                    [&](const CommandRow& row) { return row.word == first; });
    if (named != commandTable().end()) {
      result.command = named->command;
      if (result.command == CommandLine::Command::Bench)
        scene = &result.bench.scene;
      else if (result.command != CommandLine::Command::View)
        scene = nullptr;  // not one scene
    } else if (std::filesystem::path(first).has_extension()) {
      result.view.scene = first;  // "illum scene.gltf"
    } else {
      std::string words;
      for (const CommandRow& row : commandTable())
        words += (words.empty() ? "" : &row == &commandTable().back() ? " or " : ", ") + row.word;
      return badOption(first, "unknown command (expected " + words + ")");
    }
  }

  while (!cursor.done()) {
    const std::string argument = cursor.next();
    if (argument == "--help" || argument == "-h") {
      result.helpTopic = result.command;  // each command's own options
      result.command = CommandLine::Command::Help;
      return result;
    }
    if (result.command == CommandLine::Command::Compare && argument.rfind("-", 0) != 0) {
      std::filesystem::path& side =
          result.compare.reference.empty() ? result.compare.reference : result.compare.test;
      if (!result.compare.test.empty())
        return badOption(argument, "unexpected argument (compare takes REFERENCE and TEST)");
      side = argument;
      continue;
    }
    if (result.command == CommandLine::Command::Render && argument.rfind("-", 0) != 0) {
      result.render.scenes.push_back(argument);  // files and folders: a batch
      continue;
    }
    if (argument.rfind("-", 0) != 0) {
      if (scene == nullptr) return badOption(argument, "unexpected argument");
      if (*scene) return badOption(argument, "only one scene file may be given");
      *scene = argument;
      continue;
    }
    Status status = parseOption(argument, cursor, result);
    if (!status) return status.error();
  }
  if (result.command == CommandLine::Command::Compare) {
    if (result.compare.test.empty())
      return badOption("compare", "needs REFERENCE and TEST: two PNG files or two folders of them");
    CompareThresholds& thresholds = result.compare.options.thresholds;
    if (result.compare.thresholdsOnly &&
        describeThresholds(thresholds) == describeThresholds(CompareThresholds{}))
      return badOption("--thresholds-only", "needs at least one threshold (--max, --mean, ...)");
    thresholds = thresholdsInEffect(thresholds, result.compare.thresholdsOnly);
  }
  if (result.bench.scene && result.bench.builtInScene)
    return badOption("--built-in", "charts the built-in scene; give it or a SCENE, not both");
  if (result.command == CommandLine::Command::Render)
    if (Status status = checkCiRenderOptions(result.render); !status) return status.error();
  if (result.view.viewer.screenshot && result.view.viewer.exitAfterFrames == 0)
    result.view.viewer.exitAfterFrames = 3;  // a few frames, so the panel has laid itself out
  return result;
}

}  // namespace illum
