// SPDX-License-Identifier: MIT
#include "options.h"

#include "batch/render_batch.h"
#include "choice/model_choice.h"
#include "core/atomic_file.h"
#include "core/output_plan.h"
#include "core/version.h"
#include "render/phase_timings.h"
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"
#include "scene/gltf_writer.h"
#include "scene/lecture_assets.h"
#include "viewer/viewer.h"
#include "viewer/viewer_reads.h"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>

#if defined(ILLUM_SANITIZED)
// OSMesa keeps a few bytes per context it never frees; LeakSanitizer attributes them to the
// library (clang's runtime reports them, gcc's does not), so they are passed over by name.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
#endif

namespace illum {
namespace {

// Names the generator without its version, so regenerated assets stay byte-identical.
constexpr const char* kGenerator = "illum make-assets";

void say(const std::string& line) {
  std::fprintf(stderr, "illum: %s\n", displayText(line).c_str());
}

volatile std::sig_atomic_t gStopSignal = 0;

// Messages quote untrusted text (a URI from a file, a driver's log, a file name that is not
// UTF-8): the user sees one line, cut at a length a terminal can show, with control characters
// and bytes that are not UTF-8 as \xHH.
constexpr std::size_t kMaxErrorLine = 1000;

int fail(const Error& error) {
  std::string line = error.line();
  line.resize(std::min(line.find('\n'), line.size()));
  line = displayText(line);
  if (line.size() > kMaxErrorLine) {
    std::size_t cut = kMaxErrorLine;
    while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xc0) == 0x80) --cut;  // UTF-8
    line = line.substr(0, cut) + "...";
  }
  std::fprintf(stderr, "%s\n", line.c_str());
  if (error.kind == ErrorKind::Interrupted && gStopSignal != 0)
    return kExitSignalBase + gStopSignal;
  return exitCodeFor(error.kind);
}

Expected<Scene> sceneFor(const std::optional<std::filesystem::path>& path) {
  if (!path) return defaultScene();
  auto scene = loadGltfScene(*path);
  if (scene)
    for (const std::string& warning : scene->warnings)
      say("warning: " + path->string() + ": " + warning);
  return scene;
}

int render(const RenderJob& job, double startupSeconds) {
  // A long --frames run stops at the next frame boundary on Ctrl+C or a kill, leaving only
  // whole frames behind.
  struct sigaction stop {};
  stop.sa_handler = [](int signal) { gStopSignal = signal; };
  sigemptyset(&stop.sa_mask);
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaction(signal, &stop, nullptr);
  BatchHooks hooks;
  hooks.log = say;
  hooks.report = fail;
  hooks.stopRequested = [] { return gStopSignal != 0; };
  hooks.startupSeconds = startupSeconds;
  // Tearing down the context, its driver threads and the scene costs a process that renders
  // one scene several milliseconds (tens on a loaded machine) and writes nothing. The sanitizer
  // build keeps it, so LeakSanitizer still sees every allocation; ILLUM_FULL_TEARDOWN=1 keeps it
  // too, for scripts/bench-process and for valgrind.
#if !defined(ILLUM_SANITIZED)
  if (std::getenv("ILLUM_FULL_TEARDOWN") == nullptr)
    hooks.finishedEverything = [](int code) {
      std::fflush(stdout);
      std::fflush(stderr);
      std::_Exit(code);
    };
#endif
  return runRenderBatch(job, hooks);
}

int makeAssets(const std::filesystem::path& folder) {
  std::vector<NamedFile> files;
  for (const LectureAsset& asset : lectureAssets())
    files.push_back({asset.fileName, gltfText(asset.scene, kGenerator)});
  files.push_back({"README.md", lectureAssetsReadme()});
  if (Status status = writeFileSet(folder, files, "--out"); !status) return fail(status.error());
  say("wrote " + std::to_string(lectureAssets().size()) + " lecture scenes and README.md to " +
      folder.string());
  return 0;
}

