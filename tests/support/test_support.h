// SPDX-License-Identifier: MIT
//
// Helpers shared by the test tiers: paths configured by CMake (never found through "../"),
// a scratch folder, a child process, and PNG decoding with stb_image, which is independent of
// illum's own encoder and decoder.
#pragma once

#include "image/compare.h"
#include "image/png.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace illum::test {

std::filesystem::path sourceDir();   // the repository
std::filesystem::path executable();  // the illum binary under test
std::filesystem::path outputDir();   // where failing tests leave frames for a human to see

// A fresh empty folder, removed with everything in it at the end of the test.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct ProcessResult {
  int exitCode = -1;   // the status, or 128 + signal when it was killed
  std::string output;  // stdout and stderr together
};

// A display of the caller's own for as long as it lives: a private Xvfb that picks a free
// display number itself and says it on a pipe (-displayfd) once it accepts clients, so tests
// run in parallel never race for one and never wait a fixed time. name() is empty when Xvfb
// could not start.
class OwnDisplay {
 public:
  OwnDisplay();
  ~OwnDisplay();
  OwnDisplay(const OwnDisplay&) = delete;
  OwnDisplay& operator=(const OwnDisplay&) = delete;
  const std::string& name() const { return name_; }  // ":12"

 private:
  int pid_ = -1;
  std::string name_;
};

// Whether Xvfb is installed, so that window tests can have displays of their own.
bool canStartDisplays();

// Runs a shell command line; onLine, when given, sees each line of its output as it comes, so
// a test can act while the command runs (edit a file once the viewer says it captured one).
ProcessResult runCommand(const std::string& commandLine,
                         const std::function<void(const std::string& line)>& onLine = nullptr);
// Runs illum with the arguments, each quoted for the shell; `environment` comes first as-is
// ("LP_NUM_THREADS=1"). The viewer (`view`, or no command) gets a display of its own.
ProcessResult runIllum(const std::vector<std::string>& arguments,
                       const std::string& environment = "",
                       const std::function<void(const std::string& line)>& onLine = nullptr);

// Starts illum with the arguments, reads its stderr as it comes, and once `count` lines have
// held `marker` ("wrote ") sends it `signal`; returns its wait status. No timing: the signal
// follows what illum said, and a run that ends first ends the wait.
int interruptIllumAfter(const std::vector<std::string>& arguments, const std::string& marker,
                        std::size_t count, int signal);

std::optional<Image> readPng(const std::filesystem::path& path);

// tests/golden/thresholds.txt, the one place the project's golden thresholds live (max and
// mean given; a key missing from the file stays unset).
CompareThresholds goldenThresholds();

// A whole file's bytes; empty when it cannot be read.
std::string fileBytes(const std::filesystem::path& path);

// Number of entries in a folder; 0 when it does not exist.
std::size_t entryCount(const std::filesystem::path& folder);

}  // namespace illum::test
