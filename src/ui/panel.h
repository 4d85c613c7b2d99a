// SPDX-License-Identifier: MIT
#pragma once

#include "reference/probe.h"
#include "ui/heat_ramp.h"
#include "ui/lobe_plot.h"
#include "ui/settings.h"

#include <imgui.h>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace illum {

// What the viewer tells the panel about the frame it drew.
struct PanelInfo {
  std::string frameRate;    // e.g. "60 fps, 16.7 ms a frame"
  std::string frameTime;    // the scene pass: GL timer or CPU wall clock, and which
  std::string renderer;     // GL_RENDERER and version
  std::string shaderError;  // the last reload's error, empty when fine
  std::string status;       // the last save, capture or recording
  std::string writeError;   // a save, capture or recording just refused or failed
  bool canTessellate = false;
  bool recording = false;
  std::optional<reference::Probe> probe;  // the last probed pixel
};

// What the panel asks of the viewer this frame.
struct PanelRequests {
  bool reloadShaders = false;
  bool save = false;
  bool capture = false;
  bool record = false;  // start or stop a recording
  bool resetCamera = false;
  bool frameScene = false;
  bool tessellationChanged = false;
  bool autoPick = false;  // the cheapest program (and tessellation) within settings.autoError
  bool uiScaleChanged = false;
  // Presenting, the folded panel's title bar (x0, y0, x1, y1, window units): what the
  // captions under it move below.
  std::optional<ImVec4> foldedBar;
};

// Draws the panel in the rectangle the layout gives it (ImGui units from the top left):
// docked, it edits settings and the scene's materials and lights in place, in tabs; as a
// bar, it shows one line.
PanelRequests drawPanel(ViewerSettings& settings, Scene& scene, const PanelInfo& info, float x,
                        float y, float width, float height);

// The tabs other than the first (panel_tabs.cpp).
bool lightsTab(ViewerSettings& settings, Scene& scene);
void lobeTab(ViewerSettings& settings, const Scene& scene, const PanelInfo& info);
// The lobe plot's input from the settings, the edited material and the probe, which it
// follows while lobeFromProbe is set: it then writes the probe's incidence into settings. The
// panel's tab and the viewer's lobe pane both draw it.
LobePlotInput lobePlotFollowingProbe(ViewerSettings& settings, const Scene& scene,
                                     const PanelInfo& info);
// The probe the plot can follow: one that hit the scene under at least one light.
const reference::Probe* probeForLobe(const PanelInfo& info);
void probeTab(ViewerSettings& settings, const PanelInfo& info);
void frameTab(ViewerSettings& settings, const PanelInfo& info, PanelRequests& requests);

// Widgets the tabs share: each notes its label for the no-clipped-label test.
// A slider whose value, `format` at its widest `widest`, always fits inside it.
bool slider(const char* label, float& value, float min, float max, const char* format,
            const char* widest, int flags = 0);
bool sliderDouble(const char* label, double& value, float min, float max, int flags = 0);
bool colorEdit(const char* label, glm::dvec3& color);
bool dragDouble3(const char* label, glm::dvec3& value, float speed);
bool checkbox(const char* label, bool& value);
bool button(const char* label);
void text(const char* format, ...);
// Text wrapped at the panel's edge, in `color` if given.
void wrappedText(const char* line, std::optional<ImVec4> color = std::nullopt);
// `text` broken into lines at spaces, none wider than `width` at `size` (a single word wider
// than that is cut where it must be), and the widest word (the whole text where it fits).
struct WrappedWords {
  std::string text;
  float longestWord = 0.0f;
};
WrappedWords wrapWords(const ImFont* font, float size, std::string_view text, float width);
// Rectangles already drawn on (x0, y0, x1, y1). `place` returns where a label of `size`, wanted
// at `at`, goes: there, or moved by whole steps of `step` until it covers none of them; the
// spot is then taken too. Pure, for the tests.
struct TakenRects {
  std::vector<glm::vec4> rects;
  glm::vec2 place(glm::vec2 at, glm::vec2 size, glm::vec2 step);
};

// Puts the next item of `width` on this line if it fits, else on the next.
void sameLineIfFits(float width);

// That ramp, 0 at the left, as a bar of width x height from origin (screen pixels).
void drawHeatBar(ImDrawList* draw, ImVec2 origin, float width, float height);

}  // namespace illum
