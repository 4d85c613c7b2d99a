// SPDX-License-Identifier: MIT
//
// The help texts and the README's generated blocks, printed from the option table.
#include "option_table.h"

#include "viewer/actions.h"
#include "viewer/keys.h"

#include <algorithm>

namespace illum {
namespace {

std::string withoutBackticks(std::string text) {
  text.erase(std::remove(text.begin(), text.end(), '`'), text.end());
  return text;
}

// Words filled to `width` columns, every line after the first indented by `indent`.
std::string wrapped(const std::string& text, std::size_t indent, std::size_t firstColumn,
                    std::size_t width = 96) {
  std::string out;
  std::size_t column = firstColumn;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t space = std::min(text.find(' ', at), text.size());
    const std::string word = text.substr(at, space - at);
    at = space + 1;
    if (column > indent && column + 1 + word.size() > width) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
    } else if (column > indent || (column == indent && !out.empty() && out.back() != ' ')) {
      out += ' ';
      ++column;
    }
    out += word;
    column += word.size();
  }
  return out;
}

std::string markdownCell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string invocation(const OptionRow& row) {
  return row.value.empty() ? row.name : row.name + " " + row.value;
}

}  // namespace

std::string usageFor(CommandLine::Command command) {
  if (command == CommandLine::Command::Help) return usageText();
  const CommandRow& row = commandRow(command);
  std::string text = "usage: " + row.synopsis + "\n\n" +
                     wrapped(withoutBackticks(row.description), 0, 0) + "\n\noptions:\n";
  constexpr std::size_t kMeaningColumn = 22;
  for (const OptionRow& option : row.options) {
    std::string line = "  " + invocation(option);
    if (line.size() + 1 < kMeaningColumn) {
      line.resize(kMeaningColumn, ' ');
    } else {
      line += "\n" + std::string(kMeaningColumn, ' ');
    }
    std::string meaning = withoutBackticks(option.meaning);
    if (!option.byDefault.empty())
      meaning += " (default: " + withoutBackticks(option.byDefault) + ")";
    text += line + wrapped(meaning, kMeaningColumn, kMeaningColumn) + "\n";
  }
  if (command == CommandLine::Command::View)
    text += "\n" + actionsHelpText() + "\nkeys:\n" + keyHelpText();
  text += "\nExit codes: illum --help.\n";
  return text;
}

std::string usageText() {
  std::string text =
      "illum: the Phong illumination model, its Blinn-Phong variant and Gouraud shading\n\n"
      "usage:\n";
  for (const CommandRow& row : commandTable()) {
    std::string line = "  " + row.synopsis;
    line.resize(std::max<std::size_t>(line.size() + 2, 42), ' ');
    text += line + wrapped(withoutBackticks(row.summary), 42, line.size()) + "\n";
  }
  text += "\nprograms (--model, export-shaders, bench, the viewer's number keys in this order):\n";
  for (const ProgramInfo& program : kPrograms) {
    std::string name(program.name);
    name.resize(std::max<std::size_t>(name.size() + 2, 20), ' ');
    text += "  " + name + std::string(program.label) +
            (program.evaluation == Evaluation::PerVertex ? ", per vertex\n" : ", per pixel\n");
  }
  text +=
      "\nEach command's own options: illum <command> --help. SCENE is a glTF 2.0 file (.gltf or "
      ".glb).\n\nexit codes:\n";
  for (const ExitCodeRow& row : exitCodeTable()) {
    std::string code = "  " + std::string(row.code);
    code.resize(12, ' ');
    text += code + wrapped(withoutBackticks(row.meaning), 12, 12) + "\n";
  }
  return text;
}

std::string generatedMarkdown(const std::string& key) {
  if (key == "exit codes") {
    std::string text = "| exit | meaning |\n|---|---|\n";
    for (const ExitCodeRow& row : exitCodeTable())
      text += "| " + std::string(row.code) + " | " + markdownCell(row.meaning) + " |\n";
    return text;
  }
  if (key == "commands") {
    std::string text = "| command | does |\n|---|---|\n";
    for (const CommandRow& row : commandTable())
      text += "| `" + row.synopsis + "` | " + markdownCell(row.summary) + " |\n";
    return text +
           "| `illum --help`, `illum <command> --help`, `illum --version` | usage or the "
           "version on stdout, exit 0 (`-h` and `illum help` too) |\n";
  }
  for (const CommandRow& row : commandTable()) {
    if (key != "options " + row.word) continue;
    std::string text = "| option | meaning | default |\n|---|---|---|\n";
    for (const OptionRow& option : row.options) {
      std::string byDefault = option.byDefault;
      if (!byDefault.empty() && byDefault.find('`') == std::string::npos)
        byDefault = "`" + byDefault + "`";
      text += "| `" + markdownCell(invocation(option)) + "` | " + markdownCell(option.meaning) +
              " | " + markdownCell(byDefault) + " |\n";
    }
    return text;
  }
  return "";
}

}  // namespace illum
