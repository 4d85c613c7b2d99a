// SPDX-License-Identifier: MIT
#include "render/golden_check.h"

#include "core/atomic_file.h"
#include "core/file_read.h"
#include "core/version.h"
#include "gl/gl.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace illum {
namespace {

namespace fs = std::filesystem;

}  // namespace

fs::path goldenName(const fs::path& sceneFolder, ShadingModel model, int frame, int frameCount) {
  if (frameCount > 1) return framePath(sceneFolder, model, frame).lexically_normal();
  return (sceneFolder / (std::string(nameOf(model)) + ".png")).lexically_normal();
}

GoldenChecker::GoldenChecker(const RenderJob& job, PhaseTimings& timings,
                             const std::function<void(const std::string&)>& log)
    : job_(job), timings_(timings), log_(log) {
  outcome_.suite = "illum render --check";
}

GoldenChecker GoldenChecker::open(const RenderJob& job, PhaseTimings& timings,
                                  const std::function<void(const std::string&)>& log, Run run) {
  GoldenChecker checker(job, timings, log);
  checker.run_ = std::move(run);
  auto manifest = readGoldenManifest(job.check->goldenDir);
  if (!manifest) {
    checker.manifestError_ = manifest.error();
  } else {
    checker.manifest_ = std::move(manifest.value());
  }
  checker.options_.thresholds = checker.thresholdsFor({});
  if (job.check->pixelsPerDegree) checker.options_.pixelsPerDegree = *job.check->pixelsPerDegree;
  const GoldenManifest* made = checker.manifest_ ? &*checker.manifest_ : nullptr;
  if (!made || job.check->update) return checker;
  const std::string where = (job.check->goldenDir / kGoldenManifestName).string();
  // A run set up otherwise than the goldens fails every frame; say why once.
  if (made->width > 0 && (made->width != job.width || made->height != job.height))
    checker.warn(where + ": the goldens are " + std::to_string(made->width) + "x" +
                 std::to_string(made->height) + ", this run renders " + std::to_string(job.width) +
                 "x" + std::to_string(job.height) + " (give --size " + std::to_string(made->width) +
                 "x" + std::to_string(made->height) + ")");
  if (made->srgb != job.srgb)
    checker.warn(where + ": the goldens are " + (made->srgb ? "sRGB" : "linear") +
                 ", this run writes " + (job.srgb ? "sRGB" : "linear") + " frames (" +
                 (made->srgb ? "add --srgb" : "drop --srgb") + ")");
  if (made->frames > 0 && made->frames != job.frames)
    checker.warn(where + ": the goldens are of " + std::to_string(made->frames) +
                 " frame(s) a program, this run renders " + std::to_string(job.frames) +
                 " (give --frames " + std::to_string(made->frames) + ")");
  for (const auto& [scene, thresholds] : made->scenes)
    if (std::find(checker.run_.allStems.begin(), checker.run_.allStems.end(), scene) ==
        checker.run_.allStems.end())
      checker.warn(
          where + ": scenes." + displayText(scene) +
          ": no scene of this run is named so; its thresholds apply to nothing (a scene's name "
          "is its file name without the extension)");
  return checker;
}

CompareThresholds GoldenChecker::thresholdsFor(const fs::path& sceneFolder) const {
  const GoldenCheck& check = *job_.check;
  if (check.thresholdsOnly || !manifest_ || check.update)
    return thresholdsInEffect(check.thresholds, check.thresholdsOnly);
  CompareThresholds thresholds = overlaid(defaultThresholds(), manifest_->thresholds);
  if (const auto scene = manifest_->scenes.find(sceneKey(sceneFolder));
      scene != manifest_->scenes.end())
    thresholds = overlaid(thresholds, scene->second);
  return overlaid(thresholds, check.thresholds);
}

std::string GoldenChecker::sceneKey(const fs::path& sceneFolder) const {
  if (!sceneFolder.empty()) return sceneFolder.string();
  return run_.allStems.size() == 1 ? run_.allStems.front() : std::string();
}

