#include "domain/quad_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace quadsplit::detail {

double estimate_quad_count(const PreparedDomain& prep, const WorkMesh& work) {
  const double edges = static_cast<double>(prep.boundary_edges.size());
  if (edges == 0.0) return 0.0;
  double length = 0.0;
  for (const TaggedEdge& e : prep.boundary_edges) {
    const Point& a = work.pts[e.a];
    const Point& b = work.pts[e.b];
    length += std::hypot(b.x - a.x, b.y - a.y);
  }
  const double h = length / edges;
  const double area = prep.area;
  double quads = h > 0.0 ? area / (h * h) : 0.0;
  for (const SizeSource& s : work.size_sources) {
    if (!(s.size < h)) continue;
    const double k = s.growth - 1.0;
    double disc;  // quads wanted in the disc where the source asks for less than h
    if (k * (h - s.size) > 1e-12 * s.size) {
      // integral over r in [0, R] of 2 pi r / (s + k r)^2 minus the disc at h, R = (h - s) / k
      const double reach = (h - s.size) / k;
      disc = 2.0 * std::numbers::pi / (k * k) * (std::log(h / s.size) + s.size / h - 1.0) -
             std::numbers::pi * reach * reach / (h * h);
    } else {
      disc = area / (s.size * s.size);  // no growth: the whole domain at the source's size
    }
    quads += std::clamp(disc, 0.0, area / (s.size * s.size));
  }
  return std::max(quads, edges / 4.0);
}

}  // namespace quadsplit::detail
