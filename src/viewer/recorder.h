// SPDX-License-Identifier: MIT
//
// What the viewer writes of its window: screenshots and MP4 recordings, each checked first
// against what the viewer reads (it never writes over its own inputs). No ImGui.
#pragma once

#include "core/output_plan.h"
#include "render/renderer.h"
#include "render/video_writer.h"

#include <filesystem>
#include <optional>
#include <string>

namespace illum {

class Recorder {
 public:
  // `reads`: what the viewer reads, which it outlives and which may grow.
  explicit Recorder(const OutputPlan& reads) : reads_(reads) {}

  // The first free illum-capture-N.png (viewer_reads.h).
  std::filesystem::path nextCaptureName();
  // The window's framebuffer (width x height) as an sRGB-tagged PNG: the screen shows its
  // bytes as sRGB, so slides and browsers show the shot as the room saw it.
  Status capture(const std::filesystem::path& path, int width, int height) const;

  // Starts recording `area` of the framebuffer to `path`, or to the first free
  // illum-recording-N.mp4.
  Expected<std::filesystem::path> start(std::optional<std::filesystem::path> path,
                                        const Viewport& area);
  // Ends the recording and finishes its file; says how many frames went where.
  Expected<std::string> stop();
  // Appends the recorded area of a framebuffer of that size; a failure ends the recording.
  Status recordFrame(int framebufferWidth, int framebufferHeight);
  bool recording() const { return video_.has_value(); }

 private:
  const OutputPlan& reads_;
  int captures_ = 0, recordings_ = 0;
  std::optional<VideoWriter> video_;
  Viewport area_;  // the picture when the recording started, in framebuffer pixels
};

}  // namespace illum
