// SPDX-License-Identifier: MIT
#include "image/compare.h"

#include "image/colormap.h"
#include "image/flip.h"
#include "image/label.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

namespace illum {
namespace {

namespace fs = std::filesystem;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// Any .png but a folder: a FIFO or a device of that name is a frame the reader refuses by
// name, not one that is "missing".
bool isPng(const fs::directory_entry& entry) {
  std::string extension = entry.path().extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  std::error_code ec;
  return extension == ".png" && !entry.is_directory(ec);
}

}  // namespace

Expected<std::vector<std::string>> pngFileNames(const fs::path& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (isPng(*it)) names.push_back(it->path().filename().string());
  if (ec) return Error{ErrorKind::FileUnreadable, folder.string(), ec.message()};
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

// Labels grow with the frame, so a 1080p composite reads at the size a 480p one does.
int labelScale(int width) {
  return std::clamp(width / 480 + (width >= 480 ? 1 : 0), 1, 5);
}

// The longest of the ways to say the scale that fits in `width` pixels.
std::string heatLabel(float topLevels, int width, int scale) {
  char levels[32];
  std::snprintf(levels, sizeof levels, "%g", double(topLevels));
  for (const std::string& text :
       {"heat 0 to " + std::string(levels) + " levels", "0 to " + std::string(levels) + " levels",
        "0-" + std::string(levels)})
    if (labelWidth(text, scale) + 4 * scale <= width) return text;
  return levels;
}

// The heat image with a strip below: the scale from black to white, and what white means.
Image withHeatLegend(const Image& heat, float topLevels) {
  const int scale = labelScale(heat.width);
  const int bar = 4 * scale, margin = 2 * scale;
  Image out{heat.width, heat.height + bar + kLabelHeight * scale + 3 * margin, {}};
  out.rgba.assign(std::size_t(out.width) * out.height * 4, 0);
  for (std::size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 255;
  std::copy(heat.rgba.begin(), heat.rgba.end(), out.rgba.begin());
  for (int y = heat.height + margin; y < heat.height + margin + bar; ++y)
    for (int x = 0; x < out.width; ++x) {
      const Rgb8 colour = heatRgb8(out.width > 1 ? float(x) / float(out.width - 1) : 1.0f);
      std::copy(colour.begin(), colour.end(), &out.rgba[4 * (std::size_t(y) * out.width + x)]);
    }
  drawLabel(out, margin, heat.height + 2 * margin + bar, heatLabel(topLevels, out.width, scale),
            {255, 255, 255}, scale);
  return out;
}

// Panels side by side, each with its label above, on black; 2 px of grey between them.
Image sideBySide(const std::vector<std::pair<const Image*, const char*>>& panels) {
  int width = 0, height = 0;
  for (const auto& [image, label] : panels) {
    width += image->width + (width ? 2 : 0);
    height = std::max(height, image->height);
  }
  const int scale = labelScale(panels.front().first->width);
  const int top = (kLabelHeight + 4) * scale;
  Image out{width, height + top,
            std::vector<std::uint8_t>(std::size_t(width) * (height + top) * 4)};
  for (std::size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 255;
  int left = 0;
  for (const auto& [image, label] : panels) {
    if (left) {
      for (int y = 0; y < out.height; ++y)
        for (int x = left - 2; x < left; ++x)
          std::fill_n(&out.rgba[4 * (std::size_t(y) * out.width + x)], 3, std::uint8_t(96));
    }
    for (int y = 0; y < image->height; ++y)
      std::copy_n(&image->rgba[4 * std::size_t(y) * image->width], 4 * image->width,
                  &out.rgba[4 * (std::size_t(y + top) * out.width + left)]);
    drawLabel(out, left + 2 * scale, 2 * scale, label, {255, 255, 255}, scale);
    left += image->width + 2;
  }
  return out;
}

}  // namespace

std::vector<fs::path> diffImagePaths(const fs::path& folder, const std::string& name) {
  std::vector<fs::path> paths;
  for (const char* ending : kDiffImageEndings)
    paths.push_back(folder / (fs::path(name).stem().string() + ending));
  return paths;
}

Status writeDiffImages(const fs::path& folder, const std::string& name,
                       const ImageComparison& comparison, const ComparedPair& frames) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Error{ErrorKind::OutputFailed, folder.string(), ec.message()};
  const std::string stem = fs::path(name).stem().string();
  const FrameFigures& figures = comparison.figures;
  // White at the frame's own largest difference, so a drift of 2 levels shows in full colour
  // rather than as near black on a fixed scale.
  const float top = float(std::max(figures.max, 1));
  const Image heat =
      withHeatLegend(heatImage(comparison.difference, figures.width, figures.height, top), top);
  if (Status status = writePng(folder / (stem + ".diff.png"), heat, true); !status) return status;
  if (Status status =
          writePng(folder / (stem + ".flip.png"),
                   magmaImage(comparison.flipError, figures.width, figures.height), true);
      !status)
    return status;
  return writePng(folder / (stem + ".compare.png"),
                  sideBySide({{&frames.reference, frames.referenceLabel},
                              {&frames.test, frames.testLabel},
                              {&heat, "difference"}}),
                  true);
}

CompareThresholds defaultThresholds() {
  CompareThresholds thresholds;
  thresholds.max = 2.0;
  thresholds.mean = 0.01;
  return thresholds;
}

CompareThresholds overlaid(const CompareThresholds& base, const CompareThresholds& top) {
  CompareThresholds effect = base;
  for (auto [from, to] : {std::pair{&top.max, &effect.max},
                          {&top.mean, &effect.mean},
                          {&top.p99, &effect.p99},
                          {&top.badShare, &effect.badShare},
                          {&top.flipMean, &effect.flipMean}})
    if (*from) *to = *from;
  return effect;
}

CompareThresholds thresholdsInEffect(const CompareThresholds& given, bool thresholdsOnly) {
  return thresholdsOnly ? given : overlaid(defaultThresholds(), given);
}

std::string describeThresholds(const CompareThresholds& thresholds) {
  std::string text;
  const auto add = [&](const char* figure, const std::optional<double>& value) {
    if (value) text += (text.empty() ? "" : ", ") + std::string(figure) + " " + number(*value);
  };
  add("max", thresholds.max);
  add("mean", thresholds.mean);
  add("p99", thresholds.p99);
  add("bad-share", thresholds.badShare);
  add("flip", thresholds.flipMean);
  return text.empty() ? "none" : text;
}

std::string ThresholdFailure::describe() const {
  return figure + " " + number(value) + " > " + number(threshold);
}

ImageComparison compareImages(const Image& reference, const Image& test, double pixelsPerDegree) {
  ImageComparison result;
  FrameFigures& figures = result.figures;
  figures.width = reference.width;
  figures.height = reference.height;
  const std::size_t pixels = std::size_t(reference.width) * reference.height;
  result.difference.resize(pixels);
  std::array<std::size_t, 256> histogram{};
  double sum = 0.0, squares = 0.0;
  for (std::size_t i = 0; i < pixels; ++i) {
    int largest = 0;
    for (int channel = 0; channel < 3; ++channel)
      largest = std::max(largest, std::abs(int(reference.rgba[4 * i + channel]) -
                                           int(test.rgba[4 * i + channel])));
    result.difference[i] = float(largest);
    ++histogram[largest];
    sum += largest;
    squares += double(largest) * largest;
  }
  if (pixels > 0) {
    figures.mean = sum / double(pixels);
    figures.rmse = std::sqrt(squares / double(pixels));
    // Nearest rank: the level at rank ceil(0.99 n) in ascending order.
    const std::size_t rank = std::size_t(std::ceil(0.99 * double(pixels)));
    std::size_t seen = 0, bad = 0;
    for (int level = 0; level < 256; ++level) {
      if (histogram[level] > 0) figures.max = level;
      if (seen < rank && seen + histogram[level] >= rank) figures.p99 = level;
      seen += histogram[level];
      if (level > kBadPixelLevels) bad += histogram[level];
    }
    figures.badShare = double(bad) / double(pixels);
  }
  FlipResult flip = computeFlip(reference, test, pixelsPerDegree);
  figures.flipMean = flip.mean;
  figures.flipWeightedMedian = flip.weightedMedian;
  figures.flipWeightedFirstQuartile = flip.weightedFirstQuartile;
  figures.flipWeightedThirdQuartile = flip.weightedThirdQuartile;
  result.flipError = std::move(flip.errorMap);
  return result;
}

std::vector<ThresholdFailure> checkThresholds(const FrameFigures& figures,
                                              const CompareThresholds& thresholds) {
  std::vector<ThresholdFailure> failures;
  const auto check = [&](const char* figure, double value, const std::optional<double>& limit) {
    if (limit && value > *limit) failures.push_back({figure, value, *limit});
  };
  check("max", figures.max, thresholds.max);
  check("mean", figures.mean, thresholds.mean);
  check("p99", figures.p99, thresholds.p99);
  check("bad-share", figures.badShare, thresholds.badShare);
  check("flip", figures.flipMean, thresholds.flipMean);
  return failures;
}

std::size_t CompareOutcome::count(bool (*which)(const FrameComparison&)) const {
  return std::size_t(std::count_if(frames.begin(), frames.end(), which));
}

std::string outcomeCounts(const CompareOutcome& outcome) {
  const std::size_t errors = outcome.count(isErrored);
  return std::to_string(outcome.count(isPassed)) + " passed, " +
         std::to_string(outcome.count(isFailed)) + " failed, " + std::to_string(errors) +
         (errors == 1 ? " error" : " errors");
}

bool CompareOutcome::passed() const {
  return std::all_of(frames.begin(), frames.end(),
                     [](const FrameComparison& frame) { return frame.passed(); });
}

FrameComparison judgedFrame(std::string name, fs::path reference, fs::path test,
                            const FrameFigures& figures, const CompareThresholds& thresholds) {
  FrameComparison frame;
  frame.name = std::move(name);
  frame.reference = std::move(reference);
  frame.test = std::move(test);
  frame.figures = figures;
  frame.failures = checkThresholds(figures, thresholds);
  frame.thresholds = thresholds;
  return frame;
}

Expected<FrameComparison> compareFiles(const fs::path& reference, const fs::path& test,
                                       const std::string& name, const CompareOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // Sizes from the headers first: frames of two sizes are not decoded at all.
  auto referenceSize = readPngSize(reference);
  if (!referenceSize) return referenceSize.error();
  auto testSize = readPngSize(test);
  if (!testSize) return testSize.error();
  if (!(*referenceSize == *testSize))
    return Error{ErrorKind::BadValue, test.string(),
                 "is " + testSize->text() + " but the reference " + reference.string() + " is " +
                     referenceSize->text()};
  auto referenceImage = readPng(reference);
  if (!referenceImage) return referenceImage.error();
  auto testImage = readPng(test);
  if (!testImage) return testImage.error();
  const ImageComparison comparison =
      compareImages(*referenceImage, *testImage, options.pixelsPerDegree);
  if (options.diffDir)
    if (Status status =
            writeDiffImages(*options.diffDir, name, comparison, {*referenceImage, *testImage});
        !status)
      return status.error();
  FrameComparison frame =
      judgedFrame(name, reference, test, comparison.figures, options.thresholds);
  if (options.diffDir) frame.diffImages = diffImagePaths(*options.diffDir, name);
  frame.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return frame;
}

Expected<CompareOutcome> comparePaths(const fs::path& reference, const fs::path& test,
                                      const CompareOptions& options,
                                      const std::function<void(const FrameComparison&)>& onFrame) {
  std::error_code ec;
  for (const fs::path& path : {reference, test})
    if (!fs::exists(path, ec)) return Error{ErrorKind::FileNotFound, path.string(), "no such file"};
  CompareOutcome outcome;
  outcome.folders = fs::is_directory(reference, ec);
  if (outcome.folders != fs::is_directory(test, ec)) {
    const fs::path& folder = outcome.folders ? reference : test;
    const fs::path& file = outcome.folders ? test : reference;
    return Error{
        ErrorKind::BadOption, file.string(),
        "is a file but " + folder.string() + " is a folder (give two PNG files or two folders)"};
  }
  const auto compareOne = [&](const fs::path& r, const fs::path& t,
                              const std::string& name) -> Status {
    auto frame = compareFiles(r, t, name, options);
    if (!frame) return frame.error();
    if (onFrame) onFrame(*frame);
    outcome.frames.push_back(std::move(frame.value()));
    return success();
  };
  if (!outcome.folders) {
    if (Status status = compareOne(reference, test, test.filename().string()); !status)
      return status.error();
    return outcome;
  }

  auto referenceNames = pngFileNames(reference);
  if (!referenceNames) return referenceNames.error();
  auto testNames = pngFileNames(test);
  if (!testNames) return testNames.error();
  // illum's own diff images beside failed frames are not frames.
  const auto isDiffImage = [](const std::string& name) {
    for (const char* ending : kDiffImageEndings)
      if (name.size() > std::strlen(ending) &&
          name.compare(name.size() - std::strlen(ending), std::string::npos, ending) == 0)
        return true;
    return false;
  };
  std::map<std::string, int> sides;  // bit 1: in the reference, bit 2: in the test
  for (const std::string& name : *referenceNames)
    if (!isDiffImage(name)) sides[name] |= 1;
  for (const std::string& name : *testNames)
    if (!isDiffImage(name)) sides[name] |= 2;
  if (sides.empty())
    return Error{ErrorKind::BadValue, reference.string(), "neither folder holds a PNG file"};
  // A render's one frame is X-0000.png where its golden is X.png: those pair when neither
  // name has a partner of its own.
  std::vector<std::pair<std::string, std::string>> pairs;  // reference name, test name
  for (auto& [name, side] : sides) {
    if (side == 3) pairs.push_back({name, name});
    if (side == 3 || side == 0 || name.size() < 4) continue;
    const std::string first = name.substr(0, name.size() - 4) + "-0000.png";
    if (const auto other = sides.find(first);
        other != sides.end() && (other->second | side) == 3 && other->second != 3) {
      pairs.push_back(side == 1 ? std::pair{name, first} : std::pair{first, name});
      side = other->second = 0;  // paired
    }
  }
  // Every frame on one side only is found before any is compared: bad input fails fast.
  for (const auto& [name, side] : sides) {
    if (side == 3 || side == 0) continue;
    const bool inReference = side == 1;
    if (!options.allowMissing)
      return Error{ErrorKind::FileNotFound, ((inReference ? test : reference) / name).string(),
                   std::string("missing: the ") + (inReference ? "reference" : "test") +
                       " folder has it (--allow-missing skips such frames)"};
    outcome.missing.push_back({name, inReference});
  }
  if (pairs.empty())
    return Error{ErrorKind::BadValue, test.string(),
                 "no frame is in both folders (" + reference.string() +
                     "): nothing was compared, which is no pass"};
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [referenceName, testName] : pairs)
    if (Status status = compareOne(reference / referenceName, test / testName, testName); !status)
      return status.error();
  return outcome;
}

std::string frameSummary(const FrameComparison& frame) {
  const std::string name = displayText(frame.name);
  if (!frame.error.empty()) return name + ": ERROR: " + displayText(frame.error);
  const FrameFigures& f = frame.figures;
  char text[320];
  std::snprintf(text, sizeof text,
                "%s: max %d  mean %.3f  rmse %.3f  p99 %d  bad %.3f%%  flip %.4f (weighted median "
                "%.4f)",
                name.c_str(), f.max, f.mean, f.rmse, f.p99, 100.0 * f.badShare, f.flipMean,
                f.flipWeightedMedian);
  std::string line = text;
  if (frame.passed()) return line + "  ok";
  line += "  FAILED:";
  for (const ThresholdFailure& failure : frame.failures) line += " " + failure.describe() + ";";
  line.pop_back();
  return line;
}

}  // namespace illum
