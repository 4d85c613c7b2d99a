// SPDX-License-Identifier: MIT
#include "viewer/keys.h"

#include "lighting/shading_model.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>

namespace illum {
namespace {

std::string lowered(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The mouse is no key, but the help and the README list it with them.
const char* const kMouseRows[][2] = {
    {"left click",
     "after P (or the probe tab's check box): probe that pixel, numbers in the panel"},
    {"left drag", "orbit; on a light marker, move the light in the view plane"},
    {"right or middle drag", "pan"},
    {"wheel", "zoom"},
};

}  // namespace

const std::vector<KeyBinding>& keyBindings() {
  static const std::vector<KeyBinding> bindings = [] {
    std::vector<KeyBinding> rows;
    for (std::size_t i = 0; i < kPrograms.size() && i < 9; ++i)
      rows.push_back({std::to_string(i + 1),
                      {GLFW_KEY_1 + int(i), 0},
                      KeyCommand::Program,
                      int(i),
                      std::string(kPrograms[i].label)});
    const auto row = [&rows](const char* name, int key, int mods, KeyCommand command,
                             const char* does) {
      rows.push_back({name, {key, mods}, command, -1, does});
    };
    row("S", GLFW_KEY_S, 0, KeyCommand::CycleLayout,
        "views: one program -> this program | Phong -> Gouraud | Phong | Blinn -> all programs");
    row("D", GLFW_KEY_D, 0, KeyCommand::Difference,
        "difference from per-pixel Phong, as a heat map (toggle)");
    row("E", GLFW_KEY_E, 0, KeyCommand::WithDifference,
        "this program beside its error: its difference from per-pixel Phong (toggle)");
    row("B", GLFW_KEY_B, 0, KeyCommand::WithLobe, "this program beside the lobe plot (toggle)");
    row("T", GLFW_KEY_T, 0, KeyCommand::CycleTerm, "terms: all -> ambient -> diffuse -> specular");
    row("W", GLFW_KEY_W, 0, KeyCommand::Wireframe, "wireframe overlay");
    row("N", GLFW_KEY_N, 0, KeyCommand::MarkNonFinite, "paint NaN and Inf pixels magenta");
    row("M", GLFW_KEY_M, 0, KeyCommand::MatchPhong, "\"match Phong\": the Blinn programs use 4n");
    row("L", GLFW_KEY_L, 0, KeyCommand::Markers,
        "light markers (arrows at the edge for lights out of view)");
    row("H", GLFW_KEY_H, 0, KeyCommand::Panel, "panel: docked -> a thin bar -> hidden");
    row("F5", GLFW_KEY_F5, 0, KeyCommand::Present,
        "present: the picture fills the window, captioned, the panel floats over it (again: "
        "docked)");
    row("P", GLFW_KEY_P, 0, KeyCommand::Probe,
        "probe: the next left click shows that pixel's numbers");
    row("F", GLFW_KEY_F, 0, KeyCommand::Frame, "frame the scene's bounding box tightly");
    row("R", GLFW_KEY_R, 0, KeyCommand::ResetCamera, "reset to the scene's camera");
    row("Left", GLFW_KEY_LEFT, 0, KeyCommand::OrbitLeft,
        "the scene turns 15 degrees left (camera orbit 15 0)");
    row("Right", GLFW_KEY_RIGHT, 0, KeyCommand::OrbitRight,
        "the scene turns 15 degrees right (camera orbit -15 0)");
    row("Up", GLFW_KEY_UP, 0, KeyCommand::OrbitUp, "the eye rises 15 degrees (camera orbit 0 15)");
    row("Down", GLFW_KEY_DOWN, 0, KeyCommand::OrbitDown,
        "the eye sinks 15 degrees (camera orbit 0 -15)");
    row("=", GLFW_KEY_EQUAL, 0, KeyCommand::ZoomIn,
        "zoom in a step, as the wheel does (camera zoom 1)");
    row("-", GLFW_KEY_MINUS, 0, KeyCommand::ZoomOut, "zoom out a step (camera zoom -1)");
    row("V", GLFW_KEY_V, 0, KeyCommand::Record,
        "record the window to the first free illum-recording-N.mp4, again to stop (needs ffmpeg)");
    row("F12", GLFW_KEY_F12, 0, KeyCommand::Capture,
        "capture the window to the first free illum-capture-N.png");
    row("Ctrl+R", GLFW_KEY_R, GLFW_MOD_CONTROL, KeyCommand::ReloadShaders,
        "reload the shaders (also automatic, within a second of a change in the shader folder)");
    return rows;
  }();
  return bindings;
}

const KeyBinding* keyNamed(std::string_view name) {
  const std::string wanted = lowered(name);
  for (const KeyBinding& binding : keyBindings())
    if (lowered(binding.name) == wanted) return &binding;
  return nullptr;
}

const KeyBinding* keyFor(KeyChord chord) {
  // Shift, Caps Lock and Num Lock do not change what a key does; Ctrl does.
  chord.mods &= GLFW_MOD_CONTROL;
  for (const KeyBinding& binding : keyBindings())
    if (binding.chord == chord) return &binding;
  return nullptr;
}

std::string keyHelpText() {
  std::string text;
  const auto line = [&text](const std::string& name, const std::string& does) {
    std::string padded = "  " + name;
    padded.resize(std::max<std::size_t>(padded.size() + 2, 23), ' ');
    text += padded + does + "\n";
  };
  for (const KeyBinding& binding : keyBindings())
    line(binding.name,
         binding.command == KeyCommand::Program ? "program: " + binding.does : binding.does);
  for (const auto& mouse : kMouseRows) line(mouse[0], mouse[1]);
  return text;
}

std::string keyMarkdownTable() {
  const auto escaped = [](const std::string& cell) {  // a '|' would end the table's cell
    std::string out;
    for (char c : cell) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  std::string text = "| key / mouse | does |\n|---|---|\n";
  for (const KeyBinding& binding : keyBindings())
    text += "| `" + binding.name + "` | " +
            escaped(binding.command == KeyCommand::Program ? "program: " + binding.does
                                                           : binding.does) +
            " |\n";
  for (const auto& mouse : kMouseRows)
    text += std::string("| ") + mouse[0] + " | " + mouse[1] + " |\n";
  return text;
}

}  // namespace illum
