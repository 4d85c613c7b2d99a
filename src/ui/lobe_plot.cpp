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
                    int samples, LobeCut cut) {
  LobeCurve curve;
  const dvec3 N(0.0, 1.0, 0.0), L = inPlane(-incidenceRadians), R = inPlane(incidenceRadians);
  const dvec3 across(0.0, 0.0, 1.0);  // N x L's direction, whatever the incidence
  for (int i = 0; i < samples; ++i) {
    const double angle = -0.5 * kPi + kPi * i / (samples - 1);
    const dvec3 V =
        cut == LobeCut::InPlane ? inPlane(angle) : std::cos(angle) * R + std::sin(angle) * across;
    const double S = lighting::specularTerm(N, L, V, shininess, normalized, lobe);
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

double lobeRadius(double S, double top, bool logScale) {
  if (!logScale) return std::clamp(S / top, 0.0, 1.0);
  if (S <= 0.0) return 0.0;
  return std::clamp(1.0 + std::log10(S / top) / kLogDecades, 0.0, 1.0);
}

std::vector<double> lobeRingValues(double top, bool logScale) {
  std::vector<double> values;
  for (double ring : {0.25, 0.5, 0.75, 1.0})
    values.push_back(logScale ? top * std::pow(10.0, (ring - 1.0) * kLogDecades) : ring * top);
  return values;
}

namespace {

constexpr ImU32 kGrey = IM_COL32(110, 110, 110, 255), kWhite = IM_COL32(235, 235, 235, 255);
constexpr ImU32 kRingText = IM_COL32(200, 200, 200, 255);
constexpr ImU32 kPhongColor = IM_COL32(255, 150, 60, 255),
                kBlinnColor = IM_COL32(80, 200, 255, 255);
constexpr ImU32 kLightColor = IM_COL32(255, 230, 90, 255),
                kViewColor = IM_COL32(120, 255, 120, 255);

// Where the plot is on the screen: angles from N, radii in the outer ring's.
struct PlotFrame {
  ImVec2 origin;
  float radius, font;

  ImVec2 at(double angle, double r) const {
    return ImVec2(origin.x + float(r * std::sin(angle)) * radius,
                  origin.y - float(r * std::cos(angle)) * radius);
  }
  // A letter past the outer ring along its direction, within the room reserved above it.
  ImVec2 labelAt(double angle) const {
    const ImVec2 p = at(angle, 1.0);
    return ImVec2(p.x + 0.7f * font * float(std::sin(angle)) - 0.3f * font,
                  p.y - 0.7f * font * float(std::cos(angle)) - 0.5f * font);
  }
};

// Each ring's value under the axis, right of the centre, where no curve reaches: the outer
// ring's first, then each inner one that keeps a letter's room from the last drawn.
void drawRingValues(ImDrawList* draw, const PlotFrame& plot, const std::vector<double>& rings) {
  float freeTo = 1e9f;
  for (std::size_t i = rings.size(); i-- > 0;) {
    char value[24];
    std::snprintf(value, sizeof value, "%.3g", rings[i]);
    const float textWidth = ImGui::CalcTextSize(value).x;
    const float x = plot.origin.x + float(0.25 * double(i + 1)) * plot.radius - 0.5f * textWidth;
    if (x + textWidth > freeTo || x < plot.origin.x) continue;
    draw->AddText({x, plot.origin.y + 0.15f * plot.font}, kRingText, value);
    freeTo = x - plot.font;
  }
}

// N, L, R and V. They meet at normal incidence or on a highlight: each letter moves right of any
// already there, a third of a letter apart ("NV" touching reads as one word).
void drawDirections(ImDrawList* draw, const PlotFrame& plot, const LobePlotInput& input,
                    float thick) {
  TakenRects letters;
  const auto letter = [&](ImVec2 wanted, ImU32 color, const char* text) {
    const ImVec2 size = ImGui::CalcTextSize(text);
    const float gap = 0.3f * plot.font;
    const glm::vec2 placed =
        letters.place({wanted.x, wanted.y}, {size.x + gap, size.y}, {gap, 0.0f});
    draw->AddText({placed.x, placed.y}, color, text);
  };
  draw->AddLine(plot.origin, plot.at(0.0, 1.0), kGrey, 1.0f);
  if (input.cut == LobeCut::InPlane) {
    letter(plot.labelAt(0.0), kWhite, "N");
    draw->AddLine(plot.origin, plot.at(-input.incidenceRadians, 1.0), kLightColor, thick);
    letter(plot.labelAt(-input.incidenceRadians), kLightColor, "L");
    for (int dash = 0; dash < 10; dash += 2)  // the mirror direction R, dashed
      draw->AddLine(plot.at(input.incidenceRadians, dash / 10.0),
                    plot.at(input.incidenceRadians, (dash + 1) / 10.0), kWhite, thick);
    letter(plot.labelAt(input.incidenceRadians), kWhite, "R");
  } else {
    letter(plot.labelAt(0.0), kWhite, "R");
  }
  if (input.viewRadians) {
    draw->AddLine(plot.origin, plot.at(*input.viewRadians, 1.0), kViewColor, thick);
    letter(plot.labelAt(*input.viewRadians), kViewColor, "V");
  }
}

}  // namespace

void drawLobePlot(const LobePlotInput& input, float height, bool explain) {
  const double blinnN = input.matchPhong ? 4.0 * input.shininess : input.shininess;
  const LobeCurve phong = lobeCurve(lighting::Lobe::Phong, input.shininess, input.normalized,
                                    input.incidenceRadians, 721, input.cut);
  const LobeCurve blinn = lobeCurve(lighting::Lobe::Blinn, blinnN, input.normalized,
                                    input.incidenceRadians, 721, input.cut);
  const double top = input.fixedTop ? std::max(*input.fixedTop, 1e-300)
                                    : std::max({phong.peak, blinn.peak, 1e-300});
  const auto radius = [&](double S) { return lobeRadius(S, top, input.logScale); };

  const double degrees = 180.0 / kPi;
  char figures[2][160];
  for (const auto* curve : {&phong, &blinn}) {
    const bool isPhong = curve == &phong;
    std::snprintf(figures[isPhong ? 0 : 1], sizeof figures[0],
                  "%s n=%.0f: peak\u00a0%.3g, %.1f\u00a0deg%s", isPhong ? "Phong" : "Blinn",
                  isPhong ? input.shininess : blinnN, curve->peak, curve->halfWidth * degrees,
                  curve->peak > top * 1.000001 ? ", past the scale" : "");
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float font = ImGui::GetFontSize(), line = ImGui::GetTextLineHeightWithSpacing();
  const float width = ImGui::GetContentRegionAvail().x;
  const float figuresWidth =
      std::max(ImGui::CalcTextSize(figures[0]).x, ImGui::CalcTextSize(figures[1]).x);
  // Room above for the labels past the outer ring, below for the rings' values; the figures
  // go under the plot, or beside it where the room is wide and low (a pane of the picture).
  const float besideRadius =
      std::min(0.5f * (width - figuresWidth) - 2.0f * font, height - 2.6f * font);
  const float underRadius = std::min(0.5f * width - font, height - 2.6f * font - 2.0f * line);
  const bool beside = besideRadius > underRadius;
  const float plotRadius = std::max(beside ? besideRadius : underRadius, 2.0f * font);
  const ImVec2 corner = ImGui::GetCursorScreenPos();
  const ImVec2 origin(corner.x + (beside ? plotRadius + font : 0.5f * width),
                      corner.y + plotRadius + 1.3f * font);
  const PlotFrame plot{origin, plotRadius, font};
  const float thick = std::max(2.0f, font / 8.0f);
  const bool inPlaneCut = input.cut == LobeCut::InPlane;
  // The surface (in the plane) or the line at right angles to R (across it), and the rings.
  draw->AddLine({origin.x - plotRadius, origin.y}, {origin.x + plotRadius, origin.y},
                inPlaneCut ? kWhite : kGrey, inPlaneCut ? thick : 1.0f);
  for (double ring : {0.25, 0.5, 0.75, 1.0})
    draw->PathArcTo(origin, float(ring) * plotRadius, float(kPi), float(2.0 * kPi), 48),
        draw->PathStroke(kGrey, 0, 1.0f);
  drawRingValues(draw, plot, lobeRingValues(top, input.logScale));
  drawDirections(draw, plot, input, thick);
  for (const auto* curve : {&phong, &blinn}) {
    std::vector<ImVec2> points;
    for (std::size_t i = 0; i < curve->angles.size(); ++i)
      points.push_back(plot.at(curve->angles[i], radius(curve->values[i])));
    draw->AddPolyline(points.data(), int(points.size()),
                      curve == &phong ? kPhongColor : kBlinnColor, 0, thick);
  }
  if (beside) {
    ImGui::Dummy({2.0f * (plotRadius + font), plotRadius + 2.6f * font});
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::Dummy({1.0f, 0.5f * (plotRadius + 2.6f * font) - line});  // centred on the plot
  } else {
    ImGui::Dummy({width, plotRadius + 2.6f * font});
  }
  wrappedText(figures[0], ImGui::ColorConvertU32ToFloat4(kPhongColor));
  wrappedText(figures[1], ImGui::ColorConvertU32ToFloat4(kBlinnColor));
  if (beside) ImGui::EndGroup();
  if (!explain) return;
  char paragraph[512];
  std::snprintf(
      paragraph, sizeof paragraph,
      "S %s, %s scale%s; widths at half the peak.%s Blinn's lobe with n is wider than Phong's: "
      "N.H turns half as fast as R.V near the mirror direction, so 4n matches it in the plane. "
      "Across the plane, Blinn's width also changes with the angle between L and V, and 4n drifts.",
      inPlaneCut ? "in the plane of incidence" : "across the plane of incidence, through R",
      input.logScale ? "log (4 decades)" : "linear", input.fixedTop ? ", fixed" : "",
      input.viewRadians ? " V: the probed pixel's, projected into the cut." : "");
  wrappedText(paragraph);
}

}  // namespace illum