void GoldenChecker::warn(const std::string& text) {
  log_("warning: " + text);
  outcome_.warnings.push_back(text);
}

void GoldenChecker::noteRenderer() {
  renderer_ = gl::text(GL_RENDERER);
  glVersion_ = gl::text(GL_VERSION);
  outcome_.renderer = renderer_ + ", OpenGL " + glVersion_;
  const std::string& renderer = renderer_;
  const std::string& glVersion = glVersion_;
  if (job_.check->update || !manifest_ || manifest_->renderer.empty()) return;
  if (manifest_->renderer != renderer || manifest_->glVersion != glVersion)
    warn((job_.check->goldenDir / kGoldenManifestName).string() + ": the goldens were made with " +
         manifest_->renderer + ", OpenGL " + manifest_->glVersion + "; this run renders with " +
         renderer + ", OpenGL " + glVersion +
         ". Another renderer differs at silhouettes: see docs/ci.md, \"Goldens from another "
         "renderer\" for thresholds that hold");
}

std::string GoldenChecker::ownThresholds() const {
  std::string text;
  for (const std::string& scene : scenesWithOwnThresholds_)
    text += (text.empty() ? " (" : ", ") + scene +
            " by the manifest's: " + describeThresholds(thresholdsFor(scene));
  return text.empty() ? text : text + ")";
}

