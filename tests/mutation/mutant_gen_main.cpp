// SPDX-License-Identifier: MIT
// mutant_gen: writes generated mutants in tests/mutants.txt's format, for scripts/mutate.
//   mutant_gen --folders FILE --count N --seed S [--equivalent FILE] [FOLDER ...]
// FILE has one `FOLDER | CTEST REGEX` line per folder (tests/mutation/folders.txt): the tests
// the folder's mutants run against. From each folder (or only those named), N mutants of its
// .cpp and GLSL files (headers aside: a header's mutant rebuilds half the tree), chosen with
// seed S, leaving out the mutants --equivalent lists (tests/mutation/equivalent.txt: a line
// as it is and as a mutant has it, found to change nothing). Run from the repository's root.
#include "mutant_generator.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string trimmed(const std::string& text) {
  const std::size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

bool mutable_(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  return extension == ".cpp" || extension == ".glsl" || extension == ".vert" ||
         extension == ".frag";
}

int usage(const char* why) {
  std::fprintf(stderr,
               "mutant_gen: %s\nusage: mutant_gen --folders FILE --count N --seed S [FOLDER ...]\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string folders;
  std::size_t count = 10;
  std::uint32_t seed = 1;
  std::vector<std::string> wanted;
  std::string equivalentFile;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--folders" || arg == "--count" || arg == "--seed" || arg == "--equivalent") &&
        i + 1 >= argc)
      return usage((arg + " needs a value").c_str());
    if (arg == "--folders") {
      folders = argv[++i];
    } else if (arg == "--count") {
      count = std::stoul(argv[++i]);
    } else if (arg == "--equivalent") {
      equivalentFile = argv[++i];
    } else if (arg == "--seed") {
      seed = std::uint32_t(std::stoul(argv[++i]));
    } else if (arg.rfind("--", 0) == 0) {
      return usage(("unknown option " + arg).c_str());
    } else {
      wanted.push_back(arg);
    }
  }
  if (folders.empty()) return usage("--folders is required");
  // The (line, mutated line) pairs known to change nothing.
  std::set<std::pair<std::string, std::string>> equivalent;
  if (!equivalentFile.empty()) {
    std::istringstream lines(readAll(equivalentFile));
    std::string original;
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("-", 0) == 0) original = line.substr(1);
      if (line.rfind("+", 0) == 0) equivalent.insert({original, line.substr(1)});
    }
  }
  std::istringstream table(readAll(folders));
  std::size_t folderCount = 0;
  for (std::string line; std::getline(table, line);) {
    if (trimmed(line).empty() || trimmed(line)[0] == '#') continue;
    const std::size_t bar = line.find('|');
    if (bar == std::string::npos) return usage(("a line without '|' in " + folders).c_str());
    const std::string folder = trimmed(line.substr(0, bar));
    const std::string regex = trimmed(line.substr(bar + 1));
    if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), folder) == wanted.end())
      continue;
    ++folderCount;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(folder))
      if (entry.is_regular_file() && mutable_(entry.path())) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    std::vector<illum::mutation::Mutant> all;
    for (const auto& file : files) {
      for (auto& mutant : illum::mutation::mutantsOf(file.string(), readAll(file)))
        if (!equivalent.count({mutant.original, mutant.mutated})) all.push_back(std::move(mutant));
    }
    std::cout << "# " << folder << ": " << all.size() << " mutants in " << files.size()
              << " files, " << std::min(count, all.size()) << " chosen with seed " << seed << "\n";
    int number = 0;
    for (const auto& mutant : illum::mutation::sample(all, count, seed)) {
      std::string name = folder;
      std::replace(name.begin(), name.end(), '/', '-');
      std::cout << "## gen-" << name << "-" << ++number << "-" << mutant.op << " | " << mutant.file
                << " | " << regex << "\n-" << mutant.original << "\n+" << mutant.mutated << "\n\n";
    }
  }
  if (!wanted.empty() && folderCount != wanted.size())
    return usage(("a folder named is not in " + folders).c_str());
  return 0;
}
