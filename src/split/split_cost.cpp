#include "split/split_cost.hpp"

#include <algorithm>
#include <cmath>

namespace quadsplit::detail {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double cut_allowance(double theta) { return cut_allowance(theta, 0.5 * kPi, 2.0 * kPi / 3.0); }

double angle_term(double alpha1, double alpha2, double alpha3, double alpha4) {
  return angle_term_ramp(alpha1, alpha2, alpha3, alpha4, 0.5 * kPi, 2.0 * kPi / 3.0);
}

double angle_term(double alpha1, double alpha2, double alpha3, double alpha4, const CostWeights& w) {
  return angle_term_ramp(alpha1, alpha2, alpha3, alpha4, ramp_radians(w.ramp_start), ramp_radians(w.ramp_end));
}

double structure_penalty(int valence, int ideal_valence) {
  const int delta = valence + 1 - ideal_valence;
  if (delta <= 0) return 4.0;
  if (delta == 1) return 36.0;
  return 36.0 * delta * delta;
}

double structure_term(int valence_a, int ideal_a, int valence_b, int ideal_b) {
  return (structure_penalty(valence_a, ideal_a) + structure_penalty(valence_b, ideal_b)) / 200.0;
}

}  // namespace quadsplit::detail
