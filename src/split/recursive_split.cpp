#include "split/recursive_split.hpp"

#include <cmath>

#include "domain/planar_graph.hpp"
#include "geometry/convex_quad.hpp"
#include "core/line_nodes.hpp"
#include "quadsplit/errors.hpp"
#include "split/six_node.hpp"
#include "split/split_search.hpp"
#include "split/triangle_fallback.hpp"

namespace quadsplit::detail {
namespace {

constexpr int kMaxDepth = 4000;

struct Pending {
  Walk walk;
  int depth;
};

// Nodes of the line from a to b, in order from a.
std::vector<NodeId> place_line_nodes(WorkMesh& work, NodeId a, NodeId b, int m) {
  const Point pa = work.pts[a], pb = work.pts[b];
  std::vector<double> fractions, sizes;
  line_node_fractions(work, a, b, m + 1, fractions, sizes);
  std::vector<NodeId> line;
  line.reserve(m);
  for (int t = 0; t < m; ++t) {
    const double s = fractions[t];
    const NodeId v = work.add_node({pa.x + (pb.x - pa.x) * s, pa.y + (pb.y - pa.y) * s}, sizes[t], false, 4);
    work.valence[v] = 2;
    line.push_back(v);
  }
  ++work.valence[a];
  ++work.valence[b];
  return line;
}

bool resolve_six(const Walk& walk, WorkMesh& work) {
  std::array<Point, 6> p;
  for (int i = 0; i < 6; ++i) p[i] = work.pts[walk[i]];
  auto patch = resolve_six_node_loop(p, work.clearance);
  if (!patch) return false;
  std::vector<NodeId> local(walk.begin(), walk.end());
  double h = 0;
  for (NodeId v : walk) h += work.spacing[v] / 6;
  for (const Point& q : patch->new_points) local.push_back(work.add_node(q, h, false, 4));
  for (const auto& q : patch->quads) work.quads.push_back({local[q[0]], local[q[1]], local[q[2]], local[q[3]]});
  return true;
}

void fallback(const Walk& walk, WorkMesh& work, SplitStats& stats) {
  ++stats.fallbacks;
  if (!quadrangulate_by_triangles(walk, work))
    throw MeshingError("could not quadrangulate a loop of " + std::to_string(walk.size()) + " nodes",
                       "near " + describe(work.pts[walk[0]]));
}

}  // namespace

SplitStats split_all(std::vector<Walk> loops, WorkMesh& work, const MeshOptions& options, double diagonal) {
  SplitStats stats;
  std::vector<Pending> stack;
  for (auto it = loops.rbegin(); it != loops.rend(); ++it) stack.push_back({std::move(*it), 0});
  while (!stack.empty()) {
    Pending item = std::move(stack.back());
    stack.pop_back();
    const Walk& walk = item.walk;
    const int n = static_cast<int>(walk.size());
    if (n == 4) {
      if (work.good_quad(walk[0], walk[1], walk[2], walk[3]))
        work.quads.push_back({walk[0], walk[1], walk[2], walk[3]});
      else
        fallback(walk, work, stats);
      continue;
    }
    if (n == 6 && resolve_six(walk, work)) {
      ++stats.six_node;
      continue;
    }
    std::optional<SplitChoice> split;
    if (item.depth < kMaxDepth) split = find_split(walk, work, options.weights, diagonal);
    if (!split) {
      fallback(walk, work, stats);
      continue;
    }
    ++stats.splits;
    const int a = split->a, b = split->b;
    const std::vector<NodeId> line = place_line_nodes(work, walk[a], walk[b], split->m);
    Walk first(walk.begin() + a, walk.begin() + b + 1);
    first.insert(first.end(), line.rbegin(), line.rend());
    Walk second(walk.begin() + b, walk.end());
    second.insert(second.end(), walk.begin(), walk.begin() + a + 1);
    second.insert(second.end(), line.begin(), line.end());
    stack.push_back({std::move(second), item.depth + 1});
    stack.push_back({std::move(first), item.depth + 1});
  }
  return stats;
}

}  // namespace quadsplit::detail
