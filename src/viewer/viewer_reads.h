// SPDX-License-Identifier: MIT
//
// The viewer keeps the command line's promise: it never writes over a file it reads. Its read
// set is one OutputPlan, made before the window opens and grown as the viewer reads more (a
// folder given to `reload DIR`); every screenshot, recording and save is checked against it
// when it is asked for, and a script's named writes before the window opens.
#pragma once

#include "core/output_plan.h"
#include "viewer/actions.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace illum {

// The scene file and every buffer and image it names (resolved as the loader resolves them),
// the shader folder, every folder a script's `reload DIR` names, and (withCache) the
// --max-error cache.
OutputPlan viewerReads(const std::optional<std::filesystem::path>& scene,
                       const std::vector<std::filesystem::path>& sceneFiles,
                       const std::optional<std::filesystem::path>& shaderDir,
                       const std::vector<Action>& actions, bool withCache = true);

// The shader files the viewer would read from `folder`.
void readShaderFolder(OutputPlan& reads, const std::filesystem::path& folder);

// --screenshot and every file a script names for `screenshot`, `save` and `record`.
Status checkScriptedWrites(const OutputPlan& reads,
                           const std::optional<std::filesystem::path>& screenshot,
                           const std::vector<Action>& actions);

// Default names: `stem-N.extension` for the first N from `next` on that names no existing file
// (nor a link, even a broken one) and nothing the viewer reads, so that a second session never
// replaces the first one's captures. `next` moves past the name returned.
std::filesystem::path nextFreeName(const OutputPlan& reads, const std::string& stem,
                                   const std::string& extension, int& next);

}  // namespace illum
