// SPDX-License-Identifier: MIT
#include "viewer/actions.h"

#include "core/decimal.h"
#include "scene/limits.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

namespace illum {
namespace {

struct VerbRow {
  const char* word;
  Action::Verb verb;
  const char* usage;  // as the help shows it
};

const VerbRow kVerbs[] = {
    {"key", Action::Verb::Key,
     "key NAME        a key of the table below, e.g. key 2, key s, key ctrl+r"},
    {"wait", Action::Verb::Wait,
     "wait N|reload   let N frames pass, or wait for the shader folder's next reload (an edit "
     "saved in it, Ctrl+R)"},
    {"set", Action::Verb::Set,
     "set NAME VALUE  NAME: k_ambient k_diffuse k_specular shininess ambient, or as the "
     "panel names them: k_a k_d k_s n"},
    {"add-light", Action::Verb::AddLight, "add-light       add a point light"},
    {"panel", Action::Verb::Panel,
     "panel on|bar|off|float  dock the panel, collapse it to a bar, hide it, or present: the "
     "picture fills the window, the panel floats over it"},
    {"tab", Action::Verb::Tab, "tab NAME        show a panel tab: scene lights lobe probe frame"},
    {"probe", Action::Verb::Probe,
     "probe X Y       probe the window's pixel X, Y (from the top left)"},
    {"resize", Action::Verb::Resize,
     "resize WxH      resize the window, which lays itself out again"},
    {"reload", Action::Verb::Reload,
     "reload [DIR]    rebuild the programs from DIR or the shader folder"},
    {"save", Action::Verb::Save, "save [FILE]     write the scene as glTF with extras.illum"},
    {"screenshot", Action::Verb::Screenshot, "screenshot [FILE]  write the window as PNG"},
    {"record", Action::Verb::Record, "record [FILE]|stop  start an MP4 (ffmpeg), or stop it"},
    {"auto", Action::Verb::Auto, "auto [E]        the cheapest program within error E"},
    {"orbit-lights", Action::Verb::OrbitLights, "orbit-lights    every light orbits the scene"},
    {"light", Action::Verb::Light,
     "light I position X Y Z|colour R G B|intensity V|on|off  edit light I (from 0)"},
    {"camera", Action::Verb::Camera,
     "camera orbit YAW PITCH|zoom STEPS|pan DX DY|reset  degrees; steps of 10%; view heights"},
    {"pane", Action::Verb::Pane,
     "pane I program NAME  the three-way split's pane I (0 to 2) shows program NAME"},
    {"report", Action::Verb::Report,
     "report          RSS, GL objects, frame rate, pass times, picture area to stderr"},
    {"quit", Action::Verb::Quit, "quit            close the window"},
};

// Untrusted text for one error line: control characters as '?', cut at `most` characters.
// (The fuzzer found a key name of control bytes echoed whole into the message.)
std::string shown(std::string text, std::size_t most) {
  if (text.size() > most) text = text.substr(0, most - 3) + "...";
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return text;
}

std::string lowered(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::optional<double> finiteNumber(const std::string& word) {
  return decimalNumber(word);
}

std::optional<int> wholeNumber(const std::string& word, int min, int max) {
  return wholeNumberIn(word, min, max);
}

template <typename List>
std::string joined(const List& words) {
  std::string out;
  for (const auto& word : words) out += (out.empty() ? "" : ", ") + std::string(word);
  return out;
}

// What follows a sub-command's word: how many numbers, and the range each must lie in.
struct WordArguments {
  std::size_t count = 0;
  double least = 0.0, most = 0.0;
  const char* range = "";  // the range, as a message says it
};

// words[at], one of `choices` ("color" read as "colour"), into action.name, and the numbers
// after it into action.numbers; the message on failure.
std::optional<std::string> wordAndNumbers(const std::vector<std::string>& words, std::size_t at,
                                          const std::map<std::string, WordArguments>& choices,
                                          const std::string& what, Action& action) {
  action.name = lowered(words[at]);
  if (action.name == "color") action.name = "colour";
  const auto word = choices.find(action.name);
  if (word == choices.end()) {
    std::vector<std::string> names;
    for (const auto& choice : choices) names.push_back(choice.first);
    return "unknown " + what + " '" + words[at] + "' (expected " + joined(names) + ")";
  }
  if (words.size() != at + 1 + word->second.count)
    return action.name + " takes " + std::to_string(word->second.count) + " number(s)";
  for (std::size_t i = at + 1; i < words.size(); ++i) {
    const auto value = finiteNumber(words[i]);
    if (!value || *value < word->second.least || *value > word->second.most)
      return action.name + " takes numbers " + word->second.range + ", got '" + words[i] + "'";
    action.numbers.push_back(*value);
  }
  return std::nullopt;
}

// `set NAME VALUE`: the name (short or long) and a value in its range.
std::optional<std::string> parseSet(const std::vector<std::string>& words, Action& action) {
  action.name = lowered(words[1]);
  // Short names beside the long ones; n is what the panel's slider calls the shininess.
  static const std::map<std::string, std::string> kShortNames = {
      {"k_a", "k_ambient"}, {"k_d", "k_diffuse"}, {"k_s", "k_specular"}, {"n", "shininess"}};
  if (const auto alias = kShortNames.find(action.name); alias != kShortNames.end())
    action.name = alias->second;
  const auto& names = settableNames();
  if (std::find(names.begin(), names.end(), action.name) == names.end())
    return "cannot set '" + words[1] + "' (expected " + joined(names) + ", or k_a k_d k_s n)";
  const auto value = finiteNumber(words[2]);
  if (!value) return "expected a number, got '" + words[2] + "'";
  // The scene's own numbers obey the loader's rule, so what the viewer saves loads again.
  const bool sceneValue = action.name == "k_ambient" || action.name == "k_diffuse" ||
                          action.name == "k_specular" || action.name == "shininess" ||
                          action.name == "ambient";
  if (sceneValue && !(*value >= 0.0 && *value <= kMaxShadingValue))
    return action.name + " must be from 0 to 1e30, as in a scene file; got '" + words[2] + "'";
  if (action.name == "shininess" && *value > 0.0 &&
      *value < double(std::numeric_limits<float>::min()))
    return "shininess " + words[2] +
           " is below the smallest normal float, which the GPU reads as 0; set 0 or at least "
           "1.2e-38";
  // The viewer's own settings: a switch is 0 or 1, a slider takes its slider's range.
  struct Range {
    double min, max;
  };
  static const std::map<std::string, Range> kRanges = {
      {"incidence", {0.0, 89.0}}, {"ui-scale", {0.5, 3.0}},  {"mesh", {0.3, 4.0}},
      {"heat", {2.55, 255.0}},    {"exposure", {-8.0, 8.0}}, {"outer-ring", {0.1, 1000.0}}};
  if (const auto range = kRanges.find(action.name); range != kRanges.end()) {
    if (!(*value >= range->second.min && *value <= range->second.max)) {
      char expected[96];
      std::snprintf(expected, sizeof expected, "%s takes %g to %g, got '", action.name.c_str(),
                    range->second.min, range->second.max);
      return expected + words[2] + "'";
    }
  } else if (!sceneValue && *value != 0.0 && *value != 1.0) {
    return action.name + " is a switch: 0 or 1, got '" + words[2] + "'";
  }
  action.value = *value;
  action.hasValue = true;
  return std::nullopt;
}

// `pane N program NAME`.
std::optional<std::string> parsePane(const std::vector<std::string>& words, const char* usage,
                                     Action& action) {
  const auto index = wholeNumber(words[1], 0, 2);
  if (!index) return "expected a pane from 0 to 2, got '" + words[1] + "'";
  if (lowered(words[2]) != "program") return std::string("expected ") + usage;
  const auto model = shadingModelNamed(lowered(words[3]));
  if (!model) {
    std::vector<std::string> names;
    for (const ProgramInfo& program : kPrograms) names.emplace_back(program.name);
    return "unknown program '" + words[3] + "' (expected " + joined(names) + ")";
  }
  action.count = *index;
  action.model = *model;
  return std::nullopt;
}

// `resize WxH`.
std::optional<std::string> parseResize(const std::vector<std::string>& words, Action& action) {
  const std::size_t x = words[1].find('x');
  const auto width = wholeNumber(words[1].substr(0, x), 64, 16384);
  const auto height =
      x == std::string::npos ? std::nullopt : wholeNumber(words[1].substr(x + 1), 64, 16384);
  if (!width || !height)
    return "expected WxH with each side from 64 to 16384, got '" + words[1] + "'";
  action.count = *width;
  action.y = *height;
  return std::nullopt;
}

// `light N SETTING NUMBERS...`.
std::optional<std::string> parseLight(const std::vector<std::string>& words, Action& action) {
  const auto index = wholeNumber(words[1], 0, int(kMaxLights) - 1);
  if (!index)
    return "expected a light's number from 0 to " + std::to_string(kMaxLights - 1) + ", got '" +
           words[1] + "'";
  action.count = *index;
  // The loader's ranges, so that what the viewer saves loads again.
  static const std::map<std::string, WordArguments> kWords = {
      {"position", {3, -kMaxCoordinate, kMaxCoordinate, "within 1e18"}},
      {"colour", {3, 0.0, kMaxShadingValue, "from 0 to 1e30"}},
      {"intensity", {1, 0.0, kMaxShadingValue, "from 0 to 1e30"}},
      {"on", {}},
      {"off", {}}};
  return wordAndNumbers(words, 2, kWords, "light setting", action);
}

// `probe X Y`.
std::optional<std::string> parseProbe(const std::vector<std::string>& words, Action& action) {
  const auto x = wholeNumber(words[1], 0, 1 << 16), y = wholeNumber(words[2], 0, 1 << 16);
  if (!x || !y)
    return "expected two whole numbers of pixels, got '" + words[1] + " " + words[2] + "'";
  action.count = *x;
  action.y = *y;
  return std::nullopt;
}

// `wait N` frames, or `wait reload`.
std::optional<std::string> parseWait(const std::vector<std::string>& words, Action& action) {
  if (lowered(words[1]) == "reload") {
    action.hasValue = true;
    return std::nullopt;
  }
  const auto frames = wholeNumber(words[1], 0, 1000000);
  if (!frames) return "expected a whole number of frames from 0 to 1000000, got '" + words[1] + "'";
  action.count = *frames;
  return std::nullopt;
}

// One action's words into `action`; the message without the position on failure.
std::optional<std::string> parseOne(const std::vector<std::string>& words, Action& action) {
  const std::string verb = lowered(words[0]);
  const auto row = std::find_if(std::begin(kVerbs), std::end(kVerbs),
                                [&verb](const VerbRow& r) { return verb == r.word; });
  if (row == std::end(kVerbs))
    return "unknown action (expected " + joined([] {
             std::vector<std::string> names;
             for (const VerbRow& r : kVerbs) names.emplace_back(r.word);
             return names;
           }()) +
           ")";
  action.verb = row->verb;
  const std::size_t arguments = words.size() - 1;
  const auto expect = [&](std::size_t least, std::size_t most) -> std::optional<std::string> {
    if (arguments >= least && arguments <= most) return std::nullopt;
    return std::string("expected ") + row->usage;
  };
  const std::string first = arguments > 0 ? words[1] : "";
  switch (action.verb) {
    case Action::Verb::Key:
      if (auto bad = expect(1, 1)) return bad;
      action.key = keyNamed(first);
      if (!action.key) {
        std::vector<std::string> names;
        for (const KeyBinding& binding : keyBindings()) names.push_back(binding.name);
        return "unknown key '" + first + "' (expected " + joined(names) + ")";
      }
      return std::nullopt;
    case Action::Verb::Wait:
      if (auto bad = expect(1, 1)) return bad;
      return parseWait(words, action);
    case Action::Verb::Set:
      if (auto bad = expect(2, 2)) return bad;
      return parseSet(words, action);
    case Action::Verb::Panel:
      if (auto bad = expect(1, 1)) return bad;
      action.name = lowered(first);
      if (action.name != "on" && action.name != "bar" && action.name != "off" &&
          action.name != "float")
        return "expected on, bar, off or float, got '" + first + "'";
      return std::nullopt;
    case Action::Verb::Tab: {
      if (auto bad = expect(1, 1)) return bad;
      action.name = lowered(first);
      const auto& names = panelTabNames();
      if (std::find(names.begin(), names.end(), action.name) == names.end())
        return "unknown tab '" + first + "' (expected " + joined(names) + ")";
      return std::nullopt;
    }
    case Action::Verb::Probe:
      if (auto bad = expect(2, 2)) return bad;
      return parseProbe(words, action);
    case Action::Verb::Resize:
      if (auto bad = expect(1, 1)) return bad;
      return parseResize(words, action);
    case Action::Verb::Auto:
      if (auto bad = expect(0, 1)) return bad;
      if (arguments == 1) {
        const auto value = finiteNumber(first);
        if (!value || !(*value > 0.0 && *value <= 1.0))
          return "expected a fraction in (0, 1], got '" + first + "'";
        action.value = *value;
        action.hasValue = true;
      }
      return std::nullopt;
    case Action::Verb::Reload:
    case Action::Verb::Save:
    case Action::Verb::Screenshot:
    case Action::Verb::Record:
      if (auto bad = expect(0, 1)) return bad;
      action.name = first;
      action.hasValue = arguments == 1;
      return std::nullopt;
    case Action::Verb::Light:
      if (arguments < 2) return std::string("expected ") + row->usage;
      return parseLight(words, action);
    case Action::Verb::Camera: {
      if (arguments < 1) return std::string("expected ") + row->usage;
      static const std::map<std::string, WordArguments> kWords = {
          {"orbit", {2, -1e6, 1e6, "within 1e6"}},
          {"zoom", {1, -1e6, 1e6, "within 1e6"}},
          {"pan", {2, -1e6, 1e6, "within 1e6"}},
          {"reset", {}}};
      return wordAndNumbers(words, 1, kWords, "camera move", action);
    }
    case Action::Verb::Pane:
      if (auto bad = expect(3, 3)) return bad;
      return parsePane(words, row->usage, action);
    case Action::Verb::AddLight:
    case Action::Verb::OrbitLights:
    case Action::Verb::Report:
    case Action::Verb::Quit:
      return expect(0, 0);
  }
  return std::nullopt;
}

}  // namespace

const std::vector<std::string>& settableNames() {
  static const std::vector<std::string> names = {
      "k_ambient",
      "k_diffuse",
      "k_specular",
      "shininess",
      "ambient",
      "normalize",           // 1: the lobe times f(n), 0: the unnormalized model
      "exact-blinn-factor",  // 1: Blinn's exact factor (10e), 0: (n+8)/(8 pi)
      "specular-times-nl",   // 1: S times N.L (4b), 0: S as (4)
      "light-falloff",       // 1: glTF's, 1 / d^2 and the range, 0: the lecture notes' none
      "incidence",           // the lobe plot's angle of incidence, degrees
      "log-scale",           // the lobe plot's radial axis: 1 logarithmic, 0 linear
      "across",              // 1: the lobe plot cuts across the plane of incidence, through R
      "fixed-scale",         // 1: the lobe plot's outer ring stays at outer-ring's value
      "outer-ring",          // the fixed scale's outer ring, 0.1 to 1000
      "ui-scale",            // the presentation scale, 0.5 to 3
      "mesh",                // the built-in scene's tessellation, times 0.3 to 4
      "heat",                // the difference view's top, in levels of 255 (2.55 to 255)
      "keep-within",         // 1: editing k_d or k_s keeps k_d + k_s <= 1
      "exposure",            // stops, -8 to 8: the picture times 2^stops before the clamp
      "over-one",            // 1: what the clamp cuts (a channel above 1) in cyan
      "pane-times",          // 1: each pane's caption shows its frame time
      "pane-errors",         // 1: ... and its RMSE against per-pixel Phong
      "timings",             // 0: no live frame rate or pass times in the panel
  };
  return names;
}

const std::vector<std::string>& panelTabNames() {
  static const std::vector<std::string> names = {"scene", "lights", "lobe", "probe", "frame"};
  return names;
}

Expected<std::vector<Action>> parseActions(std::string_view script) {
  std::vector<Action> actions;
  std::size_t start = 0;
  int position = 0;
  while (start <= script.size()) {
    std::size_t end = script.find(';', start);
    if (end == std::string_view::npos) end = script.size();
    const std::string text(script.substr(start, end - start));
    start = end + 1;
    std::istringstream stream(text);
    std::vector<std::string> words;
    for (std::string word; stream >> word;) words.push_back(word);
    if (words.empty()) continue;  // "a; ; b" and a trailing ';' are fine
    Action action;
    action.position = ++position;
    action.text = text.substr(text.find_first_not_of(" \t\n\r\f\v"));
    action.text.erase(action.text.find_last_not_of(" \t\n\r\f\v") + 1);
    if (auto message = parseOne(words, action))
      return Error{ErrorKind::BadOption, "--actions",
                   "action " + std::to_string(action.position) + " ('" + shown(action.text, 60) +
                       "'): " + shown(*message, 400)};
    actions.push_back(std::move(action));
  }
  return actions;
}

std::string actionsHelpText() {
  std::string text;
  for (const VerbRow& row : kVerbs) text += std::string("    ") + row.usage + "\n";
  text +=
      "    set also takes normalize, exact-blinn-factor, specular-times-nl (0 or 1),\n"
      "    light-falloff (0 or 1: glTF's 1/d^2 and range, or the lecture notes' none),\n"
      "    mesh (0.3..4, the built-in scene), heat (2.55..255 levels), keep-within (0 or 1),\n"
      "    exposure (stops, -8..8), over-one (0 or 1: values the clamp cuts in cyan),\n"
      "    incidence (degrees), log-scale (0 or 1), ui-scale (0.5..3),\n"
      "      across (0 or 1: the lobe plot's cut through R, across the plane of incidence),\n"
      "      fixed-scale (0 or 1) and outer-ring (0.1..1000: the lobe plot's fixed scale),\n"
      "      pane-times and pane-errors (0 or 1: the captions' frame time, RMSE vs Phong),\n"
      "      timings (0 or 1: the panel's live frame rate and pass times)\n";
  return text;
}

}  // namespace illum
