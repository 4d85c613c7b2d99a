// SPDX-License-Identifier: MIT
#include "options.h"

#include "render_options.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>

namespace illum {
namespace {

Error badOption(const std::string& option, const std::string& message) {
  return Error{ErrorKind::BadOption, option, message};
}

std::optional<int> parseInt(const std::string& text, int min, int max) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [at, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || at != end || value < min || value > max) return std::nullopt;
  return value;
}

// Walks the arguments, splitting "--name=value" and fetching separate values.
class ArgumentCursor {
 public:
  explicit ArgumentCursor(const std::vector<std::string>& arguments) : arguments_(arguments) {}

  bool done() const { return index_ >= arguments_.size(); }

  // The next argument; for "--name=value" the name, with the value kept for value().
  std::string next() {
    std::string argument = arguments_[index_++];
    inlineValue_.reset();
    if (argument.rfind("--", 0) == 0) {
      if (const auto equals = argument.find('='); equals != std::string::npos) {
        inlineValue_ = argument.substr(equals + 1);
        argument.resize(equals);
      }
    }
    return argument;
  }

  Expected<std::string> value(const std::string& option) {
    if (inlineValue_) return *std::exchange(inlineValue_, std::nullopt);
    // "--frames --out x" means the value was forgotten, not that it is "--out".
    if (done() || arguments_[index_].rfind("--", 0) == 0) return badOption(option, "needs a value");
    return arguments_[index_++];
  }

  bool hasInlineValue() const { return inlineValue_.has_value(); }

 private:
  const std::vector<std::string>& arguments_;
  std::size_t index_ = 0;
  std::optional<std::string> inlineValue_;
};

// "all", one program, or several separated by commas ("phong,blinn"), each once.
Expected<std::vector<ShadingModel>> parseModels(const std::string& text) {
  if (text == "all")
    return std::vector<ShadingModel>(kAllShadingModels.begin(), kAllShadingModels.end());
  std::vector<ShadingModel> models;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, comma - start);
    const auto model = shadingModelNamed(name);
    if (!model)
      return badOption("--model", "unknown model '" + name + "' (expected " +
                                      programNameList(", ") + " or all, or a list: phong,blinn)");
    if (std::find(models.begin(), models.end(), *model) != models.end())
      return badOption("--model", "'" + name + "' is listed twice");
    models.push_back(*model);
    start = comma + 1;
  }
  return models;
}

Status parseFolder(const std::string& option, ArgumentCursor& cursor,
                   std::filesystem::path& folder) {
  auto value = cursor.value(option);
  if (!value) return value.error();
  if (value->empty()) return badOption(option, "expected a folder, got ''");
  folder = *value;
  return success();
}

Status parseViewOption(const std::string& option, ArgumentCursor& cursor, ViewerOptions& viewer) {
  if (option == "--no-panel") {
    viewer.showPanel = false;
    return success();
  }
  if (option != "--size" && option != "--shader-dir" && option != "--screenshot" &&
      option != "--exit-after-frames" && option != "--actions" && option != "--ui-scale")
    return badOption(option, "unknown option for 'illum view'");
  auto value = cursor.value(option);
  if (!value) return value.error();
  const std::string& text = *value;
  if (option == "--size") {
    auto size = parseSize(text);
    if (!size) return size.error();
    std::tie(viewer.width, viewer.height) = *size;
  } else if (option == "--shader-dir") {
    if (!std::filesystem::is_directory(text))
      return badOption(option, "'" + text + "' is not a folder");
    viewer.shaderDir = text;
  } else if (option == "--screenshot") {
    if (text.empty()) return badOption(option, "expected a file name, got ''");
    viewer.screenshot = text;
  } else if (option == "--exit-after-frames") {
    auto frames = parseInt(text, 1, kMaxFrames);
    if (!frames)
      return badOption(option, "expected a whole number from 1 to " + std::to_string(kMaxFrames) +
                                   ", got '" + text + "'");
    viewer.exitAfterFrames = *frames;
  } else if (option == "--ui-scale") {
    char* end = nullptr;
    const double scale = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(scale >= 0.5 && scale <= 3.0))
      return badOption(option, "expected a scale from 0.5 to 3, got '" + text + "'");
    viewer.uiScale = float(scale);
  } else {  // --actions: parsed whole now, so a typo fails before the window opens
    auto actions = parseActions(text);
    if (!actions) return actions.error();
    viewer.actions = std::move(actions.value());
  }
  return success();
}

