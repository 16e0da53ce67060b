// Even edge counts per face of a discretized curve domain.
//
// Faces are found on the final straight-line graph: its face walks (reused
// from the .poly reader's planar graph), the walks outside the domain merged
// into one "outside" node, and the outer walk of every floating piece of the
// graph (a hole, a free leader) merged into the face that contains it. Each
// free unit (piece interval) is an edge of the dual graph between the faces
// on its two sides; a spanning forest of it, cheapest change first, is fixed
// from the leaves to the outside node. A tree that does not reach the outside
// node must have an even total already, or the fixed counts are refused.

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "core/union_find.hpp"
#include "geometry/predicates.hpp"
#include "io/json_discrete.hpp"
#include "io/poly_planar.hpp"
#include "quadsplit/errors.hpp"

namespace quadsplit::detail::json {
namespace {

using detail::UnionFind;

/// Harm of changing a unit from k to k2 edges: how much further its spacing
/// moves from the wanted one, in log terms.
double harm(const Unit& u, int k2) {
  const double w = std::max(u.wanted, 1e-300);
  return std::fabs(std::log(k2 / w)) - std::fabs(std::log(u.count / w));
}

/// The better change of one edge for a unit: +1 or -1.
int best_step(const Unit& u) {
  if (u.count <= u.min_count) return +1;
  return harm(u, u.count - 1) < harm(u, u.count + 1) ? -1 : +1;
}

struct Walks {
  std::vector<int> walk_of;               ///< per half-edge
  int count = 0;
  std::vector<std::vector<int>> half_edges;  ///< per walk
};

/// Exact ray-crossing test of q against the closed walk of half-edges hs.
bool walk_contains(const poly::PlanarGraph& graph, const std::vector<int>& hs, const Point& q) {
  bool inside = false;
  for (int h : hs) {
    const Point& a = graph.point(graph.origin(h));
    const Point& b = graph.point(graph.target(h));
    if ((a.y > q.y) == (b.y > q.y)) continue;
    const int o = orient2d(a, b, q);
    if ((b.y > a.y) ? o > 0 : o < 0) inside = !inside;
  }
  return inside;
}

}  // namespace

void make_faces_even(const std::vector<DiscreteChain>& chains, const DiscreteGraph& g, std::vector<Unit>& units) {
  if (g.edges.empty()) return;
  const poly::PlanarGraph graph(g.points, g.edges);
  const poly::FaceWalks fw = poly::trace_face_walks(graph);
  const int walk_count = fw.count;
  std::vector<std::vector<int>> walk_half_edges(walk_count);
  for (int h = 0; h < graph.half_edge_count(); ++h)
    if (fw.walk_of[h] >= 0) walk_half_edges[fw.walk_of[h]].push_back(h);

  // In the domain: the left of every loop edge (loops are oriented so).
  std::vector<char> in_domain(walk_count, 1);
  for (std::size_t e = 0; e < g.edges.size(); ++e)
    if (chains[g.edge_chain[e]].loop) in_domain[fw.walk_of[2 * e + 1]] = 0;

  // Connected pieces of the graph and the walk around the outside of each.
  UnionFind pieces(static_cast<int>(g.points.size()));
  for (const auto& [a, b] : g.edges) pieces.unite(a, b);
  std::map<int, int> lowest;  // piece root -> its lowest-leftmost vertex
  for (int v = 0; v < static_cast<int>(g.points.size()); ++v) {
    if (graph.degree(v) == 0) continue;
    const int r = pieces.find(v);
    const auto it = lowest.find(r);
    const auto less = [&](int a, int b) {
      return g.points[a].x < g.points[b].x || (g.points[a].x == g.points[b].x && g.points[a].y < g.points[b].y);
    };
    if (it == lowest.end())
      lowest[r] = v;
    else if (less(v, it->second))
      it->second = v;
  }
  std::vector<char> outer_walk(walk_count, 0);
  std::vector<int> walk_piece(walk_count, -1);
  for (int w = 0; w < walk_count; ++w) walk_piece[w] = pieces.find(graph.origin(walk_half_edges[w].front()));
  std::vector<std::pair<int, int>> floating;  // (walk, probe vertex)
  for (const auto& [root, v] : lowest) {
    // Every edge at v leaves towards +x (or straight up): the outside lies
    // left of the most counter-clockwise one.
    int best = graph.first_out(v);
    for (int h = graph.ccw_next(best); h != graph.first_out(v); h = graph.ccw_next(h))
      if (orient2d(g.points[v], g.points[graph.target(best)], g.points[graph.target(h)]) > 0) best = h;
    const int w = fw.walk_of[best];
    outer_walk[w] = 1;
    if (in_domain[w]) floating.emplace_back(w, v);
  }

  // Merge each floating piece into the smallest bounded walk containing it.
  std::vector<double> area(walk_count, 0.0);
  std::vector<Point> lo(walk_count, Point{INFINITY, INFINITY}), hi(walk_count, Point{-INFINITY, -INFINITY});
  for (int w = 0; w < walk_count; ++w)
    for (int h : walk_half_edges[w]) {
      const Point& a = graph.point(graph.origin(h));
      const Point& b = graph.point(graph.target(h));
      area[w] += 0.5 * (a.x * b.y - a.y * b.x);
      lo[w] = {std::min(lo[w].x, a.x), std::min(lo[w].y, a.y)};
      hi[w] = {std::max(hi[w].x, a.x), std::max(hi[w].y, a.y)};
    }
  std::vector<int> bounded;
  for (int w = 0; w < walk_count; ++w)
    if (in_domain[w] && !outer_walk[w]) bounded.push_back(w);
  std::sort(bounded.begin(), bounded.end(), [&](int a, int b) { return std::fabs(area[a]) < std::fabs(area[b]); });
  UnionFind faces(walk_count + 1);
  const int outside = walk_count;
  for (int w = 0; w < walk_count; ++w)
    if (!in_domain[w]) faces.unite(w, outside);
  for (const auto& [w, v] : floating) {
    const Point& q = g.points[v];
    for (int b : bounded) {
      if (walk_piece[b] == walk_piece[w] || q.x < lo[b].x || q.x > hi[b].x || q.y < lo[b].y || q.y > hi[b].y) continue;
      if (walk_contains(graph, walk_half_edges[b], q)) {
        faces.unite(w, b);
        break;
      }
    }
  }
  const auto face_of_half_edge = [&](int h) { return faces.find(fw.walk_of[h]); };
  const int root = faces.find(outside);

  // Parity of every face.
  std::vector<char> odd(walk_count + 1, 0);
  for (int h = 0; h < graph.half_edge_count(); ++h) odd[face_of_half_edge(h)] ^= 1;
  odd[root] = 0;

  // Dual edges, cheapest change first: one per free unit (one edge more or
  // less), and one per pair of neighbouring units of a fixed piece (one edge
  // moved from one to the other). Each flips the parity of the faces it
  // borders; the outside node absorbs any flip.
  std::vector<int> unit_edge(units.size(), -1);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const int u = chains[g.edge_chain[e]].edge_unit[g.edge_in_chain[e]];
    if (unit_edge[u] < 0) unit_edge[u] = static_cast<int>(e);
  }
  struct Change {
    int a, b;          // faces whose parity it flips
    int unit, other;   // other >= 0: an edge moves between unit and other
    double cost;
  };
  const auto transfer_cost = [&](int from, int to) {
    if (units[from].count <= units[from].min_count) return static_cast<double>(INFINITY);
    return harm(units[from], units[from].count - 1) + harm(units[to], units[to].count + 1);
  };
  std::vector<Change> changes;
  const auto add_change = [&](std::vector<int> sides, int unit, int other, double cost) {
    // Faces flipped an odd number of times, the outside left out.
    std::sort(sides.begin(), sides.end());
    std::vector<int> flipped;
    for (std::size_t i = 0; i < sides.size();) {
      std::size_t j = i;
      while (j < sides.size() && sides[j] == sides[i]) ++j;
      if ((j - i) % 2 == 1 && sides[i] != root) flipped.push_back(sides[i]);
      i = j;
    }
    if (flipped.size() == 1) flipped.push_back(root);
    if (flipped.size() == 2 && std::isfinite(cost)) changes.push_back({flipped[0], flipped[1], unit, other, cost});
  };
  for (std::size_t u = 0; u < units.size(); ++u) {
    const int e = unit_edge[u];
    if (e < 0) continue;
    const std::vector<int> sides{face_of_half_edge(2 * e), face_of_half_edge(2 * e + 1)};
    if (!units[u].fixed) {
      add_change(sides, static_cast<int>(u), -1, harm(units[u], units[u].count + best_step(units[u])));
      continue;
    }
    const int v = units[u].next;
    if (v < 0 || unit_edge[v] < 0) continue;
    std::vector<int> both = sides;
    both.push_back(face_of_half_edge(2 * unit_edge[v]));
    both.push_back(face_of_half_edge(2 * unit_edge[v] + 1));
    // Moving edges keeps a fixed count: cheaper than nothing, dearer than any free change.
    const double cost = 1e6 + std::min(transfer_cost(static_cast<int>(u), v), transfer_cost(v, static_cast<int>(u)));
    add_change(both, static_cast<int>(u), v, cost);
  }
  std::stable_sort(changes.begin(), changes.end(), [](const Change& l, const Change& r) { return l.cost < r.cost; });
  UnionFind forest(walk_count + 1);
  std::vector<std::vector<std::pair<int, int>>> tree(walk_count + 1);  // (neighbour face, change)
  for (std::size_t c = 0; c < changes.size(); ++c) {
    const Change& ch = changes[c];
    if (!forest.unite(ch.a, ch.b)) continue;
    tree[ch.a].emplace_back(ch.b, static_cast<int>(c));
    tree[ch.b].emplace_back(ch.a, static_cast<int>(c));
  }
  const auto apply = [&](const Change& ch) {
    if (ch.other < 0) {
      units[ch.unit].count += best_step(units[ch.unit]);
      return true;
    }
    const double forward = transfer_cost(ch.unit, ch.other), backward = transfer_cost(ch.other, ch.unit);
    if (!std::isfinite(forward) && !std::isfinite(backward)) return false;
    const int from = forward <= backward ? ch.unit : ch.other;
    const int to = from == ch.unit ? ch.other : ch.unit;
    --units[from].count;
    ++units[to].count;
    return true;
  };

