#include "split/split_admissibility.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/convex_quad.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The local size of a node that a line passes is at most this many of the
// line's node spacings (Admissibility::node_clearance).
constexpr double kMaxLocalSpacings = 3.0;
// Admissibility::grading: a passed node is refused only where the line's
// spacing is above this many of its edge lengths (a line without nodes:
// the second). Below, the rule would only move lines in meshes of nearly
// uniform size.
constexpr double kGradingRatio = 3.0;
constexpr double kGradingRatioNoNodes = 5.0;
// Admissibility::grading acts only in loops of more than kGradingMinLoop
// nodes, and on a line with more than kGradingFarMaxNodes nodes only at
// passed nodes closer than kGradingReach of their edge lengths. Without
// these limits the rule refused long lines of the first splits for one
// fine node a few edges away (jig_us48: the interior graded down to the
// coast, 1.18 -> 2.64 million quads), and in the recursion's last small
// loops, where few lines are left, it sent the search to fans
// (gmsh_many_holes: min SJ 0.364 -> 0.150). Short coarse chords keep the
// full rule: they are the lines that pass a thin fine flap at 5-20 of its
// edges (tests/data/quality/coarse_box_fine_flap.poly). docs/quality.md,
// "Session 7b".
constexpr int kGradingMinLoop = 12;
constexpr int kGradingFarMaxNodes = 4;
constexpr double kGradingReach = 3.0;

double dist(const Point& u, const Point& v) { return std::hypot(u.x - v.x, u.y - v.y); }

// Angle from direction (dx, dy) counter-clockwise to direction (ex, ey), in [0, 2pi).
double ccw_angle(double dx, double dy, double ex, double ey) {
  double t = std::atan2(ey, ex) - std::atan2(dy, dx);
  while (t < 0) t += 2 * kPi;
  while (t >= 2 * kPi) t -= 2 * kPi;
  return t;
}

// The line leaves occurrence i towards `to`: its angles to the edge to the
// next node (counter-clockwise from that edge) and to the edge from the
// previous node must both reach the limit.
bool end_angles_ok(std::span<const Point> p, std::span<const double> theta, int i, const Point& to,
                   const Admissibility& rule) {
  const int n = static_cast<int>(p.size());
  const Point& s = p[i];
  const Point& next = p[(i + 1) % n];
  const double alpha = ccw_angle(next.x - s.x, next.y - s.y, to.x - s.x, to.y - s.y);
  const double limit = std::min(rule.end_angle, rule.end_angle_share * theta[i]);
  return alpha >= limit && theta[i] - alpha >= limit;
}

}  // namespace

bool split_line_admissible(std::span<const Point> p, std::span<const double> theta, int a, int b, int m,
                           const Admissibility& rule) {
  const int n = static_cast<int>(p.size());
  if (n < 4 || a < 0 || b >= n || a >= b) return false;
  const Point& pa = p[a];
  const Point& pb = p[b];
  if (!end_angles_ok(p, theta, a, pb, rule) || !end_angles_ok(p, theta, b, pa, rule)) return false;
  const double spacing = dist(pa, pb) / (m + 1);
  const double cap = kMaxLocalSpacings * spacing;
  // Admissibility::grading: the line's spacing graded between its ends'
  // sizes (their shorter loop edges), scaled to the m + 1 edges it gets.
  auto end_size = [&](int e) { return std::min(dist(p[e], p[(e + 1) % n]), dist(p[e], p[(e + n - 1) % n])); };
  const double ha = end_size(a), hb = end_size(b);
  const double scale = ha + hb > 0.0 ? 2.0 * dist(pa, pb) / ((m + 1) * (ha + hb)) : 1.0;
  const double ratio = m == 0 ? kGradingRatioNoNodes : kGradingRatio;
  const double lx = pb.x - pa.x, ly = pb.y - pa.y, l2 = lx * lx + ly * ly;
  double reach = std::max(rule.node_clearance, rule.strip_clearance) * cap;  // no threshold is larger
  if (rule.grading > 0.0) reach = std::max(reach, std::max(ha, hb) * scale / rule.grading);  // h - e < grading d
  const double x0 = std::min(pa.x, pb.x) - reach, x1 = std::max(pa.x, pb.x) + reach;
  const double y0 = std::min(pa.y, pb.y) - reach, y1 = std::max(pa.y, pb.y) + reach;
  auto neighbour = [&](int k, int e) { return k == e || k == (e + 1) % n || k == (e + n - 1) % n; };
  int first_near = -1, last_near = -2;
  for (int k = 0; k < n; ++k) {
    const Point& q = p[k];
    if (q.x < x0 || q.x > x1 || q.y < y0 || q.y > y1) continue;
    if (neighbour(k, a) || neighbour(k, b)) continue;
    if ((q.x == pa.x && q.y == pa.y) || (q.x == pb.x && q.y == pb.y)) continue;  // another visit of an end
    // The node's shorter loop edge, times theta / pi if it is reflex, up to
    // kMaxLocalSpacings line spacings: a node between long edges (a coarse
    // hole next to a finer mesh) that the line passes closely leaves a
    // strip as thin as the gap but as long as those edges, which the
    // recursion fills with slivers; a reflex node (a leader's free end, a
    // vertex of a convex hole) needs room for its own quads towards the line.
    const double edges = std::min(dist(q, p[(k + 1) % n]), dist(q, p[(k + n - 1) % n]));
    const double local = std::min(edges * std::max(1.0, theta[k] / kPi), cap);
    const double d = distance_to_segment(q, pa, pb);
    if (d < rule.node_clearance * local) return false;
    if (rule.grading > 0.0 && n > kGradingMinLoop && (m <= kGradingFarMaxNodes || d < kGradingReach * edges)) {
      const double u = l2 > 0.0 ? std::clamp(((q.x - pa.x) * lx + (q.y - pa.y) * ly) / l2, 0.0, 1.0) : 0.5;
      const double h = (ha + (hb - ha) * u) * scale;
      if (h > ratio * edges && h > edges + rule.grading * d) return false;
    }
    // Two consecutive nodes both closer than strip_clearance: the line runs
    // along the edge between them, cutting a strip thinner than the edge.
    if (d < rule.strip_clearance * local) {
      if (last_near == k - 1) return false;
      if (k == n - 1 && first_near == 0) return false;
      if (first_near < 0) first_near = k;
      last_near = k;
    }
  }
  return true;
}

}  // namespace quadsplit::detail
