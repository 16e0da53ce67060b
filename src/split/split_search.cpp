#include "split/split_search.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "geometry/convex_quad.hpp"
#include "core/line_nodes.hpp"
#include "geometry/predicates.hpp"
#include "geometry/segment_grid.hpp"
#include "geometry/wedge.hpp"
#include "split/six_node.hpp"
#include "split/split_cost.hpp"
#include "quadsplit/quality.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;
// Smallest angle a cut may make with a boundary edge at its ends (radians),
// and the smallest distance, relative to its length, at which it may pass a
// node: below these the cut is numerically on the boundary (e.g. along a
// straight run of nodes whose rounded positions are not exactly collinear).
constexpr double kMinCutAngle = 1e-2;
constexpr double kMinClearance = 1e-9;
// A half thinner than this fraction of the cut's length squared is a sliver
// along the cut (e.g. between two nearly coincident lines).
constexpr double kMinHalfArea = 1e-3;
constexpr double kMinCutAngleRelaxed = 1e-3;
// A 4-node half becomes a quad and a 6-node half a fixed patch at once:
// worse than this scaled Jacobian (a corner of about 177 degrees) is taken
// only in the relaxed last pass.
constexpr double kMinHalfQuality = 0.05;
// Loops with more nodes than this try only every k-th node as an end
// (k = n / kFullSearch), so a split costs O(kFullSearch^2), not O(n^2).
constexpr int kFullSearch = 1200;
constexpr double kMinHalfAreaRelaxed = 1e-6;



// atan2 to about 1e-5 rad, several times faster than std::atan2: the cost
// only ranks candidates (validity is decided exactly later), and the
// smallest angle it screens is 1e-3 rad.
double fast_atan2(double y, double x) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double mx = std::max(ax, ay);
  if (mx == 0.0) return 0.0;
  const double z = std::min(ax, ay) / mx;
  const double z2 = z * z;
  double r = z * (0.9998660 + z2 * (-0.3302995 + z2 * (0.1801410 + z2 * (-0.0851330 + z2 * 0.0208351))));
  if (ay > ax) r = 1.5707963267948966 - r;
  if (x < 0) r = kPi - r;
  return y < 0 ? -r : r;
}

double wrap_positive(double t) {
  while (t < 0) t += kTwoPi;
  while (t >= kTwoPi) t -= kTwoPi;
  return t;
}

// Per-occurrence geometry of a walk, for O(1) cost evaluation of any pair.
struct WalkGeometry {
  std::vector<Point> p;
  std::vector<double> dir_next;  // angle of the edge to the next node
  std::vector<double> theta;     // interior angle (0, 2pi]
  std::vector<double> prefix;    // prefix sums of shoelace terms (relative to p[0])
  double area2 = 0.0;            // twice the area

  WalkGeometry(const Walk& walk, const WorkMesh& work) {
    const std::size_t n = walk.size();
    p.resize(n);
    for (std::size_t k = 0; k < n; ++k) p[k] = work.pts[walk[k]];
    dir_next.resize(n);
    theta.resize(n);
    prefix.assign(n + 1, 0.0);
    const Point o = p[0];
    for (std::size_t k = 0; k < n; ++k) {
      const Point& a = p[(k + n - 1) % n];
      const Point& b = p[(k + 1) % n];
      dir_next[k] = std::atan2(b.y - p[k].y, b.x - p[k].x);
      double t = std::atan2(a.y - p[k].y, a.x - p[k].x) - dir_next[k];
      while (t <= 0) t += kTwoPi;
      while (t > kTwoPi) t -= kTwoPi;
      theta[k] = t;
      prefix[k + 1] = prefix[k] + ((p[k].x - o.x) * (b.y - o.y) - (p[k].y - o.y) * (b.x - o.x));
    }
    area2 = prefix[n];
  }

  // Twice the area of the half a..b closed by the chord b->a.
  double half_area2(int a, int b) const {
    const Point& o = p[0];
    return prefix[b] - prefix[a] + ((p[b].x - o.x) * (p[a].y - o.y) - (p[b].y - o.y) * (p[a].x - o.x));
  }
};

struct Scored {
  double cost;
  int a, b;
  bool operator<(const Scored& o) const { return cost < o.cost || (cost == o.cost && (a < o.a || (a == o.a && b < o.b))); }
};

class SplitSearch {
 public:
  SplitSearch(const Walk& walk, const WorkMesh& work, const CostWeights& w, double diagonal)
      : walk_(walk), work_(work), w_(w), diagonal_(diagonal), g_(walk, work), n_(static_cast<int>(walk.size())) {}

