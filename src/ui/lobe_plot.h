// SPDX-License-Identifier: MIT
//
// The lobe plot: Phong's and Blinn's specular term S as polar curves over the outgoing
// direction, in the plane of incidence or across it (the plane through R at right angles to
// it, where the 4n rule drifts), for the material's n and normalization and the "match Phong"
// (4n) setting. The curves are plain data (tested without a window); drawing them is ImGui's
// draw list, no GL, in the panel's lobe tab or in a pane of the picture.
#pragma once

#include "lighting/lighting.h"

#include <optional>
#include <vector>

namespace illum {

// In the plane of N and L; or across it, in the plane of R and N x L.
enum class LobeCut { InPlane, Across };

struct LobePlotInput {
  double shininess = 32.0;
  bool normalized = true;
  bool matchPhong = false;                       // Blinn uses 4n
  double incidenceRadians = 0.7853981633974483;  // the angle between N and L
  // The probed V's angle in the cut, signed: from N in the plane, from R across it.
  std::optional<double> viewRadians;
  bool logScale = false;
  LobeCut cut = LobeCut::InPlane;
  // The outer ring's value when fixed, so a sharper lobe reaches further out; without it the
  // higher peak of the two is the outer ring.
  std::optional<double> fixedTop;
};

struct LobeCurve {
  // The outgoing angle, -pi/2 .. pi/2: in the plane from N, the mirror side positive; across
  // it from R, towards N x L positive.
  std::vector<double> angles;
  std::vector<double> values;  // S there (specularTerm, the normalization included if on)
  double peak = 0.0, peakAngle = 0.0;
  double halfWidth = 0.0;  // the lobe's full width at half its peak, radians
};

// S over `samples` outgoing directions in the cut; L lies at -incidence from N.
LobeCurve lobeCurve(lighting::Lobe lobe, double shininess, bool normalized, double incidenceRadians,
                    int samples = 721, LobeCut cut = LobeCut::InPlane);

// How far out (0 at the centre, 1 the outer ring) the plot draws S, the outer ring standing for
// `top`: linear, or four decades of log; what passes the outer ring is drawn on it.
double lobeRadius(double S, double top, bool logScale);

// The values the plot's rings (a quarter, a half, three quarters and all of its radius) stand
// for, innermost first: a linear scale's fractions of `top`, or a log scale's decades below it.
std::vector<double> lobeRingValues(double top, bool logScale);

// Draws the plot at the cursor, as wide as the window's column and at most `height` tall, and
// its figures under it; `explain` adds the paragraph that says how to read it.
void drawLobePlot(const LobePlotInput& input, float height = 1e9f, bool explain = true);

}  // namespace illum
