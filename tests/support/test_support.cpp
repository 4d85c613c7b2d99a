// SPDX-License-Identifier: MIT
#include "test_support.h"

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <random>
#include <sstream>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

extern char** environ;

namespace illum::test {

std::filesystem::path sourceDir() {
  return ILLUM_SOURCE_DIR;
}
std::filesystem::path executable() {
  return ILLUM_EXECUTABLE;
}
std::filesystem::path outputDir() {
  std::filesystem::create_directories(ILLUM_TEST_OUTPUT_DIR);
  return ILLUM_TEST_OUTPUT_DIR;
}

ScratchDir::ScratchDir() {
  std::random_device random;
  path_ = std::filesystem::temp_directory_path() /
          ("illum-test-" + std::to_string(random()) + std::to_string(random()));
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

ProcessResult runCommand(const std::string& commandLine,
                         const std::function<void(const std::string& line)>& onLine) {
  ProcessResult result;
  FILE* pipe = popen((commandLine + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  std::size_t told = 0;  // the output up to here went to onLine
  // read(), not fread(): it returns what has come, so a line reaches onLine when it is written.
  for (ssize_t n; (n = ::read(fileno(pipe), buffer.data(), buffer.size())) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    result.output.append(buffer.data(), std::size_t(n));
    for (std::size_t end; onLine && (end = result.output.find('\n', told)) != std::string::npos;
         told = end + 1)
      onLine(result.output.substr(told, end - told));
  }
  const int status = pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

namespace {

namespace fs = std::filesystem;

// The values of these options are what illum writes; every other path it is given, it reads.
bool isOutputOption(const std::string& option, bool update) {
  return option == "--out" || option == "--junit" || option == "--report" || option == "--diff" ||
         option == "--video" || option == "--screenshot" || (update && option == "--check");
}

struct FileState {
  std::string bytes;
  fs::file_time_type time;
};

std::optional<FileState> stateOf(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || fs::file_size(path, ec) > (32u << 20)) return std::nullopt;
  return FileState{fileBytes(path), fs::last_write_time(path, ec)};
}

// Every regular file named by an argument that is not an output, or lying in a folder so
// named (three levels down at most): illum must leave each as it found it.
class InputSnapshot {
 public:
  explicit InputSnapshot(const std::vector<std::string>& arguments) {
    const bool update =
        std::find(arguments.begin(), arguments.end(), "--update") != arguments.end();
    std::vector<fs::path> candidates;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
      const std::string& argument = arguments[i];
      if (argument.rfind("--", 0) != 0) {
        candidates.push_back(argument);
        continue;
      }
      const auto equals = argument.find('=');
      const std::string option = argument.substr(0, equals);
      std::optional<std::string> value;
      if (equals != std::string::npos)
        value = argument.substr(equals + 1);
      else if (i + 1 < arguments.size() && arguments[i + 1].rfind("--", 0) != 0)
        value = arguments[i + 1];
      if (!value) continue;
      if (isOutputOption(option, update)) {
        outputs_.push_back(fs::absolute(*value).lexically_normal());
        if (equals == std::string::npos) ++i;
      }
    }
    for (const fs::path& candidate : candidates) add(candidate, candidate, 0);
  }

  void expectUnchanged() const {
    for (const auto& [path, before] : files_) {
      const auto after = stateOf(path);
      if (!after)
        ADD_FAILURE() << "illum removed or replaced its input " << path;
      else if (after->bytes != before.bytes || after->time != before.time)
        ADD_FAILURE() << "illum changed its input " << path << " (it never writes a file it reads)";
    }
  }

 private:
  static bool isInside(const fs::path& path, const fs::path& folder) {
    const fs::path relative = path.lexically_relative(folder);
    return !relative.empty() && *relative.begin() != "..";
  }

  // An output folder inside a folder given as input (OUT inside the scenes' folder) holds what
  // earlier runs wrote, not inputs. An output that is the input folder or holds it does not
  // make its files outputs: that overlap is what illum must refuse.
  bool isOutputWithin(const fs::path& path, const fs::path& top) const {
    const fs::path absolute = fs::absolute(path).lexically_normal();
    const fs::path topFolder = fs::absolute(top).lexically_normal();
    for (const fs::path& output : outputs_)
      if (isInside(absolute, output) && output != topFolder && !isInside(topFolder, output))
        return true;
    return false;
  }

  void add(const fs::path& path, const fs::path& top, int depth) {
    std::error_code ec;
    if (files_.size() > 4000 || (depth > 0 && isOutputWithin(path, top))) return;
    const fs::file_status status = fs::status(path, ec);
    if (fs::is_regular_file(status)) {
      if (auto state = stateOf(path)) files_.emplace(fs::absolute(path), std::move(*state));
    } else if (fs::is_directory(status) && depth < 3) {
      for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
        add(it->path(), top, depth + 1);
    }
  }

  std::vector<fs::path> outputs_;
  std::map<fs::path, FileState> files_;
};

}  // namespace

OwnDisplay::OwnDisplay() {
  int pipeFds[2];
  if (::pipe(pipeFds) != 0) return;
  const std::string fd = std::to_string(pipeFds[1]);
  const char* argv[] = {"Xvfb",         "-displayfd", fd.c_str(), "-screen",  "0",
                        "1920x1080x24", "-nolisten",  "tcp",      "-noreset", nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, pipeFds[0]);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t child = 0;
  const int spawned =
      posix_spawnp(&child, "Xvfb", &actions, nullptr, const_cast<char* const*>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipeFds[1]);
  if (spawned != 0) {
    ::close(pipeFds[0]);
    return;
  }
  pid_ = child;
  // Xvfb writes the number once it listens; an end of file means it exited.
  std::string number;
  char c = 0;
  while (::read(pipeFds[0], &c, 1) == 1 && c != '\n') number += c;
  ::close(pipeFds[0]);
  if (!number.empty()) name_ = ":" + number;
}

OwnDisplay::~OwnDisplay() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

bool canStartDisplays() {
  static const bool found = runCommand("command -v Xvfb").exitCode == 0;
  return found;
}

ProcessResult runIllum(const std::vector<std::string>& arguments, const std::string& environment,
                       const std::function<void(const std::string& line)>& onLine) {
  const InputSnapshot inputs(arguments);
  const bool viewer = (arguments.empty() || arguments[0] == "view") &&
                      std::find(arguments.begin(), arguments.end(), "--help") == arguments.end();
  std::optional<OwnDisplay> display;
  if (viewer) display.emplace();
  std::string line =
      (display && !display->name().empty() ? "export DISPLAY=" + display->name() + "; "
                                           : std::string()) +
      environment + (environment.empty() ? "" : " ") + "'" + executable().string() + "'";
  for (const std::string& argument : arguments) {
    std::string quoted;
    for (char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += " '" + quoted + "'";
  }
  ProcessResult result = runCommand(line, onLine);
  inputs.expectUnchanged();
  return result;
}

int interruptIllumAfter(const std::vector<std::string>& arguments, const std::string& marker,
                        std::size_t count, int signal) {
  const InputSnapshot inputs(arguments);
  const std::string program = executable().string();
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  int pipeFds[2];
  if (::pipe(pipeFds) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeFds[1], 2);
  posix_spawn_file_actions_addclose(&actions, pipeFds[0]);
  pid_t child = 0;
  const int spawned = posix_spawn(&child, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipeFds[1]);
  if (spawned != 0) {
    ::close(pipeFds[0]);
    return -1;
  }
  // Read what illum says as it says it; the signal goes once the marker has come `count` times.
  std::string pending;
  std::size_t seen = 0;
  bool sent = false;
  std::array<char, 4096> buffer;
  for (ssize_t n; (n = ::read(pipeFds[0], buffer.data(), buffer.size())) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    pending.append(buffer.data(), std::size_t(n));
    for (std::size_t end; (end = pending.find('\n')) != std::string::npos;
         pending.erase(0, end + 1))
      seen += pending.substr(0, end).find(marker) != std::string::npos;
    if (!sent && seen >= count) {
      ::kill(child, signal);
      sent = true;
    }
  }
  ::close(pipeFds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  inputs.expectUnchanged();
  return status;
}

std::optional<Image> readPng(const std::filesystem::path& path) {
  // stb_image (Debian's libstb), not illum::readPng: the frames a test checks are decoded by
  // code that is not under test. It returns the stored samples, ignoring gAMA and sRGB, as the
  // tests want (libpng's simplified API would convert a linear frame to sRGB).
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (pixels == nullptr) return std::nullopt;
  Image image{width, height,
              std::vector<std::uint8_t>(pixels, pixels + std::size_t(width) * height * 4)};
  stbi_image_free(pixels);
  return image;
}

std::string fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

CompareThresholds goldenThresholds() {
  CompareThresholds thresholds;
  std::ifstream file(sourceDir() / "tests/golden/thresholds.txt");
  for (std::string key; file >> key;) {
    double value = 0.0;
    if (key == "max_levels" && file >> value)
      thresholds.max = value;
    else if (key == "mean_levels" && file >> value)
      thresholds.mean = value;
    else
      std::getline(file, key);  // a comment
  }
  return thresholds;
}

std::size_t entryCount(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return 0;
  std::size_t count = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++count;
  return count;
}

}  // namespace illum::test
