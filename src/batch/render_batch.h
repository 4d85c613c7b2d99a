// SPDX-License-Identifier: MIT
//
// `illum render a.gltf b.glb DIR ...`: many scenes in one process with one GL context, a
// deterministic share of them with --shard, each frame checked against its golden with --check.
#pragma once

#include "core/output_plan.h"
#include "render/render_job.h"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace illum {

struct BatchScene {
  std::filesystem::path path;  // empty: the built-in scene
  std::string stem;            // the output subfolder when the batch has per-scene folders
};

struct BatchPlan {
  std::vector<BatchScene> scenes;     // this shard's, in order
  std::size_t totalScenes = 0;        // before sharding
  std::vector<std::string> allStems;  // every scene's, before sharding
  // OUT/<stem>/ per scene when the command names more than one scene or any folder; a single
  // scene file (or the built-in scene) keeps OUT/<model>-<frame>.png. Decided before sharding,
  // so every shard writes the same layout.
  bool perSceneFolders = false;
};

// The indices 0..count-1 that belong to shard.index of shard.count: k with k mod N = I - 1.
std::vector<std::size_t> shardIndices(std::size_t count, const Shard& shard);

// Expands folders (their .gltf and .glb files, not recursive), sorts the whole list by path,
// refuses two scenes with the same stem (they would write the same OUT/<stem>/) and keeps this
// shard's part. Errors are bad input.
Expected<BatchPlan> planBatch(const RenderJob& job);

// Every path the job reads (scenes, goldens, --shader-dir) and writes (frames, diff images,
// reports, goldens under --update, the video), checked by OutputPlan::check() before anything
// is written. A refusal is bad input.
Expected<OutputPlan> planRenderOutputs(const RenderJob& job, const BatchPlan& batch);

struct BatchHooks {
  std::function<void(const std::string&)> log;  // "illum: " lines on stderr
  std::function<int(const Error&)> report;      // prints the error line, gives its exit code
  std::function<bool()> stopRequested;          // polled between frames
  double startupSeconds = 0.0;                  // exec to main, for --timings
  // Called with the exit code once a run has written everything and stopped every child:
  // what is left (GL objects, the context, the driver's threads, the scene's memory) is the
  // kernel's to reclaim, so the caller may end the process here. Empty: return normally.
  std::function<void(int)> finishedEverything;
};

// Renders the job; returns the exit code: 0, 1 when a frame is outside the --check
// thresholds or a runtime failure hit a scene, 2 when any scene or golden was bad input, and
// 128 + the signal when interrupted. A failing scene fails alone: the others are rendered.
int runRenderBatch(const RenderJob& job, const BatchHooks& hooks);

}  // namespace illum
