// SPDX-License-Identifier: MIT
#include "viewer/recorder.h"

#include "gl/render_target.h"
#include "image/png.h"
#include "viewer/viewer_reads.h"

namespace illum {

std::filesystem::path Recorder::nextCaptureName() {
  return nextFreeName(reads_, "illum-capture", ".png", captures_);
}

Status Recorder::capture(const std::filesystem::path& path, int width, int height) const {
  if (Status status = reads_.checkWrite(path, "screenshot"); !status) return status;
  return writePng(path, Image{width, height, gl::readFramebufferRgba8(0, width, height)}, true);
}

Expected<std::filesystem::path> Recorder::start(std::optional<std::filesystem::path> path,
                                                const Viewport& area) {
  const std::filesystem::path file =
      path ? *path : nextFreeName(reads_, "illum-recording", ".mp4", recordings_);
  if (Status allowed = reads_.checkWrite(file, "record"); !allowed) return allowed.error();
  auto opened = VideoWriter::open(file, area.width, area.height);
  if (!opened) return opened.error();
  video_.emplace(std::move(opened.value()));
  area_ = area;
  return file;
}

Expected<std::string> Recorder::stop() {
  const Status status = video_->finish();
  const std::string said =
      "recorded " + std::to_string(video_->frames()) + " frames to " + video_->path().string();
  video_.reset();
  if (!status) return status.error();
  return said;
}

Status Recorder::recordFrame(int framebufferWidth, int framebufferHeight) {
  Status status = success();
  if (area_.x + area_.width > framebufferWidth || area_.y + area_.height > framebufferHeight)
    status = Error{ErrorKind::OutputFailed, video_->path().string(),
                   "the window shrank below the recorded picture; the recording stops"};
  else
    status =
        video_->write(gl::readFramebufferRgba8(0, area_.width, area_.height, area_.x, area_.y));
  if (!status) video_.reset();
  return status;
}

}  // namespace illum
