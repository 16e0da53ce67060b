#include "support/adversarial_domains.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "geometry/predicates.hpp"
#include "support/domain_generator.hpp"

namespace quadsplit::testing {
namespace {

constexpr double kPi = std::numbers::pi;
using Polygon = std::vector<Point>;

Point lerp(const Point& a, const Point& b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; }
double dist(const Point& a, const Point& b) { return std::hypot(b.x - a.x, b.y - a.y); }

/// 10^u for u uniform in [lo, hi].
double log_uniform(Random& r, double lo_exp, double hi_exp) { return std::pow(10.0, r.uniform(lo_exp, hi_exp)); }

/// Number of pieces, bounded by the sample's scale (at least 1).
int count(Random& r, int lo, int hi, double scale) {
  const int top = std::max(lo, static_cast<int>(std::lround(hi * scale)));
  return r.integer(lo, top);
}

double signed_area(const Polygon& p) {
  long double s = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point& a = p[k];
    const Point& b = p[(k + 1) % p.size()];
    s += static_cast<long double>(a.x) * b.y - static_cast<long double>(b.x) * a.y;
  }
  return static_cast<double>(s / 2);
}

Polygon oriented(Polygon p, bool ccw) {
  if ((signed_area(p) > 0) != ccw) std::reverse(p.begin(), p.end());
  return p;
}

/// Exact test: no two edges of the closed polygon meet except adjacent ones
/// at their shared node, and no adjacent pair folds back on itself.
bool is_simple(const Polygon& p) {
  const std::size_t n = p.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = p[i];
    const Point& b = p[(i + 1) % n];
    if (a == b) return false;
    const Point& c = p[(i + 2) % n];
    if (detail::orient2d(a, b, c) == 0 && (c.x - b.x) * (a.x - b.x) + (c.y - b.y) * (a.y - b.y) > 0) return false;
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (detail::segments_intersect(a, b, p[j], p[(j + 1) % n])) return false;
    }
  }
  return true;
}

/// Each edge of a closed polygon cut into `pieces` equal parts.
Polygon subdivide(const Polygon& corners, int pieces) {
  Polygon out;
  for (std::size_t k = 0; k < corners.size(); ++k)
    for (int i = 0; i < pieces; ++i)
      out.push_back(lerp(corners[k], corners[(k + 1) % corners.size()], static_cast<double>(i) / pieces));
  return out;
}

Polygon regular(int k, double radius, double phase, Point c = {0, 0}) {
  Polygon p;
  for (int i = 0; i < k; ++i) {
    const double t = phase + 2 * kPi * i / k;
    p.push_back({c.x + radius * std::cos(t), c.y + radius * std::sin(t)});
  }
  return p;
}