  std::optional<SplitChoice> run() {
    // Passes: the best 32, then all candidates; then cuts of a single
    // corner (a 3-node half needs three nodes on a short line: a dense,
    // badly shaped 4-1-1 patch); then halves of poor quality; last, thin
    // cuts (small angles, thin halves) rather than the fallback.
    for (int pass = 0; pass < 5; ++pass) {
      allow_corner_cuts_ = pass >= 2;
      min_half_quality_ = pass >= 3 ? 0.0 : kMinHalfQuality;
      min_angle_ = pass == 4 ? kMinCutAngleRelaxed : kMinCutAngle;
      min_half_area_ = pass == 4 ? kMinHalfAreaRelaxed : kMinHalfArea;
      const std::size_t keep = pass == 0 ? 32 : std::size_t{1} << 30;
      std::vector<Scored> cands = best_candidates(keep);
      std::sort(cands.begin(), cands.end());
      for (const Scored& c : cands) {
        if (auto m = validate(c.a, c.b)) return SplitChoice{c.a, c.b, *m, c.cost};
      }
      if (pass == 0 && cands.size() < keep) pass = 1;  // the first pass already saw them all
    }
    return std::nullopt;
  }

 private:
  // Cost of joining occurrences a < b, or infinity when the line cannot
  // leave both ends into the region (by the rounded angles; exact tests
  // come in validate) or when its cheap terms alone reach `bound`.
  double cost(int a, int b, double bound) const {
    if (walk_[a] == walk_[b]) return INFINITY;
    if (!allow_corner_cuts_ && (b - a == 2 || n_ - (b - a) == 2)) return INFINITY;
    const double a1 = g_.half_area2(a, b);
    const double a2 = g_.area2 - a1;
    if (!(a1 > 0.0) || !(a2 > 0.0)) return INFINITY;
    const Point& pa = g_.p[a];
    const Point& pb = g_.p[b];
    const double dx = pb.x - pa.x, dy = pb.y - pa.y;
    const double len = std::sqrt(dx * dx + dy * dy);  // hypot's overflow guard is slow and not needed here
    if (std::min(a1, a2) < 2.0 * min_half_area_ * len * len) return INFINITY;  // a1, a2 are doubled areas
    const NodeId na = walk_[a], nb = walk_[b];
    double f = w_.area * area_balance_term(a1, a2) + w_.length * length_term(len, diagonal_) +
               w_.structure * structure_term(work_.valence[na], work_.ideal_valence[na], work_.valence[nb],
                                             work_.ideal_valence[nb]);
    if (f >= bound) return INFINITY;  // the angle term only adds
    const double d = fast_atan2(dy, dx);
    // The cut must leave both ends into the region, clear of the edges
    // there (a near-zero angle means it runs along the boundary).
    const double alpha1 = wrap_positive(d - g_.dir_next[a]);
    if (!(alpha1 > min_angle_ && alpha1 < g_.theta[a] - min_angle_)) return INFINITY;
    const double alpha3 = wrap_positive(d + kPi - g_.dir_next[b]);
    if (!(alpha3 > min_angle_ && alpha3 < g_.theta[b] - min_angle_)) return INFINITY;
    f += w_.angle * angle_term(alpha1, g_.theta[a] - alpha1, alpha3, g_.theta[b] - alpha3);
    if (w_.node_error > 0.0) {
      const double want = wanted_edges(work_, na, nb) - 1.0;
      const int m = nodes_on_split(work_, na, nb, a, b, n_);
      f += w_.node_error * std::fabs(m - want) / std::max(1.0, want);
    }
    return f;
  }

  std::vector<Scored> best_candidates(std::size_t keep) const {
    std::priority_queue<Scored> heap;  // max-heap of the best `keep`
    std::vector<Scored> all;
    const int stride = n_ > kFullSearch ? (n_ + kFullSearch - 1) / kFullSearch : 1;
    for (int a = 0; a < n_; a += stride) {
      for (int b = a + 2; b < n_; b += (b - a < 2 * stride ? 1 : stride)) {
        if (a == 0 && b == n_ - 1) continue;
        const bool bounded = keep <= (std::size_t{1} << 20) && heap.size() == keep;
        const double c = cost(a, b, bounded ? heap.top().cost : INFINITY);
        if (!std::isfinite(c)) continue;
        const Scored s{c, a, b};
        if (keep > (std::size_t{1} << 20)) {
          all.push_back(s);
        } else if (heap.size() < keep) {
          heap.push(s);
        } else if (s < heap.top()) {
          heap.pop();
          heap.push(s);
        }
      }
    }
    while (!heap.empty()) {
      all.push_back(heap.top());
      heap.pop();
    }
    return all;
  }

