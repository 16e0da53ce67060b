#include "geometry/predicates.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace quadsplit::detail {
namespace {

// Error-free transformations: a + b = s + e and a * b = p + e exactly.
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  const double av = s - bv;
  e = (a - av) + (b - bv);
}

inline void two_product(double a, double b, double& p, double& e) {
  p = a * b;
  e = std::fma(a, b, -p);
}

// Sign of the exact sum of the terms, by distillation: repeatedly replace
// the terms by an equivalent set whose largest magnitudes no longer overlap.
template <std::size_t N>
int exact_sign_of_sum(const std::array<double, N>& t) {
  // Grow an expansion (Shewchuk's Grow-Expansion) term by term; the expansion
  // stays nonoverlapping and sorted by increasing magnitude, so its sign is
  // the sign of its last nonzero component.
  std::array<double, N> e{};
  int len = 0;
  for (double x : t) {
    double q = x;
    int out = 0;
    for (int i = 0; i < len; ++i) {
      double s, err;
      two_sum(q, e[i], s, err);
      if (err != 0.0) e[out++] = err;
      q = s;
    }
    if (q != 0.0 || out == 0) e[out++] = q;
    len = out;
  }
  for (int i = len - 1; i >= 0; --i) {
    if (e[i] > 0.0) return 1;
    if (e[i] < 0.0) return -1;
  }
  return 0;
}

int orient2d_expanded(const Point& a, const Point& b, const Point& c);

// Exact sign of p1 - p2 when the differences that formed the factors were
// exact (true on grids and for nearby points): each product is its rounded
// value plus an exact fma tail, so the sign of four terms decides. Products
// of moderate size only (no underflow in the tails): the caller checks.
int difference_of_products_sign(double x1, double y1, double x2, double y2) {
  std::array<double, 4> t{};
  two_product(x1, y1, t[0], t[1]);
  two_product(-x2, y2, t[2], t[3]);
  return exact_sign_of_sum(t);
}

bool exact_difference(double a, double b, double d) {
  double s, e;
  two_sum(a, -b, s, e);
  return s == d && e == 0.0;
}

// Products of tiny coordinates underflow and of huge ones overflow: scale
// all six by one power of two first (exact, and the sign is unchanged).
int orient2d_exact(const Point& a, const Point& b, const Point& c) {
  const double m = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y), std::fabs(c.x),
                             std::fabs(c.y)});
  if (m == 0.0) return 0;
  const int e = std::ilogb(m);
  if (e > -400 && e < 400) return orient2d_expanded(a, b, c);
  auto s = [&](const Point& p) { return Point{std::ldexp(p.x, -e), std::ldexp(p.y, -e)}; };
  return orient2d_expanded(s(a), s(b), s(c));
}

int orient2d_expanded(const Point& a, const Point& b, const Point& c) {
  // det = (ax-cx)(by-cy) - (ay-cy)(bx-cx)
  //     = ax*by - ax*cy - cx*by - ay*bx + ay*cx + cy*bx   (cx*cy cancels)
  std::array<double, 12> t{};
  two_product(a.x, b.y, t[0], t[1]);
  two_product(-a.x, c.y, t[2], t[3]);
  two_product(-c.x, b.y, t[4], t[5]);
  two_product(-a.y, b.x, t[6], t[7]);
  two_product(a.y, c.x, t[8], t[9]);
  two_product(c.y, b.x, t[10], t[11]);
  return exact_sign_of_sum(t);
}

}  // namespace

int orient2d(const Point& a, const Point& b, const Point& c) {
  const double detleft = (a.x - c.x) * (b.y - c.y);
  const double detright = (a.y - c.y) * (b.x - c.x);
  const double det = detleft - detright;
  // Shewchuk's ccwerrboundA = (3 + 16 eps) eps with eps = 2^-53, slightly
  // enlarged; the differences a-c, b-c are rounded too, which the bound covers.
  constexpr double kErrBound = 3.3306690738754716e-16 * 1.01;
  const double detsum = std::fabs(detleft) + std::fabs(detright);
  if (det > kErrBound * detsum) return 1;
  if (-det > kErrBound * detsum) return -1;
  // Nearly or exactly collinear (common: straight boundaries, grids). If
  // the four differences were exact, det is a difference of two products.
  const double acx = a.x - c.x, bcy = b.y - c.y, acy = a.y - c.y, bcx = b.x - c.x;
  // A difference of doubles is zero only for equal doubles, so a zero
  // factor in each product means det is exactly zero (points on one
  // axis-parallel line).
  if ((acx == 0.0 || bcy == 0.0) && (acy == 0.0 || bcx == 0.0)) return 0;
  if (detsum > 1e-250 && detsum < 1e250 && exact_difference(a.x, c.x, acx) && exact_difference(b.y, c.y, bcy) &&
      exact_difference(a.y, c.y, acy) && exact_difference(b.x, c.x, bcx))
    return difference_of_products_sign(acx, bcy, acy, bcx);
  return orient2d_exact(a, b, c);
}

bool on_segment(const Point& p, const Point& a, const Point& b) {
  if (orient2d(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segments_intersect(const Point& a, const Point& b, const Point& c, const Point& d) {
  const int o1 = orient2d(a, b, c);
  const int o2 = orient2d(a, b, d);
  const int o3 = orient2d(c, d, a);
  const int o4 = orient2d(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
  return (o1 == 0 && on_segment(c, a, b)) || (o2 == 0 && on_segment(d, a, b)) ||
         (o3 == 0 && on_segment(a, c, d)) || (o4 == 0 && on_segment(b, c, d));
}

bool angle_less(const Point& origin, const Point& u, const Point& v) {
  // Half-plane of a direction: 0 for angles in [0, pi), 1 for [pi, 2pi).
  const auto hp = [&](const Point& p) {
    if (p.y > origin.y || (p.y == origin.y && p.x > origin.x)) return 0;
    return 1;
  };
  const int hu = hp(u);
  const int hv = hp(v);
  if (hu != hv) return hu < hv;
  return orient2d(origin, u, v) > 0;
}

}  // namespace quadsplit::detail
