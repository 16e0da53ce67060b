// qmcheck's float64 tests replicated, and the repair that makes a mesh pass
// them (see float_judge.hpp). Compiled with -ffp-contract=off (src/check/CMakeLists.txt).

#include "check/float_judge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include "geometry/convex_quad.hpp"
#include "quadsplit/quality.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kTolDup = 1e-12;   // qmcheck TOL_DUP, relative to the bounding-box diagonal
constexpr double kTolGeom = 1e-9;   // qmcheck TOL_GEOM
constexpr double kClearMargin = 4;  // a quad is "clear" if every corner is this many tolerances from the rest
constexpr int kMaxUlps = 48;        // nudges of up to this many ulps per coordinate
constexpr std::size_t kNudgeCount = 240;  // nudges tried per node
constexpr int kJointTrials = 400;  // joint nudges of a quad's free corners
constexpr std::size_t kBudgetPerQuad = 10;  // quad evaluations the search may spend, per quad of the mesh
constexpr std::size_t kBudgetBase = 4000000;  // ... plus this many (about 0.4 s)
constexpr int kPasses = 10;         // sweeps over the failing quads

std::array<Point, 4> corners(const QuadMesh& m, std::size_t q) {
  const auto& c = m.quads[q];
  return {m.nodes[static_cast<std::size_t>(c[0])], m.nodes[static_cast<std::size_t>(c[1])],
          m.nodes[static_cast<std::size_t>(c[2])], m.nodes[static_cast<std::size_t>(c[3])]};
}

/// numpy: diag = hypot(*(pts.max(0) - pts.min(0))), 1 if 0.
double checker_diagonal(const QuadMesh& m) {
  if (m.nodes.empty()) return 1.0;
  double x0 = m.nodes[0].x, x1 = x0, y0 = m.nodes[0].y, y1 = y0;
  for (const Point& p : m.nodes) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  const double d = std::hypot(x1 - x0, y1 - y0);
  return d == 0.0 ? 1.0 : d;
}

/// Nodes on a boundary or leader edge: input nodes, never moved.
std::vector<bool> fixed_nodes(const QuadMesh& m) {
  std::vector<bool> fixed(m.nodes.size(), false);
  for (const auto* edges : {&m.boundary_edges, &m.leader_edges})
    for (const TaggedEdge& e : *edges) {
      fixed[static_cast<std::size_t>(e.a)] = true;
      fixed[static_cast<std::size_t>(e.b)] = true;
    }
  return fixed;
}

/// Quads around each node (CSR).
struct NodeQuads {
  std::vector<std::int32_t> start, quads;
  explicit NodeQuads(const QuadMesh& m) : start(m.nodes.size() + 1, 0) {
    for (const auto& q : m.quads)
      for (std::int32_t v : q) ++start[static_cast<std::size_t>(v) + 1];
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    quads.resize(static_cast<std::size_t>(start.back()));
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t q = 0; q < m.quads.size(); ++q)
      for (std::int32_t v : m.quads[q]) quads[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = static_cast<std::int32_t>(q);
  }
  template <class F>
  void each(std::int32_t v, F&& f) const {
    for (std::int32_t k = start[static_cast<std::size_t>(v)]; k < start[static_cast<std::size_t>(v) + 1]; ++k)
      f(static_cast<std::size_t>(quads[static_cast<std::size_t>(k)]));
  }
};

// ---- tolerance tests (hanging and duplicate nodes) --------------------------