// Both sides' frames are read; the reports and the diff images are written.
Status checkCompareOutputs(const CompareJob& job) {
  namespace fs = std::filesystem;
  OutputPlan plan;
  std::set<std::string> stems;  // the diff images are <stem> + kDiffImageEndings
  std::error_code ec;
  if (fs::is_directory(job.reference, ec) && fs::is_directory(job.test, ec)) {
    for (const auto& [folder, role] :
         {std::pair{job.reference, "a reference frame"}, std::pair{job.test, "a test frame"}}) {
      auto names = pngFileNames(folder);
      if (!names) return names.error();
      for (const std::string& name : *names) {
        plan.read(folder / name, role);
        stems.insert(fs::path(name).stem().string());
      }
      if (job.options.diffDir && fs::exists(*job.options.diffDir, ec) &&
          fs::equivalent(*job.options.diffDir, folder, ec))
        return Error{ErrorKind::BadOption, "--diff",
                     "'" + job.options.diffDir->string() + "' is the folder " + folder.string() +
                         " being compared; its diff images would become frames of the next "
                         "comparison (give another folder)"};
    }
  } else {
    plan.read(job.reference, "the reference");
    plan.read(job.test, "the test frame");
    stems.insert(job.test.stem().string());
  }
  if (job.report) plan.write(*job.report, "--report");
  if (job.junit) plan.write(*job.junit, "--junit");
  if (job.options.diffDir) {
    // Every diff image's name is free or a file before the first is written.
    const fs::path& diffs = *job.options.diffDir;
    if (fs::exists(fs::symlink_status(diffs, ec)) && !fs::is_directory(diffs, ec))
      return Error{ErrorKind::BadOption, "--diff", "'" + diffs.string() + "' is not a folder"};
    for (const std::string& stem : stems)
      for (const char* ending : kDiffImageEndings)
        if (const fs::path image = diffs / (stem + ending);
            fs::exists(fs::symlink_status(image, ec)) && !fs::is_regular_file(image, ec))
          return Error{ErrorKind::BadOption, "--diff",
                       "'" + image.string() + "' is not a regular file, where a diff image goes"};
  }
  if (job.options.diffDir)
    plan.writeInto(*job.options.diffDir, "--diff", [&stems](const fs::path& relative) {
      const std::string name = relative.string();
      for (const char* ending : kDiffImageEndings)
        if (name.size() > std::strlen(ending) &&
            name.compare(name.size() - std::strlen(ending), std::string::npos, ending) == 0 &&
            stems.count(name.substr(0, name.size() - std::strlen(ending))) > 0)
          return true;
      return false;
    });
  return plan.check();
}

int compare(const CompareJob& job) {
  if (Status safe = checkCompareOutputs(job); !safe) return fail(safe.error());
  auto outcome =
      comparePaths(job.reference, job.test, job.options, [](const FrameComparison& frame) {
        std::printf("%s\n", frameSummary(frame).c_str());
        std::fflush(stdout);
      });
  if (!outcome) {
    // The reports asked for still say why the comparison did not happen.
    CompareOutcome failed;
    FrameComparison errored;
    errored.name = outcome.error().subject;
    errored.error = displayText(outcome.error().line().substr(std::strlen("illum: error: ")));
    failed.frames.push_back(std::move(errored));
    if (job.report)
      (void)writeFileMakingFolder(*job.report, compareReportJson(failed, job.options));
    if (job.junit) (void)writeFileMakingFolder(*job.junit, compareReportJunit(failed));
    return fail(outcome.error());
  }
  for (const MissingFrame& missing : outcome->missing)
    say("warning: " + missing.name + ": only in the " +
        (missing.inReference ? "reference" : "test") + " folder, skipped");
  if (job.report)
    if (Status status =
            writeFileMakingFolder(*job.report, compareReportJson(*outcome, job.options));
        !status)
      return fail(status.error());
  if (job.junit)
    if (Status status = writeFileMakingFolder(*job.junit, compareReportJunit(*outcome)); !status)
      return fail(status.error());
  std::size_t failed = 0;
  for (const FrameComparison& frame : outcome->frames) failed += frame.passed() ? 0 : 1;
  say("compared " + std::to_string(outcome->frames.size()) + " frame(s) with thresholds " +
      describeThresholds(job.options.thresholds) + ": " +
      (failed ? std::to_string(failed) + " outside the thresholds" : "all within the thresholds"));
  return failed ? kExitCheckFailed : kExitSuccess;
}

