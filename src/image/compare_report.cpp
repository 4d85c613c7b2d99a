// SPDX-License-Identifier: MIT
// The JSON report and JUnit XML of `illum compare`.
#include "image/compare.h"

#include "core/json_text.h"

#include <cstdio>

namespace illum {
namespace {

std::string jsonString(const std::string& raw) {
  return jsonQuoted(displayText(raw));  // JSON holds Unicode text only
}

// Enough digits to round-trip what a threshold was compared with.
std::string jsonNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

std::string xmlEscaped(const std::string& raw) {
  // XML 1.0 holds well-formed UTF-8 and no control character but tab and newline; displayText
  // leaves neither.
  const std::string text = displayText(raw);
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string thresholdsJson(const CompareThresholds& thresholds) {
  std::string out = "{";
  for (const ThresholdFigure& figure : kThresholdFigures) {
    const std::optional<double>& value = thresholds.*(figure.field);
    if (!value) continue;
    if (out.size() > 1) out += ", ";
    out += std::string("\"") + figure.key + "\": " + jsonNumber(*value);
  }
  return out + "}";
}

}  // namespace

std::string compareReportJson(const CompareOutcome& outcome, const CompareOptions& options) {
  std::string out = "{\n  \"passed\": " + std::string(outcome.passed() ? "true" : "false") +
                    ",\n  \"counts\": {\"passed\": " + std::to_string(outcome.count(isPassed)) +
                    ", \"failed\": " + std::to_string(outcome.count(isFailed)) +
                    ", \"errors\": " + std::to_string(outcome.count(isErrored)) + "}" +
                    ",\n  \"ppd\": " + jsonNumber(options.pixelsPerDegree) +
                    ",\n  \"thresholds\": " + thresholdsJson(options.thresholds) +
                    ",\n  \"frames\": [";
  for (std::size_t i = 0; i < outcome.frames.size(); ++i) {
    const FrameComparison& frame = outcome.frames[i];
    const FrameFigures& f = frame.figures;
    out += std::string(i ? "," : "") + "\n    {\"name\": " + jsonString(frame.name) +
           ", \"reference\": " + jsonString(frame.reference.string()) +
           ", \"test\": " + jsonString(frame.test.string()) +
           ",\n     \"passed\": " + (frame.passed() ? "true" : "false") +
           (frame.error.empty() ? "" : ", \"error\": " + jsonString(frame.error)) +
           ", \"thresholds\": " + thresholdsJson(frame.thresholds);
    if (!frame.diffImages.empty()) {
      out += ",\n     \"diff_images\": [";
      for (std::size_t j = 0; j < frame.diffImages.size(); ++j)
        out += std::string(j ? ", " : "") + jsonString(frame.diffImages[j].string());
      out += "]";
    }
    // A frame that could not be compared has no figures, rather than figures of zero.
    if (frame.error.empty())
      out += ", \"width\": " + std::to_string(f.width) +
             ", \"height\": " + std::to_string(f.height) +
             ",\n     \"max\": " + std::to_string(f.max) + ", \"mean\": " + jsonNumber(f.mean) +
             ", \"rmse\": " + jsonNumber(f.rmse) + ", \"p99\": " + std::to_string(f.p99) +
             ", \"bad_share\": " + jsonNumber(f.badShare) +
             ",\n     \"flip_mean\": " + jsonNumber(f.flipMean) +
             ", \"flip_weighted_median\": " + jsonNumber(f.flipWeightedMedian) +
             ", \"flip_weighted_q1\": " + jsonNumber(f.flipWeightedFirstQuartile) +
             ", \"flip_weighted_q3\": " + jsonNumber(f.flipWeightedThirdQuartile);
    out += ",\n     \"failures\": [";
    for (std::size_t j = 0; j < frame.failures.size(); ++j) {
      const ThresholdFailure& failure = frame.failures[j];
      out += std::string(j ? ", " : "") + "{\"figure\": " + jsonString(failure.figure) +
             ", \"value\": " + jsonNumber(failure.value) +
             ", \"threshold\": " + jsonNumber(failure.threshold) + "}";
    }
    out += "]}";
  }
  out += std::string(outcome.frames.empty() ? "" : "\n  ") + "],\n  \"missing\": [";
  std::string separator;
  for (const MissingFrame& missing : outcome.missing) {
    out += separator + "{\"name\": " + jsonString(missing.name) + ", \"only_in\": \"" +
           (missing.inReference ? "reference" : "test") + "\"}";
    separator = ", ";
  }
  // A frame rendered with no golden: only the run has it.
  for (const std::filesystem::path& golden : outcome.missingGoldens) {
    out += separator + "{\"name\": " + jsonString(golden.filename().string()) +
           ", \"only_in\": \"test\", \"golden\": " + jsonString(golden.string()) + "}";
    separator = ", ";
  }
  out += "],\n  \"stale\": [";
  for (std::size_t i = 0; i < outcome.stale.size(); ++i)
    out += std::string(i ? ", " : "") + jsonString(outcome.stale[i]);
  out += "]";
  if (!outcome.renderer.empty()) out += ",\n  \"renderer\": " + jsonString(outcome.renderer);
  out += ",\n  \"warnings\": [";
  for (std::size_t i = 0; i < outcome.warnings.size(); ++i)
    out += std::string(i ? ", " : "") + jsonString(outcome.warnings[i]);
  return out + "]\n}\n";
}

namespace {

std::string junitSeconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", std::max(0.0, seconds));
  return text;
}

}  // namespace

std::string compareReportJunit(const CompareOutcome& outcome) {
  double seconds = 0.0;
  for (const FrameComparison& frame : outcome.frames) seconds += frame.seconds;
  // Jenkins' strict schemas (junit-4, junit-10) allow `skipped` on a testsuite only, and read
  // times as seconds with at most three decimals.
  const std::string counts =
      "tests=\"" + std::to_string(outcome.frames.size() + outcome.missing.size()) +
      "\" failures=\"" + std::to_string(outcome.count(isFailed)) + "\" errors=\"" +
      std::to_string(outcome.count(isErrored)) + "\" time=\"" + junitSeconds(seconds) + "\"";
  const std::string suite = xmlEscaped(outcome.suite);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"" + suite +
                    "\" " + counts + ">\n  <testsuite name=\"" + suite + "\" " + counts +
                    " skipped=\"" + std::to_string(outcome.missing.size()) + "\">\n";
  for (const FrameComparison& frame : outcome.frames) {
    out += "    <testcase classname=\"illum.compare\" name=\"" + xmlEscaped(frame.name) +
           "\" time=\"" + junitSeconds(frame.seconds) + "\"";
    if (frame.passed()) {
      out += "/>\n";
      continue;
    }
    if (!frame.error.empty()) {
      out += std::string(">\n      <error type=\"") + (frame.errorIsRuntime ? "runtime" : "input") +
             "\" message=\"" + xmlEscaped(frame.error) + "\"/>\n    </testcase>\n";
      continue;
    }
    // One failure element (most readers keep only the first), naming every figure over.
    std::string message;
    for (const ThresholdFailure& failure : frame.failures)
      message += (message.empty() ? "" : "; ") + failure.describe();
    out += ">\n      <failure type=\"threshold\" message=\"" + xmlEscaped(message) + "\">" +
           xmlEscaped(frameSummary(frame)) + "</failure>\n    </testcase>\n";
  }
  for (const MissingFrame& missing : outcome.missing)
    out += "    <testcase classname=\"illum.compare\" name=\"" + xmlEscaped(missing.name) +
           "\" time=\"0\">\n      <skipped message=\"only in the " +
           (missing.inReference ? "reference" : "test") + " folder\"/>\n    </testcase>\n";
  return out + "  </testsuite>\n</testsuites>\n";
}

}  // namespace illum
