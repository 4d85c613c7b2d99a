// SPDX-License-Identifier: MIT
//
// The panel's tabs after the first: lights, the lobe plot, the pixel probe, the frame.
#include "ui/label_fit.h"

#include "scene/scene.h"
#include "ui/lobe_plot.h"
#include "ui/panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace illum {

bool lightsTab(ViewerSettings& settings, Scene& scene) {
  settings.lights.resize(scene.lights.size());
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("intensity").x -
                       ImGui::GetStyle().ItemInnerSpacing.x);
  colorEdit("I_a", scene.ambient);
  // glTF's falloff (14)-(15) against the lecture notes' lights, which lose nothing with distance.
  bool gltfFalloff = scene.lightFalloff == LightFalloff::Gltf;
  if (checkbox("falloff 1/d^2 (glTF)", gltfFalloff))
    scene.lightFalloff = gltfFalloff ? LightFalloff::Gltf : LightFalloff::Lecture;
  text("%zu of %zu lights", scene.lights.size(), kMaxLights);
  if (scene.lights.size() < kMaxLights) {
    sameLineIfFits(ImGui::CalcTextSize("add").x + 2.0f * ImGui::GetStyle().FramePadding.x);
    if (button("add")) {
      scene.lights.push_back(addedLight(scene));
      settings.lights.emplace_back();
    }
  }
  int removed = -1;
  for (std::size_t j = 0; j < scene.lights.size(); ++j) {
    ImGui::PushID(int(j));
    Light& light = scene.lights[j];
    LightState& state = settings.lights[j];
    ImGui::Checkbox("##on", &state.enabled);
    ImGui::SameLine();
    const char* type = light.type == lighting::LightType::Spot          ? " (spot)"
                       : light.type == lighting::LightType::Directional ? " (sun)"
                                                                        : "";
    if (ImGui::TreeNodeEx("light", ImGuiTreeNodeFlags_DefaultOpen, "%zu: %s%s", j,
                          light.name.c_str(), type)) {
      // The light's controls at the panel's full width, not the tree's indent: three numbers
      // need it with larger text.
      ImGui::Unindent();
      // The widths again, from the line the tree began.
      ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("intensity").x -
                           ImGui::GetStyle().ItemInnerSpacing.x);
      dragDouble3("xyz", light.positionWorld, 0.02f);
      colorEdit("colour", light.color);
      sliderDouble("intensity", light.intensity, 0.0f, 5.0f);
      checkbox("orbit", state.orbiting);
      if (state.orbiting) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("rad/s").x -
                                ImGui::GetStyle().ItemInnerSpacing.x);
        sliderDouble("rad/s", state.orbitSpeed, -3.0f, 3.0f);
      }
      if (button("remove")) removed = int(j);
      ImGui::PopItemWidth();
      ImGui::Indent();
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  ImGui::PopItemWidth();
  if (removed >= 0) {
    scene.lights.erase(scene.lights.begin() + removed);
    settings.lights.erase(settings.lights.begin() + removed);
  }
  return removed >= 0;
}

LobePlotInput lobePlotFollowingProbe(ViewerSettings& settings, const Scene& scene,
                                     const PanelInfo& info) {
  LobePlotInput input;
  if (!scene.materials.empty()) {
    const auto& c = scene
                        .materials[std::size_t(
                            std::clamp(settings.material, 0, int(scene.materials.size()) - 1))]
                        .constants;
    input.shininess = c.shininess;
    input.normalized = c.normalized;
  }
  input.matchPhong = settings.matchPhong;
  input.logScale = settings.lobeLogScale;
  input.cut = settings.lobeAcross ? LobeCut::Across : LobeCut::InPlane;
  if (settings.lobeFixedScale) input.fixedTop = double(settings.lobeTop);
  const reference::Probe* probe = probeForLobe(info);
  if (probe && settings.lobeFromProbe) {
    // The probed point's plane of incidence (N and its first light's L), V projected into the
    // cut: into that plane, or into the one through R at right angles to it.
    const auto& light = probe->lights.front();
    const double incidence = std::acos(std::clamp(light.NoL, -1.0, 1.0));
    settings.incidenceDegrees = float(incidence * 180.0 / lighting::kPi);
    const glm::dvec3 N = glm::normalize(probe->N);
    const glm::dvec3 along = light.L - light.NoL * N;  // L's part along the surface
    if (glm::dot(along, along) > 1e-12) {
      const glm::dvec3 mirrorSide = -glm::normalize(along);
      const glm::dvec3 R = 2.0 * light.NoL * N - light.L;
      const glm::dvec3 across = glm::normalize(glm::cross(N, light.L));
      // Across, a V more than 90 degrees from R (steep incidence, V towards the light) is off
      // the half disc the plot draws: no V then.
      if (!settings.lobeAcross)
        input.viewRadians = std::atan2(glm::dot(probe->V, mirrorSide), glm::dot(probe->V, N));
      else if (glm::dot(probe->V, R) > 0.0)
        input.viewRadians = std::atan2(glm::dot(probe->V, across), glm::dot(probe->V, R));
    }
  }
  input.incidenceRadians = double(settings.incidenceDegrees) * lighting::kPi / 180.0;
  return input;
}

