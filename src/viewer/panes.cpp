// SPDX-License-Identifier: MIT
#include "viewer/panes.h"

#include <cmath>

namespace illum {

std::vector<Viewport> gridViewports(int count, int width, int height) {
  std::vector<Viewport> viewports;
  if (count <= 0) return viewports;
  const int columns = int(std::ceil(std::sqrt(double(count))));
  const int rows = (count + columns - 1) / columns;
  const int paneWidth = width / columns, paneHeight = height / rows;
  for (int i = 0; i < count; ++i) {
    const int row = i / columns, column = i % columns;
    const int inRow = std::min(columns, count - row * columns);
    const int left = (columns - inRow) * paneWidth / 2;  // centres a short last row
    // Viewports count from the bottom; rows are filled from the top.
    viewports.push_back(
        {left + column * paneWidth, (rows - 1 - row) * paneHeight, paneWidth, paneHeight});
  }
  return viewports;
}

std::vector<Pane> panesFor(Layout layout, ShadingModel current, int width, int height) {
  std::vector<Pane> panes;
  switch (layout) {
    case Layout::Single:
    case Layout::Difference:
      panes.push_back({current, {0, 0, width, height}});
      break;
    case Layout::Pair: {
      const ShadingModel left = current == ShadingModel::Phong ? ShadingModel::Gouraud : current;
      panes.push_back({left, {0, 0, width / 2, height}});
      panes.push_back({ShadingModel::Phong, {width / 2, 0, width / 2, height}});
      break;
    }
    case Layout::SideBySide: {
      const int count = int(kSideBySideModels.size());
      for (int i = 0; i < count; ++i)
        panes.push_back(
            {kSideBySideModels[std::size_t(i)], {i * width / count, 0, width / count, height}});
      break;
    }
    case Layout::Grid: {
      const std::vector<Viewport> viewports = gridViewports(int(kPrograms.size()), width, height);
      for (std::size_t i = 0; i < kPrograms.size(); ++i)
        panes.push_back({kPrograms[i].model, viewports[i]});
      break;
    }
  }
  return panes;
}

}  // namespace illum
