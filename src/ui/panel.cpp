// SPDX-License-Identifier: MIT
#include "ui/panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace illum {
namespace {

const char* const kLayoutLabels[] = {"single program", "two: this program | Phong",
                                     "side by side: Gouraud | Phong | Blinn", "all programs",
                                     "difference from per-pixel Phong"};
const char* const kTermLabels[] = {"all terms", "ambient only", "diffuse only", "specular only"};

// Edits a double through ImGui's float slider; true when it changed.
bool sliderDouble(const char* label, double& value, float min, float max,
                  ImGuiSliderFlags flags = 0) {
  float proxy = float(value);
  if (!ImGui::SliderFloat(label, &proxy, min, max, "%.3f", flags)) return false;
  value = proxy;
  return true;
}

bool colorEdit(const char* label, glm::dvec3& color) {
  float proxy[3] = {float(color.r), float(color.g), float(color.b)};
  if (!ImGui::ColorEdit3(label, proxy, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR))
    return false;
  color = {proxy[0], proxy[1], proxy[2]};
  return true;
}

void materialSection(ViewerSettings& settings, Scene& scene) {
  if (scene.materials.empty()) return;
  settings.material = std::clamp(settings.material, 0, int(scene.materials.size()) - 1);
  if (scene.materials.size() > 1) {
    const std::string& current = scene.materials[std::size_t(settings.material)].name;
    if (ImGui::BeginCombo("material", current.empty() ? "(unnamed)" : current.c_str())) {
      for (int i = 0; i < int(scene.materials.size()); ++i) {
        const std::string& name = scene.materials[std::size_t(i)].name;
        if (ImGui::Selectable((std::to_string(i) + ": " + name).c_str(), i == settings.material))
          settings.material = i;
      }
      ImGui::EndCombo();
    }
  }
  lighting::MaterialConstants& c = scene.materials[std::size_t(settings.material)].constants;
  sliderDouble("k_ambient", c.kAmbient, 0.0f, 1.0f);
  const bool diffuseEdited = sliderDouble("k_diffuse", c.kDiffuse, 0.0f, 1.0f);
  const bool specularEdited = sliderDouble("k_specular", c.kSpecular, 0.0f, 1.0f);
  if (settings.keepConstraint && (diffuseEdited || specularEdited))
    keepWithinConstraint(c, diffuseEdited);
  sliderDouble("shininess n", c.shininess, 0.0f, 10000.0f, ImGuiSliderFlags_Logarithmic);
  ImGui::SameLine();
  if (ImGui::SmallButton("n = 0")) c.shininess = 0.0;
  ImGui::Checkbox("normalize: (n+2)/(2 pi), (n+8)/(8 pi)", &c.normalized);
  colorEdit("base colour C", c.baseColor);

  const double sum = c.kDiffuse + c.kSpecular;
  char line[160];
  std::snprintf(line, sizeof line, "k_d + k_s = %.2f %s 1, k_a = %.2f %s 1", sum,
                sum <= 1.0 ? "<=" : ">", c.kAmbient, c.kAmbient <= 1.0 ? "<=" : ">");
  if (sum <= 1.0 && c.kAmbient <= 1.0)
    ImGui::TextUnformatted(line);
  else
    ImGui::TextColored({1.0f, 0.45f, 0.3f, 1.0f}, "%s: reflects more than arrives", line);
  ImGui::Checkbox("keep within the constraint", &settings.keepConstraint);
  ImGui::Checkbox("match Phong: Blinn programs use 4n", &settings.matchPhong);
  if (settings.matchPhong)
    ImGui::TextWrapped(
        "f_B(4n) = f_P(n). Exact in the plane of incidence only: the lobe error "
        "grows with the angle between L and V, 11%% at 60, 27%% at 90, 48%% at "
        "120 degrees.");
}

bool lightsSection(ViewerSettings& settings, Scene& scene) {
  settings.lights.resize(scene.lights.size());
  ImGui::Text("%zu of %zu point lights", scene.lights.size(), kMaxLights);
  if (scene.lights.size() < kMaxLights) {
    ImGui::SameLine();
    if (ImGui::SmallButton("add light")) {
      const Bounds bounds = worldBounds(scene);
      const glm::dvec3 center = bounds.empty() ? glm::dvec3(0.0) : bounds.center();
      const double size = bounds.empty() ? 1.0 : glm::length(bounds.max - bounds.min);
      scene.lights.push_back({"light " + std::to_string(scene.lights.size()),
                              center + glm::dvec3(0.0, size, 0.6 * size),
                              {1, 1, 1},
                              1.0});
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
    if (ImGui::TreeNode("light", "%zu: %s", j, light.name.c_str())) {
      float position[3] = {float(light.positionWorld.x), float(light.positionWorld.y),
                           float(light.positionWorld.z)};
      if (ImGui::DragFloat3("position", position, 0.02f))
        light.positionWorld = {position[0], position[1], position[2]};
      colorEdit("colour", light.color);
      sliderDouble("intensity", light.intensity, 0.0f, 5.0f);
      ImGui::Checkbox("orbit", &state.orbiting);
      if (state.orbiting) {
        ImGui::SameLine();
        sliderDouble("rad/s", state.orbitSpeed, -3.0f, 3.0f);
      }
      if (ImGui::SmallButton("remove")) removed = int(j);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (removed >= 0) {
    scene.lights.erase(scene.lights.begin() + removed);
    settings.lights.erase(settings.lights.begin() + removed);
  }
  return removed >= 0;
}

void heatLegend(float scale) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x, height = ImGui::GetFrameHeight();
  for (int i = 0; i < 3; ++i) {
    const auto color = [](float t) {
      const glm::vec3 c = heatColor(t);
      return ImGui::ColorConvertFloat4ToU32({c.r, c.g, c.b, 1.0f});
    };
    const float a = float(i) / 3.0f, b = float(i + 1) / 3.0f;
    draw->AddRectFilledMultiColor({origin.x + a * width, origin.y},
                                  {origin.x + b * width, origin.y + height}, color(a), color(b),
                                  color(b), color(a));
  }
  ImGui::Dummy({width, height});
  ImGui::Text("0 levels .. %.0f levels (of 255) and above", scale * 255.0f);
}

}  // namespace

glm::vec3 heatColor(float t) {
  return glm::clamp(glm::vec3(3.0f * t, 3.0f * t - 1.0f, 3.0f * t - 2.0f), 0.0f, 1.0f);
}

PanelRequests drawPanel(ViewerSettings& settings, Scene& scene, const PanelInfo& info) {
  PanelRequests requests;
  ImGui::SetNextWindowPos({10, 10}, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize({ImGui::GetFontSize() * 30.0f, 0.0f}, ImGuiCond_FirstUseEver);
  ImGui::Begin("illum   (H hides this panel)");
  ImGui::PushItemWidth(ImGui::GetFontSize() * -9.0f);  // room for the labels

  // One button per program, "<key> <label>", wrapped onto a new line when the next would not fit.
  int model = int(settings.model);
  for (std::size_t i = 0; i < kPrograms.size(); ++i) {
    const std::string label = std::to_string(i + 1) + " " + std::string(kPrograms[i].label);
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width =
        ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(label.c_str()).x;
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (i > 0 && ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= right)
      ImGui::SameLine();
    ImGui::RadioButton(label.c_str(), &model, int(i));
  }
  settings.model = kPrograms[std::size_t(model)].model;
  int layout = int(settings.layout), term = int(settings.term);
  ImGui::Combo("view", &layout, kLayoutLabels, 5);
  ImGui::Combo("terms", &term, kTermLabels, 4);
  settings.layout = Layout(layout);
  settings.term = Term(term);
  if (settings.layout == Layout::Difference) {
    ImGui::SliderFloat("heat scale", &settings.differenceScale, 0.01f, 1.0f, "%.2f",
                       ImGuiSliderFlags_Logarithmic);
    heatLegend(settings.differenceScale);
  }
  ImGui::Checkbox("wireframe", &settings.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("NaN/Inf in magenta", &settings.markNonFinite);
  ImGui::SameLine();
  ImGui::Checkbox("light markers (L)", &settings.showMarkers);
  requests.autoPick = ImGui::Button("auto: the cheapest within");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
  ImGui::SliderFloat("error", &settings.autoError, 0.002f, 0.2f, "%.3f",
                     ImGuiSliderFlags_Logarithmic);
  if (info.canTessellate)
    requests.tessellationChanged = ImGui::SliderFloat("tessellation", &settings.tessellation, 0.3f,
                                                      4.0f, "x %.2f", ImGuiSliderFlags_Logarithmic);

  if (ImGui::CollapsingHeader("material", ImGuiTreeNodeFlags_DefaultOpen))
    materialSection(settings, scene);
  if (ImGui::CollapsingHeader("lights", ImGuiTreeNodeFlags_DefaultOpen)) {
    colorEdit("ambient I_a", scene.ambient);
    lightsSection(settings, scene);
  }
  if (ImGui::CollapsingHeader("frame", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextUnformatted(info.frameTime.c_str());
    ImGui::TextWrapped("%s", info.renderer.c_str());
    requests.capture = ImGui::Button("capture (F12)");
    ImGui::SameLine();
    requests.reloadShaders = ImGui::Button("reload shaders (Ctrl+R)");
    ImGui::SameLine();
    requests.resetCamera = ImGui::Button("reset camera (R)");
    char path[512];
    std::snprintf(path, sizeof path, "%s", settings.savePath.c_str());
    if (ImGui::InputText("##save", path, sizeof path)) settings.savePath = path;
    ImGui::SameLine();
    requests.save = ImGui::Button("save scene");
    if (!info.shaderError.empty())
      ImGui::TextColored({1.0f, 0.4f, 0.3f, 1.0f}, "%s", info.shaderError.c_str());
    if (!info.status.empty()) ImGui::TextWrapped("%s", info.status.c_str());
  }
  ImGui::PopItemWidth();
  ImGui::End();
  return requests;
}

}  // namespace illum
