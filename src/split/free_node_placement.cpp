#include "split/free_node_placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "geometry/predicates.hpp"

namespace quadsplit::detail {
namespace {

constexpr int kSweeps = 12;
constexpr int kNudge = 3;  // ulps tried around a rounded centre in each direction

// One corner test of the patch: orient2d(prev, cur, next) > 0.
struct Corner {
  NodeId prev, cur, next;
};

// The naive cross product of corner u, v, w (what floating-point checkers compute).
double naive_turn(const Point& u, const Point& v, const Point& w) {
  const double ex = v.x - u.x, ey = v.y - u.y, fx = w.x - v.x, fy = w.y - v.y;
  return ex * fy - ey * fx;
}

bool corner_ok(const WorkMesh& work, const Corner& c) {
  const Point &u = work.pts[c.prev], &v = work.pts[c.cur], &w = work.pts[c.next];
  return orient2d(u, v, w) > 0 && naive_turn(u, v, w) > 0.0;
}

struct HalfPlane {
  double nx, ny, c;  // n . q + c >= t (n a unit normal, q relative to the node's position)
};

// The Chebyshev centre of the half-planes (largest t with n . q + c >= t for
// all), by trying every triple of active constraints (a handful of them).
bool chebyshev_centre(const std::vector<HalfPlane>& h, double& qx, double& qy, double& best_t) {
  const int m = static_cast<int>(h.size());
  bool found = false;
  best_t = -INFINITY;
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      for (int k = j + 1; k < m; ++k) {
        // Solve nx*x + ny*y - t = -c for the three rows (Cramer's rule).
        const HalfPlane* r[3] = {&h[i], &h[j], &h[k]};
        double a[3][3], b[3];
        for (int s = 0; s < 3; ++s) {
          a[s][0] = r[s]->nx;
          a[s][1] = r[s]->ny;
          a[s][2] = -1.0;
          b[s] = -r[s]->c;
        }
        auto det3 = [](const double (&x)[3][3]) {
          return x[0][0] * (x[1][1] * x[2][2] - x[1][2] * x[2][1]) - x[0][1] * (x[1][0] * x[2][2] - x[1][2] * x[2][0]) +
                 x[0][2] * (x[1][0] * x[2][1] - x[1][1] * x[2][0]);
        };
        const double d = det3(a);
        if (!(std::fabs(d) > 1e-12)) continue;
        double sol[3];
        for (int col = 0; col < 3; ++col) {
          double t[3][3];
          for (int s = 0; s < 3; ++s)
            for (int u = 0; u < 3; ++u) t[s][u] = u == col ? b[s] : a[s][u];
          sol[col] = det3(t) / d;
        }
        if (!std::isfinite(sol[0]) || !std::isfinite(sol[1]) || !std::isfinite(sol[2])) continue;
        if (sol[2] <= best_t) continue;
        const double tol = 1e-9 * (std::fabs(sol[2]) + std::hypot(sol[0], sol[1]));
        bool feasible = true;
        for (const HalfPlane& p : h)
          if (p.nx * sol[0] + p.ny * sol[1] + p.c < sol[2] - tol) {
            feasible = false;
            break;
          }
        if (!feasible) continue;
        qx = sol[0];
        qy = sol[1];
        best_t = sol[2];
        found = true;
      }
  return found;
}

class Placement {
 public:
  Placement(WorkMesh& work, std::size_t first_node, std::size_t first_quad, bool require_shoelace)
      : work_(work), first_node_(first_node), first_quad_(first_quad), require_shoelace_(require_shoelace) {
    const std::size_t n = work.size() - first_node;
    corners_of_.resize(n);
    for (std::size_t q = first_quad; q < work.quads.size(); ++q) {
      const Quad& quad = work.quads[q];
      for (int k = 0; k < 4; ++k) {
        const Corner c{quad[(k + 3) % 4], quad[k], quad[(k + 1) % 4]};
        corners_.push_back(c);
        for (NodeId v : {c.prev, c.cur, c.next})
          if (is_free(v)) {
            auto& list = corners_of_[v - first_node];
            if (std::find(list.begin(), list.end(), corners_.size() - 1) == list.end()) list.push_back(corners_.size() - 1);
          }
      }
    }
  }

  bool run() {
    for (int sweep = 0; sweep < kSweeps; ++sweep) {
      if (all_ok()) return true;
      if (corners_ok()) {
        corners_held_ = true;
        return false;  // only the shoelace sums fail: moving on does not help them
      }
      for (std::size_t v = first_node_; v < work_.size(); ++v) relocate(static_cast<NodeId>(v));
    }
    corners_held_ = corners_ok();
    return all_ok();
  }

  bool corners_held() const { return corners_held_; }

 private:
  bool is_free(NodeId v) const { return static_cast<std::size_t>(v) >= first_node_; }

  bool corners_ok() const {
    for (const Corner& c : corners_)
      if (!corner_ok(work_, c)) return false;
    return true;
  }

