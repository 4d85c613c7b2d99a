// SPDX-License-Identifier: MIT
//
// The viewer's keys, in one table: the key handler looks commands up in it, `--actions`
// names keys from it, and `illum view --help` and docs/lecture.md's key table are printed from it
// (a unit test holds that file to it).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace illum {

enum class KeyCommand {
  Program,         // binding.program: the program of that row of kPrograms
  CycleLayout,     // one program -> this | Phong -> Gouraud | Phong | Blinn -> all programs
  Difference,      // the heat map of |program - per-pixel Phong|
  WithDifference,  // the program beside that heat map
  WithLobe,        // the program beside the lobe plot
  CycleTerm,       // all -> ambient -> diffuse -> specular
  Wireframe,
  MarkNonFinite,
  MatchPhong,
  Markers,
  Panel,    // docked panel -> collapsed bar -> hidden
  Present,  // the presentation mode (the panel floating), or back to docked
  Frame,
  ResetCamera,
  OrbitLeft,  // the camera about the scene, by 15 degrees
  OrbitRight,
  OrbitUp,
  OrbitDown,
  ZoomIn,  // by one step of the wheel
  ZoomOut,
  Probe,   // the next left click probes a pixel
  Record,  // start or stop an MP4 recording
  Capture,
  ReloadShaders,
};

// A key with its modifiers, as GLFW reports them (GLFW_KEY_*, GLFW_MOD_*).
struct KeyChord {
  int key = 0;
  int mods = 0;
  bool operator==(const KeyChord& other) const { return key == other.key && mods == other.mods; }
};

struct KeyBinding {
  std::string name;  // as --actions and the help write it: "1", "S", "F12", "Ctrl+R"
  KeyChord chord;
  KeyCommand command;
  int program = -1;  // KeyCommand::Program: the index into kPrograms
  std::string does;
};

// Every binding, number keys first (one per program, up to 9), in the order the help lists them.
const std::vector<KeyBinding>& keyBindings();

// The binding of a name, case-insensitive ("s", "f12", "ctrl+r").
const KeyBinding* keyNamed(std::string_view name);

// The binding a key press triggers; the Ctrl+R row only with Ctrl, the others without it.
const KeyBinding* keyFor(KeyChord chord);

// "  S        one program -> ..." lines, then the mouse, for `illum view --help`.
std::string keyHelpText();

// The README's table: "| key / mouse | does |" rows.
std::string keyMarkdownTable();

}  // namespace illum