int run(const std::vector<std::string>& arguments, double startupSeconds) {
  auto commandLine = parseCommandLine(arguments);
  if (!commandLine) return fail(commandLine.error());
  switch (commandLine->command) {
    case CommandLine::Command::Help:
      std::fputs(usageFor(commandLine->helpTopic).c_str(), stdout);
      return 0;
    case CommandLine::Command::Version:
      std::printf("illum %s\n", illumVersion());
      return 0;
    case CommandLine::Command::Render:
      return render(commandLine->render, startupSeconds);
    case CommandLine::Command::ExportShaders:
      if (Status status = exportShaders(commandLine->exportShaders, embeddedShaderFiles()); !status)
        return fail(status.error());
      if (commandLine->exportShaders.npmPackage)
        say("wrote the npm package illum-shaders (every program, every target) to " +
            commandLine->exportShaders.out.string());
      else if (commandLine->exportShaders.part == ExportPart::Library)
        say("wrote the lighting library to " +
            (commandLine->exportShaders.out / kExportedLibraryFile).string());
      else
        say(std::string("wrote the vertex and fragment shaders") +
            (commandLine->exportShaders.target == GlslTarget::Vulkan ? " (GLSL and SPIR-V)" : "") +
            " of each program to " + commandLine->exportShaders.out.string());
      return 0;
    case CommandLine::Command::Compare:
      return compare(commandLine->compare);
    case CommandLine::Command::MakeAssets:
      return makeAssets(commandLine->assetsOut);
    case CommandLine::Command::Bench: {
      BenchJob job = commandLine->bench;
      const bool oneScene = job.scene || job.builtInScene;
      // The matrix asks for a compatibility profile, so the fixed-function peer can run beside
      // the programs; a scene's bench, the context --max-error picks in.
      auto context = oneScene
                         ? createHeadlessContext(Backend::Auto)
                         : createHeadlessContext(Backend::Auto, nullptr, GlProfile::Compatibility);
      if (!context && !oneScene) context = createHeadlessContext(Backend::Auto);
      if (!context) return fail(context.error());
      job.context = context->get();
      job.executable = std::filesystem::read_symlink("/proc/self/exe");
      if (Status status = oneScene ? runSceneBench(job, say) : runBench(job, say); !status)
        return fail(status.error());
      return 0;
    }
    case CommandLine::Command::View: {
      auto scene = sceneFor(commandLine->view.scene);
      if (!scene) return fail(scene.error());
      ViewerOptions viewer = commandLine->view.viewer;
      viewer.builtInScene = !commandLine->view.scene;
      // Lecturers edit the repository's shaders live; an installed binary has none to watch.
      if (!viewer.shaderDir && std::filesystem::is_directory(ILLUM_SHADER_SOURCE_DIR))
        viewer.shaderDir = ILLUM_SHADER_SOURCE_DIR;
      viewer.calibrationCache =
          choice::usableCalibrationCache(viewerReads(commandLine->view.scene, scene->externalFiles,
                                                     viewer.shaderDir, viewer.actions, false),
                                         say);
      viewer.inputs = viewerReads(commandLine->view.scene, scene->externalFiles, viewer.shaderDir,
                                  viewer.actions);
      if (Status status = checkScriptedWrites(viewer.inputs, viewer.screenshot, viewer.actions);
          !status)
        return fail(status.error());
      if (Status status = runViewer(std::move(scene.value()), viewer); !status)
        return fail(status.error());
      return 0;
    }
  }
  return kExitCouldNotRun;
}

}  // namespace
}  // namespace illum

int main(int argc, char** argv) {
  const double startupSeconds = illum::secondsSinceExec();  // first, for --timings
  try {
    return illum::run(std::vector<std::string>(argv + 1, argv + argc), startupSeconds);
  } catch (const std::bad_alloc&) {
    // Sizes from files and options are checked before allocating; this is what is left: the
    // machine itself running short.
    return illum::fail({illum::ErrorKind::OutOfMemory, "memory",
                        "ran out of memory (the machine, or a limit such as ulimit -v, leaves too "
                        "little for this scene or frame)"});
  }
}
