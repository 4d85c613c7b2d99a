// SPDX-License-Identifier: MIT
//
// The panel's window, its bar, its first tab (programs, views, the material) and the
// widgets every tab shares.
#include "ui/panel.h"

#include "scene/scene.h"

#include "ui/label_fit.h"
#include "ui/ui_scale.h"

#include <imgui.h>
#include <imgui_internal.h>  // FindRenderedTextEnd: where a label's "##" id begins

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>

namespace illum {
namespace {

const char* const kLayoutLabels[kLayoutCount] = {
    "one program",           "this | Phong",          "Gouraud | Phong | Blinn", "all programs",
    "difference from Phong", "this | its difference", "this | lobe plot"};
const char* const kTermLabels[] = {"all terms", "ambient only", "diffuse only", "specular only"};
const char* const kTabLabels[] = {"scene", "lights", "lobe", "probe", "frame"};

// Where the next item would be narrower than `needed` (larger text), its label goes on a line
// above and the item takes the panel's width. Returns the id to give the item (the label, or
// "##" and the label once it is drawn above) and the width the item gets.
struct PlacedItem {
  std::string id;
  float width;
};
PlacedItem placeItem(const char* label, float needed) {
  PlacedItem placed{label, ImGui::CalcItemWidth()};
  if (placed.width >= needed) return placed;
  const bool hidden = placed.id.rfind("##", 0) == 0;
  if (!hidden) text("%s", label);
  placed.width = ImGui::GetContentRegionAvail().x;
  ImGui::SetNextItemWidth(placed.width);
  if (!hidden) placed.id = "##" + placed.id;
  return placed;
}

// A combo's width less its preview's room: the frame's padding and the arrow button.
float comboChrome() {
  return ImGui::GetFrameHeight() + 2.0f * ImGui::GetStyle().FramePadding.x;
}

bool combo(const char* label, int& value, const char* const* items, int count) {
  const float chrome = comboChrome();
  float longest = 0.0f;
  for (int i = 0; i < count; ++i) longest = std::max(longest, ImGui::CalcTextSize(items[i]).x);
  const PlacedItem placed = placeItem(label, longest + chrome);
  const bool changed = ImGui::Combo(placed.id.c_str(), &value, items, count);
  noteText(items[value], ImGui::CalcTextSize(items[value]).x, placed.width - chrome);
  noteItem(placed.id.c_str());
  return changed;
}

void heatLegend() {
  const float width = ImGui::GetContentRegionAvail().x, height = ImGui::GetFrameHeight();
  drawHeatBar(ImGui::GetWindowDrawList(), ImGui::GetCursorScreenPos(), width, height);
  ImGui::Dummy({width, height});
}

void programButtons(ViewerSettings& settings) {
  int model = int(settings.model);
  const ImGuiStyle& style = ImGui::GetStyle();
  for (std::size_t i = 0; i < kPrograms.size(); ++i) {
    std::string label = std::to_string(i + 1) + " " + std::string(kPrograms[i].label);
    // Larger text than the panel has room for: the program's short name, not a cut label.
    if (ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(label.c_str()).x >
        ImGui::GetContentRegionAvail().x)
      label = std::to_string(i + 1) + " " + std::string(kPrograms[i].name);
    if (i > 0)
      sameLineIfFits(ImGui::GetFrameHeight() + style.ItemInnerSpacing.x +
                     ImGui::CalcTextSize(label.c_str()).x);
    ImGui::RadioButton(label.c_str(), &model, int(i));
    noteItem(label.c_str(), ImGui::GetFrameHeight() + style.ItemInnerSpacing.x);
  }
  settings.model = kPrograms[std::size_t(model)].model;
}

// Which program each pane of the three-way split shows (as `pane I program NAME`), on one line:
// the pane, then its program, by label where the line holds the longest, else by name.
void splitPanes(ViewerSettings& settings) {
  static const char* const kPanes[] = {"pane 0", "pane 1", "pane 2"};
  const float chrome = comboChrome();
  ImGui::SetNextItemWidth(std::ceil(ImGui::CalcTextSize(kPanes[0]).x + chrome) + 1.0f);
  ImGui::Combo("##pane", &settings.splitPane, kPanes, 3);
  noteText(kPanes[settings.splitPane], ImGui::CalcTextSize(kPanes[settings.splitPane]).x,
           ImGui::GetItemRectSize().x - chrome);
  ImGui::SameLine();
  const float width = ImGui::GetContentRegionAvail().x;
  std::vector<const char*> labels, names;
  float longest = 0.0f;
  int chosen = 0;
  for (std::size_t i = 0; i < kPrograms.size(); ++i) {
    labels.push_back(kPrograms[i].label.data());
    names.push_back(kPrograms[i].name.data());
    longest = std::max(longest, ImGui::CalcTextSize(labels.back()).x);
    if (kPrograms[i].model == settings.sideBySide[std::size_t(settings.splitPane)]) chosen = int(i);
  }
  const std::vector<const char*>& shown = longest + chrome <= width ? labels : names;
  ImGui::SetNextItemWidth(width);
  if (ImGui::Combo("##pane program", &chosen, shown.data(), int(shown.size())))
    settings.sideBySide[std::size_t(settings.splitPane)] = kPrograms[std::size_t(chosen)].model;
  noteText(shown[std::size_t(chosen)], ImGui::CalcTextSize(shown[std::size_t(chosen)]).x,
           width - chrome);
}

void materialControls(ViewerSettings& settings, Scene& scene) {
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
    noteItem("material");
  }
  const Material& material = scene.materials[std::size_t(settings.material)];
  if (!material.derivation.empty()) text("%s", material.derivation.c_str());  // the sliders' start
  lighting::MaterialConstants& c = scene.materials[std::size_t(settings.material)].constants;
  sliderDouble("k_ambient", c.kAmbient, 0.0f, 1.0f);
  const bool diffuseEdited = sliderDouble("k_diffuse", c.kDiffuse, 0.0f, 1.0f);
  const bool specularEdited = sliderDouble("k_specular", c.kSpecular, 0.0f, 1.0f);
  if (settings.keepConstraint && (diffuseEdited || specularEdited))
    keepWithinConstraint(c, diffuseEdited);
  const ImGuiStyle& style = ImGui::GetStyle();
  const float zeroButton = ImGui::CalcTextSize("n = 0").x + 2.0f * style.FramePadding.x;
  ImGui::PushItemWidth(ImGui::CalcItemWidth() - zeroButton - style.ItemSpacing.x);
  sliderDouble("n", c.shininess, 0.0f, 10000.0f, ImGuiSliderFlags_Logarithmic);
  ImGui::PopItemWidth();
  sameLineIfFits(zeroButton);
  if (button("n = 0")) c.shininess = 0.0;
  // The model's switches share lines where they fit: the scene tab must fit 1280x720
  // unscrolled. docs/model.md names the factors each one picks.
  const auto checkboxAlongside = [](const char* label, bool& value) {
    sameLineIfFits(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
                   ImGui::CalcTextSize(label).x);
    checkbox(label, value);
  };
  checkbox("normalize f(n)", c.normalized);
  checkboxAlongside("exact Blinn f", c.form.exactBlinnFactor);
  checkboxAlongside("S times N.L", c.form.specularTimesNoL);
  checkboxAlongside("match Phong: 4n (M)", settings.matchPhong);
  colorEdit("colour C", c.baseColor);

