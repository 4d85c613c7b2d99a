// SPDX-License-Identifier: MIT
#include "batch/render_batch.h"

#include "choice/model_choice.h"
#include "core/atomic_file.h"
#include "core/output_plan.h"
#include "render/golden_check.h"
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"

#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <set>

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

// Failures that are no scene's fault: they would hit every scene alike, so the batch stops.
bool stopsTheBatch(ErrorKind kind) {
  return kind == ErrorKind::ShaderCompile || kind == ErrorKind::NoBackend ||
         kind == ErrorKind::GlFailure || kind == ErrorKind::OutOfMemory ||
         kind == ErrorKind::Interrupted || kind == ErrorKind::BadOption;
}

// "<model>-<digits>" followed by one of the endings; the names a frame (and its diff images)
// or a golden of --frames N > 1 takes.
bool isFrameName(const std::string& name, std::initializer_list<std::string_view> endings) {
  for (ShadingModel model : kAllShadingModels) {
    const std::string prefix = std::string(nameOf(model)) + "-";
    if (name.rfind(prefix, 0) != 0) continue;
    std::size_t digits = prefix.size();
    while (digits < name.size() && std::isdigit(static_cast<unsigned char>(name[digits]))) ++digits;
    if (digits - prefix.size() < 4) continue;
    for (std::string_view ending : endings)
      if (name.compare(digits, std::string::npos, ending) == 0) return true;
  }
  return false;
}

bool isStillGoldenName(const std::string& name) {
  for (ShadingModel model : kAllShadingModels)
    if (name == goldenName("", model, 0, 1).string()) return true;
  return false;
}

// The names written under a folder of the batch: NAME at its top, or STEM/NAME with
// per-scene folders.
OutputPlan::NamePattern namesUnder(const BatchPlan& plan,
                                   std::function<bool(const std::string&, bool top)> isName) {
  std::set<std::string> stems;
  for (const BatchScene& scene : plan.scenes) stems.insert(scene.stem);
  return [stems = std::move(stems), perScene = plan.perSceneFolders,
          isName = std::move(isName)](const fs::path& relative) {
    std::vector<std::string> parts;
    for (const fs::path& part : relative) parts.push_back(part.string());
    if (parts.size() == 1 && isName(parts[0], true)) return true;
    return perScene && parts.size() == 2 && stems.count(parts[0]) > 0 && isName(parts[1], false);
  };
}

// PNG files in a folder and in its subfolders one level down (the layout of goldens).
std::vector<fs::path> pngsUnder(const fs::path& folder) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it.depth() >= 1) it.disable_recursion_pending();
    if (it->path().extension() == ".png" && it->is_regular_file(ec)) found.push_back(it->path());
  }
  return found;
}

Error refusal(const std::string& option, const std::string& message) {
  return Error{ErrorKind::BadOption, option, message};
}

// A folder the run writes into: absent, or a folder (a link to nothing or a file there is bad
// input, named now rather than when the first frame is due).
Status checkOutputFolder(const fs::path& folder, const std::string& option) {
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(folder, ec);
  if (!fs::exists(link)) {
    // The nearest part of the path that exists must be a folder, or none can be made below it.
    for (fs::path above = folder.parent_path(); !above.empty(); above = above.parent_path()) {
      if (!fs::exists(fs::symlink_status(above, ec))) continue;
      if (!fs::is_directory(above, ec))
        return refusal(option, "'" + folder.string() + "' cannot be made: '" + above.string() +
                                   "' is a file, not a folder");
      break;
    }
    return success();
  }
  const fs::file_status target = fs::status(folder, ec);
  if (!fs::exists(target))
    return refusal(option, "'" + folder.string() + "' is a symbolic link to nothing");
  if (!fs::is_directory(target))
    return refusal(option, "'" + folder.string() + "' is " +
                               (fs::is_regular_file(target) ? "a file" : "a special file") +
                               ", not a folder");
  return success();
}

