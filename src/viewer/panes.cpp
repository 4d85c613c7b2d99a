// SPDX-License-Identifier: MIT
#include "viewer/panes.h"

#include "scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>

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
  } else if (mode == PanelMode::Floating) {
    // Where the panel first appears: the top right, clear of the captions at the top left.
    layout.panelWidth = std::floor(std::min(panelWidth, 0.45f * windowWidth));
    layout.panelHeight = std::floor(0.96f * windowHeight);
    layout.panelX = windowWidth - layout.panelWidth - 0.02f * windowHeight;
    layout.panelY = 0.02f * windowHeight;
  } else if (mode == PanelMode::Bar) {
    layout.panelWidth = windowWidth;
    layout.panelHeight = std::floor(std::min(barHeight, 0.25f * windowHeight));
    const int taken =
        std::min(framebufferHeight - 1, int(std::lround(layout.panelHeight * toPixelsY)));
    layout.scene = {0, 0, framebufferWidth, framebufferHeight - taken};
  }
  return layout;
}

std::vector<Viewport> gridViewports(int count, int width, int height, int columns) {
  std::vector<Viewport> viewports;
  if (count <= 0) return viewports;
  if (columns <= 0) columns = int(std::ceil(std::sqrt(double(count))));
  columns = std::min(columns, count);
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

namespace {

// The columns (rows following) that show content of `contentAspect` largest in each of
// `count` panes of `area`; on a tie, more columns.
int columnsFor(int count, const Viewport& area, double contentAspect) {
  int best = count;
  double largest = -1.0;
  for (int columns = count; columns >= 1; --columns) {
    const int rows = (count + columns - 1) / columns;
    const double width = double(area.width) / columns, height = double(area.height) / rows;
    const double shown = width >= height * contentAspect ? height * height * contentAspect
                                                         : width * width / contentAspect;
    if (shown > largest * 1.001) best = columns, largest = shown;
  }
  return best;
}

}  // namespace

const Pane* differencePane(const std::vector<Pane>& panes) {
  for (const Pane& pane : panes)
    if (pane.shows == PaneShows::Difference) return &pane;
  return nullptr;
}

std::vector<Pane> panesFor(Layout layout, ShadingModel current, const Viewport& area,
                           double contentAspect, const std::array<ShadingModel, 3>& sideBySide) {
  std::vector<Pane> panes;
  const auto arrange = [&](const std::vector<ShadingModel>& models) {
    const int count = int(models.size());
    const std::vector<Viewport> viewports =
        gridViewports(count, area.width, area.height, columnsFor(count, area, contentAspect));
    for (int i = 0; i < count; ++i) {
      Viewport v = viewports[std::size_t(i)];
      v.x += area.x;
      v.y += area.y;
      panes.push_back({models[std::size_t(i)], v});
    }
  };
  switch (layout) {
    case Layout::Single:
      panes.push_back({current, area});
      break;
    case Layout::Difference:
      panes.push_back({current, area, PaneShows::Difference});
      break;
    case Layout::WithDifference:
      arrange({current, current});
      panes.back().shows = PaneShows::Difference;
      break;
    case Layout::WithLobe:
      // The plot is about twice as wide as tall, as the scene is: the same arrangement.
      arrange({current, current});
      panes.back().shows = PaneShows::LobePlot;
      break;
    case Layout::Pair:
      arrange(
          {current == ShadingModel::Phong ? ShadingModel::Gouraud : current, ShadingModel::Phong});
      break;
    case Layout::SideBySide:
      arrange(std::vector<ShadingModel>(sideBySide.begin(), sideBySide.end()));
      break;
    case Layout::Grid: {
      std::vector<ShadingModel> all;
      for (const ProgramInfo& program : kPrograms) all.push_back(program.model);
      arrange(all);
      break;
    }
  }
  return panes;
}

std::vector<glm::dvec3> contentCorners(const Scene& scene) {
  std::vector<Bounds> local(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    for (const glm::vec3& position : scene.meshes[m].positions) local[m].add(glm::dvec3(position));
  std::vector<glm::dvec3> corners;
  for (const Draw& draw : scene.draws) {
    const Bounds& box = local[draw.mesh];
    if (box.empty()) continue;
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p(corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
                         corner & 4 ? box.max.z : box.min.z);
      corners.push_back(glm::dvec3(draw.worldFromLocal * glm::dvec4(p, 1.0)));
    }
  }
  return corners;
}

Framing framingOf(const Camera& camera, const std::vector<glm::dvec3>& contentPoints) {
  const bool orthographic = camera.projection == Camera::Projection::Orthographic;
  const double halfHeight = orthographic ? camera.ymag : std::tan(0.5 * camera.yfov);
  const double halfWidth = halfHeight * kDesignAspect;
  const glm::dmat4 view = viewFromWorld(camera);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  const auto add = [&](const glm::dvec3& q) {
    const double depth = orthographic ? 1.0 : -q.z;
    x0 = std::min(x0, q.x / depth), x1 = std::max(x1, q.x / depth);
    y0 = std::min(y0, q.y / depth), y1 = std::max(y1, q.y / depth);
  };
  // Each box's edges, cut where they pass behind the near plane: a floor that runs under the
  // camera reaches the frame's edge instead of folding over to the other side.
  const double nearZ = -std::max(camera.znear, 1e-6);
  for (std::size_t box = 0; box + 8 <= contentPoints.size(); box += 8) {
    glm::dvec3 q[8];
    for (int i = 0; i < 8; ++i) q[i] = glm::dvec3(view * glm::dvec4(contentPoints[box + i], 1.0));
    for (int i = 0; i < 8; ++i)
      for (int bit : {1, 2, 4}) {
        const int j = i ^ bit;
        if (j < i) continue;
        const bool inFrontI = orthographic || q[i].z <= nearZ;
        const bool inFrontJ = orthographic || q[j].z <= nearZ;
        if (inFrontI) add(q[i]);
        if (inFrontJ) add(q[j]);
        if (inFrontI != inFrontJ)
          add(q[i] + (q[j] - q[i]) * ((nearZ - q[i].z) / (q[j].z - q[i].z)));
      }
  }
  x0 = std::max(x0, -halfWidth), x1 = std::min(x1, halfWidth);
  y0 = std::max(y0, -halfHeight), y1 = std::min(y1, halfHeight);
  Framing framing;
  if (!(x1 > x0 && y1 > y0)) return framing;  // nothing in front of the camera, in its frame
  framing.valid = true;
  framing.centreX = 0.5 * (x0 + x1), framing.centreY = 0.5 * (y0 + y1);
  framing.halfWidth = 0.5 * (x1 - x0), framing.halfHeight = 0.5 * (y1 - y0);
  return framing;
}

Camera paneCamera(const Camera& camera, double aspect, const Framing& framing) {
  Camera fitted = camera;
  if (!(aspect > 0.0)) return fitted;
  const bool orthographic = camera.projection == Camera::Projection::Orthographic;
  if (aspect < kDesignAspect) {
    const double widen = kDesignAspect / aspect;
    if (orthographic)
      fitted.ymag *= widen;
    else
      fitted.yfov = 2.0 * std::atan(std::tan(0.5 * camera.yfov) * widen);
  }
  if (!framing.valid) return fitted;
  const double margin = 1.04;  // the content does not touch the pane's edges
  if (orthographic) {
    fitted.worldFromCamera =
        camera.worldFromCamera *
        glm::translate(glm::dmat4(1.0), glm::dvec3(framing.centreX, framing.centreY, 0.0));
    fitted.ymag =
        std::min(fitted.ymag, margin * std::max(framing.halfHeight, framing.halfWidth / aspect));
    return fitted;
  }
  // Turn to the content's centre, then measure the box again from there: lines of the image
  // plane stay lines under the turn, so its corners still bound it.
  const glm::dvec3 back = -glm::normalize(glm::dvec3(framing.centreX, framing.centreY, -1.0));
  const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0.0, 1.0, 0.0), back));
  const glm::dmat3 turn(right, glm::cross(back, right), back);
  double half = 0.0;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const glm::dvec3 corner =
          glm::transpose(turn) * glm::dvec3(framing.centreX + sx * framing.halfWidth,
                                            framing.centreY + sy * framing.halfHeight, -1.0);
      half =
          std::max({half, std::abs(corner.x / corner.z) / aspect, std::abs(corner.y / corner.z)});
    }
  fitted.worldFromCamera = camera.worldFromCamera * glm::dmat4(turn);
  fitted.yfov = 2.0 * std::atan(std::min(std::tan(0.5 * fitted.yfov), margin * half));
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
