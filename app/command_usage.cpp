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

}  // namespace illum