  const double sum = c.kDiffuse + c.kSpecular;
  const bool within = sum <= 1.0 && c.kAmbient <= 1.0;
  if (within) {
    text("k_d + k_s = %.2f <= 1, k_a <= 1", sum);
  } else {
    // Name what is over: k_a alone above 1 is as much "more out than in" as the sum.
    char over[96];
    if (sum > 1.0 && c.kAmbient > 1.0)
      std::snprintf(over, sizeof over, "k_d + k_s = %.2f, k_a = %.2f > 1", sum, c.kAmbient);
    else if (sum > 1.0)
      std::snprintf(over, sizeof over, "k_d + k_s = %.2f: more out than in", sum);
    else
      std::snprintf(over, sizeof over, "k_a = %.2f: more out than in", c.kAmbient);
    wrappedText(over, ImVec4(1.0f, 0.45f, 0.3f, 1.0f));
  }
  checkbox("keep within k_d + k_s <= 1", settings.keepConstraint);
}

void sceneTab(ViewerSettings& settings, Scene& scene, const PanelInfo& info,
              PanelRequests& requests) {
  programButtons(settings);
  const float labelRoom =
      ImGui::CalcTextSize("k_specular").x + ImGui::GetStyle().ItemInnerSpacing.x;
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x - labelRoom);
  int layout = int(settings.layout), term = int(settings.term);
  combo("view", layout, kLayoutLabels, kLayoutCount);
  combo("terms", term, kTermLabels, 4);
  settings.layout = Layout(layout);
  settings.term = Term(term);
  if (settings.layout == Layout::SideBySide) splitPanes(settings);
  if (settings.layout == Layout::Difference || settings.layout == Layout::WithDifference) {
    // The value shown is the top of the scale in levels of 255.
    float levels = settings.differenceScale * 255.0f;
    if (slider("heat", levels, 2.55f, 255.0f, "white at %.0f levels", "white at 255 levels",
               ImGuiSliderFlags_Logarithmic))
      settings.differenceScale = levels / 255.0f;
    heatLegend();
  }
  checkbox("wireframe (W)", settings.wireframe);
  sameLineIfFits(ImGui::GetFrameHeight() + ImGui::CalcTextSize("lights (L)").x + 8.0f);
  checkbox("lights (L)", settings.showMarkers);
  if (info.canTessellate) {
    requests.tessellationChanged = slider("mesh", settings.tessellation, 0.3f, 4.0f, "x %.2f",
                                          "x 4.00", ImGuiSliderFlags_Logarithmic);
  }
  ImGui::Separator();
  materialControls(settings, scene);
  ImGui::PopItemWidth();
}

