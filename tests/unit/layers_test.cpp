// SPDX-License-Identifier: MIT
// The include graph of src/ against the layer table of docs/architecture.md: a folder may
// include only the folders its row allows. The table is repeated here, and checked against the
// document, so that a new folder or a new dependency changes both or fails.
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace illum {
namespace {

using Layers = std::map<std::string, std::set<std::string>>;

const Layers kMayUse = {
    {"core", {}},
    {"lighting", {"core"}},
    {"scene", {"core", "lighting"}},
    {"reference", {"lighting", "scene"}},
    {"image", {"core"}},
    {"gl", {"core"}},
    {"headless", {"core", "gl"}},
    {"render", {"core", "lighting", "scene", "image", "gl", "headless"}},
    {"choice", {"core", "lighting", "scene", "gl", "render"}},
    {"bench", {"core", "lighting", "scene", "image", "gl", "headless", "render", "choice"}},
    {"batch", {"core", "scene", "render", "choice"}},
    {"ui", {"lighting", "scene", "reference"}},
    {"viewer", {"core", "lighting", "scene", "reference", "image", "gl", "render", "choice", "ui"}},
};

// Every include of a folder the table does not allow, as "file: includes folder/...".
std::vector<std::string> violations(const std::string& folder, const std::string& file,
                                    const std::string& text, const Layers& mayUse) {
  std::vector<std::string> found;
  const auto allowed = mayUse.find(folder);
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const auto quote = line.find("#include \"");
    if (quote != 0) continue;
    const auto slash = line.find('/', quote + 10);
    if (slash == std::string::npos) continue;
    const std::string included = line.substr(quote + 10, slash - quote - 10);
    if (included == folder) continue;
    if (allowed == mayUse.end() || !allowed->second.count(included))
      found.push_back(file + ": includes " + included + "/");
  }
  return found;
}

TEST(Layers, EveryIncludeInSrcIsAllowedByTheLayerTable) {
  std::size_t files = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(test::sourceDir() / "src")) {
    const auto extension = entry.path().extension();
    if (extension != ".cpp" && extension != ".h") continue;
    const auto relative = entry.path().lexically_relative(test::sourceDir() / "src");
    const std::string folder = relative.begin()->string();
    ASSERT_TRUE(kMayUse.count(folder)) << folder << "/ is in no row of the layer table";
    std::ifstream in(entry.path());
    std::ostringstream text;
    text << in.rdbuf();
    for (const std::string& violation : violations(folder, relative.string(), text.str(), kMayUse))
      ADD_FAILURE() << violation << ", which docs/architecture.md does not allow";
    ++files;
  }
  EXPECT_GT(files, 50u);
}

TEST(Layers, TheTableHereIsTheTableInTheDocument) {
  std::ifstream in(test::sourceDir() / "docs/architecture.md");
  std::map<std::string, std::set<std::string>> documented;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string folder = line.substr(3, line.find('/') - 3);
    const std::string mayUse = line.substr(line.rfind('|', line.size() - 2) + 1);
    for (const auto& [name, unused] : kMayUse)
      if (mayUse.find(" " + name + ",") != std::string::npos ||
          mayUse.find(" " + name + " ") != std::string::npos)
        documented[folder].insert(name);
  }
  for (const auto& [folder, allowed] : kMayUse) {
    ASSERT_TRUE(documented.count(folder) || allowed.empty()) << folder << " has no row";
    EXPECT_EQ(documented[folder], allowed) << "the row of " << folder << "/ differs";
  }
}

TEST(Layers, TheCheckFindsAnIncludeAgainstTheTable) {
  // The reference renderer reaching up into GL would break the GL-free tier.
  const auto found = violations("reference", "reference/x.cpp",
                                "#include \"scene/scene.h\"\n#include \"gl/gl.h\"\n", kMayUse);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], "reference/x.cpp: includes gl/");
}

}  // namespace
}  // namespace illum
