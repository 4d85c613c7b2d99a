// SPDX-License-Identifier: MIT
#include "render_options.h"

#include "image/exr.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace illum {
namespace {

constexpr int kMaxShards = 100000;

Error badOption(const std::string& option, const std::string& message) {
  return Error{ErrorKind::BadOption, option, message};
}

std::optional<int> parseWhole(const std::string& text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || at != end) return std::nullopt;
  return value;
}

// A finite number in [min, max], as `illum compare` takes its thresholds.
Expected<double> parseNumber(const std::string& option, const std::string& text, double min,
                             double max, const std::string& expected) {
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(number) || number < min || number > max)
    return badOption(option, "expected " + expected + ", got '" + text + "'");
  return number;
}

GoldenCheck& checkOf(RenderJob& job) {
  if (!job.check) job.check.emplace();
  return *job.check;
}

}  // namespace

Expected<Shard> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash != std::string::npos) {
    const auto index = parseWhole(text.substr(0, slash));
    const auto count = parseWhole(text.substr(slash + 1));
    if (index && count && *count >= 1 && *count <= kMaxShards && *index >= 1 && *index <= *count)
      return Shard{*index, *count};
  }
  return badOption("--shard", "expected I/N with 1 <= I <= N <= " + std::to_string(kMaxShards) +
                                  " (I counts from 1, as a CI matrix lists it), got '" + text +
                                  "'");
}

Expected<bool> parseCiRenderOption(const std::string& option,
                                   const std::function<Expected<std::string>()>& value,
                                   bool hasInlineValue, RenderJob& job) {
  if (option == "--timings" || option == "--update" || option == "--thresholds-only") {
    if (hasInlineValue) return badOption(option, "takes no value");
    if (option == "--timings")
      job.timings = true;
    else if (option == "--update")
      checkOf(job).update = true;
    else
      checkOf(job).thresholdsOnly = true;
    return true;
  }
  if (option != "--format" && option != "--shard" && option != "--check" && option != "--junit" &&
      option != "--report" && option != "--max" && option != "--mean" && option != "--p99" &&
      option != "--bad-share" && option != "--flip")
    return false;
  auto text = value();
  if (!text) return text.error();
  if (option == "--format") {
    if (*text == "png")
      job.format = FrameFormat::Png;
    else if (*text == "png16")
      job.format = FrameFormat::Png16;
    else if (*text == "exr")
      job.format = FrameFormat::Exr;
    else
      return badOption(option, "unknown format '" + *text + "' (expected png, png16 or exr)");
    return true;
  }
  if (option == "--shard") {
    auto shard = parseShard(*text);
    if (!shard) return shard.error();
    job.shard = *shard;
    return true;
  }
  if (option == "--check" || option == "--junit" || option == "--report") {
    if (text->empty())
      return badOption(option, option == "--check" ? "expected a folder, got ''"
                                                   : "expected a file name, got ''");
    if (option == "--check")
      checkOf(job).goldenDir = *text;
    else if (option == "--junit")
      checkOf(job).junit = std::filesystem::path(*text);
    else
      checkOf(job).report = std::filesystem::path(*text);
    return true;
  }
  const bool levels = option == "--max" || option == "--mean" || option == "--p99";
  auto number = levels ? parseNumber(option, *text, 0.0, 255.0, "levels from 0 to 255")
                       : parseNumber(option, *text, 0.0, 1.0, "a fraction from 0 to 1");
  if (!number) return number.error();
  CompareThresholds& thresholds = checkOf(job).thresholds;
  (option == "--max"         ? thresholds.max
   : option == "--mean"      ? thresholds.mean
   : option == "--p99"       ? thresholds.p99
   : option == "--bad-share" ? thresholds.badShare
                             : thresholds.flipMean) = *number;
  return true;
}

Status checkCiRenderOptions(RenderJob& job) {
  if (job.format == FrameFormat::Exr && !exrSupported())
    return badOption("--format",
                     "exr: this build has no OpenEXR (install libopenexr-dev and reconfigure)");
  if (job.format == FrameFormat::Exr && job.srgb)
    return badOption("--srgb", "EXR frames are linear floats; drop --srgb (or use --format png16)");
  if (job.video) {
    // One MP4 holds one scene's frames; a batch would write each scene over the last.
    std::error_code ec;
    if (job.scenes.size() > 1 ||
        (job.scenes.size() == 1 && std::filesystem::is_directory(job.scenes[0], ec)))
      return badOption(
          "--video",
          "writes one scene's frames; give one scene file (or none for the built-in scene)");
    if (job.check) return badOption("--video", "cannot be checked against goldens; drop --check");
    if (job.format != FrameFormat::Png)
      return badOption("--video", "encodes 8-bit frames; drop --format png16 or exr");
  }
  if (!job.check) return success();
  if (job.check->goldenDir.empty())
    return badOption("--check",
                     "--update, --junit, --report and the thresholds (--max, --mean, --p99, "
                     "--bad-share, --flip, --thresholds-only) need --check GOLDEN_DIR");
  if (job.check->thresholdsOnly &&
      describeThresholds(job.check->thresholds) == describeThresholds(CompareThresholds{}))
    return badOption("--thresholds-only", "needs at least one threshold (--max, --mean, ...)");
  if (job.format != FrameFormat::Png)
    return badOption("--check", "compares 8-bit PNG frames; drop --format png16 or exr");
  std::error_code ec;
  if (!job.check->update && !std::filesystem::is_directory(job.check->goldenDir, ec))
    return Error{ErrorKind::FileNotFound, job.check->goldenDir.string(),
                 "no such folder of goldens (--update makes it)"};
  return success();
}

}  // namespace illum
