// SPDX-License-Identifier: MIT
//
// Frames to an H.264 MP4, for slides: raw RGBA frames piped to Debian's `ffmpeg` program
// (libx264, yuv420p, +faststart so a slide deck plays it at once). illum links no codec;
// without ffmpeg on PATH, open() says so and nothing is written.
#pragma once

#include "core/error.h"

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

namespace illum {

// Where `ffmpeg` is on PATH, if it is.
std::optional<std::filesystem::path> findFfmpeg();

class VideoWriter {
 public:
  // Starts ffmpeg writing `path` from width x height frames at `fps`.
  static Expected<VideoWriter> open(const std::filesystem::path& path, int width, int height,
                                    int fps = 30);
  VideoWriter(VideoWriter&& other) noexcept;
  VideoWriter& operator=(VideoWriter&& other) noexcept;
  ~VideoWriter();  // finishes, ignoring errors

  // One frame of width * height * 4 bytes, row 0 at the top (as readRgba8 gives them).
  Status write(const std::vector<std::uint8_t>& rgba);
  // Closes the pipe and waits for ffmpeg; an error if it failed.
  Status finish();

  const std::filesystem::path& path() const { return path_; }
  int frames() const { return frames_; }

 private:
  VideoWriter() = default;
  std::filesystem::path path_;
  int width_ = 0, height_ = 0, frames_ = 0;
  int pipe_ = -1;
  pid_t child_ = -1;
};

}  // namespace illum