void bar(ViewerSettings& settings, const PanelInfo& info) {
  const std::string line = "illum  " + std::string(programInfo(settings.model).label) + "   " +
                           (settings.showTimings ? info.frameRate + "   " : "") + "H: panel";
  ImGui::TextUnformatted(line.c_str());
  noteItem(line.c_str());
}

}  // namespace

bool slider(const char* label, float& value, float min, float max, const char* format,
            const char* widest, int flags) {
  // The value is drawn inside the slider: where that is narrower than its widest text (larger
  // text), the label goes above and the slider takes the panel's width.
  const float needed = ImGui::CalcTextSize(widest).x + 2.0f * ImGui::GetStyle().FramePadding.x;
  const PlacedItem placed = placeItem(label, needed);
  const bool changed = ImGui::SliderFloat(placed.id.c_str(), &value, min, max, format, flags);
  noteItem(placed.id.c_str());
  noteText(widest, needed, placed.width);
  return changed;
}

bool sliderDouble(const char* label, double& value, float min, float max, int flags) {
  float proxy = float(value);
  const bool changed = slider(label, proxy, min, max, "%.3f", "10000.000", flags);
  if (changed) value = proxy;
  return changed;
}

namespace {

// Three numbers side by side need room for `sample` each: where the line is narrower (larger
// text), the label goes above and the numbers take the panel's width. Returns the id to use,
// and notes each number's room for the no-clipping test.
std::string placeThreeNumbers(const char* label, const char* sample, float reserved) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float each = ImGui::CalcTextSize(sample).x + 2.0f * style.FramePadding.x;
  const float spacing = 2.0f * style.ItemInnerSpacing.x + reserved;
  const PlacedItem placed = placeItem(label, 3.0f * each + spacing);
  noteText(sample, each, (placed.width - spacing) / 3.0f);
  return placed.id;
}

}  // namespace

