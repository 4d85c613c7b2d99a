// SPDX-License-Identifier: MIT
//
// Two properties of the model itself, integrated numerically over the hemisphere: how well
// Blinn with exponent m*n stands in for Phong with n, and how much light the lecture notes' model
// reflects. No GL.
#pragma once

#include "lighting/lighting.h"

#include <string>
#include <vector>

namespace illum::bench {

struct BlinnRulePoint {
  double psiDegrees;  // angle between L and V at the highlight's peak (V = R)
  double errorAt4;    // relative L2 error of f_B(4n) lobe against f_P(n) lobe
  double bestM;       // the m that minimises that error here
  double errorAtBest;
};

// For Phong exponent n, psi from 0 to 160 degrees.
std::vector<BlinnRulePoint> blinnExponentRule(double n);

// One reading of the specular term whose albedo is measured: k_s = 1.
struct AlbedoColumn {
  std::string name;  // the CSV column
  double shininess;
  lighting::Lobe lobe;
  bool normalized;
  lighting::ModelForm form;
};

struct AlbedoPoint {
  double incidenceDegrees;
  double diffuse;                // pi k_d with k_d = 1 (the model has no 1/pi)
  std::vector<double> specular;  // one per column
};

// Directional albedo: reflected flux over incoming flux, for light arriving at each angle.
std::vector<AlbedoPoint> directionalAlbedo(const std::vector<AlbedoColumn>& columns);

// blinn_rule.csv (n = 32) and albedo.csv, as `illum bench` writes them.
std::string blinnRuleCsv();
std::string albedoCsv();

}  // namespace illum::bench