Status parseRenderOption(const std::string& option, ArgumentCursor& cursor, RenderJob& render) {
  auto ciOption = parseCiRenderOption(
      option, [&] { return cursor.value(option); }, cursor.hasInlineValue(), render);
  if (!ciOption) return ciOption.error();
  if (*ciOption) return success();
  if (option == "--srgb") {
    if (cursor.hasInlineValue()) return badOption(option, "takes no value");
    render.srgb = true;
    return success();
  }
  if (option == "--max-error") {
    auto value = cursor.value(option);
    if (!value) return value.error();
    char* end = nullptr;
    const double fraction = std::strtod(value->c_str(), &end);
    if (value->empty() || *end != '\0' || !(fraction > 0.0 && fraction <= 1.0))
      return badOption(option,
                       "expected a fraction in (0, 1], e.g. 0.01 for RMSE within 2.55 "
                       "levels and 1% of the highlight, got '" +
                           *value + "'");
    render.maxError = fraction;
    return success();
  }
  if (option == "--shader-dir") {
    auto value = cursor.value(option);
    if (!value) return value.error();
    if (!std::filesystem::is_directory(*value))
      return badOption(option, "'" + *value + "' is not a folder");
    render.shaderDir = *value;
    return success();
  }
  if (option == "--video") {
    auto value = cursor.value(option);
    if (!value) return value.error();
    if (std::filesystem::path(*value).extension() != ".mp4")
      return badOption(option, "expected a file name ending in .mp4, got '" + *value + "'");
    render.video = *value;
    return success();
  }
  if (option != "--model" && option != "--size" && option != "--frames" && option != "--out" &&
      option != "--backend")
    return badOption(option, "unknown option for 'illum render'");
  auto value = cursor.value(option);
  if (!value) return value.error();
  const std::string& text = *value;
  if (option == "--model") {
    auto models = parseModels(text);
    if (!models) return models.error();
    render.models = *models;
  } else if (option == "--size") {
    auto size = parseSize(text);
    if (!size) return size.error();
    std::tie(render.width, render.height) = *size;
  } else if (option == "--frames") {
    auto frames = parseInt(text, 1, kMaxFrames);
    if (!frames)
      return badOption(option, "expected a whole number from 1 to " + std::to_string(kMaxFrames) +
                                   ", got '" + text + "'");
    render.frames = *frames;
  } else if (option == "--out") {
    if (text.empty()) return badOption(option, "expected a folder, got ''");
    render.out = text;
  } else {  // --backend
    auto backend = backendNamed(text);
    if (!backend)
      return badOption(option, "unknown backend '" + text + "' (expected auto, egl or osmesa)");
    render.backend = *backend;
  }
  return success();
}

Status parseExportOption(const std::string& option, ArgumentCursor& cursor, ExportJob& options) {
  if (option != "--target" && option != "--part" && option != "--out" && option != "--lights")
    return badOption(option, "unknown option for 'illum export-shaders'");
  auto value = cursor.value(option);
  if (!value) return value.error();
  const std::string& text = *value;
  if (option == "--target") {
    bool known = false;
    for (GlslTarget target :
         {GlslTarget::Glsl330, GlslTarget::Es300, GlslTarget::Three, GlslTarget::Vulkan})
      if (text == targetName(target)) {
        options.target = target;
        known = true;
      }
    if (!known)
      return badOption(option,
                       "unknown target '" + text + "' (expected glsl330, es300, three or vulkan)");
  } else if (option == "--part") {
    if (text == "programs") {
      options.part = ExportPart::Programs;
    } else if (text == "library") {
      options.part = ExportPart::Library;
    } else {
      return badOption(option, "unknown part '" + text + "' (expected programs or library)");
    }
  } else if (option == "--out") {
    if (text.empty()) return badOption(option, "expected a folder, got ''");
    options.out = text;
  } else {  // --lights
    auto count = parseInt(text, 1, 16);
    if (!count)
      return badOption(option, "expected a whole number from 1 to 16, got '" + text + "'");
    options.lightCount = *count;
  }
  return success();
}