/// True if every corner of the quad is farther than sqrt(clear_sq) from the
/// lines of the two edges that do not end at it, and every side and diagonal
/// is longer than that: then none of its nodes can be within that distance of
/// another cell's edge or node through this quad (a node near an edge reaches
/// it through the quad it starts in, leaving that quad near the node). The
/// distance to a line is at most that to the segment; the four triangle
/// areas (2A = cross of two sides) give all eight: d = 2A / |side|.
bool quad_clear(const std::array<Point, 4>& p, double clear_sq) {
  double len_sq[4], cross[4];
  for (int i = 0; i < 4; ++i) {
    const Point& a = p[static_cast<std::size_t>(i)];
    const Point& b = p[static_cast<std::size_t>((i + 1) % 4)];
    const Point& c = p[static_cast<std::size_t>((i + 2) % 4)];
    const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
    len_sq[i] = ux * ux + uy * uy;
    cross[i] = ux * vy - uy * vx;  // twice the area of triangle (p_i, p_i+1, p_i+2)
  }
  const double d02x = p[2].x - p[0].x, d02y = p[2].y - p[0].y, d13x = p[3].x - p[1].x, d13y = p[3].y - p[1].y;
  if (!(d02x * d02x + d02y * d02y > clear_sq) || !(d13x * d13x + d13y * d13y > clear_sq)) return false;
  for (int i = 0; i < 4; ++i) {
    // Side i (p_i -> p_i+1) against corner p_i+2 (triangle i) and corner
    // p_i+3 (triangle i+3, that is (p_i+3, p_i, p_i+1)).
    const double l = len_sq[i];
    if (!(l > clear_sq)) return false;
    const double a1 = cross[i], a2 = cross[(i + 3) % 4];
    if (!(a1 * a1 > clear_sq * l) || !(a2 * a2 > clear_sq * l)) return false;
  }
  return true;
}

/// A uniform grid of points (for the checker's near-edge and duplicate searches).
class PointGrid {
 public:
  PointGrid(const std::vector<Point>& pts, const std::vector<std::int32_t>& ids) {
    x0_ = y0_ = std::numeric_limits<double>::infinity();
    double x1 = -x0_, y1 = -y0_;
    for (std::int32_t i : ids) {
      const Point& p = pts[static_cast<std::size_t>(i)];
      x0_ = std::min(x0_, p.x);
      x1 = std::max(x1, p.x);
      y0_ = std::min(y0_, p.y);
      y1 = std::max(y1, p.y);
    }
    if (ids.empty()) x0_ = y0_ = x1 = y1 = 0.0;
    const double w = x1 - x0_, h = y1 - y0_, n = static_cast<double>(std::max<std::size_t>(ids.size(), 1));
    cell_ = std::max(std::sqrt(w * h / n), std::max(w, h) / n);
    if (!(cell_ > 0.0)) cell_ = 1.0;
    nx_ = static_cast<long>(w / cell_) + 1;
    ny_ = static_cast<long>(h / cell_) + 1;
    start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
    std::vector<std::size_t> cell(ids.size());
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const Point& p = pts[static_cast<std::size_t>(ids[k])];
      cell[k] = static_cast<std::size_t>(row(p.y) * nx_ + col(p.x));
      ++start_[cell[k] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(ids.size());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < ids.size(); ++k) items_[fill[cell[k]]++] = ids[k];
  }
  /// Calls f(id) for the points in the cells overlapping [x0, x1] x [y0, y1].
  template <class F>
  void box(double bx0, double by0, double bx1, double by1, F&& f) const {
    for (long r = row(by0); r <= row(by1); ++r)
      for (long c = col(bx0); c <= col(bx1); ++c) {
        const auto cell = static_cast<std::size_t>(r * nx_ + c);
        for (std::size_t k = start_[cell]; k < start_[cell + 1]; ++k) f(items_[k]);
      }
  }

 private:
  long col(double x) const { return clamp((x - x0_) / cell_, nx_); }
  long row(double y) const { return clamp((y - y0_) / cell_, ny_); }
  static long clamp(double t, long n) {
    return static_cast<long>(std::clamp(std::floor(t), 0.0, static_cast<double>(n - 1)));
  }
  double x0_, y0_, cell_ = 1.0;
  long nx_ = 1, ny_ = 1;
  std::vector<std::size_t> start_;
  std::vector<std::int32_t> items_;
};

/// qmcheck's points_on_segments test of point P against segment A-B
/// (interior only), in numpy's operation order.
bool checker_on_segment(const Point& P, const Point& A, const Point& B, double tol) {
  const double d0 = B.x - A.x, d1 = B.y - A.y;
  const double w0 = P.x - A.x, w1 = P.y - A.y;
  const double L2 = d0 * d0 + d1 * d1;
  const double Ls = std::sqrt(L2);
  const double t = (w0 * d0 + w1 * d1) / L2;
  const double dist = std::fabs(d0 * w1 - d1 * w0) / Ls;
  const double tt = tol / (Ls > 0 ? Ls : 1.0);
  return dist <= tol && t > tt && t < 1 - tt;
}

