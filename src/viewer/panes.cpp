// SPDX-License-Identifier: MIT
#include "viewer/panes.h"

#include <algorithm>
#include <cmath>

namespace illum {

WindowLayout windowLayout(PanelMode mode, float windowWidth, float windowHeight,
                          int framebufferWidth, int framebufferHeight, float panelWidth,
                          float barHeight) {
  WindowLayout layout;
  layout.scene = {0, 0, framebufferWidth, framebufferHeight};
  const float toPixelsX = windowWidth > 0.0f ? float(framebufferWidth) / windowWidth : 1.0f;
  const float toPixelsY = windowHeight > 0.0f ? float(framebufferHeight) / windowHeight : 1.0f;
  if (mode == PanelMode::Docked) {
    layout.panelWidth = std::floor(std::min(panelWidth, 0.45f * windowWidth));
    layout.panelHeight = windowHeight;
    const int taken =
        std::min(framebufferWidth - 1, int(std::lround(layout.panelWidth * toPixelsX)));
    layout.scene = {taken, 0, framebufferWidth - taken, framebufferHeight};
  } else if (mode == PanelMode::Bar) {
    layout.panelWidth = windowWidth;
    layout.panelHeight = std::floor(std::min(barHeight, 0.25f * windowHeight));
    const int taken =
        std::min(framebufferHeight - 1, int(std::lround(layout.panelHeight * toPixelsY)));
    layout.scene = {0, 0, framebufferWidth, framebufferHeight - taken};
  }
  return layout;
}

std::vector<Viewport> gridViewports(int count, int width, int height) {
  std::vector<Viewport> viewports;
  if (count <= 0) return viewports;
  const int columns = int(std::ceil(std::sqrt(double(count))));
  const int rows = (count + columns - 1) / columns;
  // Edges at i * size / n, so the panes tile the frame without a gap or an overlap.
  const auto edge = [](int i, int size, int n) { return int(std::int64_t(i) * size / n); };
  for (int i = 0; i < count; ++i) {
    const int row = i / columns, column = i % columns;
    const int inRow = std::min(columns, count - row * columns);
    const int shift = (columns - inRow) * (width / columns) / 2;  // centres a short last row
    const int x0 = edge(column, width, columns) + (inRow < columns ? shift : 0);
    const int x1 = inRow < columns ? x0 + width / columns : edge(column + 1, width, columns);
    // Viewports count from the bottom; rows are filled from the top.
    const int y0 = edge(rows - 1 - row, height, rows), y1 = edge(rows - row, height, rows);
    viewports.push_back({x0, y0, x1 - x0, y1 - y0});
  }
  return viewports;
}

std::vector<Pane> panesFor(Layout layout, ShadingModel current, const Viewport& area) {
  std::vector<Pane> panes;
  const auto row = [&](const std::vector<ShadingModel>& models) {
    const int count = int(models.size());
    for (int i = 0; i < count; ++i) {
      const int x0 = int(std::int64_t(i) * area.width / count);
      const int x1 = int(std::int64_t(i + 1) * area.width / count);
      panes.push_back({models[std::size_t(i)], {area.x + x0, area.y, x1 - x0, area.height}});
    }
  };
  switch (layout) {
    case Layout::Single:
    case Layout::Difference:
      panes.push_back({current, area});
      break;
    case Layout::Pair:
      row({current == ShadingModel::Phong ? ShadingModel::Gouraud : current, ShadingModel::Phong});
      break;
    case Layout::SideBySide:
      row(std::vector<ShadingModel>(kSideBySideModels.begin(), kSideBySideModels.end()));
      break;
    case Layout::Grid: {
      const std::vector<Viewport> viewports =
          gridViewports(int(kPrograms.size()), area.width, area.height);
      for (std::size_t i = 0; i < kPrograms.size(); ++i) {
        Viewport v = viewports[i];
        v.x += area.x;
        v.y += area.y;
        panes.push_back({kPrograms[i].model, v});
      }
      break;
    }
  }
  return panes;
}

Camera paneCamera(const Camera& camera, double aspect) {
  Camera fitted = camera;
  if (!(aspect > 0.0) || aspect >= kDesignAspect) return fitted;
  const double widen = kDesignAspect / aspect;
  if (camera.projection == Camera::Projection::Orthographic)
    fitted.ymag *= widen;
  else
    fitted.yfov = 2.0 * std::atan(std::tan(0.5 * camera.yfov) * widen);
  return fitted;
}

double paneRmseLevels(const std::vector<float>& frame, const std::vector<float>& reference,
                      int width, int height, const Viewport& pane) {
  double sum = 0.0;
  std::size_t count = 0;
  const int top = height - pane.y - pane.height;
  for (int y = std::max(top, 0); y < std::min(top + pane.height, height); ++y)
    for (int x = std::max(pane.x, 0); x < std::min(pane.x + pane.width, width); ++x)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i =
            (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4 + std::size_t(c);
        const double d = 255.0 * (std::clamp(double(frame[i]), 0.0, 1.0) -
                                  std::clamp(double(reference[i]), 0.0, 1.0));
        sum += d * d;
        ++count;
      }
  return count ? std::sqrt(sum / double(count)) : 0.0;
}

int paneAt(const std::vector<Pane>& panes, int framebufferHeight, int x, int y) {
  const int fromBottom = framebufferHeight - 1 - y;
  for (std::size_t i = 0; i < panes.size(); ++i) {
    const Viewport& v = panes[i].viewport;
    if (x >= v.x && x < v.x + v.width && fromBottom >= v.y && fromBottom < v.y + v.height)
      return int(i);
  }
  return -1;
}

}  // namespace illum
