// SPDX-License-Identifier: MIT
//
// Frames to an H.264 MP4, for slides: raw RGBA frames piped to Debian's `ffmpeg` program
// (libx264, yuv420p, +faststart so a slide deck plays it at once). illum links no codec;
// without ffmpeg on PATH, open() says so and nothing is written.
//
// ffmpeg writes a temporary file beside the target, named by illum ("file:" and an absolute
// path, so no name is read as an option or a protocol). finish() links it into place only
// when ffmpeg exited 0, said nothing on its error stream and left a whole MP4 (its top-level
// boxes add up to the file's size, with 'moov' among them): a full disk or a killed ffmpeg
// leaves the old video as it was and no temporary.
#pragma once

#include "core/error.h"

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace illum {

// Where `ffmpeg` is on PATH, if it is.
std::optional<std::filesystem::path> findFfmpeg();

// Why a file is not a whole MP4, or nullopt when its top-level boxes cover it exactly, the
// first is 'ftyp' and 'moov' and 'mdat' are among them.
std::optional<std::string> mp4Fault(const std::filesystem::path& path);

class VideoWriter {
 public:
  // Starts ffmpeg on width x height frames at `fps`. stopRequested is polled while ffmpeg is
  // slow to take a frame or to finish: a signal stops a stalled encoder, and so does a stall
  // of kStallSeconds. The MP4 is tagged with the frames' transfer: sRGB (the viewer's window,
  // `render --srgb`) or linear (`render` without it), so a player shows them as meant.
  static Expected<VideoWriter> open(const std::filesystem::path& path, int width, int height,
                                    std::function<bool()> stopRequested = nullptr, int fps = 30,
                                    bool srgb = true);
  static constexpr int kStallSeconds = 60;

  VideoWriter(VideoWriter&& other) noexcept;
  VideoWriter& operator=(VideoWriter&& other) noexcept;
  ~VideoWriter();  // without finish(): stops ffmpeg and removes the temporary

  // One frame of width * height * 4 bytes, row 0 at the top (as readRgba8 gives them).
  Status write(const std::vector<std::uint8_t>& rgba);
  // Waits for ffmpeg, checks the file and links it into place.
  Status finish();

  const std::filesystem::path& path() const { return path_; }
  int frames() const { return frames_; }

 private:
  VideoWriter() = default;
  void abandon();
  Status waitForFfmpeg();
  // Interrupted when a stop was asked for, failed after kStallSeconds since `since`.
  Status stillWaiting(std::chrono::steady_clock::time_point since, const char* what) const;
  std::string ffmpegSaid() const;

  std::filesystem::path path_, temporary_;
  std::function<bool()> stopRequested_;
  int width_ = 0, height_ = 0, frames_ = 0;
  int pipe_ = -1;
  int log_ = -1;      // ffmpeg's stderr, an anonymous memory file
  int unnamed_ = -1;  // the MP4 while ffmpeg writes it, without a name (O_TMPFILE)
  static constexpr int kUnnamedFd = 3;  // ffmpeg's descriptor of it
  pid_t child_ = -1;
};

}  // namespace illum
