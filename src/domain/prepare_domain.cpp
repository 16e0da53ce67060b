#include "domain/prepare_domain.hpp"

#include <cmath>

#include "domain/planar_graph.hpp"
#include "quadsplit/errors.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Interior angle of a walk at the occurrence a -> p -> b, in (0, 2pi].
double wedge_angle(const Point& a, const Point& p, const Point& b) {
  double t = std::atan2(a.y - p.y, a.x - p.x) - std::atan2(b.y - p.y, b.x - p.x);
  while (t <= 0) t += 2 * kPi;
  while (t > 2 * kPi) t -= 2 * kPi;
  return t;
}

// Elements a regular mesh puts at a boundary corner of angle theta.
int ideal_elements(double theta) {
  if (theta < 0.75 * kPi) return 1;
  if (theta < 1.25 * kPi) return 2;
  if (theta < 1.75 * kPi) return 3;
  return 4;
}

}  // namespace

PreparedDomain prepare_domain(const Domain& domain, WorkMesh& work, int threads) {
  for (std::size_t k = 0; k < domain.size_sources.size(); ++k) {
    const SizeSource& s = domain.size_sources[k];
    const std::string where = "size source " + std::to_string(k + 1);
    if (!std::isfinite(s.at.x) || !std::isfinite(s.at.y)) throw InputError("position is not finite", where);
    if (!(s.size > 0.0) || !std::isfinite(s.size)) throw InputError("size must be a finite number > 0", where);
    if (!(s.growth >= 1.0) || !std::isfinite(s.growth)) throw InputError("growth must be a finite number >= 1", where);
  }
  work.size_sources = domain.size_sources;
  PlanarGraph g = build_planar_graph(domain, work);
  FaceWalks fw = trace_face_walks(g, work);
  FaceClasses fc = classify_faces(g, work, fw, domain.hole_points);
  const std::size_t input_edges = g.edges.size();
  bridge_inner_walks(g, work, fw, fc, threads);
  if (g.edges.size() != input_edges) {
    fw = trace_face_walks(g, work);
    fc = classify_faces(g, work, fw, {});
  }

  PreparedDomain out;
  out.diagonal = std::hypot(g.hi.x - g.lo.x, g.hi.y - g.lo.y);
  // Tolerant checkers call a node within 1e-9 of the diagonal of an edge
  // "hanging": keep new quads well clear of that (smoothing and the
  // fallback's collars can halve a clearance or more).
  work.clearance = 2e-8 * out.diagonal;
  std::vector<double> angle_sum(work.size(), 0.0);
  std::vector<std::uint8_t> on_loop(work.size(), 0);
  for (const GraphEdge& e : g.edges)
    if (e.kind == EdgeKind::Loop) on_loop[e.a] = on_loop[e.b] = 1;
  long double area = 0;
  for (std::size_t w = 0; w < fw.walks.size(); ++w) {
    if (!fc.in_domain[w]) continue;
    if (fc.inner[w])
      throw MeshingError("a face still has a hole after bridging", describe(work.pts[he_origin(g, fw.walks[w][0])]));
    const auto& hw = fw.walks[w];
    Walk walk;
    walk.reserve(hw.size());
    for (std::int32_t h : hw) walk.push_back(he_origin(g, h));
    if (walk.size() % 2 != 0) {
      std::size_t loop_edges = 0, leader_edges = 0;
      for (std::int32_t h : hw) {
        loop_edges += g.edges[h >> 1].kind == EdgeKind::Loop;
        leader_edges += g.edges[h >> 1].kind == EdgeKind::Leader;
      }
      throw InputError("the region whose boundary passes " + describe(work.pts[walk[0]]) + " has " +
                           std::to_string(walk.size()) + " boundary edges (" + std::to_string(loop_edges) +
                           " on loops, " + std::to_string(leader_edges) +
                           " on leaders: a leader edge counts once for each side of it in the region), an odd "
                           "number; an all-quad mesh needs an even count: add or remove one node on its "
                           "boundary or on a leader that cuts it (or subdivide with --size)",
                       "");
    }
    const std::size_t n = walk.size();
    for (std::size_t k = 0; k < n; ++k)
      angle_sum[walk[k]] += wedge_angle(work.pts[walk[(k + n - 1) % n]], work.pts[walk[k]], work.pts[walk[(k + 1) % n]]);
    area += walk_area(g, work, hw);
    out.loops.push_back(std::move(walk));
  }
  for (std::size_t v = 0; v < work.size(); ++v)
    if (on_loop[v]) work.ideal_valence[v] = static_cast<std::int8_t>(ideal_elements(angle_sum[v]) + 1);
  out.area = static_cast<double>(area);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const GraphEdge& ge = g.edges[e];
    if (ge.kind == EdgeKind::Loop) {
      const bool forward = fc.in_domain[fw.walk_of[2 * e]] != 0;
      out.boundary_edges.push_back(forward ? TaggedEdge{ge.a, ge.b, ge.tag} : TaggedEdge{ge.b, ge.a, ge.tag});
    } else if (ge.kind == EdgeKind::Leader) {
      out.leader_edges.push_back({ge.a, ge.b, ge.tag});
    }
  }
  if (out.loops.empty()) throw InputError("the domain encloses no region to mesh", "");
  return out;
}

}  // namespace quadsplit::detail
