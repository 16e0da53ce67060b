#include "io/json_curves.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/predicates.hpp"

namespace quadsplit::detail::json {
namespace {

constexpr int kTableStepsPerSegment = 64;
constexpr double kArcSampleStep = std::numbers::pi / 90.0;  // 2 degrees

double distance(const Point& a, const Point& b) { return std::hypot(b.x - a.x, b.y - a.y); }

Point lerp(const Point& a, const Point& b, double t) { return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t}; }

/// Parameter in [0, 1] of the point of segment a-b nearest to p.
double project(const Point& p, const Point& a, const Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  if (!(len2 > 0.0)) return 0.0;
  return std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0);
}

/// Solves the tridiagonal system sub[i] x[i-1] + diag[i] x[i] + super[i] x[i+1] = rhs[i].
std::vector<double> solve_tridiagonal(const std::vector<double>& sub, std::vector<double> diag,
                                      const std::vector<double>& super, std::vector<double> rhs) {
  const std::size_t n = diag.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double m = sub[i] / diag[i - 1];
    diag[i] -= m * super[i - 1];
    rhs[i] -= m * rhs[i - 1];
  }
  std::vector<double> x(n);
  x[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) x[i] = (rhs[i] - super[i] * x[i + 1]) / diag[i];
  return x;
}