Polygon rectangle(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

Loop loop_of(const Polygon& p, bool ccw, int tag) {
  Loop l;
  l.nodes = oriented(p, ccw);
  l.edge_tags.assign(l.nodes.size(), tag);
  return l;
}

void add_hole(Domain& d, const Polygon& p, Point inside) {
  d.loops.push_back(loop_of(p, false, static_cast<int>(d.loops.size()) + 1));
  d.hole_points.push_back(inside);
}

/// Split the longest loop edge at its midpoint when the total edge count is odd
/// (leaders here are dangling trees, which do not change any region's parity).
void make_even(Domain& d) {
  if (boundary_edge_count(d) % 2 == 0) return;
  std::size_t bl = 0, be = 0;
  double best = -1;
  for (std::size_t l = 0; l < d.loops.size(); ++l)
    for (std::size_t k = 0; k < d.loops[l].nodes.size(); ++k) {
      const double len = dist(d.loops[l].nodes[k], d.loops[l].nodes[(k + 1) % d.loops[l].nodes.size()]);
      if (len > best) best = len, bl = l, be = k;
    }
  Loop& loop = d.loops[bl];
  const Point m = lerp(loop.nodes[be], loop.nodes[(be + 1) % loop.nodes.size()], 0.5);
  const auto at = static_cast<std::ptrdiff_t>(be + 1);
  loop.nodes.insert(loop.nodes.begin() + at, m);
  loop.edge_tags.insert(loop.edge_tags.begin() + at, loop.edge_tags[be]);
}

// ---- the families -----------------------------------------------------------

Polygon star_polygon(Random& r, int n, double min_radius) {
  for (;;) {
    std::vector<double> angles(static_cast<std::size_t>(n));
    for (double& a : angles) a = r.uniform(0, 2 * kPi);
    std::sort(angles.begin(), angles.end());
    bool ok = angles.front() + 2 * kPi - angles.back() < 0.9 * kPi;
    for (std::size_t k = 1; k < angles.size(); ++k) ok = ok && angles[k] - angles[k - 1] < 0.9 * kPi && angles[k] > angles[k - 1];
    if (!ok) continue;
    Polygon p;
    for (double a : angles) {
      const double rad = r.integer(0, 3) == 0 ? log_uniform(r, std::log10(min_radius), 0) : r.uniform(0.5, 1.0);
      p.push_back({rad * std::cos(a), rad * std::sin(a)});
    }
    if (is_simple(p)) return p;
  }
}

Domain star(Random& r, double scale) {
  Domain d;
  const double min_radius = log_uniform(r, -3, -1);
  const Polygon p = star_polygon(r, count(r, 3, 120, scale), min_radius);
  d.loops.push_back(loop_of(p, true, 1));
  // A small hole about the centre, inside every radius.
  if (r.integer(0, 2) == 0) {
    double clear = 1.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Point& a = p[k];
      const Point& b = p[(k + 1) % p.size()];
      const double len = dist(a, b);
      clear = std::min(clear, std::fabs(a.x * b.y - a.y * b.x) / len);
    }
    add_hole(d, regular(r.integer(3, 8), 0.5 * clear, r.uniform(0, 1)), {0, 0});
  }
  return d;
}

Domain random_walk(Random& r, double scale) {
  const int n = count(r, 4, 40, scale);
  for (;;) {
    Polygon p{{0, 0}};
    for (int k = 1; k < n; ++k) {
      const double t = r.uniform(0, 2 * kPi);
      const double len = log_uniform(r, -2, 0);
      p.push_back({p.back().x + len * std::cos(t), p.back().y + len * std::sin(t)});
    }
    // 2-opt: reversing the stretch between two crossing edges shortens the
    // polygon, so this ends with a simple polygon (or gives up and retries).
    for (int pass = 0; pass < 4 * n * n; ++pass) {
      bool crossed = false;
      for (std::size_t i = 0; i < p.size() && !crossed; ++i)
        for (std::size_t j = i + 2; j < p.size() && !crossed; ++j) {
          if (i == 0 && j == p.size() - 1) continue;
          if (detail::segments_intersect(p[i], p[i + 1], p[j], p[(j + 1) % p.size()])) {
            std::reverse(p.begin() + static_cast<std::ptrdiff_t>(i + 1), p.begin() + static_cast<std::ptrdiff_t>(j + 1));
            crossed = true;
          }
        }
      if (!crossed) break;
    }
    if (!is_simple(p)) continue;
    Domain d;
    d.loops.push_back(loop_of(p, true, 1));
    return d;
  }
}

/// A regular polygon whose chosen edges carry spikes (outward) or notches
/// (inward); tip angles from `min_deg` to `max_deg`.
Domain spiked(Random& r, double scale, bool outward) {
  const int k = r.integer(3, 12);
  const double apothem = std::cos(kPi / k);
  const Polygon base = regular(k, 1.0, r.uniform(0, 1));
  const int side_pieces = count(r, 1, 12, scale);
  Polygon p;
  for (int e = 0; e < k; ++e) {
    const Point& a = base[static_cast<std::size_t>(e)];
    const Point& b = base[static_cast<std::size_t>((e + 1) % k)];
    p.push_back(a);
    if (r.integer(0, 2) == 0) continue;
    // Spike on the middle third of the edge, along the edge's normal.
    const double tip_deg = outward ? log_uniform(r, 0, std::log10(30.0)) : r.uniform(1.0, 30.0);
    const double len = (outward ? r.uniform(0.1, 1.0) : r.uniform(0.05, 0.4)) * apothem;
    const double half = std::min(len * std::tan(tip_deg * kPi / 360.0), dist(a, b) / 6);
    const Point m = lerp(a, b, r.uniform(0.4, 0.6));
    const Point u{(b.x - a.x) / dist(a, b), (b.y - a.y) / dist(a, b)};
    const Point out_normal{u.y, -u.x};  // outward for a counter-clockwise polygon
    const double s = outward ? 1.0 : -1.0;
    const Point p0{m.x - half * u.x, m.y - half * u.y};
    const Point p1{m.x + half * u.x, m.y + half * u.y};
    const Point tip{m.x + s * len * out_normal.x, m.y + s * len * out_normal.y};
    for (int i = 0; i < side_pieces; ++i) p.push_back(lerp(p0, tip, static_cast<double>(i) / side_pieces));
    for (int i = 0; i < side_pieces; ++i) p.push_back(lerp(tip, p1, static_cast<double>(i) / side_pieces));
    p.push_back(p1);
  }
  Domain d;
  d.loops.push_back(loop_of(p, true, 1));
  return d;
}