void GoldenChecker::findStaleGoldens() {
  if (!run_.perSceneFolders || !run_.wholeFolders || (job_.shard && job_.shard->index != 1)) return;
  std::error_code ec;
  for (fs::directory_iterator it(job_.check->goldenDir, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const bool folder = it->is_directory(ec);
    // A folder of no scene, or a PNG at the top, where goldens of a single scene go.
    if (folder ? std::find(run_.allStems.begin(), run_.allStems.end(), name) == run_.allStems.end()
               : it->path().extension() == ".png")
      outcome_.stale.push_back(folder ? name + "/" : name);
  }
  std::sort(outcome_.stale.begin(), outcome_.stale.end());
  for (const std::string& stale : outcome_.stale)
    warn((job_.check->goldenDir / stale).string() +
         (stale.back() == '/'
              ? ": no scene of this run is named " + stale.substr(0, stale.size() - 1) +
                    ": stale goldens (delete the folder, or render its scene again)"
              : ": a golden of a single scene among per-scene folders: stale"));
}

std::size_t GoldenChecker::failedFrames() const {
  return outcome_.count(isFailed);
}

void GoldenChecker::recordError(const std::string& name, const Error& error) {
  FrameComparison errored;
  errored.name = name;
  errored.error = displayText(error.line().substr(std::string("illum: error: ").size()));
  errored.errorIsRuntime = exitCodeFor(error.kind) == kExitCouldNotRun;
  errored.thresholds = options_.thresholds;
  // Not printed: the caller reports the error, once, on stderr.
  outcome_.frames.push_back(std::move(errored));
}

Status GoldenChecker::check(const RenderedFrame& frame, const fs::path& sceneFolder) {
  const std::string name = (sceneFolder / frame.path.filename()).lexically_normal().string();
  Status status = compareWithGolden(frame, sceneFolder, name);
  if (!status && !job_.check->update) {
    recordError(name, status.error());
    outcome_.frames.back().reference =
        job_.check->goldenDir / goldenName(sceneFolder, frame.model, frame.frame, job_.frames);
    outcome_.frames.back().test = frame.path;
  }
  return status;
}

Status GoldenChecker::compareWithGolden(const RenderedFrame& frame, const fs::path& sceneFolder,
                                        const std::string& name) {
  return timings_.time(Phase::Check, [&]() -> Status {
    const auto start = std::chrono::steady_clock::now();
    const fs::path golden =
        job_.check->goldenDir / goldenName(sceneFolder, frame.model, frame.frame, job_.frames);
    if (job_.check->update) {
      if (Status status = updateGolden(frame, golden); !status) return status;
      ++updated_;
      // In the JUnit file an updated golden is a passing test case.
      FrameComparison updated;
      updated.name = name;
      updated.reference = golden;
      updated.test = frame.path;
      updated.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      outcome_.frames.push_back(std::move(updated));
      return success();
    }
    std::error_code ec;
    if (!fs::exists(golden, ec)) {
      outcome_.missingGoldens.push_back(golden);
      return Error{ErrorKind::FileNotFound, golden.string(),
                   "no golden for " + frame.path.string() + " (--update-missing adds it)"};
    }
    // The size from the header first: a golden of another size is not decoded at all.
    const ImageSize size{frame.image.width, frame.image.height};
    auto goldenSize = readPngSize(golden);
    if (!goldenSize) return goldenSize.error();
    if (!(*goldenSize == size))
      return Error{
          ErrorKind::BadValue, golden.string(),
          "is " + goldenSize->text() + " but " + frame.path.string() + " is " + size.text()};
    auto reference = readPng(golden);
    if (!reference) return reference.error();
    const ImageComparison comparison =
        compareImages(*reference, frame.image, options_.pixelsPerDegree);
    FrameComparison result =
        judgedFrame(name, golden, frame.path, comparison.figures, thresholdsFor(sceneFolder));
    // Only a failing frame leaves diff images, beside it.
    if (!result.passed()) {
      if (Status status = writeDiffImages(frame.path.parent_path(), frame.path.filename().string(),
                                          comparison, {*reference, frame.image, "golden", "new"});
          !status)
        return status;
      result.diffImages = diffImagePaths(frame.path.parent_path(), frame.path.filename().string());
    }
    if (manifest_ && !job_.check->thresholdsOnly && manifest_->scenes.count(sceneKey(sceneFolder)))
      scenesWithOwnThresholds_.insert(sceneKey(sceneFolder));
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%s\n", frameSummary(result).c_str());
    std::fflush(stdout);
    outcome_.frames.push_back(std::move(result));
    return success();
  });
}

Status GoldenChecker::finish() {
  return timings_.time(Phase::Check, [&]() -> Status {
    if (job_.check->update) return finishUpdate();
    outcome_.folders = true;
    findStaleGoldens();
    {  // on every run: a passing run replaces an earlier failure's report
      const fs::path report = job_.check->report.value_or(job_.out / kCheckReportName);
      if (Status status = writeFileMakingFolder(report, compareReportJson(outcome_, options_));
          !status)
        return status;
      log_("wrote " + report.string());
    }
    if (job_.check->junit)
      if (Status status = writeFileMakingFolder(*job_.check->junit, compareReportJunit(outcome_));
          !status)
        return status;
    // A scene that failed to load is a test case of the reports, not a frame.
    log_(
        "checked " + std::to_string(outcome_.frames.size()) + " test case(s) against " +
        job_.check->goldenDir.string() + " with thresholds " +
        describeThresholds(options_.thresholds) + ownThresholds() + ": " + outcomeCounts(outcome_) +
        (outcome_.stale.empty()
             ? ""
             : ", " + std::to_string(outcome_.stale.size()) + " stale golden folder(s)") +
        (outcome_.passed()    ? " (all within the thresholds)"
         : failedFrames() > 0 ? "; diff images beside the failed frames, under " + job_.out.string()
                              : ""));
    return success();
  });
}

namespace {

// "max 12 levels over 340 pixels", or "size 64x48 -> 32x24": how a golden changed.
std::string howItChanged(const Image& before, const Image& after) {
  if (before.width != after.width || before.height != after.height)
    return "size " + std::to_string(before.width) + "x" + std::to_string(before.height) + " -> " +
           std::to_string(after.width) + "x" + std::to_string(after.height);
  int largest = 0;
  std::size_t pixels = 0;
  for (std::size_t i = 0; i + 3 < before.rgba.size(); i += 4) {
    int here = 0;
    for (std::size_t c = 0; c < 4; ++c)
      here = std::max(here, std::abs(int(before.rgba[i + c]) - int(after.rgba[i + c])));
    largest = std::max(largest, here);
    pixels += here > 0;
  }
  if (pixels == 0) return "the same pixels, another encoding";
  return "max " + std::to_string(largest) + " levels over " + std::to_string(pixels) + " pixels";
}

}  // namespace

Status GoldenChecker::updateGolden(const RenderedFrame& frame, const fs::path& golden) {
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(golden, ec));
  if (exists && job_.check->onlyMissing) {
    ++unchanged_;
    return success();
  }
  const std::vector<std::uint8_t> bytes = encodePng(frame.image, job_.srgb);
  if (exists) {
    const auto old = readRegularFile(golden, std::uintmax_t(1) << 31);
    if (old && old->size() == bytes.size() &&
        std::memcmp(old->data(), bytes.data(), bytes.size()) == 0) {
      ++unchanged_;
      return success();
    }
    auto before = readPng(golden);
    log_("changed " + golden.string() + ": " +
         (before ? howItChanged(*before, frame.image) : "it could not be read before"));
    ++changed_;
  } else {
    ++added_;
  }
  fs::create_directories(golden.parent_path(), ec);
  if (ec)
    return Error{ErrorKind::OutputFailed, golden.parent_path().string(),
                 "cannot create the golden folder (" + ec.message() + ")"};
  return writeFileAtomically(golden, bytes);
}

