// SPDX-License-Identifier: MIT
#include "viewer/viewer_reads.h"

#include "choice/model_choice.h"
#include "render/shader_library.h"
#include "scene/gltf_loader.h"

namespace illum {

namespace fs = std::filesystem;

void readShaderFolder(OutputPlan& reads, const fs::path& folder) {
  for (const ShaderFile& file : embeddedShaderFiles())
    reads.read(folder / file.name, "a shader of " + folder.string());
}

OutputPlan viewerReads(const std::optional<fs::path>& scene,
                       const std::vector<fs::path>& sceneFiles,
                       const std::optional<fs::path>& shaderDir, const std::vector<Action>& actions,
                       bool withCache) {
  OutputPlan reads;
  if (scene) {
    reads.read(*scene, "the scene");
    for (const fs::path& file : gltfExternalFiles(*scene))
      reads.read(file, "a file of the scene " + scene->string());
  }
  // What the loader actually opened, should it differ from what the pre-check named.
  for (const fs::path& file : sceneFiles) reads.read(file, "a file of the scene");
  if (shaderDir) readShaderFolder(reads, *shaderDir);
  for (const Action& action : actions)
    if (action.verb == Action::Verb::Reload && action.hasValue)
      readShaderFolder(reads, action.name);
  if (const auto cache = withCache ? choice::defaultCalibrationCache() : std::nullopt) {
    reads.read(*cache, "the --max-error cache");
    reads.read(cache->parent_path() / "cost-model.csv", "the --max-error cache");
  }
  return reads;
}

Status checkScriptedWrites(const OutputPlan& reads, const std::optional<fs::path>& screenshot,
                           const std::vector<Action>& actions) {
  if (screenshot)
    if (Status status = reads.checkWrite(*screenshot, "--screenshot"); !status) return status;
  for (const Action& action : actions) {
    const bool writes =
        action.hasValue &&
        (action.verb == Action::Verb::Screenshot || action.verb == Action::Verb::Save ||
         (action.verb == Action::Verb::Record && action.name != "stop"));
    if (!writes) continue;
    if (Status status = reads.checkWrite(action.name, "--actions"); !status)
      return Error{ErrorKind::BadOption, "--actions",
                   "action " + std::to_string(action.position) + " ('" + action.text +
                       "'): " + status.error().message};
  }
  return success();
}

fs::path nextFreeName(const OutputPlan& reads, const std::string& stem,
                      const std::string& extension, int& next) {
  for (;; ++next) {
    const fs::path name = stem + "-" + std::to_string(next) + extension;
    std::error_code ec;
    if (fs::exists(fs::symlink_status(name, ec)) || !reads.checkWrite(name, "")) continue;
    ++next;
    return name;
  }
}

}  // namespace illum