/// The nodes the checker calls hanging (on the interior of an edge they do not
/// end, within tol) or duplicate (within the duplicate tolerance of another).
/// Only nodes of `suspect` quads (the quads that are not clear) can be: the
/// short path from such a node to its edge or twin starts in a quad of the
/// node and leaves it within the tolerance. Those nodes are tested against
/// every mesh edge near them, in the checker's arithmetic. Sorted.
std::vector<std::int32_t> near_nodes(const QuadMesh& m, const std::vector<std::size_t>& suspect, double diag,
                                     std::vector<std::int32_t>* edge_ends = nullptr) {
  const double tol = kTolGeom * diag, dup = kTolDup * diag;
  std::vector<std::int32_t> ids;
  for (std::size_t q : suspect)
    for (std::int32_t v : m.quads[q]) ids.push_back(v);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  const PointGrid grid(m.nodes, ids);
  double bx0 = std::numeric_limits<double>::infinity(), by0 = bx0, bx1 = -bx0, by1 = -bx0;
  for (std::int32_t v : ids) {
    const Point& p = m.nodes[static_cast<std::size_t>(v)];
    bx0 = std::min(bx0, p.x);
    bx1 = std::max(bx1, p.x);
    by0 = std::min(by0, p.y);
    by1 = std::max(by1, p.y);
  }
  std::vector<std::int32_t> out;
  for (const auto& quad : m.quads)
    for (int k = 0; k < 4; ++k) {
      // Every quad side (an inner edge twice; the output is deduplicated).
      const std::int32_t a = std::min(quad[static_cast<std::size_t>(k)], quad[static_cast<std::size_t>((k + 1) % 4)]);
      const std::int32_t b = std::max(quad[static_cast<std::size_t>(k)], quad[static_cast<std::size_t>((k + 1) % 4)]);
      const Point& A = m.nodes[static_cast<std::size_t>(a)];
      const Point& B = m.nodes[static_cast<std::size_t>(b)];
      const double x0 = std::min(A.x, B.x) - 2 * tol, x1 = std::max(A.x, B.x) + 2 * tol;
      const double y0 = std::min(A.y, B.y) - 2 * tol, y1 = std::max(A.y, B.y) + 2 * tol;
      if (x1 < bx0 || x0 > bx1 || y1 < by0 || y0 > by1) continue;
      grid.box(x0, y0, x1, y1, [&](std::int32_t p) {
        if (p != a && p != b && checker_on_segment(m.nodes[static_cast<std::size_t>(p)], A, B, tol)) {
          out.push_back(p);
          if (edge_ends) edge_ends->insert(edge_ends->end(), {a, b});
        }
      });
    }
  for (std::int32_t v : ids) {
    const Point& P = m.nodes[static_cast<std::size_t>(v)];
    grid.box(P.x - 2 * dup, P.y - 2 * dup, P.x + 2 * dup, P.y + 2 * dup, [&](std::int32_t u) {
      const Point& U = m.nodes[static_cast<std::size_t>(u)];
      const double dx = U.x - P.x, dy = U.y - P.y;
      if (u != v && dx * dx + dy * dy <= 1.0001 * dup * dup) out.push_back(v);
    });
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// ---- the repair ---------------------------------------------------------------

/// x moved by k units in the last place (k > 0: up).
double step_ulps(double x, int k) {
  if (x != 0.0 && std::isfinite(x)) {
    // Same sign: the bit pattern counts ulps away from zero.
    std::int64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    bits += x > 0 ? k : -k;
    double y;
    std::memcpy(&y, &bits, sizeof y);
    if (std::isfinite(y) && (y > 0) == (x > 0) && y != 0.0) return y;
  }
  const double dir = k > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, dir);
  return x;
}

/// The nudges, in ulps of x and y: the 24 nearest first, then a fixed
/// pseudo-random spread over +-kMaxUlps. A step of one ulp in x changes the
/// product x * y by y * ulp(x), which near 10^6 is 0.95 of the product's own
/// ulp: the rounding of the product then moves by only 0.05 ulp per step, so
/// the search needs steps of tens of ulps to meet a different rounding.
std::vector<std::array<int, 2>> nudges() {
  std::vector<std::array<int, 2>> out;
  for (int r = 1; r <= 2; ++r)
    for (int i = -r; i <= r; ++i)
      for (int j = -r; j <= r; ++j)
        if (std::max(std::abs(i), std::abs(j)) == r) out.push_back({i, j});
  std::uint32_t s = 12345;
  auto next = [&s]() {
    s = s * 1664525u + 1013904223u;
    return static_cast<int>((s >> 8) % (2 * kMaxUlps + 1)) - kMaxUlps;
  };
  while (out.size() < kNudgeCount) out.push_back({next(), next()});
  return out;
}

class Repair {
 public:
  Repair(QuadMesh& m, double sj_floor)
      : m_(m), around_(m), fixed_(fixed_nodes(m)), sj_floor_(sj_floor),
        budget_(kBudgetPerQuad * m.quads.size() + kBudgetBase) {}

  /// True once the search has evaluated its budget of quads (a bound
  /// proportional to the mesh, counted, so the result is the same on every machine).
  bool exhausted() const { return spent_ >= budget_; }

  /// How the quads around a node fare: failing count, then the sum of the
  /// failing quads' negated float areas (how far they are from passing).
  struct Score {
    int bad = 0;
    double deficit = 0.0;
    bool better_than(const Score& o) const { return bad < o.bad || (bad == o.bad && deficit < o.deficit); }
  };

  /// The score of the quads around v, or nullopt if one is not strictly
  /// convex (exact) or its scaled Jacobian fell below the floor (and below
  /// what it was).
  std::optional<Score> score_around(std::int32_t v, const std::vector<double>& sj_before) {
    Score score;
    spent_ += sj_before.size();
    bool invalid = false;
    std::size_t k = 0;
    around_.each(v, [&](std::size_t q) {
      if (invalid) return;
      const auto p = corners(m_, q);
      if (!strictly_convex(p[0], p[1], p[2], p[3]) || scaled_jacobian(p) < std::min(sj_floor_, sj_before[k])) {
        invalid = true;
        return;
      }
      ++k;
      if (!float_quad_ok(p)) {
        ++score.bad;
        score.deficit -= float_quad_area(p);
      }
    });
    if (invalid) return std::nullopt;
    return score;
  }

  std::vector<double> sj_around(std::int32_t v) const {
    std::vector<double> out;
    around_.each(v, [&](std::size_t q) { out.push_back(scaled_jacobian(corners(m_, q))); });
    return out;
  }

  /// Tries the nudges of free node v; keeps the one that leaves fewest failing
  /// quads around v (the first such), if fewer than now. Returns true if moved.
  bool nudge(std::int32_t v) {
    if (fixed_[static_cast<std::size_t>(v)] || exhausted()) return false;
    Point& p = m_.nodes[static_cast<std::size_t>(v)];
    const Point start = p;
    const std::vector<double> sj0 = sj_around(v);
    const std::optional<Score> now = score_around(v, sj0);
    if (!now || now->bad == 0) return false;
    Score best = *now;
    Point best_at = start;
    for (const auto& d : kNudges) {
      if (exhausted()) break;
      p = {step_ulps(start.x, d[0]), step_ulps(start.y, d[1])};
      const std::optional<Score> s = score_around(v, sj0);
      if (s && s->better_than(best)) {
        best = *s;
        best_at = p;
        if (best.bad == 0) break;
      }
    }
    p = best_at;
    if (best_at.x == start.x && best_at.y == start.y) return false;
    record(v, start);
    return true;
  }

  /// Nudges the free corners of quad q together (a fixed pseudo-random
  /// sequence of offsets up to +-kMaxUlps each): for a quad that no single
  /// node's nudge repairs, because each node's best rounding spoils another
  /// quad of its own. Keeps the best score over the quads around those nodes.
  bool nudge_joint(std::size_t q) {
    if (exhausted()) return false;
    std::vector<std::int32_t> vs;
    for (std::int32_t v : m_.quads[q])
      if (!fixed_[static_cast<std::size_t>(v)]) vs.push_back(v);
    if (vs.size() < 2) return false;
    std::vector<std::size_t> qs;
    for (std::int32_t v : vs) around_.each(v, [&](std::size_t r) { qs.push_back(r); });
    std::sort(qs.begin(), qs.end());
    qs.erase(std::unique(qs.begin(), qs.end()), qs.end());
    std::vector<double> sj0;
    for (std::size_t r : qs) sj0.push_back(scaled_jacobian(corners(m_, r)));
    std::vector<Point> start, best_at;
    for (std::int32_t v : vs) start.push_back(m_.nodes[static_cast<std::size_t>(v)]);
    best_at = start;
    const std::optional<Score> now = score_quads(qs, sj0);
    if (!now || now->bad == 0) return false;
    Score best = *now;
    std::uint32_t s = 987654321u;
    auto next = [&s]() {
      s = s * 1664525u + 1013904223u;
      return static_cast<int>((s >> 8) % (2 * kMaxUlps + 1)) - kMaxUlps;
    };
    for (int trial = 0; trial < kJointTrials && !exhausted(); ++trial) {
      for (std::size_t i = 0; i < vs.size(); ++i) {
        const int dx = next(), dy = next();
        m_.nodes[static_cast<std::size_t>(vs[i])] = {step_ulps(start[i].x, dx), step_ulps(start[i].y, dy)};
      }
      const std::optional<Score> sc = score_quads(qs, sj0);
      if (sc && sc->better_than(best)) {
        best = *sc;
        for (std::size_t i = 0; i < vs.size(); ++i) best_at[i] = m_.nodes[static_cast<std::size_t>(vs[i])];
        if (best.bad == 0) break;
      }
    }
    bool any = false;
    for (std::size_t i = 0; i < vs.size(); ++i) {
      m_.nodes[static_cast<std::size_t>(vs[i])] = best_at[i];
      if (best_at[i].x != start[i].x || best_at[i].y != start[i].y) {
        record(vs[i], start[i]);
        any = true;
      }
    }
    return any;
  }

  std::optional<Score> score_quads(const std::vector<std::size_t>& qs, const std::vector<double>& sj_before) {
    Score score;
    spent_ += qs.size();
    for (std::size_t k = 0; k < qs.size(); ++k) {
      const auto p = corners(m_, qs[k]);
      if (!strictly_convex(p[0], p[1], p[2], p[3]) || scaled_jacobian(p) < std::min(sj_floor_, sj_before[k]))
        return std::nullopt;
      if (!float_quad_ok(p)) {
        ++score.bad;
        score.deficit -= float_quad_area(p);
      }
    }
    return score;
  }

  /// The checker's hanging and duplicate verdicts that involve node w, among
  /// the quads within two rings of w: w on an edge there, a node there on an
  /// edge at w, w within the duplicate tolerance of a node there.
  int offending_around(std::int32_t w, double tol, double dup) const {
    std::vector<std::size_t> ring;
    around_.each(w, [&](std::size_t q) { ring.push_back(q); });
    const std::size_t first = ring.size();
    for (std::size_t i = 0; i < first; ++i)
      for (std::int32_t u : m_.quads[ring[i]]) around_.each(u, [&](std::size_t q) { ring.push_back(q); });
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    std::vector<std::int32_t> nodes;
    for (std::size_t q : ring)
      for (std::int32_t u : m_.quads[q]) nodes.push_back(u);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    const Point& W = m_.nodes[static_cast<std::size_t>(w)];
    int count = 0;
    for (std::size_t q : ring)
      for (int k = 0; k < 4; ++k) {
        const std::int32_t a = std::min(m_.quads[q][static_cast<std::size_t>(k)], m_.quads[q][static_cast<std::size_t>((k + 1) % 4)]);
        const std::int32_t b = std::max(m_.quads[q][static_cast<std::size_t>(k)], m_.quads[q][static_cast<std::size_t>((k + 1) % 4)]);
        const Point& A = m_.nodes[static_cast<std::size_t>(a)];
        const Point& B = m_.nodes[static_cast<std::size_t>(b)];
        if (a == w || b == w) {
          for (std::int32_t u : nodes)
            if (u != a && u != b && checker_on_segment(m_.nodes[static_cast<std::size_t>(u)], A, B, tol)) ++count;
        } else if (checker_on_segment(W, A, B, tol)) {
          ++count;
        }
      }
    for (std::int32_t u : nodes) {
      const Point& U = m_.nodes[static_cast<std::size_t>(u)];
      const double dx = U.x - W.x, dy = U.y - W.y;
      if (u != w && dx * dx + dy * dy <= 1.0001 * dup * dup) ++count;
    }
    return count;
  }

  /// Moves free node w (on a hanging or duplicate verdict) toward the mean
  /// of its neighbours, by the largest of a few fractions that leaves fewer
  /// such verdicts around w, its quads strictly convex and their float tests
  /// no worse.
  bool push_clear(std::int32_t w, double tol, double dup) {
    if (fixed_[static_cast<std::size_t>(w)]) return false;
    const int offending = offending_around(w, tol, dup);
    if (offending == 0) return false;
    Point& p = m_.nodes[static_cast<std::size_t>(w)];
    const Point start = p;
    double sx = 0, sy = 0;
    int n = 0;
    around_.each(w, [&](std::size_t q) {
      const auto& c = m_.quads[q];
      for (int k = 0; k < 4; ++k)
        if (c[static_cast<std::size_t>(k)] == w) {
          for (int o : {1, 3}) {
            const Point& u = m_.nodes[static_cast<std::size_t>(c[static_cast<std::size_t>((k + o) % 4)])];
            sx += u.x;
            sy += u.y;
            ++n;
          }
        }
    });
    if (n == 0) return false;
    const Point c{sx / n, sy / n};
    const std::vector<double> sj0 = sj_around(w);
    const std::optional<Score> now = score_around(w, sj0);
    if (!now) return false;
    for (double s = 0.5; s >= 1.0 / 1024; s *= 0.5) {
      p = {start.x + s * (c.x - start.x), start.y + s * (c.y - start.y)};
      const std::optional<Score> sc = score_around(w, sj0);
      if (!sc || now->better_than(*sc)) continue;
      if (offending_around(w, tol, dup) < offending) {
        record(w, start);
        return true;
      }
    }
    p = start;
    return false;
  }

  /// The first position of every node moved, in the order of their first move.
  std::vector<std::pair<std::int32_t, Point>> moved;

 private:
  void record(std::int32_t v, const Point& was) {
    if (touched_.empty()) touched_.assign(m_.nodes.size(), false);
    if (touched_[static_cast<std::size_t>(v)]) return;
    touched_[static_cast<std::size_t>(v)] = true;
    moved.emplace_back(v, was);
  }
  std::vector<bool> touched_;
  QuadMesh& m_;
  NodeQuads around_;
  std::vector<bool> fixed_;
  double sj_floor_;
  std::size_t budget_ = 0;
  std::size_t spent_ = 0;
  const std::vector<std::array<int, 2>> kNudges = nudges();
};

/// One pass over the quads: those failing the float tests, and those not
/// clear by sqrt(clear_sq) (the only ones that can hold a hanging or duplicate verdict).
void scan(const QuadMesh& m, double clear_sq, std::vector<std::size_t>& bad, std::vector<std::size_t>& unclear) {
  bad.clear();
  unclear.clear();
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    const auto p = corners(m, q);
    if (!float_quad_ok(p)) bad.push_back(q);
    if (!quad_clear(p, clear_sq)) unclear.push_back(q);
  }
}

}  // namespace

