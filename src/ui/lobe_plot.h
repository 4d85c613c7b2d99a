// SPDX-License-Identifier: MIT
//
// The panel's lobe plot: Phong's and Blinn's specular term S in the plane of incidence, as
// polar curves over the outgoing direction, for the material's n and normalization and the
// "match Phong" (4n) setting. The curves are plain data (tested without a window); drawing
// them is ImGui's draw list, no GL.
#pragma once

#include "lighting/lighting.h"

#include <optional>
#include <vector>

namespace illum {

struct LobePlotInput {
  double shininess = 32.0;
  bool normalized = true;
  bool matchPhong = false;                       // Blinn uses 4n
  double incidenceRadians = 0.7853981633974483;  // the angle between N and L
  std::optional<double> viewRadians;             // the probed V's angle from N in the plane, signed
  bool logScale = false;
};

struct LobeCurve {
  std::vector<double> angles;  // outgoing angle from N, -pi/2 .. pi/2, the mirror side positive
  std::vector<double> values;  // S there (specularTerm, the normalization included if on)
  double peak = 0.0, peakAngle = 0.0;
  double halfWidth = 0.0;  // the lobe's full width at half its peak, radians
};

// S over `samples` outgoing directions in the plane of N and L; L lies at -incidence.
LobeCurve lobeCurve(lighting::Lobe lobe, double shininess, bool normalized, double incidenceRadians,
                    int samples = 721);

// Draws the plot at the cursor, as wide as the panel's column, and a legend under it.
void drawLobePlot(const LobePlotInput& input);

}  // namespace illum
