// SPDX-License-Identifier: MIT
#include "bench/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace illum {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

double labelWidth(const std::string& label) {
  return 8.6 * double(label.size());
}

double LabelBox::overlap(const LabelBox& other) const {
  const double across = std::min(x + width, other.x + other.width) - std::max(x, other.x);
  const double down = std::min(y + height, other.y + other.height) - std::max(y, other.y);
  return across > 0.0 && down > 0.0 ? across * down : 0.0;
}

std::vector<double> niceTicks(double top, int count) {
  if (!(top > 0.0)) top = 1.0;
  const double rough = top / count, power = std::pow(10.0, std::floor(std::log10(rough)));
  double step = power;
  for (double factor : {1.0, 2.0, 5.0, 10.0})
    if (factor * power >= rough) {
      step = factor * power;
      break;
    }
  std::vector<double> ticks;
  for (int i = 0; ticks.empty() || ticks.back() < top; ++i) ticks.push_back(i * step);
  return ticks;
}

std::string svgChart(const Chart& chart) {
  // Large enough to project: 18 px labels on a 1200x760 canvas.
  const double width = 1200, height = 760, left = 110, right = 40, top = 70, bottom = 90;
  const double plotWidth = width - left - right, plotHeight = height - top - bottom;
  double maxX = 0.0, maxY = 0.0;
  for (const ChartPoint& p : chart.points) maxX = std::max(maxX, p.x), maxY = std::max(maxY, p.y);
  const std::vector<double> xTicks = niceTicks(maxX * 1.05, 6), yTicks = niceTicks(maxY * 1.05, 6);
  const double xTop = xTicks.back(), yTop = yTicks.back();
  const auto px = [&](double x) { return left + plotWidth * x / xTop; };
  const auto py = [&](double y) { return top + plotHeight * (1.0 - y / yTop); };

  static const char* const kColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd",
                                         "#8c564b", "#ff7f0e", "#17becf"};
  std::map<std::string, const char*> colour;
  std::vector<std::string> order;
  for (const ChartPoint& p : chart.points)
    if (colour.emplace(p.series, kColours[colour.size() % 7]).second) order.push_back(p.series);

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(width) +
                    "\" height=\"" + number(height) + "\" viewBox=\"0 0 " + number(width) + " " +
                    number(height) +
                    "\" font-family=\"DejaVu Sans, Verdana, sans-serif\" font-size=\"18\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + number(width / 2) + "\" y=\"36\" text-anchor=\"middle\" font-size=\"22\">" +
         escaped(chart.title) + "</text>\n";
  for (double t : xTicks) {
    svg += "<line x1=\"" + number(px(t)) + "\" y1=\"" + number(top) + "\" x2=\"" + number(px(t)) +
           "\" y2=\"" + number(top + plotHeight) + "\" stroke=\"#ddd\"/>\n";
    svg += "<text x=\"" + number(px(t)) + "\" y=\"" + number(top + plotHeight + 26) +
           "\" text-anchor=\"middle\">" + number(t) + "</text>\n";
  }
  for (double t : yTicks) {
    svg += "<line x1=\"" + number(left) + "\" y1=\"" + number(py(t)) + "\" x2=\"" +
           number(left + plotWidth) + "\" y2=\"" + number(py(t)) + "\" stroke=\"#ddd\"/>\n";
    svg += "<text x=\"" + number(left - 10) + "\" y=\"" + number(py(t) + 6) +
           "\" text-anchor=\"end\">" + number(t) + "</text>\n";
  }
  svg += "<rect x=\"" + number(left) + "\" y=\"" + number(top) + "\" width=\"" + number(plotWidth) +
         "\" height=\"" + number(plotHeight) + "\" fill=\"none\" stroke=\"black\"/>\n";
  svg += "<text x=\"" + number(left + plotWidth / 2) + "\" y=\"" + number(height - 24) +
         "\" text-anchor=\"middle\">" + escaped(chart.xLabel) + "</text>\n";
  svg += "<text transform=\"translate(30 " + number(top + plotHeight / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + escaped(chart.yLabel) + "</text>\n";
  for (const std::string& series : order) {
    std::string path;
    for (const ChartPoint& p : chart.points)
      if (p.series == series)
        path += (path.empty() ? "M" : " L") + number(px(p.x)) + " " + number(py(p.y));
    svg += "<path d=\"" + path + "\" fill=\"none\" stroke=\"" + colour[series] +
           "\" stroke-width=\"2\"/>\n";
  }
  for (const ChartPoint& p : chart.points)
    svg += "<circle cx=\"" + number(px(p.x)) + "\" cy=\"" + number(py(p.y)) + "\" r=\"6\" fill=\"" +
           colour[p.series] + "\"/>\n";
  // Each label takes the first place around its point that covers no other label and no
  // point, or else the place that covers least: clustered points stay readable.
  std::vector<LabelBox> taken;
  for (const ChartPoint& p : chart.points) taken.push_back({px(p.x) - 7, py(p.y) - 7, 14, 14});
  const LabelBox plot{left, top, plotWidth, plotHeight};
  for (const ChartPoint& p : chart.points) {
    const double w = labelWidth(p.label), h = kLabelHeight;
    const double x = px(p.x), y = py(p.y);
    LabelBox best;
    double bestOverlap = 1e300;
    for (const auto& [dx, dy] :
         std::initializer_list<std::pair<double, double>>{{10, -h - 6},
                                                          {10, 6},
                                                          {-10 - w, -h - 6},
                                                          {-10 - w, 6},
                                                          {-w / 2, -h - 12},
                                                          {-w / 2, 12},
                                                          {10, -2 * h - 8},
                                                          {10, h + 8},
                                                          {-10 - w, -2 * h - 8},
                                                          {-10 - w, h + 8}}) {
      const LabelBox box{x + dx, y + dy, w, h};
      double overlap = 1e6 * (box.area() - box.overlap(plot));  // outside the plot: worst
      for (const LabelBox& other : taken) overlap += box.overlap(other);
      if (overlap < bestOverlap) best = box, bestOverlap = overlap;
      if (overlap == 0.0) break;
    }
    taken.push_back(best);
    svg += "<text x=\"" + number(best.x) + "\" y=\"" + number(best.y + h - 3) + "\" fill=\"" +
           colour[p.series] + "\" font-size=\"15\">" + escaped(p.label) + "</text>\n";
  }
  return svg + "</svg>\n";
}

}  // namespace illum