// Per-scene folders that already exist must not lead out of the folder they belong to.
Status checkSceneFolders(const BatchPlan& batch, const fs::path& folder,
                         const std::string& option) {
  if (!batch.perSceneFolders) return success();
  for (const BatchScene& scene : batch.scenes) {
    std::error_code ec;
    const fs::path inner = folder / scene.stem;
    if (fs::exists(fs::symlink_status(inner, ec)) && !isSameOrInside(inner, folder))
      return refusal(option, "'" + inner.string() + "' is a symbolic link that leads out of '" +
                                 folder.string() + "'; illum writes only inside it");
  }
  return success();
}

}  // namespace

Expected<OutputPlan> planRenderOutputs(const RenderJob& job, const BatchPlan& batch) {
  OutputPlan plan;
  for (const BatchScene& scene : batch.scenes) {
    if (scene.path.empty()) continue;
    plan.read(scene.path, "the scene");
    for (const fs::path& file : gltfExternalFiles(scene.path))
      plan.read(file, "a file of the scene " + scene.path.string());
  }
  if (job.shaderDir)
    for (const ShaderFile& file : embeddedShaderFiles())
      plan.read(*job.shaderDir / file.name, "a shader of --shader-dir");
  if (job.check && job.check->junit) plan.write(*job.check->junit, "--junit");
  if (job.check && (!job.check->update || job.check->report))
    plan.write(job.check->report.value_or(job.out / kCheckReportName),
               job.check->report ? "--report" : "--check's report");
  if (job.video) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(*job.video, ec)) && !fs::is_regular_file(*job.video, ec))
      return refusal("--video", "'" + job.video->string() +
                                    "' is not a regular file; illum writes the MP4 as one");
    plan.write(*job.video, "--video");
  } else {
    if (Status status = checkOutputFolder(job.out, "--out"); !status) return status.error();
    if (Status status = checkSceneFolders(batch, job.out, "--out"); !status) return status.error();
    plan.writeInto(job.out, "--out", namesUnder(batch, [](const std::string& name, bool) {
                     return isFrameName(name, {".png", ".exr"}) ||
                            std::any_of(
                                std::begin(kDiffImageEndings), std::end(kDiffImageEndings),
                                [&](const char* ending) { return isFrameName(name, {ending}); });
                   }));
  }
  if (job.check) {
    const fs::path& goldens = job.check->goldenDir;
    if (!job.video && (isSameOrInside(job.out, goldens) || isSameOrInside(goldens, job.out)))
      return refusal("--out", "'" + job.out.string() + "' and the goldens folder '" +
                                  goldens.string() +
                                  "' (--check) overlap; frames and goldens must live apart");
    if (job.check->update) {
      if (Status status = checkOutputFolder(goldens, "--check"); !status) return status.error();
      if (Status status = checkSceneFolders(batch, goldens, "--check"); !status)
        return status.error();
      plan.writeInto(goldens, "--update", namesUnder(batch, [](const std::string& name, bool top) {
                       return isStillGoldenName(name) || isFrameName(name, {".png"}) ||
                              (top && name == kGoldenManifestName);
                     }));
    } else {
      for (const fs::path& golden : pngsUnder(goldens)) plan.read(golden, "a golden (--check)");
      plan.read(goldens / kGoldenManifestName, "the goldens' manifest (--check)");
    }
  }
  if (Status status = plan.check(); !status) return status.error();
  return plan;
}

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
    // "...gltf" has the stem "..": its frames would go to OUT/../ and its goldens above theirs.
    if (plan.perSceneFolders && (stem.empty() || stem == "." || stem == ".."))
      return Error{ErrorKind::BadValue, path.string(),
                   "its name gives no folder of its own inside " + job.out.string() +
                       " (the part before the extension is '" + stem + "'); rename it"};
    // Its folder would take the place of the report or of the goldens' manifest.
    if (plan.perSceneFolders && (stem == kCheckReportName || stem == kGoldenManifestName))
      return Error{ErrorKind::BadValue, path.string(),
                   "its frames would go to a folder named " + stem +
                       ", the name of illum's own file beside them; rename the scene"};
    if (const auto [it, added] = byStem.emplace(stem, path); !added)
      return Error{ErrorKind::BadValue, path.string(),
                   "has the same name as " + it->second.string() + ": both would write " +
                       (job.out / stem).string() + "/ (rename one)"};
    plan.scenes.push_back({path, stem});
  }
  plan.totalScenes = plan.scenes.size();
  for (const BatchScene& scene : plan.scenes) plan.allStems.push_back(scene.stem);
  if (job.shard) {
    std::vector<BatchScene> mine;
    for (std::size_t k : shardIndices(plan.scenes.size(), *job.shard))
      mine.push_back(plan.scenes[k]);
    plan.scenes = std::move(mine);
  }
  return plan;
}

