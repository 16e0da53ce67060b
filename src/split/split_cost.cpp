#include "split/split_cost.hpp"

#include <algorithm>
#include <cmath>

namespace quadsplit::detail {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double area_balance_term(double a1, double a2) {
  const double total = a1 + a2;
  return total > 0.0 ? std::fabs(a2 - a1) / total : 1.0;
}

double length_term(double length, double diagonal) { return diagonal > 0.0 ? length / diagonal : 0.0; }

double cut_allowance(double theta, double start, double end) {
  return std::clamp((theta - start) / (end - start), 0.0, 1.0);
}

double cut_allowance(double theta) { return cut_allowance(theta, 0.5 * kPi, 2.0 * kPi / 3.0); }

namespace {
double angle_term_ramp(double alpha1, double alpha2, double alpha3, double alpha4, double start, double end) {
  const double theta1 = alpha1 + alpha2;
  const double theta2 = alpha3 + alpha4;
  const double psi = (std::fabs(alpha1 - alpha2) + std::fabs(alpha3 - alpha4)) / (theta1 + theta2);
  const double z = cut_allowance(theta1, start, end) * cut_allowance(theta2, start, end);
  return (1.0 - z) + z * psi;
}
}  // namespace

double angle_term(double alpha1, double alpha2, double alpha3, double alpha4) {
  return angle_term_ramp(alpha1, alpha2, alpha3, alpha4, 0.5 * kPi, 2.0 * kPi / 3.0);
}

double angle_term(double alpha1, double alpha2, double alpha3, double alpha4, const CostWeights& w) {
  constexpr double deg = kPi / 180.0;
  return angle_term_ramp(alpha1, alpha2, alpha3, alpha4, w.ramp_start * deg, w.ramp_end * deg);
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