Domain slits(Random& r, double scale) {
  // Unit square, slots rising from the bottom edge at distinct x.
  const int m = count(r, 1, 6, scale);
  const int pieces = count(r, 1, 20, scale);
  Polygon p{{0, 0}};
  std::vector<Point> crack_roots;
  for (int i = 0; i < m; ++i) {
    const double x = (i + 0.5) / m;
    const double w = log_uniform(r, -6, -2) / m;
    const double depth = r.uniform(0.2, 0.9);
    if (r.integer(0, 1) == 0) {
      crack_roots.push_back({x, 0});  // a zero-width crack: a leader from the boundary
      p.push_back({x, 0});
      continue;
    }
    const Point a{x - w / 2, 0}, b{x - w / 2, depth}, c{x + w / 2, depth}, e{x + w / 2, 0};
    p.push_back(a);
    for (int k = 1; k < pieces; ++k) p.push_back(lerp(a, b, static_cast<double>(k) / pieces));
    p.push_back(b);
    p.push_back(c);
    for (int k = 1; k < pieces; ++k) p.push_back(lerp(c, e, static_cast<double>(k) / pieces));
    p.push_back(e);
  }
  p.push_back({1, 0});
  const int side = count(r, 1, 20, scale);
  const Polygon corners{{1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (std::size_t c = 0; c + 1 < corners.size(); ++c)
    for (int k = c == 0 ? 1 : 0; k < side; ++k) p.push_back(lerp(corners[c], corners[c + 1], static_cast<double>(k) / side));
  Domain d;
  d.loops.push_back(loop_of(p, true, 1));
  for (const Point& root : crack_roots) {
    Leader l;
    const double depth = r.uniform(0.2, 0.9);
    for (int k = 0; k <= pieces; ++k) l.nodes.push_back({root.x, depth * k / pieces});
    l.edge_tags.assign(l.nodes.size() - 1, 9);
    d.leaders.push_back(l);
  }
  return d;
}

Domain near_collinear(Random& r, double scale) {
  const int k = r.integer(3, 8);
  const Polygon corners = regular(k, 1.0, r.uniform(0, 1));
  const int pieces = count(r, 2, 40, scale);
  const double rel = log_uniform(r, -16, -12);
  Polygon p;
  for (int e = 0; e < k; ++e) {
    const Point& a = corners[static_cast<std::size_t>(e)];
    const Point& b = corners[static_cast<std::size_t>((e + 1) % k)];
    const Point n{-(b.y - a.y) / dist(a, b), (b.x - a.x) / dist(a, b)};
    p.push_back(a);
    for (int i = 1; i < pieces; ++i) {
      const Point q = lerp(a, b, static_cast<double>(i) / pieces);
      const double off = rel * r.uniform(-1, 1) * (r.integer(0, 3) == 0 ? 0.0 : 1.0);
      p.push_back({q.x + off * n.x, q.y + off * n.y});
    }
  }
  Domain d;
  d.loops.push_back(loop_of(p, true, 1));
  // Also a nearly straight hole: a thin sliver of nearly collinear nodes.
  if (r.integer(0, 1) == 0) {
    const double h = 0.2 * std::cos(kPi / k);
    Polygon hole;
    const int m = count(r, 2, 20, scale);
    for (int i = 0; i <= m; ++i) hole.push_back({-h + 2 * h * i / m, rel * r.uniform(-1, 1) * h});
    hole.push_back({0, h * 0.1});
    add_hole(d, hole, {0, h * 0.05});
  }
  return d;
}

Domain touching_holes(Random& r, double scale) {
  const int nx = count(r, 1, 4, scale), ny = count(r, 1, 4, scale);
  const auto gap = [&] { return r.integer(0, 1) == 0 ? log_uniform(r, -9, -3) : r.uniform(0.02, 0.1); };
  // Column and row bands: gap, hole, gap, hole, ..., gap.
  auto bands = [&](int n) {
    std::vector<double> edges{0};
    for (int i = 0; i < n; ++i) {
      edges.push_back(edges.back() + gap());
      edges.push_back(edges.back() + r.uniform(0.2, 1.0));
    }
    edges.push_back(edges.back() + gap());
    const double total = edges.back();
    for (double& e : edges) e /= total;
    return edges;
  };
  const std::vector<double> xs = bands(nx), ys = bands(ny);
  const int pieces = count(r, 1, 6, scale);
  Domain d;
  d.loops.push_back(loop_of(subdivide(rectangle(0, 0, 1, 1), count(r, 1, 12, scale)), true, 1));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double x0 = xs[static_cast<std::size_t>(2 * i + 1)], x1 = xs[static_cast<std::size_t>(2 * i + 2)];
      const double y0 = ys[static_cast<std::size_t>(2 * j + 1)], y1 = ys[static_cast<std::size_t>(2 * j + 2)];
      if (!(x0 < x1 && y0 < y1)) continue;
      add_hole(d, subdivide(rectangle(x0, y0, x1, y1), pieces), {(x0 + x1) / 2, (y0 + y1) / 2});
    }
  // Optionally rotate everything (the gaps survive: they are >= 1e-9, rounding is 1e-16).
  if (r.integer(0, 1) == 0) {
    const double t = r.uniform(0, 2 * kPi), c = std::cos(t), s = std::sin(t);
    auto rot = [&](Point& q) { q = {c * q.x - s * q.y, s * q.x + c * q.y}; };
    for (Loop& l : d.loops)
      for (Point& q : l.nodes) rot(q);
    for (Point& q : d.hole_points) rot(q);
  }
  return d;
}

Domain edge_ratio(Random& r, double scale) {
  const int k = r.integer(3, 6);
  const Polygon corners = regular(k, 1.0, r.uniform(0, 1));
  Polygon p;
  for (int e = 0; e < k; ++e) {
    const Point& a = corners[static_cast<std::size_t>(e)];
    const Point& b = corners[static_cast<std::size_t>((e + 1) % k)];
    // Piece lengths spanning four decades, in random order or graded.
    const int m = count(r, 1, 30, scale);
    std::vector<double> len(static_cast<std::size_t>(m));
    for (double& l : len) l = log_uniform(r, -4, 0);
    if (r.integer(0, 1) == 0) std::sort(len.begin(), len.end());
    double total = 0;
    for (double l : len) total += l;
    double s = 0;
    p.push_back(a);
    for (int i = 0; i + 1 < m; ++i) {
      s += len[static_cast<std::size_t>(i)];
      p.push_back(lerp(a, b, s / total));
    }
  }
  Domain d;
  d.loops.push_back(loop_of(p, true, 1));
  return d;
}

Domain thin_channel(Random& r, double scale) {
  const double aspect = log_uniform(r, 1, 4);
  const double w = 1.0 / aspect;
  const int along = count(r, 1, 200, scale);
  Domain d;
  if (r.integer(0, 1) == 0) {
    // A straight strip 1 x w.
    Polygon p;
    const int across = r.integer(1, 3);
    for (int i = 0; i < along; ++i) p.push_back({static_cast<double>(i) / along, 0});
    for (int i = 0; i < across; ++i) p.push_back({1, w * i / across});
    for (int i = 0; i < along; ++i) p.push_back({1 - static_cast<double>(i) / along, w});
    for (int i = 0; i < across; ++i) p.push_back({0, w - w * i / across});
    d.loops.push_back(loop_of(p, true, 1));
  } else {
    // A dumbbell: two unit squares joined by a channel of length 1 and width w.
    const int sq = count(r, 1, 8, scale);
    Polygon p;
    auto run = [&](Point a, Point b, int n) {
      for (int i = 0; i < n; ++i) p.push_back(lerp(a, b, static_cast<double>(i) / n));
    };
    const double lo = 0.5 - w / 2, hi = 0.5 + w / 2;
    run({0, 0}, {1, 0}, sq);
    run({1, 0}, {1, lo}, sq);
    run({1, lo}, {2, lo}, along);
    run({2, lo}, {2, 0}, sq);
    run({2, 0}, {3, 0}, sq);
    run({3, 0}, {3, 1}, sq);
    run({3, 1}, {2, 1}, sq);
    run({2, 1}, {2, hi}, sq);
    run({2, hi}, {1, hi}, along);
    run({1, hi}, {1, 1}, sq);
    run({1, 1}, {0, 1}, sq);
    run({0, 1}, {0, 0}, sq);
    d.loops.push_back(loop_of(p, true, 1));
  }
  return d;
}

Domain many_holes(Random& r, double scale) {
  // Hole count log-uniform in 1..1000 (shrunk by the sample's scale).
  const int wanted = std::max(1, static_cast<int>(std::lround(log_uniform(r, 0, 3) * std::min(1.0, scale))));
  const int g = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(wanted))));
  const double cell = 1.0 / g;
  Domain d;
  d.loops.push_back(loop_of(subdivide(rectangle(0, 0, 1, 1), std::max(1, g * r.integer(1, 2))), true, 1));
  int placed = 0;
  for (int i = 0; i < g && placed < wanted; ++i)
    for (int j = 0; j < g && placed < wanted; ++j, ++placed) {
      const double rad = cell * r.uniform(0.1, 0.35);
      const Point c{cell * (i + 0.5) + r.uniform(-1, 1) * (0.45 * cell - rad),
                    cell * (j + 0.5) + r.uniform(-1, 1) * (0.45 * cell - rad)};
      add_hole(d, regular(r.integer(3, 8), rad, r.uniform(0, 1), c), c);
    }
  return d;
}