namespace {

// A run that stops before it renders still gives the CI job its JUnit file (and the JSON
// report, when --report names it), with the error as its one test case: the report step finds
// a file that says why. Only where the output plan allows it (before the plan is made, a plan
// of the scenes named and the reports alone).
int reportBeforeRendering(const RenderJob& job, const BatchHooks& hooks, const Error& error,
                          const OutputPlan* outputs) {
  const int code = hooks.report(error);
  if (!job.check || (!job.check->junit && !job.check->report)) return code;
  OutputPlan scenesOnly;
  if (!outputs) {
    for (const fs::path& scene : job.scenes) scenesOnly.read(scene, "a scene");
    if (job.check->junit) scenesOnly.write(*job.check->junit, "--junit");
    if (job.check->report) scenesOnly.write(*job.check->report, "--report");
    if (!scenesOnly.check()) return code;
  }
  CompareOutcome outcome;
  outcome.suite = "illum render --check";
  FrameComparison errored;
  errored.name = error.subject.empty() ? std::string("illum render") : error.subject;
  errored.error = displayText(error.line().substr(std::string("illum: error: ").size()));
  errored.errorIsRuntime = exitCodeFor(error.kind) == kExitCouldNotRun;
  outcome.frames.push_back(std::move(errored));
  const std::pair<const std::optional<fs::path>*, std::string> reports[] = {
      {&job.check->junit, compareReportJunit(outcome)},
      {&job.check->report, compareReportJson(outcome, CompareOptions{})}};
  for (const auto& [path, text] : reports)
    if (*path)
      if (Status status = writeFileMakingFolder(**path, text); !status)
        return std::max(code, hooks.report(status.error()));
  return code;
}

// One run of a batch: its plan, the goldens' checker and the GL, and the worst exit code so far.
// The exit codes rise with what the run could not tell: a batch that could not write a scene
// (3) or read one (2) says so before it says a frame drifted (1), so the worst one wins.
class BatchRun {
 public:
  BatchRun(const RenderJob& job, const BatchHooks& hooks) : job_(job), hooks_(hooks) {
    timings_.add(Phase::Startup, hooks.startupSeconds);
  }
  int run();

 private:
  // Each returns the exit code when the run ends there, already finished.
  std::optional<int> prepare();
  std::optional<int> openChecker();
  std::optional<int> renderScene(std::size_t index);
  std::optional<int> makeContext(const std::string& sceneName);
  int finish(int code);
  // A failure that ends the whole batch still leaves reports that say so.
  int stop(const Error& error, const std::string& scene);
  std::string nameOfScene(std::size_t index) const;

