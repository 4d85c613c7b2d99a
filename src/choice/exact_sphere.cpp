// SPDX-License-Identifier: MIT
#include "choice/exact_sphere.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace illum::choice {

ExactFrame exactSphere(double radius, const lighting::MaterialConstants& material,
                       const Scene& lightsAndAmbient, const Camera& camera, int width, int height,
                       lighting::Lobe lobe) {
  using glm::dvec3;
  const glm::dmat4 view = viewFromWorld(camera);
  const glm::dmat4 unproject = glm::inverse(clipFromView(camera, double(width) / height));
  const dvec3 center(view * glm::dvec4(0.0, 0.0, 0.0, 1.0));  // view space
  const LightsInView lights = lightsInView(lightsAndAmbient, view);

  ExactFrame frame;
  frame.width = width;
  frame.height = height;
  frame.color.assign(std::size_t(width) * height, dvec3(0.0));
  frame.covered.assign(frame.color.size(), false);
  frame.interior.assign(frame.color.size(), false);
  // Interior: the ray passes more than 1.5 pixels inside the silhouette, a pixel measured at
  // the sphere's centre distance (perspective) or by the view's height (orthographic).
  const double pixel = camera.projection == Camera::Projection::Perspective
                           ? glm::length(center) * 2.0 * std::tan(0.5 * camera.yfov) / height
                           : 2.0 * camera.ymag / height;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double ndcX = (x + 0.5) / width * 2.0 - 1.0, ndcY = 1.0 - (y + 0.5) / height * 2.0;
      const glm::dvec4 nearPoint = unproject * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
      const glm::dvec4 midPoint = unproject * glm::dvec4(ndcX, ndcY, 0.0, 1.0);
      const dvec3 origin = dvec3(nearPoint) / nearPoint.w;
      const dvec3 direction = glm::normalize(dvec3(midPoint) / midPoint.w - origin);
      const dvec3 toCenter = center - origin;
      const double along = glm::dot(toCenter, direction);
      const double miss2 = glm::dot(toCenter, toCenter) - along * along;  // squared ray distance
      if (miss2 >= radius * radius) continue;
      const double t = along - std::sqrt(radius * radius - miss2);
      const dvec3 point = origin + t * direction;
      const dvec3 N = glm::normalize(point - center);
      const std::size_t i = std::size_t(y) * width + x;
      frame.covered[i] = true;
      frame.color[i] =
          lighting::illuminateShaped(material, lightsAndAmbient.ambient, lights.lights,
                                     lights.shapes, N, lighting::viewDirection(point), point, lobe);
      frame.interior[i] = radius - std::sqrt(miss2) > 1.5 * pixel;
    }
  }
  return frame;
}

}  // namespace illum::choice