/// True if segment [a,b] meets none of the domain's loop and leader edges,
/// except at `allowed` (the node it starts from).
bool clear_of(const Domain& d, const Point& a, const Point& b, const Point& allowed) {
  auto hits = [&](const Point& c, const Point& e) {
    if (!detail::segments_intersect(a, b, c, e)) return false;
    // Touching only at the allowed node is fine.
    const bool c_is = c == allowed, e_is = e == allowed;
    if (!(c_is || e_is) || !(a == allowed)) return true;
    const Point& other = c_is ? e : c;
    if (detail::orient2d(a, b, other) == 0 &&
        (b.x - a.x) * (other.x - a.x) + (b.y - a.y) * (other.y - a.y) > 0)
      return true;  // overlapping
    return detail::on_segment(b, c, e) || detail::on_segment(other, a, b);
  };
  for (const Loop& l : d.loops)
    for (std::size_t k = 0; k < l.nodes.size(); ++k)
      if (hits(l.nodes[k], l.nodes[(k + 1) % l.nodes.size()])) return false;
  for (const Leader& l : d.leaders)
    for (std::size_t k = 0; k + 1 < l.nodes.size(); ++k)
      if (hits(l.nodes[k], l.nodes[k + 1])) return false;
  return true;
}

bool in_polygon(const Polygon& p, const Point& q) {
  bool in = false;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point& a = p[k];
    const Point& b = p[(k + 1) % p.size()];
    if ((a.y > q.y) != (b.y > q.y)) {
      const int o = detail::orient2d(a, b, q);
      if ((b.y > a.y) ? o > 0 : o < 0) in = !in;
    }
  }
  return in;
}

