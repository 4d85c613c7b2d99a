// SPDX-License-Identifier: MIT
#include "bench/lobe_studies.h"

#include "lighting/lighting.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <sstream>

namespace illum::bench {
namespace {

using glm::dvec3;
using lighting::kPi;
using lighting::Lobe;

// The hemisphere around +Z as a grid of directions with their solid angles.
struct Hemisphere {
  std::vector<dvec3> directions;
  std::vector<double> weights;
  explicit Hemisphere(int rings) {
    const int segments = 2 * rings;
    for (int i = 0; i < rings; ++i) {
      const double theta = (i + 0.5) / rings * 0.5 * kPi;
      for (int j = 0; j < segments; ++j) {
        const double phi = (j + 0.5) / segments * 2.0 * kPi;
        directions.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                std::cos(theta));
        weights.push_back(std::sin(theta) * (0.5 * kPi / rings) * (2.0 * kPi / segments));
      }
    }
  }
};

const dvec3 kNormal(0.0, 0.0, 1.0);

double ruleError(const Hemisphere& hemisphere, dvec3 L, double n, double m) {
  double difference = 0.0, reference = 0.0;
  for (std::size_t i = 0; i < hemisphere.directions.size(); ++i) {
    const dvec3& V = hemisphere.directions[i];
    const double phong = lighting::specularTerm(kNormal, L, V, n, true, Lobe::Phong);
    const double blinn = lighting::specularTerm(kNormal, L, V, m * n, true, Lobe::Blinn);
    difference += (blinn - phong) * (blinn - phong) * hemisphere.weights[i];
    reference += phong * phong * hemisphere.weights[i];
  }
  return std::sqrt(difference / reference);
}

}  // namespace

std::vector<BlinnRulePoint> blinnExponentRule(double n) {
  const Hemisphere hemisphere(240);
  std::vector<BlinnRulePoint> points;
  for (int degrees = 0; degrees <= 160; degrees += 10) {
    const double theta = 0.5 * degrees * kPi / 180.0;  // L and R each theta from N
    const dvec3 L(std::sin(theta), 0.0, std::cos(theta));
    // The error is unimodal in m: a golden-section search finds the best one.
    double low = 0.5, high = 8.0;
    const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int step = 0; step < 16; ++step) {
      const double a = high - golden * (high - low), b = low + golden * (high - low);
      if (ruleError(hemisphere, L, n, a) < ruleError(hemisphere, L, n, b))
        high = b;
      else
        low = a;
    }
    const double best = 0.5 * (low + high);
    points.push_back({double(degrees), ruleError(hemisphere, L, n, 4.0), best,
                      ruleError(hemisphere, L, n, best)});
  }
  return points;
}

std::vector<AlbedoPoint> directionalAlbedo(const std::vector<AlbedoColumn>& columns) {
  const Hemisphere hemisphere(400);
  std::vector<AlbedoPoint> points;
  for (int degrees = 0; degrees <= 88; degrees += 2) {
    const double theta = degrees * kPi / 180.0;
    const dvec3 L(std::sin(theta), 0.0, std::cos(theta));
    AlbedoPoint point{double(degrees), kPi, {}};
    for (const AlbedoColumn& column : columns) {
      // Reflected: the integral of S(V) cos(theta_v); arriving: cos(theta_i).
      double reflected = 0.0;
      for (std::size_t i = 0; i < hemisphere.directions.size(); ++i) {
        const dvec3& V = hemisphere.directions[i];
        reflected += lighting::specularTerm(kNormal, L, V, column.shininess, column.normalized,
                                            column.lobe, column.form) *
                     V.z * hemisphere.weights[i];
      }
      point.specular.push_back(reflected / std::cos(theta));
    }
    points.push_back(point);
  }
  return points;
}

std::string blinnRuleCsv() {
  std::ostringstream rule;
  rule << "psi_degrees,error_m4,best_m,error_best_m\n";
  for (const auto& p : blinnExponentRule(32.0))
    rule << p.psiDegrees << ',' << p.errorAt4 << ',' << p.bestM << ',' << p.errorAtBest << '\n';
  return rule.str();
}

std::string albedoCsv() {
  std::ostringstream albedo;
  using lighting::Lobe;
  const lighting::ModelForm lecture, exactBlinn{true, false}, brdf{false, true},
      exactBlinnBrdf{true, true};
  const std::vector<AlbedoColumn> columns = {
      {"specular_n8", 8.0, Lobe::Phong, true, lecture},
      {"specular_n32", 32.0, Lobe::Phong, true, lecture},
      {"specular_n128", 128.0, Lobe::Phong, true, lecture},
      {"blinn_n32", 32.0, Lobe::Blinn, true, lecture},
      {"blinn_exact_n32", 32.0, Lobe::Blinn, true, exactBlinn},
      {"unnormalized_phong_n32", 32.0, Lobe::Phong, false, lecture},
      {"unnormalized_blinn_n32", 32.0, Lobe::Blinn, false, lecture},
      {"phong_nol_n32", 32.0, Lobe::Phong, true, brdf},
      {"blinn_exact_nol_n32", 32.0, Lobe::Blinn, true, exactBlinnBrdf},
  };
  albedo << "incidence_degrees,diffuse_kd1";
  for (const auto& column : columns) albedo << ',' << column.name;
  albedo << '\n';
  for (const auto& p : directionalAlbedo(columns)) {
    albedo << p.incidenceDegrees << ',' << p.diffuse;
    for (double specular : p.specular) albedo << ',' << specular;
    albedo << '\n';
  }
  return albedo.str();
}

}  // namespace illum::bench
