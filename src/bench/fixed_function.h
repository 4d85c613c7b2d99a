// SPDX-License-Identifier: MIT
//
// The peer in the benchmark: Mesa's legacy fixed-function lighting (glLight, glMaterial,
// local viewer), which computes per vertex what gouraud-blinn computes with normalization
// off. Needs a compatibility-profile context.
#pragma once

#include <memory>

#include "core/error.h"
#include "headless/headless.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace illum::bench {

class FixedFunctionPeer {
 public:
  // Loads the legacy entry points; fails unless context is a current compatibility one.
  static Expected<FixedFunctionPeer> load(const HeadlessContext& context);

  // Clears the viewport and draws the scene's first draw with fixed-function lighting.
  // Shininess is clamped to 128, the legacy pipeline's limit; colours are clamped per vertex.
  void draw(const Scene& scene, const Camera& camera, const Viewport& viewport) const;

 private:
  struct Functions;
  explicit FixedFunctionPeer(std::shared_ptr<const Functions> functions)
      : functions_(std::move(functions)) {}
  std::shared_ptr<const Functions> functions_;
};

}  // namespace illum::bench
