// SPDX-License-Identifier: MIT
//
// `illum compare`: how far a test frame is from its reference, in plain 8-bit levels and in
// LDR-FLIP, checked against thresholds. Files and folders; the per-frame result is what
// `illum render --check` reuses.
#pragma once

#include "core/error.h"
#include "image/png.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace illum {

// A pixel is "bad" when its difference is more than this many levels.
constexpr int kBadPixelLevels = 2;

// Each is checked only when given; a frame is within it when its figure is <= the threshold.
struct CompareThresholds {
  std::optional<double> max;       // levels
  std::optional<double> mean;      // levels
  std::optional<double> p99;       // levels
  std::optional<double> badShare;  // fraction of pixels, 0..1
  std::optional<double> flipMean;  // 0..1
};

// The five figures a threshold may bound, by the key the JSON report and the goldens' manifest
// both use, with the largest value each can take.
struct ThresholdFigure {
  const char* key;
  std::optional<double> CompareThresholds::*field;
  double most;  // levels go to 255, shares and FLIP to 1
};
inline constexpr ThresholdFigure kThresholdFigures[] = {
    {"max", &CompareThresholds::max, 255.0},     {"mean", &CompareThresholds::mean, 255.0},
    {"p99", &CompareThresholds::p99, 255.0},     {"bad_share", &CompareThresholds::badShare, 1.0},
    {"flip", &CompareThresholds::flipMean, 1.0},
};

// The per-pixel difference is the largest absolute difference over R, G and B in 8-bit levels
// (alpha is ignored); every figure but FLIP's is over that one number per pixel.
struct FrameFigures {
  int width = 0;
  int height = 0;
  int max = 0;            // the largest difference
  double mean = 0.0;      // mean difference
  double rmse = 0.0;      // square root of the mean squared difference
  int p99 = 0;            // the smallest level that 99% of the pixels are within (nearest rank)
  double badShare = 0.0;  // share of pixels more than kBadPixelLevels off
  double flipMean = 0.0;
  double flipWeightedMedian = 0.0;
  double flipWeightedFirstQuartile = 0.0;
  double flipWeightedThirdQuartile = 0.0;
};

// The thresholds of a comparison when none is given, and to which a given one adds: max 2 and
// mean 0.01 levels, which absorb a rounding change of a Mesa update and nothing more, so two
// different frames fail unless the user says how different they may be.
CompareThresholds defaultThresholds();
// The defaults with each given threshold in its figure's place; only the given ones when
// thresholdsOnly (--thresholds-only).
// `top`'s thresholds where it has them, `base`'s for the other figures.
CompareThresholds overlaid(const CompareThresholds& base, const CompareThresholds& top);

CompareThresholds thresholdsInEffect(const CompareThresholds& given, bool thresholdsOnly);
// "max 2, mean 0.01", as the runs print them; "none" when empty.
std::string describeThresholds(const CompareThresholds& thresholds);

struct ThresholdFailure {
  std::string figure;  // "max", "mean", "p99", "bad-share" or "flip", as the option is named
  double value = 0.0;
  double threshold = 0.0;
  std::string describe() const;  // "max 12 > 4"
};

struct ImageComparison {
  FrameFigures figures;
  std::vector<float> difference;  // per pixel, in levels
  std::vector<float> flipError;   // per pixel, in [0, 1]
};

// The images must have the same size.
ImageComparison compareImages(const Image& reference, const Image& test, double pixelsPerDegree);

std::vector<ThresholdFailure> checkThresholds(const FrameFigures& figures,
                                              const CompareThresholds& thresholds);

struct CompareOptions {
  CompareThresholds thresholds;
  double pixelsPerDegree = 67.0;
  // Writes the diff images of each frame there (writeDiffImages).
  std::optional<std::filesystem::path> diffDir;
  bool allowMissing = false;  // a PNG on one side only is skipped instead of an error
};