const reference::Probe* probeForLobe(const PanelInfo& info) {
  return info.probe && info.probe->hit && !info.probe->lights.empty() ? &*info.probe : nullptr;
}

void lobeTab(ViewerSettings& settings, const Scene& scene, const PanelInfo& info) {
  const LobePlotInput input = lobePlotFollowingProbe(settings, scene, info);
  if (settings.layout == Layout::WithLobe)
    wrappedText("The plot is beside the picture (view: this | lobe plot).");
  else
    drawLobePlot(input);
  const float labelRoom =
      ImGui::CalcTextSize("outer ring").x + ImGui::GetStyle().ItemInnerSpacing.x;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - labelRoom);
  // Tilting the slider takes the plot off the probe, which would set it back each frame.
  if (slider("incidence", settings.incidenceDegrees, 0.0f, 89.0f, "%.1f deg", "89.0 deg"))
    settings.lobeFromProbe = false;
  checkbox("log scale", settings.lobeLogScale);
  sameLineIfFits(ImGui::GetFrameHeight() + ImGui::CalcTextSize("across the plane").x + 8.0f);
  checkbox("across the plane", settings.lobeAcross);
  checkbox("fixed scale", settings.lobeFixedScale);
  if (settings.lobeFixedScale) {
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - labelRoom);
    slider("outer ring", settings.lobeTop, 0.1f, 1000.0f, "%.3g", "0.123",
           ImGuiSliderFlags_Logarithmic);
  }
  // Only a probe gives the plot a point to follow.
  if (!probeForLobe(info)) settings.lobeFromProbe = false;
  ImGui::BeginDisabled(!probeForLobe(info));
  checkbox("from the probe", settings.lobeFromProbe);
  ImGui::EndDisabled();
}

namespace {

// "-.07 .25 .97": two decimals, no leading zero, so a vector fits a column of the table.
std::string compact(double value) {
  char text[16];
  std::snprintf(text, sizeof text, "%.2f", value);
  std::string out = text;
  if (out.rfind("0.", 0) == 0) out.erase(0, 1);
  if (out.rfind("-0.", 0) == 0) out.erase(1, 1);
  return out == "-.00" ? ".00" : out;
}

std::string compact(const glm::dvec3& v) {
  return compact(v.x) + " " + compact(v.y) + " " + compact(v.z);
}

void cell(const std::string& value) {
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(value.c_str());
  noteItem(value.c_str());
}

}  // namespace

