// SPDX-License-Identifier: MIT
#include "render/video_writer.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

extern char** environ;

namespace illum {

std::optional<std::filesystem::path> findFfmpeg() {
  const char* path = std::getenv("PATH");
  std::string folders = path ? path : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= folders.size();) {
    std::size_t end = folders.find(':', start);
    if (end == std::string::npos) end = folders.size();
    const std::filesystem::path candidate =
        std::filesystem::path(folders.substr(start, end - start)) / "ffmpeg";
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return std::nullopt;
}

Expected<VideoWriter> VideoWriter::open(const std::filesystem::path& path, int width, int height,
                                        int fps) {
  const auto ffmpeg = findFfmpeg();
  if (!ffmpeg)
    return Error{ErrorKind::NoBackend, path.string(),
                 "an MP4 needs the ffmpeg program, which is not on PATH (Debian: apt-get "
                 "install ffmpeg); nothing was written"};
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    return Error{ErrorKind::OutputFailed, path.string(),
                 std::string("pipe: ") + std::strerror(errno)};
  // A dead ffmpeg must become a write error here, not a SIGPIPE that ends illum.
  std::signal(SIGPIPE, SIG_IGN);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  // H.264 in 4:2:0 needs even sides: an odd one is padded by a row or column.
  std::vector<std::string> words = {ffmpeg->string(),
                                    "-hide_banner",
                                    "-loglevel",
                                    "error",
                                    "-y",
                                    "-f",
                                    "rawvideo",
                                    "-pix_fmt",
                                    "rgba",
                                    "-s",
                                    size,
                                    "-r",
                                    rate,
                                    "-i",
                                    "-",
                                    "-vf",
                                    "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                    "-c:v",
                                    "libx264",
                                    "-pix_fmt",
                                    "yuv420p",
                                    "-movflags",
                                    "+faststart",
                                    path.string()};
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  pid_t child = -1;
  const int spawned = posix_spawn(&child, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    return Error{ErrorKind::OutputFailed, path.string(),
                 "cannot start ffmpeg (" + std::string(std::strerror(spawned)) + ")"};
  }
  VideoWriter writer;
  writer.path_ = path;
  writer.width_ = width;
  writer.height_ = height;
  writer.pipe_ = fds[1];
  writer.child_ = child;
  return writer;
}

VideoWriter::VideoWriter(VideoWriter&& other) noexcept {
  *this = std::move(other);
}

VideoWriter& VideoWriter::operator=(VideoWriter&& other) noexcept {
  if (this != &other) {
    if (pipe_ >= 0) (void)finish();
    path_ = std::move(other.path_);
    width_ = other.width_, height_ = other.height_, frames_ = other.frames_;
    pipe_ = std::exchange(other.pipe_, -1);
    child_ = std::exchange(other.child_, -1);
  }
  return *this;
}

VideoWriter::~VideoWriter() {
  if (pipe_ >= 0) (void)finish();
}

Status VideoWriter::write(const std::vector<std::uint8_t>& rgba) {
  if (pipe_ < 0) return Error{ErrorKind::OutputFailed, path_.string(), "the video is finished"};
  if (rgba.size() != std::size_t(width_) * height_ * 4)
    return Error{ErrorKind::OutputFailed, path_.string(), "a frame of another size"};
  const std::uint8_t* at = rgba.data();
  std::size_t left = rgba.size();
  while (left > 0) {
    const ssize_t written = ::write(pipe_, at, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0)
      return Error{ErrorKind::OutputFailed, path_.string(),
                   "ffmpeg stopped taking frames (" + std::string(std::strerror(errno)) + ")"};
    at += written;
    left -= std::size_t(written);
  }
  ++frames_;
  return success();
}

Status VideoWriter::finish() {
  if (pipe_ < 0) return success();
  ::close(std::exchange(pipe_, -1));
  int status = 0;
  while (::waitpid(child_, &status, 0) < 0 && errno == EINTR) {
  }
  child_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return Error{ErrorKind::OutputFailed, path_.string(),
                 "ffmpeg failed to encode the video (exit " +
                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")"};
  return success();
}

}  // namespace illum