double float_quad_area(const std::array<Point, 4>& p) {
  double t[4];
  for (int i = 0; i < 4; ++i) {
    const Point& a = p[static_cast<std::size_t>(i)];
    const Point& b = p[static_cast<std::size_t>((i + 1) % 4)];
    const double xy = a.x * b.y;  // x * roll(y, -1)
    const double yx = b.x * a.y;  // roll(x, -1) * y
    t[i] = xy - yx;
  }
  const double sum = ((t[0] + t[1]) + t[2]) + t[3];
  return 0.5 * sum;
}

namespace {

// qmcheck's corner terms: e1 = next - p, e2 = prev - p, cr = e1x*e2y - e1y*e2x,
// each product rounded on its own (this file is built without FMA).
struct CornerTerms {
  double e1x, e1y, e2x, e2y, cr;
};

CornerTerms corner_terms(const std::array<Point, 4>& p, int i) {
  const Point& c = p[static_cast<std::size_t>(i)];
  const Point& next = p[static_cast<std::size_t>((i + 1) % 4)];
  const Point& prev = p[static_cast<std::size_t>((i + 3) % 4)];
  CornerTerms t{next.x - c.x, next.y - c.y, prev.x - c.x, prev.y - c.y, 0.0};
  const double a = t.e1x * t.e2y;
  const double b = t.e1y * t.e2x;
  t.cr = a - b;
  return t;
}

double corner_sj(const CornerTerms& t) {
  const double l1 = std::hypot(t.e1x, t.e1y);
  const double l2 = std::hypot(t.e2x, t.e2y);
  const double l = l1 * l2;
  const double sj = t.cr / l;
  return std::isfinite(sj) ? sj : -1.0;
}

}  // namespace