void probeTab(ViewerSettings& settings, const PanelInfo& info) {
  checkbox("probe on click (P)", settings.probeArmed);
  if (!info.probe) {
    wrappedText(
        "Press P, then click a pixel of the picture: its N, L, V, R, H, the terms "
        "and the value, as the CPU reference computes them.");
    return;
  }
  const reference::Probe& probe = *info.probe;
  text("pixel %d, %d of %s", probe.x, probe.y, std::string(programInfo(probe.model).label).c_str());
  if (!probe.hit) {
    text("the background");
    return;
  }
  text("N %s", compact(probe.N).c_str());
  text("V %s", compact(probe.V).c_str());
  // One column per light, the first three or as many as the panel's width holds; the full
  // numbers are on stdout.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float column = ImGui::CalcTextSize("-.00 -.00 -.00").x + 2.0f * style.CellPadding.x;
  const float names = ImGui::CalcTextSize("specular").x + 2.0f * style.CellPadding.x;
  const int room = std::max(1, int((ImGui::GetContentRegionAvail().x - names) / column));
  const int lights = std::min({int(probe.lights.size()), 3, room});
  if (lights > 0 && ImGui::BeginTable("terms", lights + 1, ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("");
    for (int j = 0; j < lights; ++j)
      ImGui::TableSetupColumn(("light " + std::to_string(j)).c_str());
    ImGui::TableHeadersRow();
    const auto row = [&](const char* name, auto value) {
      ImGui::TableNextRow();
      cell(name);
      for (int j = 0; j < lights; ++j) cell(value(probe.lights[std::size_t(j)]));
    };
    using Terms = reference::ProbeLight;
    row("L", [](const Terms& l) { return compact(l.L); });
    row("R", [](const Terms& l) { return compact(l.R); });
    row("H", [](const Terms& l) { return compact(l.H); });
    row("N.L", [](const Terms& l) { return compact(l.NoL); });
    row("R.V", [](const Terms& l) { return compact(l.RoV); });
    row("N.H", [](const Terms& l) { return compact(l.NoH); });
    row("diffuse", [](const Terms& l) { return compact(l.diffuse); });
    row("specular", [](const Terms& l) { return compact(l.specular); });
    ImGui::EndTable();
  }
  if (int(probe.lights.size()) == lights + 1)
    text("light %d: on stdout", lights);
  else if (int(probe.lights.size()) > lights)
    text("lights %d to %zu: on stdout", lights, probe.lights.size() - 1);
  text("ambient     %s", compact(probe.ambient).c_str());
  text("%s %s", probe.perVertex ? "per pixel  " : "sum        ", compact(probe.perPixel).c_str());
  if (probe.perVertex) {
    text("interpolated from the vertices:");
    for (const reference::ProbeVertex& vertex : probe.vertices)
      text("  %s x %s", compact(vertex.weight).c_str(), compact(vertex.color).c_str());
  }
  text("value       %s", compact(probe.value).c_str());
  text("clamped     %d %d %d of 255", probe.bytes[0], probe.bytes[1], probe.bytes[2]);
}

void frameTab(ViewerSettings& settings, const PanelInfo& info, PanelRequests& requests) {
  checkbox("timings", settings.showTimings);
  if (settings.showTimings) {
    wrappedText(info.frameRate.c_str());
    wrappedText(info.frameTime.c_str());
  }
  // The GL's own words: a long one is the driver's, cut where it must be.
  ImGui::TextUnformatted(wrapWords(ImGui::GetFont(), ImGui::GetFontSize(), info.renderer,
                                   ImGui::GetContentRegionAvail().x)
                             .text.c_str());
  checkbox("frame time in captions", settings.paneTimes);
  checkbox("error vs Phong in captions", settings.paneErrors);
  const float labelRoom =
      std::max(ImGui::CalcTextSize("text size").x, ImGui::CalcTextSize("exposure").x) +
      ImGui::GetStyle().ItemInnerSpacing.x;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - labelRoom);
  requests.uiScaleChanged = slider("text size", settings.uiScale, 0.5f, 3.0f, "x %.2f", "x 3.00");
  // Values above 1: the normalized highlight is far above white, which the clamp hides.
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - labelRoom);
  slider("exposure", settings.exposureStops, -8.0f, 8.0f, "%+.1f stops", "-8.0 stops");
  checkbox("above 1 in cyan", settings.markOverOne);
  requests.capture = button("capture (F12)");
  sameLineIfFits(ImGui::CalcTextSize("record (V)").x + 2.0f * ImGui::GetStyle().FramePadding.x);
  requests.record = button(info.recording ? "stop (V)" : "record (V)");
  requests.reloadShaders = button("reload (Ctrl+R)");
  sameLineIfFits(ImGui::CalcTextSize("camera (R)").x + 2.0f * ImGui::GetStyle().FramePadding.x);
  requests.resetCamera = button("camera (R)");
  requests.autoPick = button("auto: cheapest within");
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  slider("##error", settings.autoError, 0.002f, 0.2f, "error %.3f", "error 0.200",
         ImGuiSliderFlags_Logarithmic);
  char path[512];
  std::snprintf(path, sizeof path, "%s", settings.savePath.c_str());
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  if (ImGui::InputTextWithHint("##save", "illum-scene-N.gltf", path, sizeof path))
    settings.savePath = path;
  requests.save = button("save scene");
  // Paths and compiler lines: cut where they must be, not noted.
  const float room = ImGui::GetContentRegionAvail().x;
  if (!info.shaderError.empty())
    ImGui::TextColored(
        {1.0f, 0.4f, 0.3f, 1.0f}, "%s",
        wrapWords(ImGui::GetFont(), ImGui::GetFontSize(), info.shaderError, room).text.c_str());
  if (!info.status.empty())
    ImGui::TextUnformatted(
        wrapWords(ImGui::GetFont(), ImGui::GetFontSize(), info.status, room).text.c_str());
}

}  // namespace illum