Status GoldenChecker::finishUpdate() {
  const fs::path manifestPath = job_.check->goldenDir / kGoldenManifestName;
  // A manifest that could not be read holds someone's thresholds: it is never replaced. An
  // update that stopped short leaves the manifest as it was, describing the goldens it made.
  const bool whole =
      !manifestError_ && (expectedFrames_ == 0 || updated_ == expectedFrames_) &&
      !(job_.check->onlyMissing && manifest_) &&
      outcome_.count([](const FrameComparison& frame) { return !frame.error.empty(); }) == 0;
  if (whole) {
    // What the goldens were made with; the per-scene thresholds someone wrote stay.
    GoldenManifest made;
    made.illumVersion = illumVersion();
    made.renderer = renderer_;
    made.glVersion = glVersion_;
    made.width = job_.width;
    made.height = job_.height;
    made.srgb = job_.srgb;
    made.frames = job_.frames;
    made.thresholds = job_.check->thresholds;  // those given to this --update, no others
    if (manifest_) made.scenes = manifest_->scenes;
    if (Status status = writeFileMakingFolder(manifestPath, goldenManifestJson(made)); !status)
      return status;
  }
  if (job_.check->report)
    if (Status status =
            writeFileMakingFolder(*job_.check->report, compareReportJson(outcome_, options_));
        !status)
      return status;
  if (job_.check->junit)
    if (Status status = writeFileMakingFolder(*job_.check->junit, compareReportJunit(outcome_));
        !status)
      return status;
  const std::string counts = std::to_string(added_) + " new, " + std::to_string(changed_) +
                             " changed, " + std::to_string(unchanged_) +
                             (job_.check->onlyMissing ? " kept" : " unchanged");
  if (whole)
    log_("updated " + std::to_string(updated_) + " golden(s) (" + counts + ") and " +
         kGoldenManifestName + " in " + job_.check->goldenDir.string());
  else
    log_("updated " + std::to_string(updated_) + " golden(s) (" + counts + ") in " +
         job_.check->goldenDir.string() + "; " + kGoldenManifestName + " left as it was (" +
         (manifestError_            ? std::string("it could not be read")
          : job_.check->onlyMissing ? std::string("--update-missing keeps it")
                                    : "the update stopped before every golden was written; the "
                                      "goldens are now of two runs until the same --update "
                                      "finishes") +
         ")");
  return success();
}

}  // namespace illum