Domain leaders(Random& r, double scale) {
  Domain d;
  const int base = r.integer(0, 2);
  Polygon outer;
  if (base == 0)
    outer = subdivide(rectangle(0, 0, 1, 1), count(r, 1, 10, scale));
  else if (base == 1)
    outer = subdivide(regular(r.integer(5, 12), 0.5, 0, {0.5, 0.5}), count(r, 1, 4, scale));
  else
    outer = star_polygon(r, count(r, 5, 40, scale), 0.3);
  d.loops.push_back(loop_of(outer, true, 1));
  if (r.integer(0, 2) == 0) {
    const Point c = base == 2 ? Point{0, 0} : Point{0.5, 0.5};
    const double rad = base == 2 ? 0.05 : 0.1;
    add_hole(d, regular(6, rad, 0.3, c), c);
  }
  const Polygon& outline = d.loops[0].nodes;
  double lox = 1e300, loy = 1e300, hix = -1e300, hiy = -1e300;
  for (const Point& q : outline) lox = std::min(lox, q.x), loy = std::min(loy, q.y), hix = std::max(hix, q.x), hiy = std::max(hiy, q.y);
  auto inside = [&](const Point& q) {
    if (!in_polygon(outline, q)) return false;
    for (std::size_t l = 1; l < d.loops.size(); ++l)
      if (in_polygon(d.loops[l].nodes, q)) return false;
    return true;
  };
  const int wanted = count(r, 1, 40, scale);
  const double step = 0.3 * std::min(hix - lox, hiy - loy) / std::sqrt(static_cast<double>(wanted));
  for (int attempt = 0; attempt < 20 * wanted && static_cast<int>(d.leaders.size()) < wanted; ++attempt) {
    Point start;
    const int from = r.integer(0, 2);
    if (from == 0) {
      start = outline[static_cast<std::size_t>(r.integer(0, static_cast<int>(outline.size()) - 1))];
    } else if (from == 1 && !d.leaders.empty()) {
      const Leader& other = d.leaders[static_cast<std::size_t>(r.integer(0, static_cast<int>(d.leaders.size()) - 1))];
      start = other.nodes[static_cast<std::size_t>(r.integer(0, static_cast<int>(other.nodes.size()) - 1))];
    } else {
      start = {r.uniform(lox, hix), r.uniform(loy, hiy)};
      if (!inside(start) || !clear_of(d, start, start, Point{1e300, 1e300})) continue;
    }
    Leader l;
    l.nodes.push_back(start);
    const int segs = r.integer(1, 5);
    for (int s = 0; s < segs; ++s) {
      const double t = r.uniform(0, 2 * kPi), len = step * r.uniform(0.2, 1.0);
      const Point a = l.nodes.back();
      const Point b{a.x + len * std::cos(t), a.y + len * std::sin(t)};
      if (!inside(b)) break;
      // Against everything so far, including this leader's own edges.
      Domain with_self = d;
      with_self.leaders.push_back(l);
      if (!clear_of(with_self, a, b, a)) break;
      l.nodes.push_back(b);
    }
    if (l.nodes.size() < 2) continue;
    l.edge_tags.assign(l.nodes.size() - 1, 20 + static_cast<int>(d.leaders.size() % 5));
    d.leaders.push_back(std::move(l));
  }
  return d;
}

