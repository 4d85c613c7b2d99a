// SPDX-License-Identifier: MIT
//
// `illum <command> --help`: each command's own options. The viewer's keys and actions come
// from their tables (keys.h, actions.h), so the help cannot drift from what is accepted.
#include "options.h"

#include "viewer/actions.h"
#include "viewer/keys.h"

namespace illum {
namespace {

const char* const kViewUsage = R"(usage: illum [view] [SCENE] [options]

Opens the viewer on SCENE (a glTF 2.0 file) or the built-in scene. The panel is docked at the
left and the picture drawn beside it, never under it.

options:
  --size WxH       window size                                      (1280x720)
  --ui-scale S     the panel's presentation scale, 0.5 to 3, times the automatic one that
                   follows the window and the monitor                (1)
  --no-panel       start with the panel hidden (H cycles docked, bar, hidden)
  --shader-dir DIR rebuild the programs when DIR's shaders change (and on Ctrl+R)
  --screenshot F   write the window to F after --exit-after-frames frames, then exit
  --exit-after-frames N                                             (3 with --screenshot)
  --actions "A; B; ..."  scripted input, parsed whole before the window opens (a bad
                   action is exit 2, naming its position), run from the first frame:
)";

const char* const kRenderUsage = R"(usage: illum render [SCENE] [options]

Renders frames headless (EGL or OSMesa) to DIR/<model>-<frame, 4 digits>.png.

options:
  --model M        gouraud, phong, blinn, gouraud-blinn, phong-unnormalized or all  (all)
  --size WxH       frame size in pixels, each side up to 16384      (1280x720)
  --frames N       frame i orbits the camera by 360 i / N degrees   (1)
  --out DIR        the output folder, created if missing            (out)
  --backend B      auto, egl or osmesa                              (auto)
  --srgb           encode the frames as sRGB instead of linear
  --shader-dir DIR compile the programs from DIR instead of the built-in shaders
  --max-error E    only the cheapest program within error E (a fraction in (0, 1])
  --video F.mp4    write the frames as one H.264 MP4 instead of PNGs, through the ffmpeg
                   program (exit 1 naming it when it is not installed)
)";

const char* const kExportUsage = R"(usage: illum export-shaders [options]

Writes DIR/<program>.vert and .frag for every program: complete sources, ready to paste.

options:
  --target T       glsl330 or es300                                 (glsl330)
  --out DIR        the output folder                                (out/shaders)
  --lights N       number of point lights compiled in, 1..16        (4)
)";

const char* const kBenchUsage = R"(usage: illum bench [options]

Measures the cost and the error of every program over tessellation, light count and frame
size, and writes bench.csv, highlight.csv, blinn_rule.csv, albedo.csv and targets.csv.

options:
  --quick          the small matrix (about 15 s), as CI runs it
  --out DIR        the output folder                                (out/bench)
)";

}  // namespace

std::string usageFor(CommandLine::Command command) {
  switch (command) {
    case CommandLine::Command::View:
      return kViewUsage + actionsHelpText() + "\nkeys:\n" + keyHelpText();
    case CommandLine::Command::Render:
      return kRenderUsage;
    case CommandLine::Command::ExportShaders:
      return kExportUsage;
    case CommandLine::Command::Bench:
      return kBenchUsage;
    case CommandLine::Command::Compare:
      return compareUsageText();
    default:
      return usageText();
  }
}

