#pragma once
// The "quality" object of the mesh report and the check report (same keys, same order).

#include <nlohmann/json.hpp>

#include "quadsplit/quality.hpp"

inline nlohmann::ordered_json quality_json(const quadsplit::QualitySummary& q) {
  return {{"min_scaled_jacobian", q.min_scaled_jacobian},
          {"mean_scaled_jacobian", q.mean_scaled_jacobian},
          {"min_angle_deg", q.min_angle_deg},
          {"max_angle_deg", q.max_angle_deg},
          {"irregular_vertex_fraction", q.irregular_vertex_fraction},
          {"p5_scaled_jacobian", q.p5_scaled_jacobian},
          {"fraction_angles_45_135", q.fraction_angles_45_135},
          {"max_aspect_ratio", q.max_aspect_ratio},
          {"mean_aspect_ratio", q.mean_aspect_ratio}};
}