/// A valid domain broken in a way that must be refused.
Domain invalid(Random& r, double scale, std::string& note) {
  Domain d;
  d.loops.push_back(loop_of(subdivide(rectangle(0, 0, 1, 1), count(r, 1, 6, scale)), true, 1));
  switch (r.integer(0, 7)) {
    case 0: {  // odd edge count
      Loop& l = d.loops[0];
      l.nodes.insert(l.nodes.begin() + 1, lerp(l.nodes[0], l.nodes[1], 0.5));
      l.edge_tags.push_back(1);
      note = "odd edge count";
      break;
    }
    case 1:  // a coordinate that is not a number
      d.loops[0].nodes[static_cast<std::size_t>(r.integer(0, 3))].x = r.integer(0, 1) ? NAN : INFINITY;
      note = "non-finite coordinate";
      break;
    case 2: {  // a hole across the boundary
      const double y = r.uniform(0.2, 0.8);
      add_hole(d, rectangle(0.9, y, 1.1, y + 0.1), {0.95, y + 0.05});
      note = "hole crosses the boundary";
      break;
    }
    case 3: {  // two holes overlapping
      add_hole(d, rectangle(0.2, 0.2, 0.6, 0.6), {0.3, 0.3});
      add_hole(d, rectangle(0.4, 0.4, 0.8, 0.8), {0.7, 0.7});
      note = "holes overlap";
      break;
    }
    case 4: {  // a bow tie: the outer loop crosses itself
      d.loops[0] = loop_of(Polygon{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, true, 1);
      note = "self-intersecting loop";
      break;
    }
    case 5: {  // a leader leaving the domain
      Leader l;
      l.nodes = {{0.5, 0.5}, {1.5, r.uniform(0.1, 0.9)}};
      d.leaders.push_back(l);
      note = "leader crosses the boundary";
      break;
    }
    case 6: {  // all nodes on one line
      d.loops[0] = loop_of(Polygon{{0, 0}, {1, 0}, {2, 0}, {3, 0}}, true, 1);
      note = "zero-area loop";
      break;
    }
    default: {  // a spike of angle zero: the boundary folds back on itself
      d.loops[0] = loop_of(Polygon{{0, 0}, {0.5, 0}, {1, 0}, {0.75, 0}, {1, 1}, {0, 1}}, true, 1);
      note = "boundary folds back along itself";
      break;
    }
  }
  return d;
}

/// Scale by 10^[-8, 8] and offset by up to 10^6 times the size, about half the time.
void transform(Random& r, Domain& d, std::string& note) {
  if (r.integer(0, 1) == 0) return;
  const double s = log_uniform(r, -8, 8);
  const double ox = r.integer(0, 1) ? s * log_uniform(r, 0, 6) * (r.integer(0, 1) ? 1 : -1) : 0.0;
  const double oy = r.integer(0, 1) ? s * log_uniform(r, 0, 6) * (r.integer(0, 1) ? 1 : -1) : 0.0;
  auto f = [&](Point& q) { q = {q.x * s + ox, q.y * s + oy}; };
  for (Loop& l : d.loops)
    for (Point& q : l.nodes) f(q);
  for (Leader& l : d.leaders)
    for (Point& q : l.nodes) f(q);
  for (Point& q : d.hole_points) f(q);
  note += (note.empty() ? "" : ", ") + std::string("scaled ") + std::to_string(s) + " offset (" +
          std::to_string(ox) + ", " + std::to_string(oy) + ")";
}

}  // namespace

