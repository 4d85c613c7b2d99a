// SPDX-License-Identifier: MIT
#include "render_options.h"

#include "options.h"

#include "image/exr.h"

#include <algorithm>
#include <cmath>

namespace illum {
Status checkCiRenderOptions(RenderJob& job) {
  if (job.format == FrameFormat::Exr && !exrSupported())
    return badOption("--format",
                     "exr: this build has no OpenEXR (install libopenexr-dev and reconfigure)");
  if (job.format == FrameFormat::Exr && job.srgb)
    return badOption("--srgb", "EXR frames are linear floats; drop --srgb (or use --format png16)");
  if (job.maxError && job.models.size() != kAllShadingModels.size())
    return badOption("--max-error", "picks the program itself; drop --model");
  if (job.fps != 30 && !job.video)
    return badOption("--fps", "is the --video's frame rate; give --video FILE.mp4 too");
  if (job.seconds) {
    if (!job.video)
      return badOption("--seconds", "is the --video's length; give --video FILE.mp4 too");
    if (job.frames != 1)
      return badOption("--seconds", "sets the number of frames; give --frames or --seconds");
    job.frames = std::max(1, int(std::lround(*job.seconds * job.fps)));
    if (job.frames > kMaxFrames)
      return badOption("--seconds",
                       "at this --fps makes more than " + std::to_string(kMaxFrames) + " frames");
  }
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
                     "--update, --junit, --report, --ppd and the thresholds (--max, --mean, --p99, "
                     "--bad-share, --flip, --thresholds-only) need --check GOLDEN_DIR");
  if (job.check->thresholdsOnly &&
      describeThresholds(job.check->thresholds) == describeThresholds(CompareThresholds{}))
    return badOption("--thresholds-only", "needs at least one threshold (--max, --mean, ...)");
  if (job.format != FrameFormat::Png)
    return badOption("--check", "compares 8-bit PNG frames; drop --format png16 or exr");
  return success();
}

}  // namespace illum
