#include "cleanup/local_polish.hpp"

#include <algorithm>
#include <cmath>

#include "core/edge_floor.hpp"
#include "smooth/ring_quality.hpp"

namespace quadsplit::detail {

void polish_nodes(QuadTopology& t, const NodeId* nodes, std::size_t count, PolishScratch& scratch) {
  static constexpr double kDir[8][2] = {{1, 0},  {0.7071, 0.7071},   {0, 1},  {-0.7071, 0.7071},
                                        {-1, 0}, {-0.7071, -0.7071}, {0, -1}, {0.7071, -0.7071}};
  std::vector<std::int32_t>& star = scratch.star;
  std::vector<std::int32_t>& quads = scratch.quads;
  const auto quality = [&t](const Quad& q) {
    const auto& p = t.work.pts;
    return checked_quad_quality(p[q[0]], p[q[1]], p[q[2]], p[q[3]], t.work.clearance);
  };
  for (int round = 0; round < 2; ++round)
    for (std::size_t i = 0; i < count; ++i) {
      const NodeId v = nodes[i];
      if (!t.star(v, star) || star.empty()) continue;
      quads.clear();
      double h = INFINITY, mean = 0.0;
      const Point p0 = t.work.pts[v];
      for (std::int32_t e : star) {
        quads.push_back(e >> 2);
        const Point& q = t.work.pts[t.to(e)];
        const double l = std::hypot(q.x - p0.x, q.y - p0.y);
        h = std::min(h, l);
        mean += l / static_cast<double>(star.size());
      }
      // core/edge_floor.hpp: no edge at v shorter than this after the move.
      const double floor = std::min(h, kMinEdgeFraction * mean);
      const auto too_short = [&](const Point& p) {
        for (std::int32_t e : star) {
          const Point& q = t.work.pts[t.to(e)];
          if ((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y) < floor * floor) return true;
        }
        return false;
      };
      const auto worst = [&]() {
        double m = 2.0;
        for (std::int32_t q : quads) m = std::min(m, quality(t.work.quads[q]));
        return m;
      };
      double best = worst();
      Point best_p = p0;
      for (double step = 0.25 * h; step > 0.02 * h; step *= 0.5)
        for (int walk = 0; walk < 3; ++walk) {
          bool improved = false;
          const Point c = best_p;
          for (const auto& d : kDir) {
            const Point p{c.x + step * d[0], c.y + step * d[1]};
            if (too_short(p)) continue;
            t.work.pts[v] = p;
            const double q = worst();
            if (q > best + 1e-9) best = q, best_p = p, improved = true;
          }
          t.work.pts[v] = p0;
          if (!improved) break;
        }
      if (!(best_p == p0)) t.set_point(v, best_p);
    }
}

}  // namespace quadsplit::detail
