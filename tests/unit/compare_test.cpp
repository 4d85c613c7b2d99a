// SPDX-License-Identifier: MIT
// The figures of `illum compare` on images small enough to work out by hand, the threshold
// check, and the JSON and JUnit writers.
#include "image/compare.h"

#include <gtest/gtest.h>

#include <cmath>

namespace illum {
namespace {

Image filled(int width, int height, std::uint8_t value) {
  return Image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4, value)};
}

void setPixel(Image& image, int index, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  image.rgba[4 * index] = r;
  image.rgba[4 * index + 1] = g;
  image.rgba[4 * index + 2] = b;
}

TEST(Compare, FiguresOfATinyImageByHand) {
  const Image reference = filled(4, 1, 10);
  Image test = reference;
  setPixel(test, 1, 13, 10, 10);  // 3 levels off in red
  setPixel(test, 2, 10, 4, 12);   // 6 in green and 2 in blue: the largest, 6, counts
  setPixel(test, 3, 10, 10, 11);  // 1
  test.rgba[3] = 0;               // alpha is ignored
  const FrameFigures figures = compareImages(reference, test, 67.0).figures;
  EXPECT_EQ(figures.max, 6);
  EXPECT_DOUBLE_EQ(figures.mean, (0 + 3 + 6 + 1) / 4.0);
  EXPECT_DOUBLE_EQ(figures.rmse, std::sqrt((0 + 9 + 36 + 1) / 4.0));
  EXPECT_EQ(figures.p99, 6);                // rank ceil(0.99 * 4) = 4 of 0, 1, 3, 6
  EXPECT_DOUBLE_EQ(figures.badShare, 0.5);  // 3 and 6 are more than 2 off
  EXPECT_GT(figures.flipMean, 0.0);
}

TEST(Compare, P99IsTheNearestRank) {
  const Image reference = filled(100, 1, 0);
  Image test = reference;
  for (int i = 0; i < 100; ++i) setPixel(test, i, std::uint8_t(i), 0, 0);  // 0..99 levels
  const FrameFigures figures = compareImages(reference, test, 67.0).figures;
  EXPECT_EQ(figures.p99, 98);  // the 99th smallest of 0..99
  EXPECT_EQ(figures.max, 99);
  EXPECT_DOUBLE_EQ(figures.mean, 49.5);
  EXPECT_DOUBLE_EQ(figures.badShare, 0.97);  // 3..99
}

TEST(Compare, EqualImagesHaveNoDifferenceAtAll) {
  const Image image = filled(8, 8, 77);
  const FrameFigures figures = compareImages(image, image, 67.0).figures;
  EXPECT_EQ(figures.max, 0);
  EXPECT_EQ(figures.rmse, 0.0);
  EXPECT_EQ(figures.badShare, 0.0);
  EXPECT_EQ(figures.flipMean, 0.0);
  EXPECT_EQ(figures.flipWeightedMedian, 0.0);
}

TEST(Compare, AThresholdIsMetAtItsValueAndMissedAbove) {
  FrameFigures figures;
  figures.max = 6;
  figures.mean = 2.5;
  figures.flipMean = 0.02;
  CompareThresholds thresholds;
  thresholds.mean = 2.5;
  EXPECT_TRUE(checkThresholds(figures, thresholds).empty());
  thresholds.max = 5;
  thresholds.flipMean = 0.01;
  const auto failures = checkThresholds(figures, thresholds);
  ASSERT_EQ(failures.size(), 2u);
  EXPECT_EQ(failures[0].describe(), "max 6 > 5");
  EXPECT_EQ(failures[1].describe(), "flip 0.02 > 0.01");
}

CompareOutcome sampleOutcome() {
  CompareOutcome outcome;
  outcome.folders = true;
  FrameComparison good{"a.png", "ref/a.png", "test/a.png", {}, {}, 0.5, {}, false, {}, {}};
  FrameComparison bad{
      "b&<\"x\">.png", "ref/b.png", "test/b.png",       {}, {{"max", 12, 4}}, 0.25, {},
      false,           {},          {"test/b.diff.png"}};
  bad.figures.max = 12;
  outcome.frames = {good, bad};
  outcome.missing = {{"c.png", true}};
  return outcome;
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t found = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++found;
  return found;
}

TEST(Compare, JsonReportNamesTheFrameAndTheFigure) {
  CompareOptions options;
  options.thresholds.max = 4;
  const std::string json = compareReportJson(sampleOutcome(), options);
  EXPECT_NE(json.find("\"passed\": false"), std::string::npos);
  EXPECT_NE(json.find("\"thresholds\": {\"max\": 4}"), std::string::npos);
  EXPECT_NE(json.find("\"name\": \"b&<\\\"x\\\">.png\""), std::string::npos);  // escaped
  EXPECT_NE(json.find("{\"figure\": \"max\", \"value\": 12, \"threshold\": 4}"), std::string::npos);
  EXPECT_NE(json.find("{\"name\": \"c.png\", \"only_in\": \"reference\"}"), std::string::npos);
  EXPECT_NE(json.find("\"diff_images\": [\"test/b.diff.png\"]"), std::string::npos) << json;
  EXPECT_EQ(count(json, "{"), count(json, "}"));
  EXPECT_EQ(count(json, "["), count(json, "]"));
}

TEST(Compare, JunitHasOneTestcasePerFrameAndOneFailure) {
  const std::string xml = compareReportJunit(sampleOutcome());
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites", 0), 0u);
  EXPECT_NE(xml.find("<testsuite name=\"illum compare\" tests=\"3\" failures=\"1\" errors=\"0\" "
                     "time=\"0.750\" skipped=\"1\">"),
            std::string::npos)
      << xml;
  EXPECT_EQ(count(xml, "<testcase "), 3u);
  EXPECT_EQ(count(xml, "<failure "), 1u);
  EXPECT_NE(xml.find("name=\"b&amp;&lt;&quot;x&quot;&gt;.png\""), std::string::npos);
  EXPECT_NE(xml.find("message=\"max 12 &gt; 4\""), std::string::npos);
  EXPECT_NE(xml.find("<skipped message=\"only in the reference folder\"/>"), std::string::npos);
  EXPECT_EQ(count(xml, "<testcase "),
            count(xml, "</testcase>") + count(xml, "\"/>\n") - count(xml, "<skipped"));
}

}  // namespace
}  // namespace illum