bool colorEdit(const char* label, glm::dvec3& color) {
  float proxy[3] = {float(color.r), float(color.g), float(color.b)};
  // ImGui drops the "R:" prefixes itself where they do not fit; the numbers must.
  const std::string id = placeThreeNumbers(
      label, "0.000", ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x);
  const bool changed =
      ImGui::ColorEdit3(id.c_str(), proxy, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
  noteItem(id.c_str());
  if (changed) color = {proxy[0], proxy[1], proxy[2]};
  return changed;
}

bool dragDouble3(const char* label, glm::dvec3& value, float speed) {
  float proxy[3] = {float(value.x), float(value.y), float(value.z)};
  const std::string id = placeThreeNumbers(label, "-00.00", 0.0f);
  const bool changed = ImGui::DragFloat3(id.c_str(), proxy, speed, 0.0f, 0.0f, "%.2f");
  noteItem(id.c_str());
  if (changed) value = {proxy[0], proxy[1], proxy[2]};
  return changed;
}

bool checkbox(const char* label, bool& value) {
  const float box = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x;
  const char* end = ImGui::FindRenderedTextEnd(label);
  if (box + ImGui::CalcTextSize(label, end).x <= ImGui::GetContentRegionAvail().x) {
    const bool changed = ImGui::Checkbox(label, &value);
    noteItem(label, box);
    return changed;
  }
  // Larger text than the line has room for: the box, and beside it its label wrapped, which
  // a click toggles as it would the label of a check box.
  ImGui::PushID(label);
  bool changed = ImGui::Checkbox("##box", &value);
  ImGui::PopID();
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  text("%s", std::string(label, end).c_str());
  if (ImGui::IsItemClicked()) value = !value, changed = true;
  return changed;
}

bool button(const char* label) {
  const bool pressed = ImGui::Button(label);
  noteItem(label, 2.0f * ImGui::GetStyle().FramePadding.x);
  return pressed;
}

void text(const char* format, ...) {
  char line[512];
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(line, sizeof line, format, arguments);
  va_end(arguments);
  wrappedText(line);
}

WrappedWords wrapWords(const ImFont* font, float size, std::string_view text, float width) {
  WrappedWords out;
  const auto measure = [&](std::string_view s) {
    return font->CalcTextSizeA(size, FLT_MAX, 0.0f, s.data(), s.data() + s.size()).x;
  };
  // Most lines fit: measured once, copied once, every frame.
  if (text.find('\n') == std::string_view::npos) {
    const float whole = measure(text);
    if (whole <= width) return {std::string(text), whole};
  }
  // ImGui's fonts have no kerning: a line's width is the sum of its words' and spaces'.
  const float space = measure(" ");
  float lineWidth = 0.0f;
  std::string line;
  bool started = false;  // a word is on the line, even an empty one: spaces that indent count
  const auto flush = [&] {
    out.text += (out.text.empty() ? "" : "\n") + line;
    line.clear();
    lineWidth = 0.0f;
    started = false;
  };
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find_first_of(" \n", start), text.size());
    std::string_view word = text.substr(start, end - start);
    float wordWidth = measure(word);
    out.longestWord = std::max(out.longestWord, wordWidth);
    if (started && lineWidth + space + wordWidth > width) flush();
    // A word longer than the whole line (a path) is cut where it must be.
    while (!started && word.size() > 1 && measure(word) > width) {
      std::size_t fits = 1;
      while (fits < word.size() && measure(word.substr(0, fits + 1)) <= width) ++fits;
      line = std::string(word.substr(0, fits));
      flush();
      word.remove_prefix(fits);
      wordWidth = measure(word);
    }
    line += (started ? " " : "") + std::string(word);
    lineWidth += (started ? space : 0.0f) + wordWidth;
    started = true;
    if (end < text.size() && text[end] == '\n') flush();
    start = end + 1;
  }
  flush();
  return out;
}

void wrappedText(const char* line, std::optional<ImVec4> color) {
  const float room = ImGui::GetContentRegionAvail().x;
  // Between words only: ImGui's own wrapping also breaks after '.' and ',', as in "7." "50".
  const WrappedWords wrapped = wrapWords(ImGui::GetFont(), ImGui::GetFontSize(), line, room);
  if (color) ImGui::PushStyleColor(ImGuiCol_Text, *color);
  ImGui::TextUnformatted(wrapped.text.c_str());
  if (color) ImGui::PopStyleColor();
  // A word longer than the line is cut, and noted so.
  noteText(line, std::max(wrapped.longestWord, ImGui::GetItemRectSize().x), room);
}

glm::vec2 TakenRects::place(glm::vec2 at, glm::vec2 size, glm::vec2 step) {
  const auto covers = [&](glm::vec2 p) {
    for (const glm::vec4& r : rects)
      if (p.x < r.z && r.x < p.x + size.x && p.y < r.w && r.y < p.y + size.y) return true;
    return false;
  };
  for (int tries = 0; tries < 64 && covers(at); ++tries) at += step;
  rects.push_back({at.x, at.y, at.x + size.x, at.y + size.y});
  return at;
}

void sameLineIfFits(float width) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= right) ImGui::SameLine();
}

