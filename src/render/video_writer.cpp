// SPDX-License-Identifier: MIT
#include "render/video_writer.h"

#include "core/atomic_file.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <utility>

extern char** environ;

namespace illum {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

Error videoError(const fs::path& path, const std::string& message) {
  return Error{ErrorKind::OutputFailed, path.string(), message};
}

std::uint64_t bigEndian(const unsigned char* p, int bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) value = value << 8 | p[i];
  return value;
}

}  // namespace

std::optional<fs::path> findFfmpeg() {
  const char* path = std::getenv("PATH");
  std::string folders = path ? path : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= folders.size();) {
    std::size_t end = folders.find(':', start);
    if (end == std::string::npos) end = folders.size();
    const fs::path candidate = fs::path(folders.substr(start, end - start)) / "ffmpeg";
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return std::nullopt;
}

std::optional<std::string> mp4Fault(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::string("cannot be read back (") + std::strerror(errno) + ")";
  struct stat info {};
  ::fstat(fd, &info);
  const std::uint64_t size = std::uint64_t(info.st_size);
  bool moov = false, mdat = false;
  std::optional<std::string> fault;
  std::uint64_t offset = 0;
  for (int box = 0; offset < size && !fault; ++box) {
    unsigned char header[16];
    if (size - offset < 8 || ::pread(fd, header, 8, off_t(offset)) != 8) {
      fault = "ends inside a box header at byte " + std::to_string(offset);
      break;
    }
    std::uint64_t length = bigEndian(header, 4);
    const std::string type(reinterpret_cast<const char*>(header + 4), 4);
    if (length == 1) {
      if (size - offset < 16 || ::pread(fd, header + 8, 8, off_t(offset + 8)) != 8) {
        fault = "ends inside a box header at byte " + std::to_string(offset);
        break;
      }
      length = bigEndian(header + 8, 8);
    } else if (length == 0) {
      length = size - offset;  // "to the end of the file"
    }
    if (box == 0 && type != "ftyp") fault = "does not start with an 'ftyp' box";
    if (length < 8 || length > size - offset)
      fault = "its '" + type + "' box at byte " + std::to_string(offset) + " runs past the end";
    moov |= type == "moov";
    mdat |= type == "mdat";
    offset += length;
  }
  ::close(fd);
  if (fault) return fault;
  if (size == 0) return std::string("is empty");
  if (!moov || !mdat) return std::string("has no ") + (moov ? "'mdat'" : "'moov'") + " box";
  return std::nullopt;
}

Expected<VideoWriter> VideoWriter::open(const fs::path& path, int width, int height,
                                        std::function<bool()> stopRequested, int fps, bool srgb) {
  const auto ffmpeg = findFfmpeg();
  if (!ffmpeg)
    return videoError(path,
                      "an MP4 needs the ffmpeg program, which is not on PATH (Debian: apt-get "
                      "install ffmpeg); nothing was written");
  std::error_code ec;
  if (fs::exists(fs::symlink_status(path, ec)) && !fs::is_regular_file(path, ec))
    return videoError(path, "is not a regular file; illum writes the MP4 as one");
  const fs::path folder = fs::absolute(path, ec).parent_path();
  // ffmpeg writes an unnamed file (O_TMPFILE) that illum holds and names only once it is a
  // whole MP4, so that even a SIGKILL of illum leaves nothing beside the video. ffmpeg reaches
  // it as its own descriptor 3; where the file system has no O_TMPFILE, a named temporary.
  std::string temporary;
  const int unnamed = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);
  if (unnamed < 0) {
    temporary = (folder / ".illum-video-XXXXXX").string();
    const int temporaryFd = ::mkstemp(temporary.data());
    if (temporaryFd < 0)
      return videoError(path,
                        "cannot write in " + folder.string() + " (" + std::strerror(errno) + ")");
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(temporaryFd, 0666 & ~mask);  // mkstemp's 0600 is too private for a video
    ::close(temporaryFd);
  }
  VideoWriter writer;
  writer.path_ = path;
  writer.temporary_ = temporary;
  writer.unnamed_ = unnamed;
  const std::string output =
      unnamed >= 0 ? "file:/proc/self/fd/" + std::to_string(kUnnamedFd) : "file:" + temporary;
  writer.stopRequested_ = std::move(stopRequested);
  writer.width_ = width;
  writer.height_ = height;
  writer.log_ = ::memfd_create("illum-ffmpeg-log", MFD_CLOEXEC);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0)
    return videoError(path, std::string("pipe: ") + std::strerror(errno));
  // A dead ffmpeg must become a write error here, not a SIGPIPE that ends illum.
  std::signal(SIGPIPE, SIG_IGN);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  // H.264 in 4:2:0 needs even sides: an odd one is padded by a row or column.
  std::vector<std::string> words = {
      ffmpeg->string(), "-nostdin", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo",
      "-pix_fmt", "rgba", "-s", size, "-r", std::to_string(fps), "-i", "pipe:0", "-vf",
      "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
      // swscale's RGB to YUV is BT.601's matrix: tagged as such,
      // with BT.709 primaries (sRGB's) and the frames' transfer.
      "-colorspace", "smpte170m", "-color_primaries", "bt709", "-color_trc",
      srgb ? "iec61966-2-1" : "linear", "-movflags", "+faststart", "-f", "mp4", output};
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  if (writer.log_ >= 0) posix_spawn_file_actions_adddup2(&actions, writer.log_, STDERR_FILENO);
  if (unnamed >= 0) posix_spawn_file_actions_adddup2(&actions, unnamed, kUnnamedFd);
  const int spawned = posix_spawn(&writer.child_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  writer.pipe_ = fds[1];
  if (spawned != 0) {
    writer.child_ = -1;
    return videoError(path, "cannot start ffmpeg (" + std::string(std::strerror(spawned)) + ")");
  }
  // Non-blocking, so a stalled ffmpeg is noticed (and a signal heard) between polls.
  ::fcntl(writer.pipe_, F_SETFL, ::fcntl(writer.pipe_, F_GETFL) | O_NONBLOCK);
  return writer;
}

