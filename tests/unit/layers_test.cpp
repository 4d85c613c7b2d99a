// SPDX-License-Identifier: MIT
// The include graph of src/ against the layer table of docs/architecture.md: a folder may
// include only the folders its row allows. The table is repeated here, and checked against the
// document, so that a new folder or a new dependency changes both or fails.
#include "test_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace illum {
namespace {

using Layers = std::map<std::string, std::set<std::string>>;

const Layers kMayUse = {
    {"core", {}},
    {"lighting", {"core"}},
    {"scene", {"core", "lighting", "image"}},
    {"reference", {"lighting", "scene"}},
    {"image", {"core"}},
    {"gl", {"core"}},
    {"headless", {"core", "gl"}},
    {"render", {"core", "lighting", "scene", "image", "gl", "headless"}},
    {"choice", {"core", "lighting", "scene", "image", "gl", "render"}},
    {"bench", {"core", "lighting", "scene", "image", "gl", "headless", "render", "choice"}},
    {"batch", {"core", "scene", "render", "choice"}},
    {"ui", {"lighting", "scene", "reference"}},
    {"viewer", {"core", "lighting", "scene", "reference", "image", "gl", "render", "choice", "ui"}},
};

// The libraries outside the project the table names, by the start of their headers' names.
const std::vector<std::pair<std::string, std::string>> kLibraries = {{"glm/", "GLM"},
                                                                     {"tiny_gltf.h", "tinygltf"},
                                                                     {"nlohmann/", "nlohmann-json"},
                                                                     {"imgui", "ImGui"},
                                                                     {"GLFW/", "GLFW"},
                                                                     {"EGL/", "EGL"},
                                                                     {"GL/osmesa", "OSMesa"},
                                                                     {"GL/", "GL headers"},
                                                                     {"png.h", "libpng"},
                                                                     {"libdeflate", "libdeflate"},
                                                                     {"Imf", "OpenEXR"},
                                                                     {"glslang/", "glslang"}};

// What each row allows of those libraries, read from docs/architecture.md.
std::map<std::string, std::set<std::string>> documentedLibraries() {
  std::ifstream in(test::sourceDir() / "docs/architecture.md");
  std::map<std::string, std::set<std::string>> allowed;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string folder = line.substr(3, line.find('/') - 3);
    const std::string mayUse = line.substr(line.rfind('|', line.size() - 2) + 1);
    for (const auto& [prefix, library] : kLibraries)
      if (mayUse.find(library) != std::string::npos) allowed[folder].insert(library);
  }
  return allowed;
}

// Every include of a folder or a library the table does not allow, as "file: includes
// folder/..." or "file: includes <library>". Includes are read wherever the line starts with
// optional spaces and "#include", in quotes or angle brackets.
std::vector<std::string> violations(
    const std::string& folder, const std::string& file, const std::string& text,
    const Layers& mayUse,
    const std::map<std::string, std::set<std::string>>& libraries = documentedLibraries()) {
  std::vector<std::string> found;
  const auto allowed = mayUse.find(folder);
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const auto hash = line.find_first_not_of(" \t");
    if (hash == std::string::npos || line.compare(hash, 8, "#include") != 0) continue;
    const auto open = line.find_first_of("\"<", hash + 8);
    if (open == std::string::npos) continue;
    if (line[open] == '<') {
      const std::string header = line.substr(open + 1, line.find('>', open) - open - 1);
      for (const auto& [prefix, library] : kLibraries)
        if (header.rfind(prefix, 0) == 0) {
          const auto row = libraries.find(folder);
          if (row == libraries.end() || !row->second.count(library))
            found.push_back(file + ": includes <" + library + ">");
          break;
        }
      continue;
    }
    const auto slash = line.find('/', open + 1);
    if (slash == std::string::npos) continue;
    const std::string included = line.substr(open + 1, slash - open - 1);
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

// The model's source is called "the lecture notes" everywhere (the README defines them); the
// project's older word for them told a reader nothing, and the pattern below keeps it out.
TEST(Docs, TheLectureNotesAreCalledByTheirName) {
  for (const char* file :
       {"README.md", "docs/model.md", "docs/stability.md", "docs/bad-input.md", "docs/lecture.md",
        "docs/shaders.md", "docs/accuracy.md", "docs/reliability.md", "docs/command-line.md",
        "docs/ci.md", "docs/scenes.md", "docs/testing.md", "docs/architecture.md",
        "docs/charts/charts.gp", "scripts/render-docs"}) {
    const std::string text = test::fileBytes(test::sourceDir() / file);
    ASSERT_FALSE(text.empty()) << file;
    std::smatch found;
    EXPECT_FALSE(std::regex_search(text, found, std::regex("[Tt]he s[e]ed\\b|s[e]ed's")))
        << file << " still says '" << found.str() << "'";
  }
  EXPECT_NE(test::fileBytes(test::sourceDir() / "README.md").find("**the lecture notes**"),
            std::string::npos);
}

// The README names the run set package by package, as scripts/setup installs it.
TEST(Docs, TheReadmesRunSetIsTheSetupScripts) {
  const std::string setup = test::fileBytes(test::sourceDir() / "scripts/setup");
  const std::size_t begin = setup.find("run_packages=(\n");
  ASSERT_NE(begin, std::string::npos);
  std::istringstream lines(setup.substr(begin, setup.find("\n)", begin) - begin));
  std::vector<std::string> installed;
  std::string line;
  std::getline(lines, line);  // run_packages=(
  while (std::getline(lines, line)) {
    std::istringstream words(line.substr(0, line.find('#')));
    for (std::string word; words >> word;) installed.push_back(word);
  }
  const std::string readme = test::fileBytes(test::sourceDir() / "README.md");
  const std::string opening = "The run set, all that `scripts/demo` installs, is ";
  const std::size_t at = readme.find(opening);
  ASSERT_NE(at, std::string::npos);
  const std::string listed =
      readme.substr(at + opening.size(), readme.find(';', at) - at - opening.size());
  std::vector<std::string> named;
  for (std::size_t tick = listed.find('`'); tick != std::string::npos;
       tick = listed.find('`', listed.find('`', tick + 1) + 1))
    named.push_back(listed.substr(tick + 1, listed.find('`', tick + 1) - tick - 1));
  EXPECT_EQ(named, installed);
}

TEST(Layers, TheCheckFindsAnIncludeAgainstTheTable) {
  // The reference renderer reaching up into GL would break the GL-free tier.
  const auto found = violations(
      "reference", "reference/x.cpp",
      "#include \"scene/scene.h\"\n  #include \"gl/gl.h\"\n#include <GLFW/glfw3.h>\n", kMayUse);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0], "reference/x.cpp: includes gl/");
  EXPECT_EQ(found[1], "reference/x.cpp: includes <GLFW>");
}

}  // namespace
}  // namespace illum
