// SPDX-License-Identifier: MIT
//
// `illum view --actions "key 2; wait 3; screenshot a.png; quit"`: scripted input, parsed
// whole before the window opens, so a typo fails at once (exit 2, naming the action's
// position) instead of after the frames before it. No GL, no window: unit-tested and fuzzed.
#pragma once

#include "core/error.h"
#include "lighting/shading_model.h"
#include "viewer/keys.h"

#include <string>
#include <string_view>
#include <vector>

namespace illum {

struct Action {
  enum class Verb {
    Key,          // key NAME: the same handler as the keyboard
    Wait,         // wait N: N frames
    Set,          // set NAME VALUE
    AddLight,     // add-light
    Panel,        // panel on|bar|off
    Tab,          // tab NAME: the panel tab shown
    Probe,        // probe X Y: a click on the window's pixel (X, Y), from its top-left corner
    Resize,       // resize WxH: the window's size, as a user dragging its border
    Reload,       // reload [DIR]
    Save,         // save [FILE]
    Screenshot,   // screenshot [FILE]
    Record,       // record [FILE] starts an MP4; record stop ends it
    Auto,         // auto [E]: the cheapest program within E
    OrbitLights,  // orbit-lights
    Report,       // report: RSS and GL object count to stderr
    Light,        // light I position X Y Z | colour R G B | intensity V | on | off
    Camera,       // camera orbit YAW PITCH | zoom STEPS | pan DX DY | reset
    Pane,         // pane I program NAME: the three-way split's pane I (from 0)
    Quit,
  };
  Verb verb = Verb::Quit;
  const KeyBinding* key = nullptr;           // Key
  ShadingModel model = ShadingModel::Phong;  // Pane
  int count = 0;                             // Wait: frames; Probe: x; Resize: width
  int y = 0;                                 // Probe: y; Resize: height
  std::string name;             // Set: the setting; Panel, Tab: the word; files and folders
  double value = 0.0;           // Set, Auto
  std::vector<double> numbers;  // Light, Camera: the numbers after the word
  bool hasValue = false;        // Auto, and the optional words of the others
  int position = 0;             // 1-based, for messages
  std::string text;             // as written, for messages
  bool interactive = false;     // pushed by a key or the panel, not by --actions
};

// What `set` accepts, in the help's order.
const std::vector<std::string>& settableNames();
// The panel's tabs, in their order.
const std::vector<std::string>& panelTabNames();

// Parses the whole script. An unknown action, key, setting or word, a missing or extra
// argument, or a value that is not a finite number is a BadOption error on --actions:
// "action 3 ('dance'): unknown action".
Expected<std::vector<Action>> parseActions(std::string_view script);

// The help's lines for --actions.
std::string actionsHelpText();

}  // namespace illum
