// Building and validating the planar graph of a Domain.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

#include "core/point_key.hpp"
#include "domain/planar_graph.hpp"
#include "geometry/predicates.hpp"
#include "geometry/segment_grid.hpp"
#include "quadsplit/errors.hpp"

namespace quadsplit::detail {

std::string describe(const Point& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.17g, %.17g)", p.x, p.y);
  return buf;
}

namespace {

class NodeIndex {
 public:
  explicit NodeIndex(WorkMesh& work) : work_(work) {}
  NodeId get(const Point& p) {
    auto [it, inserted] = map_.try_emplace(key_of(p), static_cast<NodeId>(work_.size()));
    if (inserted) work_.add_node(p, 0.0, true, 4);
    return it->second;
  }

 private:
  WorkMesh& work_;
  std::unordered_map<PointKey, NodeId, PointKeyHash> map_;
};

std::string loop_where(std::size_t loop, std::size_t node) {
  return "loop " + std::to_string(loop + 1) + ", node " + std::to_string(node + 1);
}
std::string leader_where(std::size_t leader, std::size_t node) {
  return "leader " + std::to_string(leader + 1) + ", node " + std::to_string(node + 1);
}

void check_finite(const Point& p, const std::string& where) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y))
    throw InputError("coordinate is not a finite number; give finite x and y", where);
}

int tag_at(const std::vector<int>& tags, std::size_t k) { return k < tags.size() ? tags[k] : 0; }

// Orientation of a simple loop, exactly: the turn at its lexicographically
// smallest vertex.
int loop_orientation(const std::vector<NodeId>& ids, const WorkMesh& work) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < ids.size(); ++k) {
    const Point& p = work.pts[ids[k]];
    const Point& q = work.pts[ids[best]];
    if (p.x < q.x || (p.x == q.x && p.y < q.y)) best = k;
  }
  const std::size_t n = ids.size();
  const Point& a = work.pts[ids[(best + n - 1) % n]];
  const Point& b = work.pts[ids[best]];
  const Point& c = work.pts[ids[(best + 1) % n]];
  return orient2d(a, b, c);
}

bool point_in_polygon(const std::vector<NodeId>& ids, const WorkMesh& work, const Point& q) {
  bool inside = false;
  const std::size_t n = ids.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = work.pts[ids[k]];
    const Point& b = work.pts[ids[(k + 1) % n]];
    if ((a.y > q.y) != (b.y > q.y)) {
      const int o = orient2d(a, b, q);
      if ((b.y > a.y) ? o > 0 : o < 0) inside = !inside;
    }
  }
  return inside;
}

void check_crossings(const PlanarGraph& g, const WorkMesh& work) {
  SegmentGrid grid(g.lo, g.hi, g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e)
    grid.insert(static_cast<std::int32_t>(e), work.pts[g.edges[e].a], work.pts[g.edges[e].b]);
  auto what = [&](const GraphEdge& e) {
    return e.kind == EdgeKind::Loop ? "loop " + std::to_string(e.loop + 1) : std::string("a leader");
  };
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const GraphEdge& ea = g.edges[e];
    const Point& a = work.pts[ea.a];
    const Point& b = work.pts[ea.b];
    grid.query_box(Point{std::min(a.x, b.x), std::min(a.y, b.y)},
                   Point{std::max(a.x, b.x), std::max(a.y, b.y)}, [&](std::int32_t f) {
      if (static_cast<std::size_t>(f) <= e) return;
      const GraphEdge& eb = g.edges[f];
      const Point& c = work.pts[eb.a];
      const Point& d = work.pts[eb.b];
      const bool share_a = eb.a == ea.a || eb.b == ea.a;
      const bool share_b = eb.a == ea.b || eb.b == ea.b;
      if (share_a || share_b) {
        // Touching at the shared node is fine; overlapping along a line is not.
        const NodeId shared = share_a ? ea.a : ea.b;
        const NodeId mine = share_a ? ea.b : ea.a;
        const NodeId theirs = eb.a == shared ? eb.b : eb.a;
        const Point& s = work.pts[shared];
        const Point& m = work.pts[mine];
        const Point& t = work.pts[theirs];
        const double dot = (m.x - s.x) * (t.x - s.x) + (m.y - s.y) * (t.y - s.y);
        if (orient2d(s, m, t) == 0 && dot > 0.0)
          throw InputError("edges of " + what(ea) + " and " + what(eb) + " overlap along a line from " +
                               describe(s) + "; remove one of them",
                           "");
        return;
      }
      if (segments_intersect(a, b, c, d)) {
        std::string where = describe(a) + "-" + describe(b) + " and " + describe(c) + "-" + describe(d);
        const bool same_loop = ea.kind == EdgeKind::Loop && eb.kind == EdgeKind::Loop && ea.loop == eb.loop;
        throw InputError((same_loop ? "loop " + std::to_string(ea.loop + 1) + " intersects itself"
                                    : what(ea) + " crosses or touches " + what(eb)) +
                             " at edges " + where + "; boundaries and leaders may only meet at shared nodes",
                         "");
      }
    });
  }
}

}  // namespace