/// Cyclic tridiagonal system (sub[0] couples x[n-1], super[n-1] couples x[0]),
/// by Sherman-Morrison; n >= 3.
std::vector<double> solve_cyclic(const std::vector<double>& sub, const std::vector<double>& diag,
                                 const std::vector<double>& super, const std::vector<double>& rhs) {
  const std::size_t n = diag.size();
  const double alpha = super[n - 1];  // row n-1, column 0
  const double beta = sub[0];         // row 0, column n-1
  const double gamma = -diag[0];
  std::vector<double> b = diag;
  b[0] -= gamma;
  b[n - 1] -= alpha * beta / gamma;
  const std::vector<double> x = solve_tridiagonal(sub, b, super, rhs);
  std::vector<double> u(n, 0.0);
  u[0] = gamma;
  u[n - 1] = alpha;
  const std::vector<double> z = solve_tridiagonal(sub, b, super, u);
  const double fact = (x[0] + beta * x[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
  std::vector<double> result(n);
  for (std::size_t i = 0; i < n; ++i) result[i] = x[i] - fact * z[i];
  return result;
}

/// Second derivatives of the natural (or periodic) cubic spline through
/// values y at knots with spacings h (h.size() == y.size() - 1).
std::vector<double> spline_moments(const std::vector<double>& y, const std::vector<double>& h, bool periodic) {
  const std::size_t n = h.size();  // segments
  std::vector<double> m(n + 1, 0.0);
  if (periodic) {
    // Unknowns m[0..n-1], m[n] = m[0]; equation at every knot i (cyclic).
    std::vector<double> sub(n), diag(n), super(n), rhs(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double hp = h[(i + n - 1) % n], hn = h[i];
      const double yp = y[(i + n - 1) % n], yi = y[i], yn = y[i + 1];
      sub[i] = hp;
      diag[i] = 2.0 * (hp + hn);
      super[i] = hn;
      rhs[i] = 6.0 * ((yn - yi) / hn - (yi - yp) / hp);
    }
    const std::vector<double> x = solve_cyclic(sub, diag, super, rhs);
    for (std::size_t i = 0; i < n; ++i) m[i] = x[i];
    m[n] = m[0];
    return m;
  }
  if (n < 2) return m;
  const std::size_t k = n - 1;  // interior knots 1..n-1
  std::vector<double> sub(k), diag(k), super(k), rhs(k);
  for (std::size_t j = 0; j < k; ++j) {
    const std::size_t i = j + 1;
    sub[j] = j > 0 ? h[i - 1] : 0.0;
    diag[j] = 2.0 * (h[i - 1] + h[i]);
    super[j] = j + 1 < k ? h[i] : 0.0;
    rhs[j] = 6.0 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
  }
  const std::vector<double> x = solve_tridiagonal(sub, diag, super, rhs);
  for (std::size_t j = 0; j < k; ++j) m[j + 1] = x[j];
  return m;
}

}  // namespace

Curve Curve::polyline(std::vector<Point> points) {
  Curve c;
  c.kind_ = Kind::Polyline;
  c.points_ = std::move(points);
  c.cum_.assign(c.points_.size(), 0.0);
  for (std::size_t i = 1; i < c.points_.size(); ++i) c.cum_[i] = c.cum_[i - 1] + distance(c.points_[i - 1], c.points_[i]);
  c.length_ = c.cum_.back();
  c.start_ = c.points_.front();
  c.end_ = c.points_.back();
  for (std::size_t i = 1; i + 1 < c.points_.size(); ++i) {
    c.corner_s_.push_back(c.cum_[i]);
    c.corner_p_.push_back(c.points_[i]);
  }
  c.sample_p_ = c.points_;
  c.sample_s_ = c.cum_;
  return c;
}

Curve Curve::arc(Point center, double radius, double theta0, double sweep, const Point* start, const Point* end) {
  Curve c;
  c.kind_ = Kind::Arc;
  c.center_ = center;
  c.radius_ = radius;
  c.theta0_ = theta0;
  c.sweep_ = sweep;
  c.length_ = radius * std::fabs(sweep);
  c.start_ = start ? *start : Point{center.x + radius * std::cos(theta0), center.y + radius * std::sin(theta0)};
  const double t1 = theta0 + sweep;
  c.end_ = end ? *end : Point{center.x + radius * std::cos(t1), center.y + radius * std::sin(t1)};
  if (std::fabs(sweep) >= 2.0 * std::numbers::pi) c.end_ = c.start_;  // a full circle closes exactly
  c.exact_ends_ = start != nullptr && end != nullptr;
  c.sample_for_queries();
  return c;
}

Curve Curve::spline(std::vector<Point> points, SplineMethod method) {
  Curve c;
  c.kind_ = Kind::Spline;
  c.start_ = points.front();
  c.end_ = points.back();
  const bool closed = points.size() >= 4 && points.front() == points.back();
  const std::size_t n = points.size() - 1;  // segments
  c.cx_.resize(4 * n);
  c.cy_.resize(4 * n);
  if (method == SplineMethod::CatmullRom) {
    // Centripetal Catmull-Rom as Hermite segments; the ends reflect the
    // neighbouring point (open) or wrap (closed).
    const auto point = [&](long i) -> Point {
      const long last = static_cast<long>(n);
      if (closed) return points[static_cast<std::size_t>(((i % last) + last) % last)];
      if (i < 0) return {2 * points[0].x - points[1].x, 2 * points[0].y - points[1].y};
      if (i > last) return {2 * points[n].x - points[n - 1].x, 2 * points[n].y - points[n - 1].y};
      return points[static_cast<std::size_t>(i)];
    };
    for (std::size_t s = 0; s < n; ++s) {
      const long i = static_cast<long>(s);
      const Point p0 = point(i - 1), p1 = point(i), p2 = point(i + 1), p3 = point(i + 2);
      const double d01 = std::sqrt(distance(p0, p1)), d12 = std::sqrt(distance(p1, p2)),
                   d23 = std::sqrt(distance(p2, p3));
      // Knot intervals; a repeated neighbour (only possible at the ends) gets the middle interval.
      const double a = d01 > 0 ? d01 : d12, b = d12, c2 = d23 > 0 ? d23 : d12;
      const auto tangent = [](double pa, double pb, double pc, double ta, double tb) {
        // derivative at the middle of three knots pa, pb, pc with intervals ta, tb
        return (pb - pa) / ta - (pc - pa) / (ta + tb) + (pc - pb) / tb;
      };
      for (int axis = 0; axis < 2; ++axis) {
        const double v0 = axis ? p0.y : p0.x, v1 = axis ? p1.y : p1.x, v2 = axis ? p2.y : p2.x,
                     v3 = axis ? p3.y : p3.x;
        const double m1 = tangent(v0, v1, v2, a, b) * b;
        const double m2 = tangent(v1, v2, v3, b, c2) * b;
        double* k = axis ? &c.cy_[4 * s] : &c.cx_[4 * s];
        k[0] = v1;
        k[1] = m1;
        k[2] = -3 * v1 + 3 * v2 - 2 * m1 - m2;
        k[3] = 2 * v1 - 2 * v2 + m1 + m2;
      }
    }
  } else {
    std::vector<double> h(n), xs(n + 1), ys(n + 1);
    for (std::size_t i = 0; i < n; ++i) h[i] = distance(points[i], points[i + 1]);
    for (std::size_t i = 0; i <= n; ++i) {
      xs[i] = points[i].x;
      ys[i] = points[i].y;
    }
    const bool periodic = closed && n >= 3;
    const std::vector<double> mx = spline_moments(xs, h, periodic), my = spline_moments(ys, h, periodic);
    for (std::size_t i = 0; i < n; ++i) {
      for (int axis = 0; axis < 2; ++axis) {
        const std::vector<double>& v = axis ? ys : xs;
        const std::vector<double>& m = axis ? my : mx;
        const double A = m[i] * h[i] * h[i] / 6.0, B = m[i + 1] * h[i] * h[i] / 6.0;
        double* k = axis ? &c.cy_[4 * i] : &c.cx_[4 * i];
        k[0] = v[i];
        k[1] = v[i + 1] - v[i] - 2 * A - B;
        k[2] = 3 * A;
        k[3] = B - A;
      }
    }
  }
  // Arc-length table.
  c.table_s_.reserve(n * kTableStepsPerSegment + 1);
  c.table_t_.reserve(n * kTableStepsPerSegment + 1);
  Point prev = c.start_;
  double s = 0.0;
  c.table_s_.push_back(0.0);
  c.table_t_.push_back(0.0);
  c.sample_p_.push_back(prev);
  for (std::size_t seg = 0; seg < n; ++seg)
    for (int k = 1; k <= kTableStepsPerSegment; ++k) {
      const double t = static_cast<double>(k) / kTableStepsPerSegment;
      const Point p = (seg + 1 == n && k == kTableStepsPerSegment) ? c.end_ : c.spline_at(static_cast<int>(seg), t);
      s += distance(prev, p);
      prev = p;
      c.table_s_.push_back(s);
      c.table_t_.push_back(static_cast<double>(seg) + t);
      c.sample_p_.push_back(p);
    }
  c.length_ = s;
  c.sample_s_ = c.table_s_;
  return c;
}

Point Curve::spline_at(int segment, double t) const {
  const double* x = &cx_[4 * static_cast<std::size_t>(segment)];
  const double* y = &cy_[4 * static_cast<std::size_t>(segment)];
  return {x[0] + t * (x[1] + t * (x[2] + t * x[3])), y[0] + t * (y[1] + t * (y[2] + t * y[3]))};
}

void Curve::sample_for_queries() {
  const int steps = std::max(8, static_cast<int>(std::ceil(std::fabs(sweep_) / kArcSampleStep)));
  sample_p_.reserve(steps + 1);
  sample_s_.reserve(steps + 1);
  for (int i = 0; i <= steps; ++i) {
    const double s = length_ * static_cast<double>(i) / steps;
    sample_s_.push_back(s);
    sample_p_.push_back(at(s));
  }
}

Point Curve::at(double s) const {
  if (!(s > 0.0)) return start_;
  if (!(s < length_)) return end_;
  switch (kind_) {
    case Kind::Polyline: {
      const std::size_t i = static_cast<std::size_t>(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin());
      const std::size_t k = std::clamp<std::size_t>(i, 1, cum_.size() - 1);
      const double span = cum_[k] - cum_[k - 1];
      return lerp(points_[k - 1], points_[k], span > 0 ? (s - cum_[k - 1]) / span : 0.0);
    }
    case Kind::Arc: {
      const double theta = theta0_ + (sweep_ < 0 ? -s : s) / radius_;
      return {center_.x + radius_ * std::cos(theta), center_.y + radius_ * std::sin(theta)};
    }
    case Kind::Spline: {
      const std::size_t i =
          static_cast<std::size_t>(std::upper_bound(table_s_.begin(), table_s_.end(), s) - table_s_.begin());
      const std::size_t k = std::clamp<std::size_t>(i, 1, table_s_.size() - 1);
      const double span = table_s_[k] - table_s_[k - 1];
      const double f = span > 0 ? (s - table_s_[k - 1]) / span : 0.0;
      const double t = table_t_[k - 1] + (table_t_[k] - table_t_[k - 1]) * f;
      const int segment = std::min(static_cast<int>(t), static_cast<int>(cx_.size() / 4) - 1);
      return spline_at(segment, t - segment);
    }
  }
  return start_;
}

double Curve::closest(const Point& p, double* dist, Point* nearest) const {
  std::size_t best = 0;
  double best_d = INFINITY, best_t = 0.0;
  for (std::size_t i = 0; i + 1 < sample_p_.size(); ++i) {
    const double t = project(p, sample_p_[i], sample_p_[i + 1]);
    const double d = distance(p, lerp(sample_p_[i], sample_p_[i + 1], t));
    if (d < best_d) {
      best_d = d;
      best = i;
      best_t = t;
    }
  }
  double s = sample_s_[best] + (sample_s_[best + 1] - sample_s_[best]) * best_t;
  if (kind_ == Kind::Polyline) {
    if (dist) *dist = best_d;
    if (nearest) {
      const Point& a = sample_p_[best];
      const Point& b = sample_p_[best + 1];
      *nearest = on_segment(p, a, b) ? p : lerp(a, b, best_t);
    }
    return s;
  }
  // Golden-section search on the true curve around the sample segment.
  double lo = sample_s_[best > 0 ? best - 1 : 0];
  double hi = sample_s_[std::min(best + 2, sample_s_.size() - 1)];
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = distance(p, at(a)), fb = distance(p, at(b));
  for (int it = 0; it < 80 && hi - lo > 1e-15 * std::max(1.0, length_); ++it) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = distance(p, at(a));
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = distance(p, at(b));
    }
  }
  const double refined = 0.5 * (lo + hi);
  const double d = distance(p, at(refined));
  if (d <= best_d) {
    s = refined;
    best_d = d;
  }
  if (dist) *dist = best_d;
  if (nearest) *nearest = at(s);
  return s;
}

}  // namespace quadsplit::detail::json
