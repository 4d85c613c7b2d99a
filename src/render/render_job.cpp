// SPDX-License-Identifier: MIT
#include "render/render_job.h"

#include "core/process_stats.h"
#include "gl/render_target.h"
#include "image/png.h"
#include "render/renderer.h"
#include "render/video_writer.h"

#include <cstdio>
#include <utility>

namespace illum {

std::filesystem::path framePath(const std::filesystem::path& folder, ShadingModel model,
                                int frame) {
  char number[16];
  std::snprintf(number, sizeof number, "%04d", frame);
  return folder / (std::string(nameOf(model)) + "-" + number + ".png");
}

Status runRenderJob(const RenderJob& job, const Scene& scene,
                    const std::function<void(const std::string&)>& log,
                    const std::function<bool()>& stopRequested) {
  std::vector<ShaderFile> shaders = embeddedShaderFiles();
  if (job.shaderDir) {
    auto loaded = loadShaderFiles(*job.shaderDir);
    if (!loaded) return loaded.error();
    shaders = std::move(loaded.value());
  }
  // Refused before the driver is asked: llvmpipe aborts rather than report a failed
  // allocation. Per pixel: colour, depth, the readback, its flipped copy and the PNG's rows.
  constexpr std::uint64_t kBytesPerPixel = 24;
  const std::uint64_t needed =
      std::uint64_t(job.width) * std::uint64_t(job.height) * kBytesPerPixel;
  if (const auto allocatable = allocatableBytes(); allocatable && needed > *allocatable)
    return Error{ErrorKind::OutOfMemory, "--size",
                 std::to_string(job.width) + "x" + std::to_string(job.height) + " needs about " +
                     std::to_string(needed >> 20) + " MiB for its frame, more than the " +
                     std::to_string(*allocatable >> 20) + " MiB this process can still allocate"};
  auto target = gl::RenderTarget::create(
      job.width, job.height, job.srgb ? gl::ColorFormat::Srgb8 : gl::ColorFormat::Rgba8);
  if (!target) return target.error();
  Renderer renderer(std::move(shaders));
  renderer.upload(scene);
  // Every program is compiled before the output folder is touched: a bad shader writes nothing.
  for (ShadingModel model : job.models)
    if (Status status = renderer.prepare(scene, model); !status) return status;
  // --video: the frames feed ffmpeg instead of PNG files. Started before the output folder
  // is made, so a missing ffmpeg leaves nothing behind.
  std::optional<VideoWriter> video;
  if (job.video) {
    auto opened = VideoWriter::open(*job.video, job.width, job.height);
    if (!opened) return opened.error();
    video.emplace(std::move(opened.value()));
  }
  std::error_code ec;
  std::filesystem::create_directories(job.out, ec);
  if (ec || !std::filesystem::is_directory(job.out))
    return Error{ErrorKind::OutputFailed, job.out.string(),
                 "cannot create the output folder" + (ec ? " (" + ec.message() + ")" : "")};
  if (job.srgb) glEnable(GL_FRAMEBUFFER_SRGB);
  int written = 0;
  // Frame 0 uses the scene's camera; frame i orbits it about the bounding-box centre, around
  // +Y, by 360 degrees * i / N (docs/model.md, section 8). Both are found once, not per
  // frame: the bounds walk every vertex.
  const Camera first = sceneCamera(scene);
  const Bounds bounds = worldBounds(scene);
  const glm::dvec3 center = bounds.empty() ? glm::dvec3(0.0) : bounds.center();

  for (ShadingModel model : job.models) {
    for (int frame = 0; frame < job.frames; ++frame) {
      if (stopRequested())
        return Error{
            ErrorKind::Interrupted, job.out.string(),
            "interrupted after " + std::to_string(written) + " frames; each of them is complete"};
      target->bind();
      if (Status status = renderer.draw(
              scene,
              frame == 0 ? first : orbited(first, center, 2.0 * lighting::kPi * frame / job.frames),
              model, {0, 0, job.width, job.height});
          !status)
        return status;
      if (video) {
        if (Status status = video->write(target->readRgba8()); !status) return status;
        ++written;
        continue;
      }
      const Image image{job.width, job.height, target->readRgba8()};
      const std::filesystem::path path = framePath(job.out, model, frame);
      if (Status status = writePng(path, image, job.srgb); !status) return status;
      ++written;
      if (job.frames == 1 || frame + 1 == job.frames)
        log("wrote " + (job.frames == 1 ? path.string()
                                        : framePath(job.out, model, 0).string() + " .. " +
                                              path.filename().string()));
    }
  }
  if (job.srgb) glDisable(GL_FRAMEBUFFER_SRGB);
  if (video) {
    if (Status status = video->finish(); !status) return status;
    log("wrote " + std::to_string(written) + " frames to " + job.video->string());
  }
  return success();
}

}  // namespace illum
