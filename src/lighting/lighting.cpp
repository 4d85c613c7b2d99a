// SPDX-License-Identifier: MIT
#include "lighting/lighting.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace illum::lighting {

dvec3 ambientTerm(dvec3 ambientIntensity, double kAmbient, dvec3 baseColor) {
  return ambientIntensity * kAmbient * baseColor;
}

dvec3 diffuseTerm(double NoL, double kDiffuse, dvec3 baseColor) {
  return kDiffuse * baseColor * std::max(NoL, 0.0);
}

double phongNormalization(double n) {
  return (n + 2.0) / (2.0 * kPi);
}

double blinnNormalization(double n) {
  return (n + 8.0) / (8.0 * kPi);
}

double blinnNormalizationExact(double n) {
  // Factored so that a huge n divides before it multiplies: (n + 2)(n + 4) overflows first.
  return (n + 2.0) / (8.0 * kPi) * ((n + 4.0) / (std::exp2(-0.5 * n) + n));
}

double powGuarded(double x, double n) {
  // pow(0, 0) and pow(x < 0, n) are undefined in GLSL; the model says x^0 = 1 (docs/model.md G1,
  // G2; docs/stability.md F1, F2).
  if (n == 0.0) return 1.0;
  return std::pow(std::max(x, 0.0), n);
}

double phongLobe(dvec3 N, dvec3 L, dvec3 V, double n) {
  const dvec3 R = 2.0 * glm::dot(N, L) * N - L;
  return powGuarded(glm::dot(R, V), n);
}

double blinnLobe(dvec3 N, dvec3 L, dvec3 V, double n) {
  const dvec3 halfway = L + V;
  const double length2 = glm::dot(halfway, halfway);
  if (length2 < kMinHalfwayLength2) return 0.0;  // V = -L: H does not exist (G4, F3)
  const double NoH = glm::dot(N, halfway) / std::sqrt(length2);
  return powGuarded(NoH, n);
}

double specularLobe(Lobe lobe, dvec3 N, dvec3 L, dvec3 V, double n, double& factor,
                    const ModelForm& form) {
  switch (lobe) {
    case Lobe::Blinn:
      factor = form.exactBlinnFactor ? blinnNormalizationExact(n) : blinnNormalization(n);
      return blinnLobe(N, L, V, n);
    case Lobe::Phong:
      break;
  }
  factor = phongNormalization(n);
  return phongLobe(N, L, V, n);
}

double specularTerm(dvec3 N, dvec3 L, dvec3 V, double n, bool normalized, Lobe lobe,
                    const ModelForm& form) {
  const double NoL = glm::dot(N, L);
  if (NoL <= 0.0) return 0.0;  // no highlight from behind the surface (F6)
  double factor = 1.0;
  const double value = specularLobe(lobe, N, L, V, n, factor, form);
  if (value <= 0.0) return 0.0;  // keeps a huge factor away from a zero lobe (F8)
  return (normalized ? factor : 1.0) * value * (form.specularTimesNoL ? NoL : 1.0);
}

dvec3 safeNormalize(dvec3 v, dvec3 fallback) {
  const double length2 = glm::dot(v, v);
  return length2 > kMinDirectionLength2 ? v / std::sqrt(length2) : fallback;
}

dvec3 viewDirection(dvec3 positionView) {
  return safeNormalize(-positionView, dvec3(0.0, 0.0, 1.0));
}

dvec3 shadingNormal(dvec3 normal, dvec3 V) {
  return safeNormalize(normal, V);
}

double lightAttenuation(const LightShape& shape, dvec3 lightPosition, dvec3 positionView, dvec3 N,
                        dvec3& L) {
  if (shape.type == LightType::Directional) {
    L = -shape.direction;
    return 1.0;
  }
  const dvec3 toLight = lightPosition - positionView;
  // A light exactly on the point has no direction; treat it as straight above (F10).
  L = safeNormalize(toLight, N);
  double attenuation = 1.0;
  if (shape.inverseSquare) {
    const double distance2 = glm::dot(toLight, toLight);
    attenuation = 1.0 / std::max(distance2, kMinFalloffDistance2);
    if (shape.range > 0.0) {
      const double ratio2 = distance2 / (shape.range * shape.range);
      attenuation *= std::clamp(1.0 - ratio2 * ratio2, 0.0, 1.0);
    }
  }
  if (shape.type == LightType::Spot) {
    const double cone =
        std::clamp(glm::dot(shape.direction, -L) * shape.coneScale + shape.coneOffset, 0.0, 1.0);
    attenuation *= cone * cone;
  }
  return attenuation;
}

dvec3 lightTerm(const MaterialConstants& material, dvec3 intensity, dvec3 L, dvec3 N, dvec3 V,
                Lobe lobe) {
  const double S =
      specularTerm(N, L, V, material.shininess, material.normalized, lobe, material.form);
  return intensity * (diffuseTerm(glm::dot(N, L), material.kDiffuse, material.baseColor) +
                      material.kSpecular * S);
}

dvec3 illuminate(const MaterialConstants& material, dvec3 ambientIntensity,
                 const std::vector<PointLight>& lights, dvec3 N, dvec3 V, dvec3 positionView,
                 Lobe lobe) {
  dvec3 result = ambientTerm(ambientIntensity, material.kAmbient, material.baseColor);
  for (const PointLight& light : lights) {
    // A light exactly on the point has no direction; treat it as straight above (F10).
    const dvec3 L = safeNormalize(light.position - positionView, N);
    result += lightTerm(material, light.intensity, L, N, V, lobe);
  }
  return result;
}

dvec3 illuminateShaped(const MaterialConstants& material, dvec3 ambientIntensity,
                       const std::vector<PointLight>& lights, const std::vector<LightShape>& shapes,
                       dvec3 N, dvec3 V, dvec3 positionView, Lobe lobe) {
  dvec3 result = ambientTerm(ambientIntensity, material.kAmbient, material.baseColor);
  for (std::size_t j = 0; j < lights.size(); ++j) {
    dvec3 L;
    const double attenuation = lightAttenuation(shapes[j], lights[j].position, positionView, N, L);
    // Outside the range or the cone nothing arrives: skipped, never 0 times a huge term.
    if (attenuation > 0.0)
      result += attenuation * lightTerm(material, lights[j].intensity, L, N, V, lobe);
  }
  return result;
}

}  // namespace illum::lighting
