// SPDX-License-Identifier: MIT
//
// What the viewer's commands change (keys, the panel, --actions alike): the scene as edited,
// the settings the panel shows, and the camera as orbited; with what is found from the scene
// once rather than per frame (its bounds, the content the comparison panes frame). No GL, no
// window: the tests drive it directly.
#pragma once

#include "scene/scene.h"
#include "ui/settings.h"
#include "viewer/orbit_camera.h"
#include "viewer/panes.h"

#include <optional>

namespace illum {

struct ViewModel {
  explicit ViewModel(Scene sceneIn);

  Scene scene;
  ViewerSettings settings;
  // Found once (and again when the meshes are rebuilt), not per frame: both walk every vertex.
  Bounds bounds;
  Camera sceneView;
  // What the scene camera frames, found with the bounds: the comparison views fit it to their
  // panes, relative to the camera as it orbits, so a zoom still zooms.
  Framing framing;
  std::optional<OrbitCamera> orbitCamera;  // from the first orbit, zoom or pan on

  Camera camera() const { return orbitCamera ? orbitCamera->camera() : sceneView; }
  glm::dvec3 center() const { return bounds.empty() ? glm::dvec3(0.0) : bounds.center(); }
  // The camera the mouse, the keys and `camera ...` move, made from the scene's on first use.
  OrbitCamera& orbit();
  // The camera `pane` draws with: one program's view keeps the camera's framing, the
  // comparison views frame the content for their panes.
  Camera paneView(const Viewport& pane) const;
  // Turns each orbiting light about the scene's vertical axis through its centre.
  void animateLights(double seconds);
  // New meshes for the same draws (the built-in scene's tessellation): bounds and framing anew.
  void replaceMeshes(std::vector<Mesh> meshes);
};

}  // namespace illum
