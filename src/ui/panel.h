// SPDX-License-Identifier: MIT
#pragma once

#include "ui/settings.h"

#include <string>

namespace illum {

// What the viewer tells the panel about the frame it drew.
struct PanelInfo {
  std::string frameTime;    // e.g. "scene pass 11.8 ms (CPU wall clock; ...)"
  std::string renderer;     // GL_RENDERER and version
  std::string shaderError;  // the last reload's error, empty when fine
  std::string status;       // the last save or capture
  bool canTessellate = false;
};

// What the panel asks of the viewer this frame.
struct PanelRequests {
  bool reloadShaders = false;
  bool save = false;
  bool capture = false;
  bool resetCamera = false;
  bool frameScene = false;
  bool tessellationChanged = false;
  bool autoPick = false;  // the cheapest program (and tessellation) within settings.autoError
};

// Draws the ImGui panel that edits settings and the scene's materials and lights in place.
PanelRequests drawPanel(ViewerSettings& settings, Scene& scene, const PanelInfo& info);

// The heat map's colour for t in 0..1, the same ramp as shaders/present.frag.
glm::vec3 heatColor(float t);

}  // namespace illum
