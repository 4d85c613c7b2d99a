// SPDX-License-Identifier: MIT
//
// What the viewer's panel edits: plain values the viewer owns. The panel owns no GL objects.
#pragma once

#include "lighting/lighting.h"
#include "lighting/shading_model.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace illum {

struct Scene;

// Pair: the current program beside per-pixel Phong (Gouraud beside it when Phong is current).
// Grid: every program. WithDifference: the current program beside its difference from Phong.
// WithLobe: the current program beside the lobe plot, drawn large.
enum class Layout { Single, Pair, SideBySide, Grid, Difference, WithDifference, WithLobe };
inline constexpr int kLayoutCount = 7;
static_assert(kLayoutCount == int(Layout::WithLobe) + 1, "a layout the panel's list would miss");
enum class Term { All, Ambient, Diffuse, Specular };
// Docked at the left, beside the scene; a one-line bar across the top; or hidden. The scene
// is drawn in what the panel leaves, never under it. Floating is the presentation mode: the
// picture fills the window, captioned, and the panel floats over it, movable and collapsible.
enum class PanelMode { Docked, Bar, Hidden, Floating };
// The panel's tabs; the first holds the main controls and fits 1280x720 without scrolling.
enum class PanelTab { Scene, Lights, Lobe, Probe, Frame };

struct LightState {
  bool enabled = true;
  bool orbiting = false;
  double orbitSpeed = 0.6;  // radians per second, about the scene's vertical axis
};

// The side-by-side view is the lecture notes' Figure 1, left to right. The grid shows every
// program, in kPrograms' order.
inline constexpr std::array<ShadingModel, 3> kSideBySideModels = {
    ShadingModel::Gouraud, ShadingModel::Phong, ShadingModel::Blinn};

struct ViewerSettings {
  ShadingModel model = ShadingModel::Phong;
  Layout layout = Layout::Single;
  Term term = Term::All;
  bool wireframe = false;
  bool markNonFinite = false;
  PanelMode panel = PanelMode::Docked;
  std::optional<bool> floatingFolded;  // presenting: whether the floating panel is folded
  std::optional<PanelTab> selectTab;   // set to switch tabs; the panel clears it
  float uiScale = 1.0f;                // the presentation scale, times the automatic one
  bool paneTimes = false;              // each pane's caption shows its frame time
  bool paneErrors = false;             // ... and its RMSE against per-pixel Phong
  // The live frame rate and pass times in the panel; off, a screenshot of the same state is
  // the same bytes each time (the docs' pictures).
  bool showTimings = true;
  bool probeArmed = false;  // the next left click probes (P)
  // The lobe plot: the angle of incidence in degrees, taken from the probe when it has one.
  float incidenceDegrees = 45.0f;
  bool lobeFromProbe = false;  // set by a probe, cleared by the incidence slider
  bool lobeLogScale = false;
  bool lobeAcross = false;      // the cut across the plane of incidence, through R
  bool lobeFixedScale = false;  // the outer ring stays at lobeTop rather than the higher peak
  float lobeTop = 20.0f;
  bool showMarkers = true;
  bool keepConstraint = false;  // hold k_d + k_s <= 1 while editing
  bool matchPhong = false;      // Blinn programs use 4n (f_B(4n) = f_P(n))
  float differenceScale = 0.25f;
  float exposureStops = 0.0f;  // the picture times 2^stops before the clamp, -8 to 8
  bool markOverOne = false;    // values the clamp cuts (a channel above 1) in cyan
  int material = 0;            // the one the sliders edit
  float tessellation = 1.0f;   // built-in scene only: multiplies every sphere's segments
  float autoError = 0.01f;     // the bound of the "auto" choice, as for --max-error
  std::vector<LightState> lights;
  // What the three-way split shows, left to right (or top to bottom); `pane I program NAME`.
  std::array<ShadingModel, 3> sideBySide = kSideBySideModels;
  int splitPane = 0;     // the pane whose program the panel's split controls show
  std::string savePath;  // empty: the first free illum-scene-N.gltf
};

// The scene as the programs should draw it under these settings: disabled lights removed,
// one term isolated, the Blinn exponent matched to Phong's. The copy has no meshes; the
// renderer draws those it uploaded.
Scene sceneToDraw(const Scene& scene, const ViewerSettings& settings, ShadingModel model);

// What a pane of `model` shows beyond the program's name, as its caption says it: the
// exponent the edited material is drawn with ("n = 256 (4n)" under "match Phong"), "not
// normalized", and the one term shown. Empty when all of it is the default.
std::string paneState(const Scene& scene, const ViewerSettings& settings, ShadingModel model);

// Keeps k_d + k_s <= 1 by lowering the constant that was not just edited.
void keepWithinConstraint(lighting::MaterialConstants& constants, bool diffuseEdited);

}  // namespace illum
