// SPDX-License-Identifier: MIT
#include "mutant_generator.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace illum::mutation {
namespace {

bool isWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Which characters of a line are code: not inside a string or character literal and not in a
// trailing comment. A raw string left open at the end of the line makes the next ones text.
std::vector<bool> codeMask(const std::string& line, bool& inRawString) {
  std::vector<bool> code(line.size(), false);
  std::size_t i = 0;
  if (inRawString) {
    const std::size_t end = line.find(")\"");
    if (end == std::string::npos) return code;
    inRawString = false;
    i = end + 2;
  }
  while (i < line.size()) {
    const char c = line[i];
    if (c == '/' && i + 1 < line.size() && line[i + 1] == '/') break;
    if (c == 'R' && line.compare(i, 3, "R\"(") == 0) {
      const std::size_t end = line.find(")\"", i + 3);
      if (end == std::string::npos) {
        inRawString = true;
        break;
      }
      i = end + 2;
      continue;
    }
    if (c == '"' || c == '\'') {
      std::size_t j = i + 1;
      while (j < line.size() && line[j] != c) j += line[j] == '\\' ? 2 : 1;
      i = j + 1;
      continue;
    }
    code[i++] = true;
  }
  return code;
}

bool allCode(const std::vector<bool>& code, std::size_t at, std::size_t length) {
  if (at + length > code.size()) return false;
  for (std::size_t k = at; k < at + length; ++k)
    if (!code[k]) return false;
  return true;
}

struct Edit {
  std::string op;
  std::string mutated;
};

void swaps(const std::string& line, const std::vector<bool>& code, const std::string& op,
           const std::vector<std::pair<std::string, std::string>>& pairs, std::vector<Edit>& out) {
  for (const auto& [from, to] : pairs)
    for (std::size_t at = line.find(from); at != std::string::npos; at = line.find(from, at + 1))
      if (allCode(code, at, from.size()))
        out.push_back({op, line.substr(0, at) + to + line.substr(at + from.size())});
}

// The end of a call's argument list that opens at `open` (the '('), or npos; the top-level
// commas on the way.
std::size_t closing(const std::string& line, std::size_t open, std::vector<std::size_t>& commas) {
  int depth = 0;
  for (std::size_t k = open; k < line.size(); ++k) {
    if (line[k] == '(') ++depth;
    if (line[k] == ')' && --depth == 0) return k;
    if (line[k] == ',' && depth == 1) commas.push_back(k);
  }
  return std::string::npos;
}

bool simpleArgument(const std::string& text) {
  if (text.empty()) return false;
  return std::all_of(text.begin(), text.end(),
                     [](char c) { return isWordChar(c) || c == '.' || c == ':'; });
}

std::string trimmed(const std::string& text) {
  const std::size_t begin = text.find_first_not_of(' ');
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(' ') - begin + 1);
}

const std::set<std::string>& keywords() {
  static const std::set<std::string> words = {
      "if",      "for",    "while", "switch",   "return", "sizeof",   "catch", "static_assert",
      "delete",  "throw",  "case",  "decltype", "break",  "continue", "else",  "do",
      "alignof", "typeid", "new",   "goto"};
  return words;
}

void calls(const std::string& line, const std::vector<bool>& code, std::vector<Edit>& out) {
  for (std::size_t open = line.find('('); open != std::string::npos;
       open = line.find('(', open + 1)) {
    if (!code[open] || open == 0) continue;
    std::size_t begin = open;
    while (begin > 0 && (isWordChar(line[begin - 1]) || line[begin - 1] == ':')) --begin;
    const std::string name = line.substr(begin, open - begin);
    if (name.empty() || keywords().count(name) || std::isdigit(static_cast<unsigned char>(name[0])))
      continue;
    std::vector<std::size_t> commas;
    const std::size_t close = closing(line, open, commas);
    if (close == std::string::npos || !allCode(code, open, close - open + 1)) continue;
    const std::string first =
        trimmed(line.substr(open + 1, (commas.empty() ? close : commas[0]) - open - 1));
    const std::size_t scope = name.rfind("::");
    const std::string bare = scope == std::string::npos ? name : name.substr(scope + 2);
    if ((bare == "min" || bare == "max" || bare == "clamp") && !commas.empty()) {
      out.push_back(
          {"bound-removed", line.substr(0, begin) + "(" + first + ")" + line.substr(close + 1)});
      continue;
    }
    if (commas.size() != 1) continue;
    const std::string second = trimmed(line.substr(commas[0] + 1, close - commas[0] - 1));
    // dot(a, b) is dot(b, a): swapping its arguments makes no bug.
    const bool commutative = bare == "dot" || bare == "distance" || bare == "hypot";
    if (!commutative && simpleArgument(first) && simpleArgument(second) && first != second)
      out.push_back({"arguments-swapped",
                     line.substr(0, open + 1) + second + ", " + first + line.substr(close)});
  }
}

// A row of a table of numbers (a colour map's entries): data, whose every value no test can be
// asked to pin; its constants are not mutated.
bool dataRow(const std::string& line) {
  return line.find_first_not_of(" \t{},.-0123456789efx") == std::string::npos;
}

