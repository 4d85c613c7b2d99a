// SPDX-License-Identifier: MIT
#include "batch/render_batch.h"

#include "choice/model_choice.h"
#include "render/golden_check.h"
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"

#include <algorithm>
#include <map>
#include <memory>
#include <optional>

namespace illum {
namespace {

namespace fs = std::filesystem;

bool isSceneFile(const fs::directory_entry& entry) {
  std::string extension = entry.path().extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  std::error_code ec;
  return (extension == ".gltf" || extension == ".glb") && entry.is_regular_file(ec);
}

// Bad input outweighs a runtime failure or a failed check: a CI job whose scenes or goldens
// are broken should say so before it says a frame drifted.
int worse(int a, int b) {
  if (a == 2 || b == 2) return 2;
  return std::max(a, b);
}

// Failures that are no scene's fault: they would hit every scene alike, so the batch stops.
bool stopsTheBatch(ErrorKind kind) {
  return kind == ErrorKind::ShaderCompile || kind == ErrorKind::NoBackend ||
         kind == ErrorKind::GlFailure || kind == ErrorKind::OutOfMemory ||
         kind == ErrorKind::Interrupted || kind == ErrorKind::BadOption;
}

}  // namespace

std::vector<std::size_t> shardIndices(std::size_t count, const Shard& shard) {
  std::vector<std::size_t> indices;
  for (std::size_t k = std::size_t(shard.index - 1); k < count; k += std::size_t(shard.count))
    indices.push_back(k);
  return indices;
}

Expected<BatchPlan> planBatch(const RenderJob& job) {
  BatchPlan plan;
  std::vector<fs::path> paths;
  for (const fs::path& argument : job.scenes) {
    std::error_code ec;
    if (!fs::is_directory(argument, ec)) {
      paths.push_back(argument);  // a missing file fails alone, when its turn comes
      continue;
    }
    plan.perSceneFolders = true;
    const std::size_t before = paths.size();
    for (fs::directory_iterator it(argument, ec), end; !ec && it != end; it.increment(ec))
      if (isSceneFile(*it)) paths.push_back(it->path());
    if (ec) return Error{ErrorKind::FileUnreadable, argument.string(), ec.message()};
    if (paths.size() == before)
      return Error{ErrorKind::BadValue, argument.string(), "holds no .gltf or .glb file"};
  }
  if (paths.size() > 1) plan.perSceneFolders = true;
  std::sort(paths.begin(), paths.end());
  if (paths.empty()) plan.scenes.push_back({{}, "default"});
  std::map<std::string, fs::path> byStem;
  for (const fs::path& path : paths) {
    const std::string stem = path.stem().string();
    if (const auto [it, added] = byStem.emplace(stem, path); !added)
      return Error{ErrorKind::BadValue, path.string(),
                   "has the same name as " + it->second.string() + ": both would write " +
                       (job.out / stem).string() + "/ (rename one)"};
    plan.scenes.push_back({path, stem});
  }
  plan.totalScenes = plan.scenes.size();
  if (job.shard) {
    std::vector<BatchScene> mine;
    for (std::size_t k : shardIndices(plan.scenes.size(), *job.shard))
      mine.push_back(plan.scenes[k]);
    plan.scenes = std::move(mine);
  }
  return plan;
}

int runRenderBatch(const RenderJob& job, const BatchHooks& hooks) {
  PhaseTimings timings;
  timings.add(Phase::Startup, hooks.startupSeconds);
  const auto finish = [&](int code) {
    if (job.timings)
      for (const std::string& line : timings.lines()) hooks.log("time: " + line);
    return code;
  };
  auto plan = planBatch(job);
  if (!plan) return finish(hooks.report(plan.error()));
  const std::size_t count = plan->scenes.size();
  if (job.shard)
    hooks.log("shard " + std::to_string(job.shard->index) + "/" + std::to_string(job.shard->count) +
              ": " + std::to_string(count) + " of " + std::to_string(plan->totalScenes) +
              " scene(s)");

  std::optional<GoldenChecker> checker;
  if (job.check) checker.emplace(job, timings, hooks.log);
  std::unique_ptr<HeadlessContext> context;
  std::optional<SceneRenderer> renderer;
  int code = 0;
  std::size_t failedScenes = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const BatchScene& entry = plan->scenes[i];
    const bool builtIn = entry.path.empty();
    if (plan->perSceneFolders)
      hooks.log("[" + std::to_string(i + 1) + "/" + std::to_string(count) + "] " +
                entry.path.string());
    auto scene = timings.time(Phase::SceneLoad, [&]() -> Expected<Scene> {
      if (builtIn) return defaultScene();
      return loadGltfScene(entry.path);
    });
    if (!scene) {
      code = worse(code, hooks.report(scene.error()));
      ++failedScenes;
      continue;
    }
    for (const std::string& warning : scene->warnings)
      hooks.log("warning: " + entry.path.string() + ": " + warning);
    // The context waits for the first good scene, so a run whose scenes are all bad input
    // fails without touching the GL.
    if (!context) {
      std::string notes;
      auto created =
          timings.time(Phase::Context, [&] { return createHeadlessContext(job.backend, &notes); });
      if (!notes.empty()) std::fputs(notes.c_str(), stderr);
      if (!created) return finish(hooks.report(created.error()));
      context = std::move(created.value());
      hooks.log(context->description());
      auto made = SceneRenderer::create(job, timings);
      if (!made) return finish(hooks.report(made.error()));
      renderer.emplace(std::move(made.value()));
    }
    std::vector<ShadingModel> models = job.models;
    if (job.maxError) {
      auto picked = choice::pickForScene(*scene, builtIn, *job.maxError, job.width, job.height,
                                         choice::defaultCalibrationCache(), hooks.log);
      if (!picked) return finish(hooks.report(picked.error()));
      models = {picked->model};
      if (builtIn) *scene = defaultScene(picked->segments / 10.0);  // its coarsest sphere has 10
    }
    const fs::path sceneFolder = plan->perSceneFolders ? fs::path(entry.stem) : fs::path();
    const auto checkFrame = [&](const RenderedFrame& frame) -> Status {
      if (!checker) return success();
      if (Status status = checker->check(frame, sceneFolder); !status) {
        // A missing or mismatched golden fails that frame alone.
        if (stopsTheBatch(status.error().kind)) return status;
        code = worse(code, hooks.report(status.error()));
      }
      return success();
    };
    if (Status status =
            renderer->render(*scene, models, sceneFolder.empty() ? job.out : job.out / sceneFolder,
                             hooks.log, hooks.stopRequested, checkFrame);
        !status) {
      if (stopsTheBatch(status.error().kind)) return finish(hooks.report(status.error()));
      code = worse(code, hooks.report(status.error()));
      ++failedScenes;
    }
  }
  if (checker) {
    if (Status status = checker->finish(); !status)
      code = worse(code, hooks.report(status.error()));
    if (checker->failedFrames() > 0) code = worse(code, 1);
  }
  if (plan->perSceneFolders)
    hooks.log("rendered " + std::to_string(count - failedScenes) + " of " + std::to_string(count) +
              " scene(s)" +
              (failedScenes ? "; " + std::to_string(failedScenes) + " failed (above)" : ""));
  return finish(code);
}

}  // namespace illum
