#pragma once
// The terms of the splitting-line cost (Bastian & Li 2003, eqs. 1-9, as read
// in docs/algorithm.md). Each is dimensionless and roughly in [0, 1].

#include <algorithm>
#include <cmath>

#include "quadsplit/mesh.hpp"

namespace quadsplit::detail {

/// alpha: area balance |A2 - A1| / (A1 + A2) of the two halves.
inline double area_balance_term(double a1, double a2) {
  const double total = a1 + a2;
  return total > 0.0 ? std::fabs(a2 - a1) / total : 1.0;
}

/// l: split length over the domain's bounding-box diagonal.
inline double length_term(double length, double diagonal) { return diagonal > 0.0 ? length / diagonal : 0.0; }

/// How much an end node's interior angle theta allows a cut: 0 below pi/2
/// (too sharp to cut), 1 above 2pi/3, linear in between.
double cut_allowance(double theta);

/// The same with the ramp from start to end (radians, start < end).
inline double cut_allowance(double theta, double start, double end) {
  return std::clamp((theta - start) / (end - start), 0.0, 1.0);
}

/// phi: perpendicularity. theta1 = alpha1 + alpha2 and theta2 = alpha3 +
/// alpha4 are the interior angles at the two ends, alpha_i the angles the
/// cut makes with the boundary edges there. psi = (|a1-a2| + |a3-a4|) /
/// (theta1 + theta2) is 0 when the cut bisects both angles;
/// phi = (1 - z1 z2) + z1 z2 psi with z = cut_allowance(theta): 1 when an
/// end is too sharp, psi when both are wide, continuous in between.
double angle_term(double alpha1, double alpha2, double alpha3, double alpha4);

/// The same with the ramp from start to end (radians): inline, for the
/// split search, which scores every candidate with it.
inline double angle_term_ramp(double alpha1, double alpha2, double alpha3, double alpha4, double start, double end) {
  const double theta1 = alpha1 + alpha2;
  const double theta2 = alpha3 + alpha4;
  const double psi = (std::fabs(alpha1 - alpha2) + std::fabs(alpha3 - alpha4)) / (theta1 + theta2);
  const double z = cut_allowance(theta1, start, end) * cut_allowance(theta2, start, end);
  return (1.0 - z) + z * psi;
}

/// The ramp of `weights` (ramp_start, ramp_end in degrees) in radians, as
/// angle_term(..., weights) uses it.
inline double ramp_radians(double degrees) { return degrees * (3.14159265358979323846 / 180.0); }

/// The same with the ramp of `weights` (ramp_start, ramp_end in degrees).
double angle_term(double alpha1, double alpha2, double alpha3, double alpha4, const CostWeights& weights);

/// Penalty for giving a node one more edge: with delta = (valence + 1) -
/// ideal valence, 4 if delta <= 0, 36 if delta == 1, 36 delta^2 beyond.
inline double structure_penalty(int valence, int ideal_valence) {
  const int delta = valence + 1 - ideal_valence;
  if (delta <= 0) return 4.0;
  if (delta == 1) return 36.0;
  return 36.0 * delta * delta;
}

/// sigma: (penalty at one end + penalty at the other) / 200.
double structure_term(int valence_a, int ideal_a, int valence_b, int ideal_b);

}  // namespace quadsplit::detail