// A finite number in [min, max].
Expected<double> parseNumber(const std::string& option, const std::string& text, double min,
                             double max, const std::string& expected) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value) || value < min || value > max)
    return badOption(option, "expected " + expected + ", got '" + text + "'");
  return value;
}

Status parseCompareOption(const std::string& option, ArgumentCursor& cursor, CompareJob& job) {
  if (option == "--allow-missing" || option == "--thresholds-only") {
    if (cursor.hasInlineValue()) return badOption(option, "takes no value");
    (option == "--allow-missing" ? job.options.allowMissing : job.thresholdsOnly) = true;
    return success();
  }
  if (option != "--max" && option != "--mean" && option != "--p99" && option != "--bad-share" &&
      option != "--flip" && option != "--ppd" && option != "--diff" && option != "--report" &&
      option != "--junit")
    return badOption(option, "unknown option for 'illum compare'");
  auto value = cursor.value(option);
  if (!value) return value.error();
  const std::string& text = *value;
  if (option == "--diff" || option == "--report" || option == "--junit") {
    if (text.empty()) return badOption(option, "expected a path, got ''");
    (option == "--diff"     ? job.options.diffDir
     : option == "--report" ? job.report
                            : job.junit) = text;
    return success();
  }
  const bool levels = option == "--max" || option == "--mean" || option == "--p99";
  auto number = option == "--ppd"
                    ? parseNumber(option, text, 1e-3, 1e4, "pixels per degree, above 0")
                : levels ? parseNumber(option, text, 0.0, 255.0, "levels from 0 to 255")
                         : parseNumber(option, text, 0.0, 1.0, "a fraction from 0 to 1");
  if (!number) return number.error();
  CompareThresholds& thresholds = job.options.thresholds;
  if (option == "--ppd") {
    job.options.pixelsPerDegree = *number;
  } else {
    (option == "--max"         ? thresholds.max
     : option == "--mean"      ? thresholds.mean
     : option == "--p99"       ? thresholds.p99
     : option == "--bad-share" ? thresholds.badShare
                               : thresholds.flipMean) = *number;
  }
  return success();
}

}  // namespace

Expected<std::pair<int, int>> parseSize(const std::string& text) {
  const auto x = text.find('x');
  const std::string limit = std::to_string(kMaxFrameSide);
  if (x != std::string::npos) {
    const auto width = parseInt(text.substr(0, x), 1, kMaxFrameSide);
    const auto height = parseInt(text.substr(x + 1), 1, kMaxFrameSide);
    if (width && height) return std::pair{*width, *height};
  }
  return badOption("--size",
                   "expected WxH with each side from 1 to " + limit + ", got '" + text + "'");
}