PlanarGraph build_planar_graph(const Domain& domain, WorkMesh& work) {
  PlanarGraph g;
  NodeIndex index(work);
  if (domain.loops.empty()) throw InputError("the domain has no boundary loop; give at least one closed loop", "");
  std::vector<std::vector<NodeId>> loop_ids(domain.loops.size());
  std::vector<std::int32_t> loop_of_node;
  for (std::size_t l = 0; l < domain.loops.size(); ++l) {
    const Loop& loop = domain.loops[l];
    auto& ids = loop_ids[l];
    for (std::size_t k = 0; k < loop.nodes.size(); ++k) {
      check_finite(loop.nodes[k], loop_where(l, k));
      ids.push_back(index.get(loop.nodes[k]));
    }
    // A closing node equal to the first is tolerated and dropped.
    if (ids.size() > 1 && ids.front() == ids.back()) ids.pop_back();
    if (ids.size() < 3)
      throw InputError("a loop needs at least 3 distinct nodes, this one has " + std::to_string(ids.size()),
                       "loop " + std::to_string(l + 1));
    loop_of_node.resize(work.size(), -1);
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const NodeId v = ids[k];
      if (ids[(k + 1) % ids.size()] == v)
        throw InputError("zero-length edge: node repeated; remove the duplicate", loop_where(l, k));
      if (loop_of_node[v] == static_cast<std::int32_t>(l))
        throw InputError("loop touches itself at " + describe(work.pts[v]) + "; loops must be simple",
                         loop_where(l, k));
      if (loop_of_node[v] >= 0)
        throw InputError("loops " + std::to_string(loop_of_node[v] + 1) + " and " + std::to_string(l + 1) +
                             " touch at " + describe(work.pts[v]) + "; separate them",
                         loop_where(l, k));
      loop_of_node[v] = static_cast<std::int32_t>(l);
    }
    for (std::size_t k = 0; k < ids.size(); ++k)
      g.edges.push_back({ids[k], ids[(k + 1) % ids.size()], tag_at(loop.edge_tags, k), EdgeKind::Loop,
                         static_cast<std::int32_t>(l)});
  }
  for (std::size_t l = 0; l < domain.leaders.size(); ++l) {
    const Leader& leader = domain.leaders[l];
    if (leader.nodes.size() < 2)
      throw InputError("a leader needs at least 2 nodes", "leader " + std::to_string(l + 1));
    NodeId prev = -1;
    for (std::size_t k = 0; k < leader.nodes.size(); ++k) {
      check_finite(leader.nodes[k], leader_where(l, k));
      const NodeId v = index.get(leader.nodes[k]);
      if (k > 0) {
        if (v == prev) throw InputError("zero-length leader edge: node repeated", leader_where(l, k));
        g.edges.push_back({prev, v, tag_at(leader.edge_tags, k - 1), EdgeKind::Leader, -1});
      }
      prev = v;
    }
  }
  // Duplicate edges.
  {
    std::unordered_set<std::uint64_t> seen;
    seen.reserve(g.edges.size() * 2);
    for (const GraphEdge& e : g.edges) {
      const auto lo = static_cast<std::uint64_t>(std::min(e.a, e.b));
      const auto hi = static_cast<std::uint64_t>(std::max(e.a, e.b));
      if (!seen.insert(lo << 32 | hi).second)
        throw InputError("the edge " + describe(work.pts[e.a]) + "-" + describe(work.pts[e.b]) +
                             " is given twice; remove the duplicate",
                         "");
    }
  }
  g.lo = g.hi = work.pts[0];
  for (const Point& p : work.pts) {
    g.lo = {std::min(g.lo.x, p.x), std::min(g.lo.y, p.y)};
    g.hi = {std::max(g.hi.x, p.x), std::max(g.hi.y, p.y)};
  }
  check_crossings(g, work);

  // Orientation and nesting depth of each loop (loops are now known to be
  // simple and disjoint, so one node decides containment).
  const std::size_t nl = loop_ids.size();
  g.loop_ccw.resize(nl);
  g.loop_depth.assign(nl, 0);
  std::vector<std::array<double, 4>> box(nl);
  for (std::size_t l = 0; l < nl; ++l) {
    g.loop_ccw[l] = loop_orientation(loop_ids[l], work) > 0 ? 1 : -1;
    box[l] = {work.pts[loop_ids[l][0]].x, work.pts[loop_ids[l][0]].y, work.pts[loop_ids[l][0]].x,
              work.pts[loop_ids[l][0]].y};
    for (NodeId v : loop_ids[l]) {
      box[l][0] = std::min(box[l][0], work.pts[v].x);
      box[l][1] = std::min(box[l][1], work.pts[v].y);
      box[l][2] = std::max(box[l][2], work.pts[v].x);
      box[l][3] = std::max(box[l][3], work.pts[v].y);
    }
  }
  for (std::size_t l = 0; l < nl; ++l) {
    const Point& q = work.pts[loop_ids[l][0]];
    for (std::size_t o = 0; o < nl; ++o) {
      if (o == l) continue;
      if (q.x < box[o][0] || q.x > box[o][2] || q.y < box[o][1] || q.y > box[o][3]) continue;
      if (point_in_polygon(loop_ids[o], work, q)) ++g.loop_depth[l];
    }
  }
  // Per-node spacing: mean length of the input edges at the node.
  std::vector<int> degree(work.size(), 0);
  for (const GraphEdge& e : g.edges) {
    const double len = std::hypot(work.pts[e.b].x - work.pts[e.a].x, work.pts[e.b].y - work.pts[e.a].y);
    work.spacing[e.a] += len;
    work.spacing[e.b] += len;
    ++degree[e.a];
    ++degree[e.b];
  }
  for (std::size_t v = 0; v < work.size(); ++v) {
    work.spacing[v] = degree[v] ? work.spacing[v] / degree[v] : 0.0;
    work.valence[v] = degree[v];
  }
  return g;
}

}  // namespace quadsplit::detail