double float_corner_sj(const std::array<Point, 4>& p, int i) { return corner_sj(corner_terms(p, i)); }

bool float_quad_ok(const std::array<Point, 4>& p) {
  if (!(float_quad_area(p) > 0.0)) return false;
  for (int i = 0; i < 4; ++i) {
    const CornerTerms t = corner_terms(p, i);
    if (!(t.cr > 0.0)) return false;
    // Fast path: then hypot(e1) * hypot(e2) is positive, finite and at most
    // `bound`, so cr / it is positive without evaluating the hypots.
    const double bound = (std::fabs(t.e1x) + std::fabs(t.e1y)) * (std::fabs(t.e2x) + std::fabs(t.e2y));
    if (t.cr > 1e-280 && bound < 1e300 && t.cr > 1e-300 * bound) continue;
    if (!(corner_sj(t) > 0.0)) return false;
  }
  return true;
}

FloatJudgeCounts float_judge_count(const QuadMesh& m) {
  FloatJudgeCounts c;
  const double diag = checker_diagonal(m);
  const double clear = kClearMargin * kTolGeom * diag;
  std::vector<std::size_t> bad, suspect;
  scan(m, clear * clear, bad, suspect);
  c.bad_quads_before = c.bad_quads_after = bad.size();
  c.near_before = c.near_after = suspect.empty() ? 0 : near_nodes(m, suspect, diag).size();
  return c;
}

