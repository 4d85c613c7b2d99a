// SPDX-License-Identifier: MIT
//
// `illum render --timings`: where a run's wall time goes, phase by phase.
#pragma once

#include <array>
#include <chrono>
#include <string>
#include <vector>

namespace illum {

enum class Phase {
  Startup,    // exec to main: the kernel, the dynamic loader, static constructors
  Context,    // the headless GL context
  SceneLoad,  // reading and checking glTF files (the built-in scene: building it)
  Pick,       // --max-error: the candidates' losses and the cost model, measured or cached
  Compile,    // compiling and linking the programs a scene needs (cached per light count)
  Draw,       // issuing the draws and waiting for them (glFinish)
  Readback,   // glReadPixels and the row flip
  Encode,     // PNG or EXR encoding
  Write,      // writing the files
  Check,      // --check: reading goldens, comparing, diff images and reports
};
inline constexpr int kPhaseCount = 10;

class PhaseTimings {
 public:
  void add(Phase phase, double seconds);

  // Runs work and adds its wall time to phase.
  template <typename Work>
  decltype(auto) time(Phase phase, Work&& work) {
    const auto start = std::chrono::steady_clock::now();
    struct Stop {
      PhaseTimings& timings;
      Phase phase;
      std::chrono::steady_clock::time_point start;
      ~Stop() {
        timings.add(
            phase, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    } stop{*this, phase, start};
    return work();
  }

  // "start-up      12.0 ms", one per phase, then the total; the counts say how often a phase
  // ran (frames, scenes) where that is more than once.
  std::vector<std::string> lines() const;

 private:
  std::array<double, kPhaseCount> seconds_{};
  std::array<int, kPhaseCount> counts_{};
};

// Seconds from this process's exec to now, from the kernel's start time in /proc/self/stat,
// which counts in clock ticks (10 ms on Linux); 0 where it cannot be read.
double secondsSinceExec();

}  // namespace illum