namespace {

const char* const kUsageBeforePrograms =
    R"(illum: the Phong illumination model, its Blinn-Phong variant and Gouraud shading

usage:
  illum [view] [SCENE]             open the viewer (the built-in scene without SCENE)
  illum render [SCENE...] [options]  render frames headless to PNG (or EXR)
  illum compare REFERENCE TEST     compare frames (two PNGs or two folders); see
                                   illum compare --help
  illum export-shaders [options]   write each program's GLSL, ready to paste elsewhere
  illum make-assets [--out DIR]    regenerate the lecture scenes (assets/)
  illum bench [--quick] [--out DIR] cost and error of every program (out/bench)

render options:
  --model M        a program below, several (phong,blinn), or all  (all)
  --size WxH       frame size in pixels, each side up to 16384   (1280x720)
  --frames N       orbit the camera about the scene in N frames  (1)
  --out DIR        write DIR/<model>-<frame>.png                 (out)
  --backend B      auto, egl or osmesa                           (auto)
  --srgb           encode the frames as sRGB instead of linear
  --shader-dir DIR compile the programs from DIR instead of the built-in shaders
  --max-error E    render only with the cheapest program (and tessellation of the
                   built-in scene) whose RMSE stays within 255 E levels and whose
                   highlight loss stays within E, as measured on this machine
  --format F       png, png16 (16-bit) or exr (32-bit float, linear)  (png)
  --timings        print the wall time of each phase on stderr

batches and CI (illum render a.gltf b.glb DIR ...: one process, one GL context;
several scenes or a folder write DIR/<scene>/<model>-<frame>.png):
  --shard I/N      render only part I of N of the sorted scenes (I from 1)
  --check GOLDEN   compare each frame with GOLDEN/[<scene>/]<model>.png (with
                   --frames N: <model>-<frame>.png); exit 1 when one is over
  --update         with --check: rewrite the goldens from the frames instead
  --max M, --mean M, --p99 M, --bad-share S, --flip F
                   --check's thresholds, as illum compare's: each given one replaces its
                   figure's default and adds to the rest       (--max 2 --mean 0.01)
  --thresholds-only  only the thresholds given count, no defaults
  --junit FILE     with --check: write JUnit XML, one testcase per frame (and per
                   scene that failed), its folder made as needed
  --report FILE    with --check: write the JSON report there on every run
                   (default: OUT/check-report.json, when a frame fails or errs)
  --video F.mp4    write the frames as one H.264 MP4 instead of PNGs (needs ffmpeg)

view options:
  --size WxH       window size                                   (1280x720)
  --shader-dir DIR rebuild the programs when DIR's shaders change (and on Ctrl+R)
  --screenshot F   write the window to F after --exit-after-frames frames, then exit
  --exit-after-frames N                                          (3 with --screenshot)
  --actions "..."  scripted input, e.g. "key 2; wait 3; screenshot a.png; quit"
                   (every action and key: illum view --help)
  --ui-scale S     the panel's presentation scale, 0.5 to 3         (1)
  --no-panel       start with the panel hidden (H cycles it)

export-shaders options:
  --target T       glsl330, es300, three (three.js) or vulkan    (glsl330)
  --part P         programs: DIR/<program>.vert and .frag (vulkan: and .spv);
                   library: DIR/illum_lighting.glsl, the functions alone  (programs)
  --out DIR        the output folder                             (out/shaders)
  --lights N       number of point lights compiled in, 1..16     (4)

programs (--model, export-shaders, bench, the viewer's number keys in this order):
)";
const char* const kUsageAfterPrograms = R"(
Each command's own options: illum view --help, illum render --help, and so on.
SCENE is a glTF 2.0 file (.gltf or .glb). Exit codes: 0 success, 1 runtime failure,
2 bad input (one line: "illum: error: <file or option>: <what>"), 128 + the signal when
SIGINT or SIGTERM stopped a render at a frame boundary.
)";

}  // namespace

const char* usageText() {
  static const std::string text = [] {
    std::string programs;
    for (const ProgramInfo& program : kPrograms) {
      std::string name(program.name);
      name.resize(std::max<std::size_t>(name.size() + 2, 20), ' ');
      programs +=
          "  " + name + std::string(program.label) +
          (program.evaluation == Evaluation::PerVertex ? ", per vertex\n" : ", per pixel\n");
    }
    return kUsageBeforePrograms + programs + kUsageAfterPrograms;
  }();
  return text.c_str();
}

const char* compareUsageText() {
  return R"(usage: illum compare REFERENCE TEST [options]

Compares two PNGs, or two folders whose PNGs are matched by file name. A pixel's difference
is the largest absolute difference over R, G and B, in 8-bit levels (alpha is ignored).
Per frame it prints the largest difference (max), the mean, the RMSE, the 99th percentile
(p99, nearest rank), the share of pixels more than 2 levels off (bad), and the mean and
weighted median of LDR-FLIP (Andersson et al. 2020; 0 = identical, 1 = as different as it
gets; the values are read as sRGB).

thresholds (a frame passes a figure when it is <= the threshold). Without any, max 2 and
mean 0.01 levels (a Mesa update's rounding, nothing more: two different frames fail); a
given threshold replaces its figure's default and adds to the others; the run prints the
thresholds in effect first:
  --max M          largest difference, in levels 0..255           (2)
  --mean M         mean difference, in levels                      (0.01)
  --p99 M          99th-percentile difference, in levels
  --bad-share S    share of pixels more than 2 levels off, a fraction 0..1
  --flip F         mean LDR-FLIP error, 0..1
  --thresholds-only  only the thresholds given count, no defaults

options:
  --ppd P          FLIP's viewing condition in pixels per degree   (67: a 0.7 m wide
                   4K display seen from 0.7 m; 30 is about a lecture hall's back row)
  --diff DIR       write DIR/<frame>.diff.png, the difference on the viewer's heat scale
                   (black, red, yellow, white at 64 levels), and DIR/<frame>.flip.png,
                   FLIP's error map in magma
  --report FILE    write the figures, thresholds and failures as JSON
  --junit FILE     write JUnit XML, one testcase per frame, for CI systems
  --allow-missing  skip a PNG found in one folder only instead of failing

Exit codes: 0 every frame within every threshold, 1 a frame is not (the output and the
report name the frame and the figure), 2 bad input: an unreadable PNG, frames of different
sizes, a PNG on one side only, a file against a folder, a bad option.
)";
}

}  // namespace illum