void constants(const std::string& line, const std::vector<bool>& code, std::vector<Edit>& out) {
  if (dataRow(line)) return;
  for (std::size_t at = 0; at < line.size(); ++at) {
    if (!code[at] || !std::isdigit(static_cast<unsigned char>(line[at]))) continue;
    if (at > 0 && (isWordChar(line[at - 1]) || line[at - 1] == '.')) continue;
    std::size_t end = at;
    while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end]))) ++end;
    if (end < line.size() && (isWordChar(line[end]) || line[end] == '.')) {
      at = end;
      continue;
    }
    if (end - at > 9) {
      at = end;
      continue;
    }
    const long value = std::stol(line.substr(at, end - at));
    out.push_back(
        {"constant-plus-one", line.substr(0, at) + std::to_string(value + 1) + line.substr(end)});
    at = end;
  }
}

void negations(const std::string& line, const std::vector<bool>& code, std::vector<Edit>& out) {
  for (std::size_t at = line.find('!'); at != std::string::npos; at = line.find('!', at + 1))
    if (code[at] && (at + 1 >= line.size() || line[at + 1] != '='))
      out.push_back({"negation-dropped", line.substr(0, at) + line.substr(at + 1)});
}

void statements(const std::string& line, const std::string& previous, std::vector<Edit>& out) {
  const std::size_t begin = line.find_first_not_of(' ');
  if (begin == std::string::npos || line.back() != ';' || previous.empty()) return;
  const char before = previous.back();
  if (before != ';' && before != '{' && before != '}' && before != ':') return;
  std::size_t end = begin;
  while (end < line.size() && (isWordChar(line[end]) || line[end] == ':')) ++end;
  const std::string word = line.substr(begin, end - begin);
  if (word.empty() || keywords().count(word) || std::isdigit(static_cast<unsigned char>(word[0])))
    return;
  const std::string rest = line.substr(end);
  const bool effect =
      rest.rfind("(", 0) == 0 || rest.rfind(".", 0) == 0 || rest.rfind("->", 0) == 0 ||
      rest.rfind(" = ", 0) == 0 || rest.rfind(" += ", 0) == 0 || rest.rfind(" -= ", 0) == 0 ||
      rest.rfind(" *= ", 0) == 0 || rest.rfind("++", 0) == 0 || rest.rfind("[", 0) == 0;
  if (!effect ||
      std::count(line.begin(), line.end(), '(') != std::count(line.begin(), line.end(), ')'))
    return;
  out.push_back({"statement-deleted", line.substr(0, begin) + ";"});
}

void returnBranches(const std::string& line, std::vector<Edit>& out) {
  const std::size_t begin = line.find_first_not_of(' ');
  if (begin == std::string::npos || line.compare(begin, 4, "if (") != 0) return;
  std::vector<std::size_t> commas;
  const std::size_t close = closing(line, begin + 3, commas);
  if (close == std::string::npos || line.compare(close, 9, ") return ") != 0) return;
  out.push_back(
      {"return-branch-deleted", line.substr(0, begin + 4) + "false" + line.substr(close)});
}

}  // namespace

std::vector<Mutant> mutantsOf(const std::string& file, const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::map<std::string, int> occurrences;
  for (const std::string& line : lines) ++occurrences[line];

  std::vector<Mutant> mutants;
  bool inRawString = false;
  bool inBlockComment = false;
  std::string previous;  // the last line of code before this one
  for (std::size_t index = 0; index < lines.size(); ++index) {
    const std::string& line = lines[index];
    const std::string body = trimmed(line);
    const bool wasRaw = inRawString;
    const std::vector<bool> code = codeMask(line, inRawString);
    if (inBlockComment || body.rfind("/*", 0) == 0) {
      inBlockComment = body.find("*/") == std::string::npos;
      continue;
    }
    if (wasRaw || body.empty() || body.rfind("//", 0) == 0 || body.rfind("#", 0) == 0 ||
        body.rfind("*", 0) == 0)
      continue;
    std::vector<Edit> edits;
    swaps(line, code, "relational",
          {{" < ", " <= "},
           {" <= ", " < "},
           {" > ", " >= "},
           {" >= ", " > "},
           {" == ", " != "},
           {" != ", " == "}},
          edits);
    swaps(line, code, "logical", {{" && ", " || "}, {" || ", " && "}}, edits);
    swaps(line, code, "arithmetic",
          {{" + ", " - "}, {" - ", " + "}, {" * ", " / "}, {" / ", " * "}}, edits);
    negations(line, code, edits);
    constants(line, code, edits);
    calls(line, code, edits);
    returnBranches(line, edits);
    statements(line, previous, edits);
    previous =
        trimmed(line.substr(0, std::find(code.rbegin(), code.rend(), true).base() - code.begin()));
    if (occurrences[line] != 1) continue;
    std::set<std::string> seen;
    for (const Edit& edit : edits)
      if (edit.mutated != line && seen.insert(edit.mutated).second)
        mutants.push_back({file, int(index + 1), edit.op, line, edit.mutated});
  }
  return mutants;
}

std::vector<Mutant> sample(std::vector<Mutant> mutants, std::size_t count, std::uint32_t seed) {
  if (mutants.size() > count) {
    std::mt19937 random(seed);
    std::shuffle(mutants.begin(), mutants.end(), random);
    mutants.resize(count);
  }
  std::sort(mutants.begin(), mutants.end(), [](const Mutant& a, const Mutant& b) {
    return a.file != b.file   ? a.file < b.file
           : a.line != b.line ? a.line < b.line
                              : a.mutated < b.mutated;
  });
  return mutants;
}

}  // namespace illum::mutation
