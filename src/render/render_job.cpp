// SPDX-License-Identifier: MIT
#include "render/render_job.h"

#include "scene/scene.h"

#include "render/video_writer.h"

#include "core/atomic_file.h"
#include "core/process_stats.h"
#include "image/exr.h"
#include "image/label.h"
#include "image/png.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace illum {
namespace {

// --format png16: clamped once and rounded to 16 bits, never through 8.
Image16 toImage16(const std::vector<float>& rgba, int width, int height, bool srgb) {
  Image16 image{width, height, std::vector<std::uint16_t>(rgba.size())};
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    // A NaN (which std::clamp would pass through) is stored as 0.
    double value = std::isnan(rgba[i]) ? 0.0 : std::clamp(double(rgba[i]), 0.0, 1.0);
    if (srgb && i % 4 != 3) value = srgbEncoded(value);
    image.rgba[i] = std::uint16_t(std::lround(65535.0 * value));
  }
  return image;
}

// A video of several programs says which one each segment shows: the program's name on a
// dark band at the top left, a twentieth of the frame tall or more.
void captionFrame(Image& frame, std::string_view name) {
  const int scale = std::max(1, frame.height / 160), pad = 2 * scale;
  const int right = std::min(frame.width, labelWidth(name, scale) + 3 * pad);
  const int bottom = std::min(frame.height, kLabelHeight * scale + 2 * pad);
  for (int y = 0; y < bottom; ++y)
    for (int x = 0; x < right; ++x)
      for (int c = 0; c < 3; ++c) frame.rgba[4 * (std::size_t(y) * frame.width + x) + c] /= 4;
  drawLabel(frame, 2 * pad, pad, name, {255, 255, 255}, scale);
}

}  // namespace

std::filesystem::path framePath(const std::filesystem::path& folder, ShadingModel model, int frame,
                                FrameFormat format) {
  char number[16];
  std::snprintf(number, sizeof number, "%04d", frame);
  return folder / (std::string(nameOf(model)) + "-" + number +
                   (format == FrameFormat::Exr ? ".exr" : ".png"));
}

SceneRenderer::SceneRenderer(const RenderJob& job, PhaseTimings& timings, gl::RenderTarget target,
                             std::vector<ShaderFile> shaders)
    : job_(&job), timings_(&timings), target_(std::move(target)), renderer_(std::move(shaders)) {}

Expected<SceneRenderer> SceneRenderer::create(const RenderJob& job, PhaseTimings& timings,
                                              std::vector<ShaderFile> shaders) {
  const bool floats = job.format != FrameFormat::Png;
  // Refused before the driver is asked: llvmpipe aborts rather than report a failed
  // allocation. Per pixel: colour, depth, the readback, its flipped copy and the encoder's
  // rows (4 bytes a sample for the float formats).
  const std::uint64_t bytesPerPixel = floats ? 72 : 24;
  const std::uint64_t needed = std::uint64_t(job.width) * std::uint64_t(job.height) * bytesPerPixel;
  if (const auto allocatable = allocatableBytes(); allocatable && needed > *allocatable)
    return Error{ErrorKind::OutOfMemory, "--size",
                 std::to_string(job.width) + "x" + std::to_string(job.height) + " needs about " +
                     std::to_string(needed >> 20) + " MiB for its frame, more than the " +
                     std::to_string(*allocatable >> 20) + " MiB this process can still allocate"};
  auto target = gl::RenderTarget::create(job.width, job.height,
                                         floats     ? gl::ColorFormat::Rgba32F
                                         : job.srgb ? gl::ColorFormat::Srgb8
                                                    : gl::ColorFormat::Rgba8);
  if (!target) return target.error();
  return SceneRenderer(job, timings, std::move(target.value()), std::move(shaders));
}

Expected<std::vector<std::uint8_t>> SceneRenderer::readAndEncode(Image& image) {
  const int width = job_->width, height = job_->height;
  if (job_->format == FrameFormat::Png) {
    image = {width, height, timings_->time(Phase::Readback, [&] { return target_.readRgba8(); })};
    return timings_->time(Phase::Encode, [&] { return encodePng(image, job_->srgb); });
  }
  std::vector<float> rgba = timings_->time(Phase::Readback, [&] { return target_.readRgba32F(); });
  if (job_->format == FrameFormat::Png16)
    return timings_->time(Phase::Encode, [&] {
      return encodePng16(toImage16(rgba, width, height, job_->srgb), job_->srgb);
    });
  return timings_->time(Phase::Encode, [&] {
    return encodeExr(FloatImage{width, height, std::move(rgba)});
  });
}

