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

double structure_term(int valence_a, int ideal_a, int valence_b, int ideal_b) {
  return (structure_penalty(valence_a, ideal_a) + structure_penalty(valence_b, ideal_b)) / 200.0;
}

}  // namespace quadsplit::detail
