// SPDX-License-Identifier: MIT
#include "test_support.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <csignal>
#include <thread>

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

ProcessResult runCommand(const std::string& commandLine) {
  ProcessResult result;
  FILE* pipe = popen((commandLine + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

ProcessResult runIllum(const std::vector<std::string>& arguments, const std::string& environment) {
  std::string line =
      environment + (environment.empty() ? "" : " ") + "'" + executable().string() + "'";
  for (const std::string& argument : arguments) {
    std::string quoted;
    for (char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += " '" + quoted + "'";
  }
  return runCommand(line);
}

int interruptIllumOnceWritten(const std::vector<std::string>& arguments,
                              const std::filesystem::path& folder, std::size_t entries,
                              int signal) {
  const std::string program = executable().string();
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t child = 0;
  const int spawned = posix_spawn(&child, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  for (int i = 0; i < 600 && entryCount(folder) < entries; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(child, signal);
  int status = 0;
  waitpid(child, &status, 0);
  return status;
}

std::optional<Image> readPng(const std::filesystem::path& path) {
  // libpng's low-level reader through illum::readPng, not its simplified API: that one
  // honours gAMA, as a viewer should, and would turn a linear frame (gAMA 1.0) into sRGB
  // values instead of the stored numbers the tests compare.
  auto image = illum::readPng(path);
  if (!image) return std::nullopt;
  return std::move(image.value());
}

std::size_t entryCount(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return 0;
  std::size_t count = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++count;
  return count;
}

}  // namespace illum::test
