#include "geometry/line_spacing.hpp"

#include <cmath>

namespace quadsplit::detail {
namespace {
bool nearly_equal(double ha, double hb) { return std::fabs(hb - ha) <= 1e-6 * (ha + hb); }
}  // namespace

double edges_on_line(double len, double ha, double hb) {
  if (!(ha > 0.0) || !(hb > 0.0)) {
    const double h = ha > 0.0 ? ha : (hb > 0.0 ? hb : len);
    return len / h;
  }
  if (nearly_equal(ha, hb)) return 2.0 * len / (ha + hb);
  return len * std::log(hb / ha) / (hb - ha);
}

double node_offset(int t, int k, double len, double ha, double hb) {
  const double u = static_cast<double>(t) / k;
  if (!(ha > 0.0) || !(hb > 0.0) || nearly_equal(ha, hb)) return len * u;
  // h(s) = ha + (hb - ha) s / len; the t-th node sits where the integral of
  // 1/h reaches u times its total: h(s) = ha (hb/ha)^u.
  return len * (ha * std::pow(hb / ha, u) - ha) / (hb - ha);
}

}  // namespace quadsplit::detail
