// Tracing the face walks of the planar graph.

#include <algorithm>
#include <numeric>

#include "domain/planar_graph.hpp"
#include "geometry/predicates.hpp"

namespace quadsplit::detail {

FaceWalks trace_face_walks(const PlanarGraph& g, const WorkMesh& work) {
  const std::size_t nh = g.edges.size() * 2;
  const std::size_t nv = work.size();
  // Outgoing half-edges of every node in counter-clockwise order (CSR layout).
  std::vector<std::int32_t> start(nv + 1, 0);
  for (std::size_t h = 0; h < nh; ++h) ++start[he_origin(g, static_cast<std::int32_t>(h)) + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::int32_t> out(nh);
  {
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t h = 0; h < nh; ++h) out[fill[he_origin(g, static_cast<std::int32_t>(h))]++] = static_cast<std::int32_t>(h);
  }
  std::vector<std::int32_t> pos(nh);
  for (std::size_t v = 0; v < nv; ++v) {
    const Point& o = work.pts[v];
    std::sort(out.begin() + start[v], out.begin() + start[v + 1], [&](std::int32_t a, std::int32_t b) {
      return angle_less(o, work.pts[he_dest(g, a)], work.pts[he_dest(g, b)]);
    });
    for (std::int32_t k = start[v]; k < start[v + 1]; ++k) pos[out[k]] = k;
  }
  // next(h) at node v = dest(h): the outgoing half-edge just clockwise of the twin.
  auto next = [&](std::int32_t h) {
    const std::int32_t twin = h ^ 1;
    const NodeId v = he_dest(g, h);
    const std::int32_t k = pos[twin];
    return out[k == start[v] ? start[v + 1] - 1 : k - 1];
  };
  FaceWalks fw;
  fw.walk_of.assign(nh, -1);
  for (std::size_t h0 = 0; h0 < nh; ++h0) {
    if (fw.walk_of[h0] >= 0) continue;
    const auto id = static_cast<std::int32_t>(fw.walks.size());
    fw.walks.emplace_back();
    auto& walk = fw.walks.back();
    std::int32_t h = static_cast<std::int32_t>(h0);
    do {
      fw.walk_of[h] = id;
      walk.push_back(h);
      h = next(h);
    } while (h != static_cast<std::int32_t>(h0));
  }
  return fw;
}

bool point_in_walk(const PlanarGraph& g, const WorkMesh& work, const std::vector<std::int32_t>& walk,
                   const Point& q) {
  bool inside = false;
  for (std::int32_t h : walk) {
    const Point& a = work.pts[he_origin(g, h)];
    const Point& b = work.pts[he_dest(g, h)];
    if ((a.y > q.y) != (b.y > q.y)) {
      const int o = orient2d(a, b, q);
      if ((b.y > a.y) ? o > 0 : o < 0) inside = !inside;
    }
  }
  return inside;
}

double walk_area(const PlanarGraph& g, const WorkMesh& work, const std::vector<std::int32_t>& walk) {
  long double s = 0;
  const Point& o = work.pts[he_origin(g, walk[0])];
  for (std::int32_t h : walk) {
    const Point& a = work.pts[he_origin(g, h)];
    const Point& b = work.pts[he_dest(g, h)];
    s += static_cast<long double>(a.x - o.x) * (b.y - o.y) - static_cast<long double>(a.y - o.y) * (b.x - o.x);
  }
  return static_cast<double>(s / 2);
}


std::size_t lowest_occurrence(const PlanarGraph& g, const WorkMesh& work,
                              const std::vector<std::int32_t>& walk) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < walk.size(); ++k) {
    const Point& p = work.pts[he_origin(g, walk[k])];
    const Point& q = work.pts[he_origin(g, walk[best])];
    if (p.x < q.x || (p.x == q.x && p.y < q.y)) best = k;
  }
  return best;
}

}  // namespace quadsplit::detail