  // Fix each tree from its leaves; the outside node absorbs any parity.
  std::vector<char> seen(walk_count + 1, 0);
  std::vector<int> parent(walk_count + 1, -1), parent_change(walk_count + 1, -1);
  std::vector<int> starts{root};
  for (int f = 0; f <= walk_count; ++f)
    if (faces.find(f) == f && f != root) starts.push_back(f);
  for (int start : starts) {
    if (seen[start]) continue;
    std::vector<int> visit{start};
    seen[start] = 1;
    for (std::size_t k = 0; k < visit.size(); ++k)
      for (const auto& [next, c] : tree[visit[k]])
        if (!seen[next]) {
          seen[next] = 1;
          parent[next] = visit[k];
          parent_change[next] = c;
          visit.push_back(next);
        }
    for (std::size_t k = visit.size(); k-- > 1;) {
      const int f = visit[k];
      if (!odd[f] || !apply(changes[parent_change[f]])) continue;
      odd[f] = 0;
      odd[parent[f]] ^= 1;
    }
    bool left_odd = start != root && odd[start];
    for (int f : visit) left_odd = left_odd || (f != root && odd[f]);
    if (!left_odd) continue;

    // An odd part whose counts are all fixed: name its chains and counts.
    std::vector<char> in_part(walk_count + 1, 0);
    for (int f : visit) in_part[f] = start != root || odd[f];
    in_part[root] = 0;
    std::vector<long long> sides(chains.size(), 0);
    long long total = 0;
    for (int h = 0; h < graph.half_edge_count(); ++h)
      if (in_part[face_of_half_edge(h)]) {
        ++sides[g.edge_chain[h >> 1]];
        ++total;
      }
    std::string list;
    bool leaders = false;
    int first_chain = -1;
    for (std::size_t c = 0; c < chains.size(); ++c) {
      if (sides[c] == 0) continue;
      if (first_chain < 0) first_chain = static_cast<int>(c);
      leaders = leaders || !chains[c].loop;
      list += (list.empty() ? "" : ", ") + chains[c].pointer + " " + std::to_string(sides[c]);
    }
    const bool whole = std::count(in_part.begin(), in_part.end(), 1) == 1 && !leaders;
    const std::string subject = whole ? "the boundary has " + std::to_string(total) + " edges"
                                      : "a part of the domain cut off by leaders has " + std::to_string(total) +
                                            " edges (a leader edge counts on each side it bounds)";
    throw InputError(subject + " (" + list +
                         "), an odd number, and every piece's count there is fixed by \"nodes\"; an all-quad mesh "
                         "needs an even count: change one piece's \"nodes\" by one, or give a piece a \"size\" instead",
                     chains[first_chain].pointer);
  }
}

}  // namespace quadsplit::detail::json