FloatJudgeCounts float_judge_repair(QuadMesh& m) {
  FloatJudgeCounts c;
  const double diag = checker_diagonal(m);
  const double clear = kClearMargin * kTolGeom * diag;
  std::vector<std::size_t> bad, suspect;
  scan(m, clear * clear, bad, suspect);
  c.bad_quads_before = bad.size();
  std::vector<std::int32_t> ends;
  std::vector<std::int32_t> near = suspect.empty() ? std::vector<std::int32_t>{} : near_nodes(m, suspect, diag, &ends);
  c.near_before = near.size();
  if (bad.empty() && near.empty()) return c;

  double sj_floor = std::numeric_limits<double>::infinity();
  for (std::size_t q = 0; q < m.quads.size(); ++q) sj_floor = std::min(sj_floor, scaled_jacobian(corners(m, q)));
  Repair repair(m, std::max(sj_floor, 0.0));
  // The nodes on the verdicts first, then the free ends of the edges they lie on.
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  for (int pass = 0; pass < 2 && !near.empty(); ++pass) {
    for (std::int32_t v : near) c.moves += repair.push_clear(v, kTolGeom * diag, kTolDup * diag);
    for (std::int32_t v : ends) c.moves += repair.push_clear(v, kTolGeom * diag, kTolDup * diag);
  }
  if (c.moves > 0) {  // the pushes may have moved a quad's float verdict
    bad.clear();
    for (std::size_t q = 0; q < m.quads.size(); ++q)
      if (!float_quad_ok(corners(m, q))) bad.push_back(q);
  }
  for (int pass = 0; pass < kPasses && !bad.empty() && !repair.exhausted(); ++pass) {
    bool moved = false;
    for (std::size_t q : bad) {
      if (repair.exhausted()) break;
      for (int k = 0; k < 4 && !float_quad_ok(corners(m, q)); ++k) {
        if (repair.nudge(m.quads[q][static_cast<std::size_t>(k)])) {
          ++c.moves;
          moved = true;
        }
      }
    }
    std::vector<std::size_t> still;
    for (std::size_t q : bad)
      if (!float_quad_ok(corners(m, q))) still.push_back(q);
    bad = std::move(still);
    if (!moved) break;
  }
  for (int pass = 0; pass < 2 && !bad.empty() && !repair.exhausted(); ++pass) {
    for (std::size_t q : bad)
      if (!repair.exhausted() && !float_quad_ok(corners(m, q))) c.moves += repair.nudge_joint(q);
    std::vector<std::size_t> still;
    for (std::size_t q : bad)
      if (!float_quad_ok(corners(m, q))) still.push_back(q);
    bad = std::move(still);
  }
  c.moved = std::move(repair.moved);
  c.min_sj = sj_floor;
  scan(m, clear * clear, bad, suspect);
  c.bad_quads_after = bad.size();
  c.near_after = suspect.empty() ? 0 : near_nodes(m, suspect, diag).size();
  return c;
}

}  // namespace quadsplit::detail