Status SceneRenderer::render(const Scene& scene, const std::vector<ShadingModel>& models,
                             const std::filesystem::path& folder,
                             const std::function<void(const std::string&)>& log,
                             const std::function<bool()>& stopRequested,
                             const std::function<Status(const RenderedFrame&)>& onFrame) {
  const RenderJob& job = *job_;
  renderer_.upload(scene);
  // Every program is compiled before the output folder is touched: a bad shader writes nothing.
  for (ShadingModel model : models)
    if (Status status =
            timings_->time(Phase::Compile, [&] { return renderer_.prepare(scene, model); });
        !status)
      return status;
  // --video: the frames feed ffmpeg instead of PNG files. Started before the output folder
  // is made, so a missing ffmpeg leaves nothing behind.
  std::optional<VideoWriter> video;
  if (job.video) {
    auto opened =
        VideoWriter::open(*job.video, job.width, job.height, stopRequested, job.fps, job.srgb);
    if (!opened) return opened.error();
    video.emplace(std::move(opened.value()));
  }
  std::error_code ec;
  if (!video) std::filesystem::create_directories(folder, ec);  // an MP4 names its own path
  if (!video && (ec || !std::filesystem::is_directory(folder)))
    return Error{ErrorKind::OutputFailed, folder.string(),
                 "cannot create the output folder" + (ec ? " (" + ec.message() + ")" : "")};
  int written = 0;
  // Frame 0 uses the scene's camera; frame i orbits it about the bounding-box centre, around
  // +Y, by 360 degrees * i / N (docs/model.md, section 8). Both are found once, not per
  // frame: the bounds walk every vertex.
  const Camera first = sceneCamera(scene);
  const Bounds bounds = worldBounds(scene);
  const glm::dvec3 center = bounds.empty() ? glm::dvec3(0.0) : bounds.center();

  // A long run says how far it is, every 100 frames (by count, so a script or a test can act on
  // the line; a clock would make the lines differ between runs).
  const auto progress = [&](ShadingModel model, int frame) {
    if (job.frames >= 200 && (frame + 1) % 100 == 0 && frame + 1 < job.frames)
      log(std::string(nameOf(model)) + ": " + std::to_string(frame + 1) + " of " +
          std::to_string(job.frames) + " frames");
  };
  for (ShadingModel model : models) {
    for (int frame = 0; frame < job.frames; ++frame) {
      if (stopRequested())
        return Error{
            ErrorKind::Interrupted, folder.string(),
            "interrupted after " + std::to_string(written) + " frames; each of them is complete"};
      target_.bind();
      if (Status status = timings_->time(
              Phase::Draw,
              [&] {
                Status drawn = renderer_.draw(
                    scene,
                    frame == 0 ? first
                               : orbited(first, center, 2.0 * lighting::kPi * frame / job.frames),
                    model, {0, 0, job.width, job.height});
                // So that draw, not readback, holds the drawing.
                glFinish();
                return drawn;
              });
          !status)
        return status;
      if (video) {
        Image shown{job.width, job.height, target_.readRgba8()};
        if (models.size() > 1) captionFrame(shown, programInfo(model).name);
        if (Status status = video->write(shown.rgba); !status) return status;
        ++written;
        progress(model, frame);
        continue;
      }
      RenderedFrame rendered{model, frame, framePath(folder, model, frame, job.format), {}};
      auto bytes = readAndEncode(rendered.image);
      if (!bytes) return bytes.error();
      if (Status status = timings_->time(
              Phase::Write, [&] { return writeFileAtomically(rendered.path, *bytes); });
          !status)
        return status;
      ++written;
      progress(model, frame);
      if (job.frames == 1 || frame + 1 == job.frames)
        log("wrote " + (job.frames == 1 ? rendered.path.string()
                                        : framePath(folder, model, 0, job.format).string() +
                                              " .. " + rendered.path.filename().string()));
      if (onFrame)
        if (Status status = onFrame(rendered); !status) return status;
    }
  }
  if (video) {
    if (Status status = video->finish(); !status) return status;
    log("wrote " + std::to_string(written) + (written == 1 ? " frame to " : " frames to ") +
        job.video->string());
  }
  return success();
}

}  // namespace illum