  bool crosses_nothing(int a, int b) {
    const Point& pa = g_.p[a];
    const Point& pb = g_.p[b];
    const NodeId na = walk_[a], nb = walk_[b];
    const double clearance = std::max(kMinClearance * std::hypot(pb.x - pa.x, pb.y - pa.y), work_.clearance);
    bool ok = true;
    auto test_edge = [&](int k) {
      const int l = (k + 1) % n_;
      if (k == a || l == a || k == b || l == b) return;
      const NodeId u = walk_[k], v = walk_[l];
      const bool su = u == na || u == nb, sv = v == na || v == nb;
      if (su && sv) {
        ok = false;
        return;
      }
      if (su || sv) {
        const NodeId shared = su ? u : v;
        const Point& s = work_.pts[shared];
        const Point& m = shared == na ? pb : pa;
        const Point& o = work_.pts[su ? v : u];
        const double dot = (m.x - s.x) * (o.x - s.x) + (m.y - s.y) * (o.y - s.y);
        if (orient2d(s, m, o) == 0 && dot > 0.0) ok = false;
        return;
      }
      if (segments_intersect(pa, pb, g_.p[k], g_.p[l]) || distance_to_segment(g_.p[k], pa, pb) < clearance ||
          distance_to_segment(g_.p[l], pa, pb) < clearance)
        ok = false;
    };
    if (n_ <= 64) {
      for (int k = 0; k < n_ && ok; ++k) test_edge(k);
      return ok;
    }
    if (!grid_) {
      Point lo = g_.p[0], hi = g_.p[0];
      for (const Point& q : g_.p) {
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
      }
      grid_.emplace(lo, hi, static_cast<std::size_t>(n_));
      for (int k = 0; k < n_; ++k) grid_->insert(k, g_.p[k], g_.p[(k + 1) % n_]);
    }
    grid_->query(pa, pb, [&](std::int32_t k) {
      if (ok) test_edge(k);
    });
    return ok;
  }

  // The half from occurrence `from` to `to` (walk order), closed by m line
  // points running from `to` back to `from`, must be a strictly convex quad
  // if it has 4 nodes and resolvable by the case table if it has 6.
  bool half_ok(int from, int to, int m) const {
    const int k = (to - from + n_) % n_ + 1;
    const int size = k + m;
    if (size != 4 && size != 6) return true;
    std::vector<Point> pts;
    for (int i = 0; i < k; ++i) pts.push_back(g_.p[(from + i) % n_]);
    const Point& s = g_.p[to];
    const Point& e = g_.p[from];
    for (int t = 1; t <= m; ++t) {
      const double u = static_cast<double>(t) / (m + 1);  // uniform: close enough to judge
      pts.push_back({s.x + (e.x - s.x) * u, s.y + (e.y - s.y) * u});
    }
    if (size == 4)
      return strictly_convex(pts[0], pts[1], pts[2], pts[3]) &&
             quad_clearance(pts[0], pts[1], pts[2], pts[3]) > work_.clearance &&
             scaled_jacobian({pts[0], pts[1], pts[2], pts[3]}) > min_half_quality_;
    const auto patch = resolve_six_node_loop({pts[0], pts[1], pts[2], pts[3], pts[4], pts[5]}, work_.clearance);
    return patch && patch->min_quality > min_half_quality_;
  }

  std::optional<int> validate(int a, int b) {
    const Point& pa = g_.p[a];
    const Point& pb = g_.p[b];
    if (!in_wedge(g_.p[(a + n_ - 1) % n_], pa, g_.p[a + 1], pb)) return std::nullopt;
    if (!in_wedge(g_.p[b - 1], pb, g_.p[(b + 1) % n_], pa)) return std::nullopt;
    if (!crosses_nothing(a, b)) return std::nullopt;
    const int m = nodes_on_split(work_, walk_[a], walk_[b], a, b, n_);
    if (!half_ok(a, b, m) || !half_ok(b, a, m)) return std::nullopt;
    return m;
  }

  const Walk& walk_;
  const WorkMesh& work_;
  const CostWeights& w_;
  double diagonal_;
  WalkGeometry g_;
  int n_;
  std::optional<SegmentGrid> grid_;
  bool allow_corner_cuts_ = false;
  double min_angle_ = kMinCutAngle;
  double min_half_area_ = kMinHalfArea;
  double min_half_quality_ = kMinHalfQuality;
};

}  // namespace

int nodes_on_split(const WorkMesh& work, NodeId na, NodeId nb, int a, int b, int n) {
  const double want = std::min(wanted_edges(work, na, nb) - 1.0, 1.0e6);
  const int k1 = b - a + 1;
  const int k2 = n - (b - a) + 1;
  const int parity = k1 % 2;
  // The integer of the right parity nearest to `want`, at least 0 (or 1).
  int m = static_cast<int>(std::floor(want));
  if (m < 0) m = 0;
  if (m % 2 != parity) ++m;  // want is in [m, m+1): m+1 is the nearest of the other parity
  if (m < parity) m = parity;
  // A 3-node half closed by one node would be a quad with a straight corner.
  if ((k1 == 3 || k2 == 3) && m < 3) m = 3;
  return m;
}

std::optional<SplitChoice> find_split(const Walk& walk, const WorkMesh& work, const CostWeights& weights,
                                      double diagonal) {
  return SplitSearch(walk, work, weights, diagonal).run();
}

}  // namespace quadsplit::detail