Expected<CommandLine> parseCommandLine(const std::vector<std::string>& arguments) {
  CommandLine result;
  ArgumentCursor cursor(arguments);
  std::optional<std::filesystem::path>* scene = &result.view.scene;
  // A first word that is no option names the command; without one, the viewer's options or
  // a scene file may follow directly ("illum scene.gltf", "illum --size 800x600").
  const bool commandGiven = !arguments.empty() && arguments[0].rfind("-", 0) != 0;
  const std::string first = arguments.empty() ? "" : arguments[0];
  if (first == "--help" || first == "-h" || first == "help") {
    result.command = CommandLine::Command::Help;
    return result;
  }
  if (first == "--version") {
    result.command = CommandLine::Command::Version;
    return result;
  }
  if (commandGiven) {
    cursor.next();
    if (first == "render") {
      result.command = CommandLine::Command::Render;
      scene = nullptr;  // scenes are collected in result.render.scenes
    } else if (first == "export-shaders") {
      result.command = CommandLine::Command::ExportShaders;
      scene = nullptr;
    } else if (first == "make-assets") {
      result.command = CommandLine::Command::MakeAssets;
      scene = nullptr;
    } else if (first == "bench") {
      result.command = CommandLine::Command::Bench;
      scene = nullptr;
    } else if (first == "compare") {
      result.command = CommandLine::Command::Compare;
      scene = nullptr;
    } else if (first == "view") {
      result.command = CommandLine::Command::View;
    } else if (std::filesystem::path(first).has_extension()) {
      result.view.scene = first;  // "illum scene.gltf"
    } else {
      return badOption(first,
                       "unknown command (expected view, render, compare, export-shaders, bench or "
                       "make-assets)");
    }
  }

  while (!cursor.done()) {
    const std::string argument = cursor.next();
    if (argument == "--help" || argument == "-h") {
      result.compareHelp = result.command == CommandLine::Command::Compare;
      result.helpTopic = result.command;  // each command's own options
      result.command = CommandLine::Command::Help;
      return result;
    }
    if (result.command == CommandLine::Command::Compare && argument.rfind("-", 0) != 0) {
      std::filesystem::path& side =
          result.compare.reference.empty() ? result.compare.reference : result.compare.test;
      if (!result.compare.test.empty())
        return badOption(argument, "unexpected argument (compare takes REFERENCE and TEST)");
      side = argument;
      continue;
    }
    if (result.command == CommandLine::Command::Render && argument.rfind("-", 0) != 0) {
      result.render.scenes.push_back(argument);  // files and folders: a batch
      continue;
    }
    if (argument.rfind("-", 0) != 0) {
      if (scene == nullptr) return badOption(argument, "unexpected argument");
      if (*scene) return badOption(argument, "only one scene file may be given");
      *scene = argument;
      continue;
    }
    Status status = success();
    switch (result.command) {
      case CommandLine::Command::Render:
        status = parseRenderOption(argument, cursor, result.render);
        break;
      case CommandLine::Command::ExportShaders:
        status = parseExportOption(argument, cursor, result.exportShaders);
        break;
      case CommandLine::Command::Bench:
        if (argument == "--quick") {
          result.bench.quick = true;
        } else if (argument == "--out") {
          status = parseFolder(argument, cursor, result.bench.out);
        } else {
          status = badOption(argument, "unknown option for 'illum bench'");
        }
        break;
      case CommandLine::Command::Compare:
        status = parseCompareOption(argument, cursor, result.compare);
        break;
      case CommandLine::Command::MakeAssets:
        status = argument == "--out"
                     ? parseFolder(argument, cursor, result.assetsOut)
                     : badOption(argument, "unknown option for 'illum make-assets'");
        break;
      default:
        status = parseViewOption(argument, cursor, result.view.viewer);
    }
    if (!status) return status.error();
  }
  if (result.command == CommandLine::Command::Compare) {
    if (result.compare.test.empty())
      return badOption("compare", "needs REFERENCE and TEST: two PNG files or two folders of them");
    CompareThresholds& thresholds = result.compare.options.thresholds;
    if (result.compare.thresholdsOnly &&
        describeThresholds(thresholds) == describeThresholds(CompareThresholds{}))
      return badOption("--thresholds-only", "needs at least one threshold (--max, --mean, ...)");
    thresholds = thresholdsInEffect(thresholds, result.compare.thresholdsOnly);
  }
  if (result.command == CommandLine::Command::Render)
    if (Status status = checkCiRenderOptions(result.render); !status) return status.error();
  if (result.view.viewer.screenshot && result.view.viewer.exitAfterFrames == 0)
    result.view.viewer.exitAfterFrames = 3;  // a few frames, so the panel has laid itself out
  return result;
}

}  // namespace illum
