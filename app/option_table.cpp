// SPDX-License-Identifier: MIT
#include "option_table.h"

#include "option_values.h"
#include "render_options.h"

#include "core/decimal.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace illum {
namespace {

std::string programsList() {
  std::string list;
  for (const ProgramInfo& program : kPrograms) list += "`" + std::string(program.name) + "`, ";
  return list;
}

std::vector<OptionRow> viewRows() {
  return {
      {"--size", "WxH", "window size in screen units, each side 1 to 16384", "1280x720",
       [](CommandLine& line, const std::string& text) {
         return store(parseSize(text), [&](std::pair<int, int> size) {
           std::tie(line.view.viewer.width, line.view.viewer.height) = size;
         });
       }},
      {"--ui-scale", "S",
       "the panel's presentation scale, 0.5 to 3, times the automatic one that follows the window "
       "and the monitor",
       "1",
       [](CommandLine& line, const std::string& text) {
         return store(number("--ui-scale", text, 0.5, 3.0, "a scale from 0.5 to 3"),
                      [&](double scale) { line.view.viewer.uiScale = float(scale); });
       }},
      {"--no-panel", "", "start with the panel hidden (`H` cycles docked, bar, hidden)", "",
       [](CommandLine& line, const std::string&) {
         line.view.viewer.showPanel = false;
         return success();
       }},
      {"--shader-dir", "DIR", "rebuild the programs when DIR's shaders change (and on Ctrl+R)",
       "the checkout's `shaders/`",
       [](CommandLine& line, const std::string& text) {
         return store(existingFolder("--shader-dir", text),
                      [&](std::filesystem::path dir) { line.view.viewer.shaderDir = dir; });
       }},
      {"--screenshot", "FILE",
       "write the window to FILE after `--exit-after-frames` frames, then exit", "",
       [](CommandLine& line, const std::string& text) {
         return store(nonEmpty("--screenshot", text, "a file name"),
                      [&](std::filesystem::path file) { line.view.viewer.screenshot = file; });
       }},
      {"--exit-after-frames", "N", "exit after N frames, 1 to 100000", "3 with `--screenshot`",
       [](CommandLine& line, const std::string& text) {
         return store(wholeNumber("--exit-after-frames", text, 1, kMaxFrames),
                      [&](int frames) { line.view.viewer.exitAfterFrames = frames; });
       }},
      {"--actions", "\"A; B; ...\"",
       "scripted input, e.g. `\"key 2; wait 3; screenshot a.png; quit\"`, parsed whole before "
       "the window opens (a bad action is exit 2, naming its position) and run from the first "
       "frame; every action and key: `illum view --help`",
       "",
       [](CommandLine& line, const std::string& text) {
         return store(parseActions(text),
                      [&](std::vector<Action> actions) { line.view.viewer.actions = actions; });
       }},
  };
}

std::vector<OptionRow> renderVideoRows();
std::vector<OptionRow> renderCheckRows();

std::vector<OptionRow> renderRows() {
  std::vector<OptionRow> rows = {
      {"--model", "M",
       programsList() + "a list of them (`phong,blinn`: each once, in the order given) or `all`",
       "all",
       [](CommandLine& line, const std::string& text) {
         return store(parseModels(text), [&](auto models) { line.render.models = models; });
       }},
      {"--size", "WxH", "frame size in pixels, each side 1 to 16384 (and within the GL's limit)",
       "1280x720",
       [](CommandLine& line, const std::string& text) {
         return store(parseSize(text), [&](std::pair<int, int> size) {
           std::tie(line.render.width, line.render.height) = size;
         });
       }},
      {"--frames", "N",
       "1 to 100000; frame 0 uses the scene's camera, frame i orbits it about the bounding-box "
       "centre, around +Y, by 360 i / N degrees",
       "1",
       [](CommandLine& line, const std::string& text) {
         return store(wholeNumber("--frames", text, 1, kMaxFrames),
                      [&](int frames) { line.render.frames = frames; });
       }},
      {"--out", "DIR",
       "the output folder, made when needed: `DIR/<model>-<frame, 4 digits>.png`, and "
       "`DIR/<scene>/...` for a batch",
       "out",
       [](CommandLine& line, const std::string& text) {
         return store(nonEmpty("--out", text, "a folder"),
                      [&](std::filesystem::path out) { line.render.out = out; });
       }},
      {"--backend", "B",
       "`auto` (an EGL device, then EGL surfaceless, then OSMesa), `egl` or `osmesa`", "auto",
       [](CommandLine& line, const std::string& text) {
         const auto backend = backendNamed(text);
         if (!backend)
           return Status(badOption(
               "--backend", "unknown backend '" + text + "' (expected auto, egl or osmesa)"));
         line.render.backend = *backend;
         return success();
       }},
      {"--srgb", "", "encode the frames as sRGB instead of linear `round(255 clamp(I_out))`", "",
       [](CommandLine& line, const std::string&) {
         line.render.srgb = true;
         return success();
       }},
      {"--format", "F",
       "`png` (8-bit), `png16` (16-bit, from a float target: no 8-bit rounding) or `exr` (32-bit "
       "float, linear, unclamped; needs OpenEXR)",
       "png",
       [](CommandLine& line, const std::string& text) {
         for (const auto& [name, format] :
              {std::pair{"png", FrameFormat::Png}, std::pair{"png16", FrameFormat::Png16},
               std::pair{"exr", FrameFormat::Exr}})
           if (text == name) {
             line.render.format = format;
             return success();
           }
         return Status(
             badOption("--format", "unknown format '" + text + "' (expected png, png16 or exr)"));
       }},
      {"--shader-dir", "DIR", "compile the programs from DIR instead of the built-in shaders", "",
       [](CommandLine& line, const std::string& text) {
         return store(existingFolder("--shader-dir", text),
                      [&](std::filesystem::path dir) { line.render.shaderDir = dir; });
       }},
      {"--max-error", "E",
       "0 < E <= 1: render only with the cheapest program (and, for the built-in scene, "
       "tessellation) whose RMSE stays within 255 E levels and unclamped error within E of "
       "each material's reference, measured on this scene",
       "",
       [](CommandLine& line, const std::string& text) {
         const double fraction = decimalNumber(text).value_or(0.0);
         if (!(fraction > 0.0 && fraction <= 1.0))
           return Status(badOption("--max-error",
                                   "expected a fraction in (0, 1], e.g. 0.01 for RMSE within "
                                   "2.55 levels and 1% unclamped error, got '" +
                                       text + "'"));
         line.render.maxError = fraction;
         return success();
       }},
  };
  for (OptionRow& row : renderVideoRows()) rows.push_back(std::move(row));
  for (OptionRow& row : renderCheckRows()) rows.push_back(std::move(row));
  return rows;
}

// --video and its timing, --timings, --shard.
std::vector<OptionRow> renderVideoRows() {
  return {
      {"--video", "FILE.mp4",
       "write the frames as one H.264 MP4 instead of PNGs, through the `ffmpeg` program (exit 3 "
       "naming it when it is not installed); with more than one program, each program's orbit "
       "is captioned with its name",
       "",
       [](CommandLine& line, const std::string& text) {
         if (std::filesystem::path(text).extension() != ".mp4")
           return Status(
               badOption("--video", "expected a file name ending in .mp4, got '" + text + "'"));
         line.render.video = text;
         return success();
       }},
      {"--fps", "N",
       "with `--video`, its frame rate, 1 to 120: `--frames 240 --fps 30` is an 8-second orbit",
       "30",
       [](CommandLine& line, const std::string& text) {
         return store(wholeNumber("--fps", text, 1, 120), [&](int fps) { line.render.fps = fps; });
       }},
      {"--seconds", "S",
       "with `--video`, its length in seconds, 0.1 to 3600, instead of `--frames`: the orbit "
       "then has S times the frame rate frames",
       "",
       [](CommandLine& line, const std::string& text) {
         return store(
             number("--seconds", text, 0.1, 3600.0, "a number of seconds from 0.1 to 3600"),
             [&](double seconds) { line.render.seconds = seconds; });
       }},
      {"--timings", "",
       "after the run, a line per phase on stderr: start-up, context, scene load, pick "
       "(--max-error), compile, draw, "
       "readback, encode, write, check, total",
       "",
       [](CommandLine& line, const std::string&) {
         line.render.timings = true;
         return success();
       }},
      {"--shard", "I/N",
       "1 <= I <= N <= 100000: only part I of N of the sorted scenes (I from 1, as a CI matrix "
       "counts)",
       "",
       [](CommandLine& line, const std::string& text) {
         return store(parseShard(text), [&](Shard shard) { line.render.shard = shard; });
       }},
  };
}

// --check and what goes with it: the goldens, the thresholds, the reports.
std::vector<OptionRow> renderCheckRows() {
  std::vector<OptionRow> rows = {
      {"--check", "GOLDEN_DIR",
       "compare each frame with `GOLDEN_DIR/[<scene>/]<model>.png` (`<model>-<frame>.png` with "
       "`--frames`); exit 1 when one is over a threshold",
       "",
       [](CommandLine& line, const std::string& text) {
         return store(nonEmpty("--check", text, "a folder"),
                      [&](std::filesystem::path dir) { checkOf(line).goldenDir = dir; });
       }},
      {"--update", "",
       "with `--check`: write the goldens and their manifest from the frames instead of comparing",
       "",
       [](CommandLine& line, const std::string&) {
         checkOf(line).update = true;
         return success();
       }},
      {"--update-missing", "",
       "with `--check`: write only the goldens that do not exist yet, leaving every other golden "
       "and the manifest as they are",
       "",
       [](CommandLine& line, const std::string&) {
         checkOf(line).update = true;
         checkOf(line).onlyMissing = true;
         return success();
       }},
  };
  for (OptionRow& row :
       thresholdRows("with `--check`: ", [](CommandLine& line) -> CompareThresholds& {
         return checkOf(line).thresholds;
       }))
    rows.push_back(std::move(row));
  rows.push_back({"--ppd", "P",
                  "with `--check`: FLIP's viewing condition in pixels per degree, as for `illum "
                  "compare`",
                  "67", [](CommandLine& line, const std::string& text) {
                    return store(number("--ppd", text, 1e-3, 1e4, "pixels per degree, above 0"),
                                 [&](double ppd) { checkOf(line).pixelsPerDegree = ppd; });
                  }});
  rows.push_back({"--thresholds-only", "",
                  "with `--check`: only the thresholds given count, not the defaults or the "
                  "goldens' manifest",
                  "", [](CommandLine& line, const std::string&) {
                    checkOf(line).thresholdsOnly = true;
                    return success();
                  }});
  rows.push_back(
      {"--junit", "FILE",
       "with `--check`: JUnit XML, one testcase per frame and per scene that failed, written on "
       "every run (its folder made when needed)",
       "", [](CommandLine& line, const std::string& text) {
         return store(nonEmpty("--junit", text, "a file name"),
                      [&](std::filesystem::path file) { checkOf(line).junit = file; });
       }});
  rows.push_back({"--report", "FILE", "with `--check`: the JSON report, written there on every run",
                  "`OUT/check-report.json`, on every run",
                  [](CommandLine& line, const std::string& text) {
                    return store(nonEmpty("--report", text, "a file name"),
                                 [&](std::filesystem::path file) { checkOf(line).report = file; });
                  }});
  return rows;
}

std::vector<OptionRow> compareRows() {
  std::vector<OptionRow> rows = thresholdRows(
      "", [](CommandLine& line) -> CompareThresholds& { return line.compare.options.thresholds; });
  const auto path = [](const char* option,
                       std::optional<std::filesystem::path> CompareJob::*field) {
    return [=](CommandLine& line, const std::string& text) {
      return store(nonEmpty(option, text, "a path"),
                   [&](std::filesystem::path file) { line.compare.*field = file; });
    };
  };
  std::vector<OptionRow> more = {
      {"--thresholds-only", "", "only the thresholds given count, not the defaults", "",
       [](CommandLine& line, const std::string&) {
         line.compare.thresholdsOnly = true;
         return success();
       }},
      {"--ppd", "P",
       "FLIP's viewing condition in pixels per degree: 67 is a 0.7 m wide 4K display seen from "
       "0.7 m, 30 about a lecture hall's back row",
       "67",
       [](CommandLine& line, const std::string& text) {
         return store(number("--ppd", text, 1e-3, 1e4, "pixels per degree, above 0"),
                      [&](double ppd) { line.compare.options.pixelsPerDegree = ppd; });
       }},
      {"--diff", "DIR",
       "write `DIR/<frame>.diff.png` (the difference on a heat scale whose top is the frame's "
       "largest difference, printed on the image), `DIR/<frame>.flip.png` (FLIP's error map in "
       "magma) and `DIR/<frame>.compare.png` (reference, test and difference side by side)",
       "",
       [](CommandLine& line, const std::string& text) {
         return store(nonEmpty("--diff", text, "a path"),
                      [&](std::filesystem::path dir) { line.compare.options.diffDir = dir; });
       }},
      {"--report", "FILE", "write the figures, thresholds and failures as JSON", "",
       path("--report", &CompareJob::report)},
      {"--junit", "FILE", "write JUnit XML, one testcase per frame", "",
       path("--junit", &CompareJob::junit)},
      {"--allow-missing", "", "skip a PNG found in one folder only instead of failing", "",
       [](CommandLine& line, const std::string&) {
         line.compare.options.allowMissing = true;
         return success();
       }},
  };
  rows.insert(rows.end(), more.begin(), more.end());
  return rows;
}

std::vector<OptionRow> exportRows() {
  return {
      {"--target", "T",
       "`glsl330`, `es300` (WebGL2, Babylon.js), `three` (three.js ShaderMaterial or "
       "RawShaderMaterial), `playcanvas` (a PlayCanvas ShaderMaterial), `vulkan` (GLSL 450 "
       "and SPIR-V), or `npm`: all of them as an npm package folder (`illum-shaders`)",
       "glsl330",
       [](CommandLine& line, const std::string& text) {
         line.exportShaders.npmPackage = text == "npm";
         if (line.exportShaders.npmPackage) return success();
         for (GlslTarget target : {GlslTarget::Glsl330, GlslTarget::Es300, GlslTarget::Three,
                                   GlslTarget::Vulkan, GlslTarget::PlayCanvas})
           if (text == targetName(target)) {
             line.exportShaders.target = target;
             return success();
           }
         return Status(badOption("--target", "unknown target '" + text +
                                                 "' (expected glsl330, es300, three, playcanvas, "
                                                 "vulkan or npm)"));
       }},
      {"--part", "P",
       "`programs`: `DIR/<program>.vert` and `.frag` for every program (vulkan: and `.spv`, and "
       "`illum_uniforms.h`, the uniform block as a C struct); "
       "`library`: `DIR/illum_lighting.glsl`, the lighting functions alone",
       "programs",
       [](CommandLine& line, const std::string& text) {
         if (text != "programs" && text != "library")
           return Status(
               badOption("--part", "unknown part '" + text + "' (expected programs or library)"));
         line.exportShaders.part = text == "library" ? ExportPart::Library : ExportPart::Programs;
         return success();
       }},
      {"--out", "DIR", "the output folder", "out/shaders",
       [](CommandLine& line, const std::string& text) {
         return store(nonEmpty("--out", text, "a folder"),
                      [&](std::filesystem::path out) { line.exportShaders.out = out; });
       }},
      {"--lights", "N", "the number of point lights compiled in (`ILLUM_LIGHT_COUNT`), 1 to 16",
       "4",
       [](CommandLine& line, const std::string& text) {
         return store(wholeNumber("--lights", text, 1, 16),
                      [&](int count) { line.exportShaders.lightCount = count; });
       }},
  };
}

std::vector<CommandRow> buildCommandTable() {
  using Command = CommandLine::Command;
  return {
      {Command::View, "view", "illum [view] [SCENE] [options]",
       "open the viewer on SCENE (a glTF 2.0 file) or the built-in scene",
       "Opens the viewer on SCENE (a glTF 2.0 file) or the built-in scene. The panel is docked at "
       "the left and the picture drawn beside it, never under it. On a machine without a "
       "display, run it under `xvfb-run -a illum ...`.",
       viewRows()},
      {Command::Render, "render", "illum render [SCENE...] [options]",
       "render frames headless to PNG (or EXR): scene files or folders of them",
       "Renders frames headless (EGL or OSMesa) to `OUT/<model>-<frame>.png`. Several scenes, or "
       "folders of them, are one batch in one process: `OUT/<scene>/<model>-<frame>.png`. "
       "Without SCENE, the built-in scene.",
       renderRows()},
      {Command::Compare, "compare", "illum compare REFERENCE TEST [options]",
       "compare frames: two PNGs, or two folders matched by file name",
       "Compares two PNGs, or two folders whose PNGs are matched by file name. A pixel's "
       "difference is the largest absolute difference over R, G and B, in 8-bit levels (alpha "
       "is ignored). Per frame it prints the largest difference (max), the mean, the RMSE, the "
       "99th percentile (p99), the share of pixels more than 2 levels off (bad), and the mean "
       "and weighted median of LDR-FLIP (0 = identical, 1 = as different as it gets; the values "
       "are read as sRGB). A frame passes a figure when it is at most the threshold. Without "
       "any, `--max 2 --mean 0.01` apply, so two different frames fail; a threshold given "
       "replaces its own default and keeps the others. The summary names the thresholds in "
       "effect.",
       compareRows()},
      {Command::ExportShaders, "export-shaders", "illum export-shaders [options]",
       "write each program's GLSL, ready to paste elsewhere",
       "Writes every program's complete GLSL (or the lighting library alone) for the target, "
       "ready to paste into another app or engine.",
       exportRows()},
      {Command::Bench,
       "bench",
       "illum bench [SCENE] [options]",
       "cost and error of every program (`out/bench`)",
       "Measures the cost and the error of every program over tessellation, light count and "
       "frame size, and writes `bench.csv`, `highlight.csv`, `blinn_rule.csv`, `albedo.csv` and "
       "`targets.csv`. Given a SCENE (a glTF file) or `--built-in`, it measures that scene "
       "instead, as `--max-error` does: every program against each material's reference, and "
       "writes `STEM.csv` and the chart `STEM-error-vs-cost.svg`.",
       {{"--quick", "", "the small matrix (about 15 s), as CI runs it", "",
         [](CommandLine& line, const std::string&) {
           line.bench.quick = true;
           return success();
         }},
        {"--out", "DIR", "the output folder", "out/bench",
         [](CommandLine& line, const std::string& text) {
           return store(nonEmpty("--out", text, "a folder"),
                        [&](std::filesystem::path out) { line.bench.out = out; });
         }},
        {"--built-in", "", "chart the built-in scene, at 1, 2, 4 and 8 times its spheres' segments",
         "",
         [](CommandLine& line, const std::string&) {
           line.bench.builtInScene = true;
           return success();
         }},
        {"--size", "WxH", "the scene chart's frame size", "640x360",
         [](CommandLine& line, const std::string& text) {
           return store(parseSize(text), [&](std::pair<int, int> size) {
             std::tie(line.bench.width, line.bench.height) = size;
           });
         }},
        {"--srgb", "", "the scene chart's RMSE in sRGB levels instead of linear", "",
         [](CommandLine& line, const std::string&) {
           line.bench.srgb = true;
           return success();
         }}}},
      {Command::MakeAssets,
       "make-assets",
       "illum make-assets [options]",
       "regenerate the lecture scenes (`assets/`)",
       "Writes the lecture scenes and their README.md, byte for byte as committed in `assets/`.",
       {{"--out", "DIR", "the output folder", "assets",
         [](CommandLine& line, const std::string& text) {
           return store(nonEmpty("--out", text, "a folder"),
                        [&](std::filesystem::path out) { line.assetsOut = out; });
         }}}},
  };
}

}  // namespace

const std::vector<CommandRow>& commandTable() {
  static const std::vector<CommandRow> table = buildCommandTable();
  return table;
}

const CommandRow& commandRow(CommandLine::Command command) {
  for (const CommandRow& row : commandTable())
    if (row.command == command) return row;
  return commandTable().front();
}

const OptionRow* findOption(const CommandRow& command, const std::string& name) {
  for (const OptionRow& row : command.options)
    if (row.name == name) return &row;
  return nullptr;
}

}  // namespace illum