VideoWriter::VideoWriter(VideoWriter&& other) noexcept {
  *this = std::move(other);
}

VideoWriter& VideoWriter::operator=(VideoWriter&& other) noexcept {
  if (this != &other) {
    abandon();
    path_ = std::move(other.path_);
    temporary_ = std::exchange(other.temporary_, {});
    unnamed_ = std::exchange(other.unnamed_, -1);
    stopRequested_ = std::move(other.stopRequested_);
    width_ = other.width_, height_ = other.height_, frames_ = other.frames_;
    pipe_ = std::exchange(other.pipe_, -1);
    log_ = std::exchange(other.log_, -1);
    child_ = std::exchange(other.child_, -1);
  }
  return *this;
}

VideoWriter::~VideoWriter() {
  abandon();
}

void VideoWriter::abandon() {
  if (pipe_ >= 0) ::close(std::exchange(pipe_, -1));
  if (child_ > 0) {
    ::kill(child_, SIGKILL);
    while (::waitpid(child_, nullptr, 0) < 0 && errno == EINTR) {
    }
    child_ = -1;
  }
  if (!temporary_.empty()) {
    std::error_code ec;
    fs::remove(std::exchange(temporary_, {}), ec);
  }
  if (unnamed_ >= 0) ::close(std::exchange(unnamed_, -1));  // the unnamed file goes with it
  if (log_ >= 0) ::close(std::exchange(log_, -1));
}

std::string VideoWriter::ffmpegSaid() const {
  if (log_ < 0) return {};
  char text[400];
  const ssize_t n = ::pread(log_, text, sizeof text - 1, 0);
  if (n <= 0) return {};
  std::string line(text, std::size_t(n));
  line.resize(std::min(line.find('\n'), line.size()));
  return line;
}

Status VideoWriter::stillWaiting(std::chrono::steady_clock::time_point since,
                                 const char* what) const {
  if (stopRequested_ && stopRequested_())
    return Error{ErrorKind::Interrupted, path_.string(),
                 "interrupted while ffmpeg worked; no video was written"};
  if (Clock::now() - since > std::chrono::seconds(kStallSeconds))
    return videoError(path_, std::string("ffmpeg ") + what + " in " +
                                 std::to_string(kStallSeconds) +
                                 " s; stopped it, no video was written");
  return success();
}

Status VideoWriter::write(const std::vector<std::uint8_t>& rgba) {
  if (pipe_ < 0) return videoError(path_, "the video is finished");
  if (rgba.size() != std::size_t(width_) * height_ * 4)
    return videoError(path_, "a frame of another size");
  const std::uint8_t* at = rgba.data();
  std::size_t left = rgba.size();
  auto lastProgress = Clock::now();
  while (left > 0) {
    const ssize_t written = ::write(pipe_, at, left);
    if (written > 0) {
      at += written;
      left -= std::size_t(written);
      lastProgress = Clock::now();
      continue;
    }
    if (written < 0 && errno != EAGAIN && errno != EINTR) {
      const std::string said = ffmpegSaid();
      return videoError(path_, "ffmpeg stopped taking frames (" +
                                   (said.empty() ? std::string(std::strerror(errno)) : said) + ")");
    }
    if (Status waiting = stillWaiting(lastProgress, "took no frame"); !waiting) return waiting;
    pollfd ready{pipe_, POLLOUT, 0};
    ::poll(&ready, 1, 200);
  }
  ++frames_;
  return success();
}

Status VideoWriter::waitForFfmpeg() {
  const auto start = Clock::now();
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(child_, &status, WNOHANG);
    if (done == child_) break;
    if (done < 0 && errno != EINTR) return videoError(path_, "lost track of ffmpeg");
    if (Status waiting = stillWaiting(start, "did not finish"); !waiting) return waiting;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  child_ = -1;
  const std::string said = ffmpegSaid();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return videoError(
        path_, "ffmpeg failed to encode the video (" +
                   (said.empty() ? WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                                     : std::string("killed")
                                 : said) +
                   "); no video was written");
  // ffmpeg exits 0 after "Error writing trailer" on a full disk: what it says counts too.
  if (!said.empty()) return videoError(path_, "ffmpeg: " + said + "; no video was written");
  return success();
}

Status VideoWriter::finish() {
  if (pipe_ < 0) return videoError(path_, "the video is finished");
  ::close(std::exchange(pipe_, -1));
  Status waited = waitForFfmpeg();
  // The MP4 as illum reaches it: its own descriptor of the unnamed file, or the temporary.
  const std::string written =
      unnamed_ >= 0 ? "/proc/self/fd/" + std::to_string(unnamed_) : temporary_.string();
  if (waited) {
    if (auto fault = mp4Fault(written))
      waited =
          videoError(path_, "ffmpeg left a broken MP4 (it " + *fault + "); no video was written");
  }
  if (waited && unnamed_ >= 0) {
    ::fsync(unnamed_);
    const auto linked = linkUnnamedFile(unnamed_, path_);
    if (linked && !*linked) waited = linked->error();
    if (!linked) waited = videoError(path_, "cannot name the video: /proc/self/fd is missing");
  } else if (waited) {
    if (const int fd = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
      ::fsync(fd);
      ::close(fd);
    }
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
      waited = videoError(path_, std::strerror(errno));
    else
      temporary_.clear();
  }
  abandon();  // the temporary, on any failure above
  return waited;
}

}  // namespace illum