struct FrameComparison {
  std::string name;  // the file name the frames were matched by
  std::filesystem::path reference, test;
  FrameFigures figures;
  std::vector<ThresholdFailure> failures;
  double seconds = 0.0;  // reading, comparing and writing the diff images
  // Why the frame could not be compared at all (a missing, corrupt or wrongly sized golden, a
  // scene that did not load): an error in the reports, not a failure.
  std::string error;
  bool errorIsRuntime = false;   // the run could not go on (no GL, ...), not a bad input
  CompareThresholds thresholds;  // what the frame was checked against
  std::vector<std::filesystem::path> diffImages;  // written for it, when it failed
  bool passed() const { return failures.empty() && error.empty(); }
};

// A frame compared under thresholds: its figures, the thresholds and those it is over.
FrameComparison judgedFrame(std::string name, std::filesystem::path reference,
                            std::filesystem::path test, const FrameFigures& figures,
                            const CompareThresholds& thresholds);

struct MissingFrame {
  std::string name;
  bool inReference = false;  // true: only the reference has it; false: only the test
};

struct CompareOutcome {
  std::string suite = "illum compare";  // the JUnit testsuite's name
  bool folders = false;
  std::vector<FrameComparison> frames;
  std::vector<MissingFrame> missing;  // only with allowMissing
  // Goldens no frame of the run can be checked against (their scene is gone): folders, named
  // relative to GOLDEN_DIR. They fail nothing; the report lists them.
  std::vector<std::string> stale;
  // `render --check`: frames with no golden (each also an errored frame), the GL renderer of
  // the run, and the warnings it printed (another renderer, size or frame count).
  std::vector<std::filesystem::path> missingGoldens;
  std::string renderer;
  std::vector<std::string> warnings;
  bool passed() const;
  std::size_t count(bool (*which)(const FrameComparison&)) const;
};

inline bool isPassed(const FrameComparison& frame) {
  return frame.passed();
}
inline bool isFailed(const FrameComparison& frame) {
  return frame.error.empty() && !frame.failures.empty();
}
inline bool isErrored(const FrameComparison& frame) {
  return !frame.error.empty();
}

// "3 passed, 1 failed, 0 errors": what a run checked, as every summary line says it.
std::string outcomeCounts(const CompareOutcome& outcome);

// The PNG files of a folder (not recursive), by name, sorted: the frames a folder comparison
// matches.
Expected<std::vector<std::string>> pngFileNames(const std::filesystem::path& folder);

// The two frames a comparison was made of, and what to call them on the composite.
struct ComparedPair {
  const Image& reference;
  const Image& test;
  const char* referenceLabel = "reference";
  const char* testLabel = "test";
};

// What writeDiffImages appends to a frame's stem.
inline constexpr const char* kDiffImageEndings[] = {".diff.png", ".flip.png", ".compare.png"};
// The diff images writeDiffImages writes for the frame `name` into folder.
std::vector<std::filesystem::path> diffImagePaths(const std::filesystem::path& folder,
                                                  const std::string& name);

// Writes folder/<name's stem>.diff.png (the difference on the heat scale, white at the frame's
// largest difference, which a strip below states), .flip.png (FLIP's error in magma) and
// .compare.png (reference | test | difference, labelled), creating folder.
Status writeDiffImages(const std::filesystem::path& folder, const std::string& name,
                       const ImageComparison& comparison, const ComparedPair& frames);

// Reads both PNGs, compares them and writes the diff images if asked.
Expected<FrameComparison> compareFiles(const std::filesystem::path& reference,
                                       const std::filesystem::path& test, const std::string& name,
                                       const CompareOptions& options);

// Two files, or two folders whose PNGs (not recursive) are matched by file name, in name
// order; onFrame sees each result as it comes. The Error is bad input (exit code 2) or a diff
// image that could not be written (1).
Expected<CompareOutcome> comparePaths(
    const std::filesystem::path& reference, const std::filesystem::path& test,
    const CompareOptions& options,
    const std::function<void(const FrameComparison&)>& onFrame = nullptr);

// One line of figures per frame, as `illum compare` prints it.
std::string frameSummary(const FrameComparison& frame);

// The machine-readable results: a JSON report and JUnit XML (one testcase per frame).
std::string compareReportJson(const CompareOutcome& outcome, const CompareOptions& options);
std::string compareReportJunit(const CompareOutcome& outcome);

}  // namespace illum
