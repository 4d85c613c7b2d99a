// SPDX-License-Identifier: MIT
#include "render/phase_timings.h"

#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <sstream>

#include <unistd.h>

namespace illum {
namespace {

constexpr const char* kPhaseNames[kPhaseCount] = {"start-up", "context", "scene load", "pick",
                                                  "compile",  "draw",    "readback",   "encode",
                                                  "write",    "check"};

}  // namespace

void PhaseTimings::add(Phase phase, double seconds) {
  seconds_[int(phase)] += seconds;
  ++counts_[int(phase)];
}

std::vector<std::string> PhaseTimings::lines() const {
  std::vector<std::string> lines;
  double total = 0.0;
  for (int phase = 0; phase < kPhaseCount; ++phase) {
    char line[96];
    std::snprintf(line, sizeof line, "%-10s %9.1f ms", kPhaseNames[phase], 1e3 * seconds_[phase]);
    std::string text = line;
    if (counts_[phase] > 1) text += " (" + std::to_string(counts_[phase]) + " times)";
    if (phase == int(Phase::Startup)) text += " (exec to main; the kernel counts in 10 ms ticks)";
    lines.push_back(text);
    total += seconds_[phase];
  }
  char line[96];
  std::snprintf(line, sizeof line, "%-10s %9.1f ms", "total", 1e3 * total);
  lines.push_back(line);
  return lines;
}

double secondsSinceExec() {
  // Field 22 of /proc/self/stat is the start time in ticks of CLOCK_BOOTTIME; field 2, the
  // command name, is in parentheses and may hold spaces, so fields are counted after it.
  std::ifstream file("/proc/self/stat");
  std::string stat((std::istreambuf_iterator<char>(file)), {});
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream fields(stat.substr(close + 2));
  std::string field;
  for (int index = 3; index <= 22 && fields >> field; ++index)
    if (index == 22) {
      timespec now{};
      clock_gettime(CLOCK_BOOTTIME, &now);
      const double started = std::stod(field) / double(sysconf(_SC_CLK_TCK));
      const double seconds = double(now.tv_sec) + 1e-9 * double(now.tv_nsec) - started;
      return seconds > 0.0 ? seconds : 0.0;
    }
  return 0.0;
}

}  // namespace illum
