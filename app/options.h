// SPDX-License-Identifier: MIT
//
// The command line of docs/model.md, section 8, parsed into plain structs.
#pragma once

#include "bench/bench.h"
#include "core/error.h"
#include "headless/headless.h"
#include "image/compare.h"
#include "lighting/shading_model.h"
#include "render/export_shaders.h"
#include "render/render_job.h"
#include "viewer/viewer.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace illum {

struct ViewOptions {
  std::optional<std::filesystem::path> scene;
  ViewerOptions viewer;
};

// illum compare REFERENCE TEST [options]
struct CompareJob {
  std::filesystem::path reference, test;
  CompareOptions options;
  std::optional<std::filesystem::path> report;  // --report FILE.json
  std::optional<std::filesystem::path> junit;   // --junit FILE.xml
  bool thresholdsOnly = false;                  // the given thresholds alone, no defaults
};

struct CommandLine {
  enum class Command { View, Render, ExportShaders, MakeAssets, Bench, Compare, Help, Version };
  Command command = Command::View;
  RenderJob render;
  ExportJob exportShaders;
  ViewOptions view;
  std::filesystem::path assetsOut = "assets";  // make-assets --out
  BenchJob bench;
  CompareJob compare;
  // With Help: the command whose --help was asked (View also for a bare `illum --help`,
  // which prints the general usage; see usageFor).
  Command helpTopic = Command::Help;
};

// Never prints or exits; a bad argument comes back as a BadOption Error naming it.
Expected<CommandLine> parseCommandLine(const std::vector<std::string>& arguments);

// The error of a bad command-line value: exit 2, one line naming the option.
Error badOption(const std::string& option, const std::string& message);

// "WxH" with both sides in 1..kMaxFrameSide.
Expected<std::pair<int, int>> parseSize(const std::string& text);

// "I/N" with 1 <= I <= N: the 1-based index a CI matrix lists (GitHub's strategy.matrix).
Expected<Shard> parseShard(const std::string& text);

// `illum --help`: the commands, the programs and the exit codes.
std::string usageText();
// `illum <command> --help`: that command's options (the general usage for Help), from the
// command's option table (option_table.h).
std::string usageFor(CommandLine::Command command);

}  // namespace illum
