// SPDX-License-Identifier: MIT
#include "ui/lobe_plot.h"

#include "ui/label_fit.h"
#include "ui/panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace illum {
namespace {

using glm::dvec3;
using lighting::kPi;

// The plane of incidence as the plot's x (along the surface) and y (along N).
dvec3 inPlane(double angleFromN) {
  return {std::sin(angleFromN), std::cos(angleFromN), 0.0};
}

constexpr double kLogDecades = 4.0;  // the log scale shows four decades below the peak

}  // namespace

LobeCurve lobeCurve(lighting::Lobe lobe, double shininess, bool normalized, double incidenceRadians,
                    int samples) {
  LobeCurve curve;
  const dvec3 N(0.0, 1.0, 0.0), L = inPlane(-incidenceRadians);
  for (int i = 0; i < samples; ++i) {
    const double angle = -0.5 * kPi + kPi * i / (samples - 1);
    const double S = lighting::specularTerm(N, L, inPlane(angle), shininess, normalized, lobe);
    curve.angles.push_back(angle);
    curve.values.push_back(S);
    if (S > curve.peak) curve.peak = S, curve.peakAngle = angle;
  }
  // The width at half the peak: the first and last samples at or above it.
  double first = 0.0, last = 0.0;
  bool found = false;
  for (std::size_t i = 0; i < curve.values.size(); ++i)
    if (curve.peak > 0.0 && curve.values[i] >= 0.5 * curve.peak) {
      if (!found) first = curve.angles[i];
      last = curve.angles[i];
      found = true;
    }
  curve.halfWidth = last - first;
  return curve;
}

void drawLobePlot(const LobePlotInput& input) {
  const double blinnN = input.matchPhong ? 4.0 * input.shininess : input.shininess;
  const LobeCurve phong =
      lobeCurve(lighting::Lobe::Phong, input.shininess, input.normalized, input.incidenceRadians);
  const LobeCurve blinn =
      lobeCurve(lighting::Lobe::Blinn, blinnN, input.normalized, input.incidenceRadians);
  const double peak = std::max({phong.peak, blinn.peak, 1e-300});
  const auto radius = [&](double S) {
    if (!input.logScale) return S / peak;
    if (S <= 0.0) return 0.0;
    return std::max(0.0, 1.0 + std::log10(S / peak) / kLogDecades);
  };

  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float width = ImGui::GetContentRegionAvail().x;
  const float plotRadius = 0.5f * width - ImGui::GetFontSize();
  const ImVec2 corner = ImGui::GetCursorScreenPos();
  const ImVec2 origin(corner.x + 0.5f * width, corner.y + plotRadius + ImGui::GetFontSize());
  const auto at = [&](double angle, double r) {
    return ImVec2(origin.x + float(r * std::sin(angle)) * plotRadius,
                  origin.y - float(r * std::cos(angle)) * plotRadius);
  };
  const ImU32 grey = IM_COL32(110, 110, 110, 255), white = IM_COL32(235, 235, 235, 255);
  const ImU32 phongColor = IM_COL32(255, 150, 60, 255), blinnColor = IM_COL32(80, 200, 255, 255);
  const float thick = std::max(2.0f, ImGui::GetFontSize() / 8.0f);
  // The surface, the scale's rings, the normal, the light and its mirror direction.
  draw->AddLine({origin.x - plotRadius, origin.y}, {origin.x + plotRadius, origin.y}, white, thick);
  for (double ring : {0.25, 0.5, 0.75, 1.0})
    draw->PathArcTo(origin, float(ring) * plotRadius, float(kPi), float(2.0 * kPi), 48),
        draw->PathStroke(grey, 0, 1.0f);
  draw->AddLine(origin, at(0.0, 1.0), grey, 1.0f);
  draw->AddText(at(0.0, 1.04), white, "N");
  draw->AddLine(origin, at(-input.incidenceRadians, 1.0), IM_COL32(255, 230, 90, 255), thick);
  draw->AddText(at(-input.incidenceRadians, 1.06), IM_COL32(255, 230, 90, 255), "L");
  for (int dash = 0; dash < 10; dash += 2)  // the mirror direction R, dashed
    draw->AddLine(at(input.incidenceRadians, dash / 10.0),
                  at(input.incidenceRadians, (dash + 1) / 10.0), white, thick);
  draw->AddText(at(input.incidenceRadians, 1.06), white, "R");
  if (input.viewRadians) {
    draw->AddLine(origin, at(*input.viewRadians, 1.0), IM_COL32(120, 255, 120, 255), thick);
    // Beside R rather than on it when the probe sits on the highlight (V close to R).
    const bool nearR = std::abs(*input.viewRadians - input.incidenceRadians) < 0.15;
    draw->AddText(at(*input.viewRadians, nearR ? 1.2 : 1.06), IM_COL32(120, 255, 120, 255), "V");
  }
  for (const auto* curve : {&phong, &blinn}) {
    std::vector<ImVec2> points;
    for (std::size_t i = 0; i < curve->angles.size(); ++i)
      points.push_back(at(curve->angles[i], radius(curve->values[i])));
    draw->AddPolyline(points.data(), int(points.size()), curve == &phong ? phongColor : blinnColor,
                      0, thick);
  }
  ImGui::Dummy({width, plotRadius + 2.0f * ImGui::GetFontSize()});

  const double degrees = 180.0 / kPi;
  char line[128];
  std::snprintf(line, sizeof line, "Phong n=%.0f: peak %.3g, %.1f deg", input.shininess, phong.peak,
                phong.halfWidth * degrees);
  wrappedText(line, ImGui::ColorConvertU32ToFloat4(phongColor));
  std::snprintf(line, sizeof line, "Blinn n=%.0f: peak %.3g, %.1f deg", blinnN, blinn.peak,
                blinn.halfWidth * degrees);
  wrappedText(line, ImGui::ColorConvertU32ToFloat4(blinnColor));
  ImGui::TextWrapped(
      "S in the plane of incidence, %s scale; widths at half the peak.%s Blinn's lobe with n is "
      "wider than Phong's: N.H turns half as fast as R.V near the mirror direction, so 4n "
      "matches it there.",
      input.logScale ? "log (4 decades)" : "linear",
      input.viewRadians ? " V: the probed pixel's, projected into the plane." : "");
}

}  // namespace illum