const char* stress_kind_name(StressKind kind) {
  switch (kind) {
    case StressKind::Star: return "star";
    case StressKind::RandomWalk: return "random_walk";
    case StressKind::Spikes: return "spikes";
    case StressKind::Notches: return "notches";
    case StressKind::Slits: return "slits";
    case StressKind::NearCollinear: return "near_collinear";
    case StressKind::TouchingHoles: return "touching_holes";
    case StressKind::EdgeRatio: return "edge_ratio";
    case StressKind::ThinChannel: return "thin_channel";
    case StressKind::ManyHoles: return "many_holes";
    case StressKind::Leaders: return "leaders";
    case StressKind::Invalid: return "invalid";
    case StressKind::Count: break;
  }
  return "?";
}

StressCase adversarial_domain(StressKind kind, std::uint64_t seed, double scale) {
  Random r(seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(kind));
  StressCase c;
  switch (kind) {
    case StressKind::Star: c.domain = star(r, scale); break;
    case StressKind::RandomWalk: c.domain = random_walk(r, scale); break;
    case StressKind::Spikes: c.domain = spiked(r, scale, true); break;
    case StressKind::Notches: c.domain = spiked(r, scale, false); break;
    case StressKind::Slits: c.domain = slits(r, scale); break;
    case StressKind::NearCollinear: c.domain = near_collinear(r, scale); break;
    case StressKind::TouchingHoles: c.domain = touching_holes(r, scale); break;
    case StressKind::EdgeRatio: c.domain = edge_ratio(r, scale); break;
    case StressKind::ThinChannel: c.domain = thin_channel(r, scale); break;
    case StressKind::ManyHoles: c.domain = many_holes(r, scale); break;
    case StressKind::Leaders: c.domain = leaders(r, scale); break;
    case StressKind::Invalid:
      c.domain = invalid(r, scale, c.note);
      c.expect_valid = false;
      break;
    case StressKind::Count: break;
  }
  if (c.expect_valid) make_even(c.domain);
  transform(r, c.domain, c.note);
  return c;
}

}  // namespace quadsplit::testing