  bool all_ok() const {
    if (!corners_ok()) return false;
    for (std::size_t q = first_quad_; q < work_.quads.size(); ++q) {
      const Quad& quad = work_.quads[q];
      double shoelace = 0.0;
      for (int k = 0; k < 4; ++k) {
        const Point &v = work_.pts[quad[k]], &w = work_.pts[quad[(k + 1) % 4]];
        shoelace += v.x * w.y - w.x * v.y;
      }
      if (require_shoelace_ && !(shoelace > 0.0)) return false;
    }
    // Each free node's corners must add up to one turn (else the patch folds).
    std::vector<double> turn(work_.size() - first_node_, 0.0);
    for (const Corner& c : corners_) {
      if (!is_free(c.cur)) continue;
      const Point &u = work_.pts[c.prev], &v = work_.pts[c.cur], &w = work_.pts[c.next];
      const double a = std::atan2(u.y - v.y, u.x - v.x), b = std::atan2(w.y - v.y, w.x - v.x);
      double angle = a - b;  // counter-clockwise from v->w to v->u, in (0, pi) for a convex corner
      while (angle < 0) angle += 2 * std::numbers::pi;
      while (angle >= 2 * std::numbers::pi) angle -= 2 * std::numbers::pi;
      turn[c.cur - first_node_] += angle;
    }
    for (double t : turn)
      if (std::fabs(t - 2 * std::numbers::pi) > 0.5) return false;
    return true;
  }

  // Corner tests of v that fail, and the smallest rounded margin (distance-like) of them.
  int failures(NodeId v) const {
    int bad = 0;
    for (std::size_t c : corners_of_[v - first_node_]) bad += corner_ok(work_, corners_[c]) ? 0 : 1;
    return bad;
  }

  void relocate(NodeId v) {
    const Point origin = work_.pts[v];
    std::vector<HalfPlane> h;
    double reach = 0.0;
    for (std::size_t ci : corners_of_[v - first_node_]) {
      const Corner& c = corners_[ci];
      // orient(prev, cur, next) is orient(a, b, v) for a line a -> b not through v.
      NodeId a, b;
      if (c.cur == v) {
        a = c.next;
        b = c.prev;
      } else if (c.prev == v) {
        a = c.cur;
        b = c.next;
      } else {
        a = c.prev;
        b = c.cur;
      }
      if (a == v || b == v) continue;
      const double ax = work_.pts[a].x - origin.x, ay = work_.pts[a].y - origin.y;
      const double dx = work_.pts[b].x - work_.pts[a].x, dy = work_.pts[b].y - work_.pts[a].y;
      const double len = std::hypot(dx, dy);
      if (!(len > 0.0)) continue;
      reach = std::max({reach, std::hypot(ax, ay), std::hypot(ax + dx, ay + dy)});
      // cross(d, q - a) = -dy*qx + dx*qy + (dy*ax - dx*ay)
      h.push_back({-dy / len, dx / len, (dy * ax - dx * ay) / len});
    }
    if (h.empty() || !(reach > 0.0)) return;
    for (const auto& [nx, ny] : {std::pair{1.0, 0.0}, std::pair{-1.0, 0.0}, std::pair{0.0, 1.0}, std::pair{0.0, -1.0}})
      h.push_back({nx, ny, reach});
    double qx = 0, qy = 0, t = 0;
    if (!chebyshev_centre(h, qx, qy, t)) return;
    const int before = failures(v);
    const Point centre{origin.x + qx, origin.y + qy};
    // The rounded centre, then the nearest doubles around it, best first.
    Point best = origin;
    int best_bad = before;
    double best_margin = margin(v);
    for (int ring = 0; ring <= kNudge; ++ring)
      for (int i = -ring; i <= ring; ++i)
        for (int j = -ring; j <= ring; ++j) {
          if (std::max(std::abs(i), std::abs(j)) != ring) continue;
          const Point p{step(centre.x, i), step(centre.y, j)};
          if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
          work_.pts[v] = p;
          const int bad = failures(v);
          const double m = margin(v);
          if (bad < best_bad || (bad == best_bad && m > best_margin)) {
            best = p;
            best_bad = bad;
            best_margin = m;
          }
        }
    work_.pts[v] = best;
  }

  // The smallest rounded distance of v's position to the lines of its corner tests.
  double margin(NodeId v) const {
    double m = INFINITY;
    for (std::size_t ci : corners_of_[v - first_node_]) {
      const Corner& c = corners_[ci];
      const Point &u = work_.pts[c.prev], &p = work_.pts[c.cur], &w = work_.pts[c.next];
      const double len = std::hypot(w.x - u.x, w.y - u.y);
      m = std::min(m, len > 0 ? naive_turn(u, p, w) / len : -INFINITY);
    }
    return m;
  }

  static double step(double x, int k) {
    for (; k > 0; --k) x = std::nextafter(x, INFINITY);
    for (; k < 0; ++k) x = std::nextafter(x, -INFINITY);
    return x;
  }

  WorkMesh& work_;
  std::size_t first_node_, first_quad_;
  bool require_shoelace_;
  bool corners_held_ = false;
  std::vector<Corner> corners_;
  std::vector<std::vector<std::size_t>> corners_of_;
};

}  // namespace

bool place_free_nodes(WorkMesh& work, std::size_t first_node, std::size_t first_quad, bool require_shoelace,
                      bool* corners_held) {
  if (corners_held) *corners_held = false;
  if (first_node >= work.size()) return false;
  std::vector<Point> saved(work.pts.begin() + static_cast<std::ptrdiff_t>(first_node), work.pts.end());
  Placement placement(work, first_node, first_quad, require_shoelace);
  if (placement.run()) return true;
  if (corners_held) *corners_held = placement.corners_held();
  std::copy(saved.begin(), saved.end(), work.pts.begin() + static_cast<std::ptrdiff_t>(first_node));
  return false;
}

}  // namespace quadsplit::detail