void drawHeatBar(ImDrawList* draw, ImVec2 origin, float width, float height) {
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
}

PanelRequests drawPanel(ViewerSettings& settings, Scene& scene, const PanelInfo& info, float x,
                        float y, float width, float height) {
  PanelRequests requests;
  const bool floating = settings.panel == PanelMode::Floating;
  if (!floating) settings.floatingFolded.reset();  // floated again, it starts folded again
  if (settings.panel == PanelMode::Hidden) return requests;
  if (!floating) {
    ImGui::SetNextWindowPos({x, y}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({width, height}, ImGuiCond_Always);
  }
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
  if (settings.panel == PanelMode::Bar) {
    labelFitTab("");
    ImGui::Begin("illum bar", nullptr, fixed | ImGuiWindowFlags_NoTitleBar);
    bar(settings, info);
    ImGui::End();
    return requests;
  }
  // Presenting, the title is short and, folded, in the picture's font (which a larger
  // presentation scale leaves as it is): the folded panel is only as wide as that title, at
  // the top right, clear of the panes' captions at their top left.
  const char* const floatingTitle = "illum   F5: dock";
  const ImGuiStyle& style = ImGui::GetStyle();
  const ImFont* titleFont = pictureFont();
  const float foldedWidth =
      titleFont->CalcTextSizeA(titleFont->FontSize, FLT_MAX, 0.0f, floatingTitle).x +
      titleFont->FontSize + 4.0f * style.FramePadding.x + 2.0f * style.WindowPadding.x;
  if (floating && !settings.floatingFolded) {
    // The lecturer's to move, resize and unfold; placed afresh, folded, each time it is
    // floated, so the picture starts whole.
    ImGui::SetNextWindowPos({x + width - foldedWidth, y}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({foldedWidth, height}, ImGuiCond_Always);
    ImGui::SetNextWindowCollapsed(true, ImGuiCond_Always);
    settings.floatingFolded = true;
  }
  const std::string title =
      floating ? std::string(floatingTitle) + "###illum floating"
               : "illum   " + (settings.showTimings ? info.frameRate : std::string()) + "###illum";
  const bool foldedTitle = floating && *settings.floatingFolded;
  if (foldedTitle) ImGui::PushFont(pictureFont());
  ImGui::Begin(title.c_str(), nullptr, floating ? ImGuiWindowFlags_NoSavedSettings : fixed);
  if (foldedTitle) ImGui::PopFont();
  if (floating && ImGui::IsWindowCollapsed() != *settings.floatingFolded) {
    // Unfolded to the panel's size or folded to the title's, keeping its right edge.
    const bool folded = ImGui::IsWindowCollapsed();
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowWidth();
    const float newWidth = folded ? foldedWidth : width;
    ImGui::SetWindowSize({newWidth, folded ? ImGui::GetWindowHeight() : height});
    ImGui::SetWindowPos({std::max(0.0f, right - newWidth), ImGui::GetWindowPos().y});
    settings.floatingFolded = folded;
  }
  if (floating && ImGui::IsWindowCollapsed()) {
    const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    requests.foldedBar = ImVec4(at.x, at.y, at.x + size.x, at.y + size.y);
  }
  // Scrolled, not shortened, when larger text leaves no room: "sce..." names no tab.
  if (ImGui::BeginTabBar("tabs", ImGuiTabBarFlags_FittingPolicyScroll)) {
    for (int tab = 0; tab < 5; ++tab) {
      const bool select = settings.selectTab && int(*settings.selectTab) == tab;
      if (!ImGui::BeginTabItem(kTabLabels[tab], nullptr,
                               select ? ImGuiTabItemFlags_SetSelected : 0))
        continue;
      labelFitTab(kTabLabels[tab]);
      switch (PanelTab(tab)) {
        case PanelTab::Scene:
          sceneTab(settings, scene, info, requests);
          break;
        case PanelTab::Lights:
          lightsTab(settings, scene);
          break;
        case PanelTab::Lobe:
          lobeTab(settings, scene, info);
          break;
        case PanelTab::Probe:
          probeTab(settings, info);
          break;
        case PanelTab::Frame:
          frameTab(settings, info, requests);
          break;
      }
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  settings.selectTab.reset();
  ImGui::End();
  return requests;
}

}  // namespace illum