  const RenderJob& job_;
  const BatchHooks& hooks_;
  PhaseTimings timings_;
  std::optional<BatchPlan> plan_;
  std::optional<OutputPlan> outputs_;
  std::vector<ShaderFile> shaders_ = embeddedShaderFiles();
  std::optional<GoldenChecker> checker_;
  std::unique_ptr<HeadlessContext> context_;
  std::optional<SceneRenderer> renderer_;
  std::size_t current_ = 0, failedScenes_ = 0;
  int code_ = 0;
};

int BatchRun::finish(int code) {
  if (job_.timings)
    for (const std::string& line : timings_.lines()) hooks_.log("time: " + line);
  return code;
}

std::string BatchRun::nameOfScene(std::size_t index) const {
  return plan_->scenes[index].path.empty() ? std::string("(the built-in scene)")
                                           : plan_->scenes[index].path.string();
}

int BatchRun::stop(const Error& error, const std::string& scene) {
  const int stopped = hooks_.report(error);
  if (checker_) {
    checker_->recordError(scene, error);
    // The scenes after it were meant to be checked too: each is an error of the reports.
    for (std::size_t later = current_ + 1; later < plan_->scenes.size(); ++later)
      checker_->recordError(nameOfScene(later), {error.kind, nameOfScene(later),
                                                 "not rendered: the run stopped at " + scene +
                                                     " (" + error.message + ")"});
    if (Status status = checker_->finish(); !status) hooks_.report(status.error());
  }
  return finish(stopped);
}

std::optional<int> BatchRun::prepare() {
  auto plan = planBatch(job_);
  if (!plan) return finish(reportBeforeRendering(job_, hooks_, plan.error(), nullptr));
  plan_.emplace(std::move(plan.value()));
  auto outputs = planRenderOutputs(job_, *plan_);
  // A plan that is refused writes nothing at all, not even the report.
  if (!outputs) return finish(hooks_.report(outputs.error()));
  outputs_.emplace(std::move(outputs.value()));
  std::error_code noFolder;
  if (job_.check && !job_.check->update && !fs::is_directory(job_.check->goldenDir, noFolder))
    return finish(reportBeforeRendering(job_, hooks_,
                                        {ErrorKind::FileNotFound, job_.check->goldenDir.string(),
                                         "no such folder of goldens (--update makes it)"},
                                        &*outputs_));
  // Read before the context, so a bad folder fails without a word from the driver.
  if (job_.shaderDir) {
    auto loaded = loadShaderFiles(*job_.shaderDir);
    if (!loaded) return finish(reportBeforeRendering(job_, hooks_, loaded.error(), &*outputs_));
    shaders_ = std::move(loaded.value());
  }
  if (job_.shard)
    hooks_.log("shard " + std::to_string(job_.shard->index) + "/" +
               std::to_string(job_.shard->count) + ": " + std::to_string(plan_->scenes.size()) +
               " of " + std::to_string(plan_->totalScenes) + " scene(s)");
  return job_.check ? openChecker() : std::nullopt;
}

std::optional<int> BatchRun::openChecker() {
  const bool wholeFolders =
      !job_.scenes.empty() &&
      std::all_of(job_.scenes.begin(), job_.scenes.end(), [](const fs::path& p) {
        std::error_code ec;
        return fs::is_directory(p, ec);
      });
  checker_.emplace(GoldenChecker::open(job_, timings_, hooks_.log,
                                       {plan_->allStems, plan_->perSceneFolders, wholeFolders}));
  checker_->expectFrames(plan_->scenes.size() * (job_.maxError ? 1 : job_.models.size()) *
                         std::size_t(job_.frames));
  if (const auto& bad = checker_->manifestError()) {
    const int code = hooks_.report(*bad);
    checker_->recordError(kGoldenManifestName, *bad);
    if (Status status = checker_->finish(); !status) hooks_.report(status.error());
    return finish(code);
  }
  return std::nullopt;
}

// The context waits for the first good scene, so a run whose scenes are all bad input fails
// without touching the GL.
std::optional<int> BatchRun::makeContext(const std::string& sceneName) {
  std::string notes;
  auto created =
      timings_.time(Phase::Context, [&] { return createHeadlessContext(job_.backend, &notes); });
  if (!notes.empty()) std::fputs(notes.c_str(), stderr);
  if (!created) return stop(created.error(), sceneName);
  context_ = std::move(created.value());
  hooks_.log(context_->description());
  if (checker_) checker_->noteRenderer();
  auto made = SceneRenderer::create(job_, timings_, shaders_);
  if (!made) return stop(made.error(), sceneName);
  renderer_.emplace(std::move(made.value()));
  return std::nullopt;
}

std::optional<int> BatchRun::renderScene(std::size_t index) {
  current_ = index;
  const BatchScene& entry = plan_->scenes[index];
  const bool builtIn = entry.path.empty();
  const std::string sceneName = nameOfScene(index);
  if (plan_->perSceneFolders)
    hooks_.log("[" + std::to_string(index + 1) + "/" + std::to_string(plan_->scenes.size()) + "] " +
               sceneName);
  auto scene = timings_.time(Phase::SceneLoad, [&]() -> Expected<Scene> {
    if (builtIn) return defaultScene();
    return loadGltfScene(entry.path);
  });
  if (!scene) {
    code_ = std::max(code_, hooks_.report(scene.error()));
    if (checker_) checker_->recordError(sceneName, scene.error());
    ++failedScenes_;
    return std::nullopt;
  }
  for (const std::string& warning : scene->warnings)
    hooks_.log("warning: " + entry.path.string() + ": " + warning);
  // What the scene read beside it, checked once more against every write. The plan knew them
  // from the pre-check; should the parser have read another, nothing more is written, reports
  // included.
  for (const fs::path& buffer : scene->externalFiles)
    if (Status safe = outputs_->checkRead(buffer, "a buffer of " + sceneName); !safe)
      return finish(hooks_.report(safe.error()));
  if (!context_)
    if (const auto stopped = makeContext(sceneName)) return stopped;
  std::vector<ShadingModel> models = job_.models;
  if (job_.maxError) {
    auto picked = timings_.time(Phase::Pick, [&] {
      return choice::pickForScene(*scene, builtIn, *job_.maxError, job_.width, job_.height,
                                  job_.srgb, choice::usableCalibrationCache(*outputs_, hooks_.log),
                                  hooks_.log, shaders_);
    });
    if (!picked) return stop(picked.error(), sceneName);
    models = {picked->model};
    if (builtIn) scene->meshes = defaultScene(picked->tessellation).meshes;
  }
  const fs::path sceneFolder = plan_->perSceneFolders ? fs::path(entry.stem) : fs::path();
  const auto checkFrame = [&](const RenderedFrame& frame) -> Status {
    if (!checker_) return success();
    if (Status status = checker_->check(frame, sceneFolder); !status) {
      // A missing or mismatched golden fails that frame alone.
      if (stopsTheBatch(status.error().kind)) return status;
      code_ = std::max(code_, hooks_.report(status.error()));
    }
    return success();
  };
  if (Status status =
          renderer_->render(*scene, models, sceneFolder.empty() ? job_.out : job_.out / sceneFolder,
                            hooks_.log, hooks_.stopRequested, checkFrame);
      !status) {
    if (stopsTheBatch(status.error().kind)) return stop(status.error(), sceneName);
    code_ = std::max(code_, hooks_.report(status.error()));
    if (checker_) checker_->recordError(sceneName, status.error());
    ++failedScenes_;
  }
  return std::nullopt;
}

int BatchRun::run() {
  if (const auto ended = prepare()) return *ended;
  const std::size_t count = plan_->scenes.size();
  for (std::size_t i = 0; i < count; ++i)
    if (const auto stopped = renderScene(i)) return *stopped;
  if (checker_) {
    if (Status status = checker_->finish(); !status)
      code_ = std::max(code_, hooks_.report(status.error()));
    if (checker_->failedFrames() > 0) code_ = std::max(code_, int(kExitCheckFailed));
  }
  if (plan_->perSceneFolders)
    hooks_.log("rendered " + std::to_string(count - failedScenes_) + " of " +
               std::to_string(count) + " scene(s)" +
               (failedScenes_ ? "; " + std::to_string(failedScenes_) + " failed (above)" : ""));
  finish(code_);
  // A video writer's child is waited for and its file linked when it finishes; ending the
  // process before its destructor would orphan a failed one, so videos take the long way.
  if (hooks_.finishedEverything && !job_.video) hooks_.finishedEverything(code_);
  return code_;
}

}  // namespace

int runRenderBatch(const RenderJob& job, const BatchHooks& hooks) {
  return BatchRun(job, hooks).run();
}

}  // namespace illum
