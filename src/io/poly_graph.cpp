#include "io/poly_graph.hpp"

#include <algorithm>
#include <tuple>

#include "geometry/predicates.hpp"
#include "io/poly_planar.hpp"

namespace quadsplit::detail::poly {
namespace {

/// Runs the three steps of decompose() and records each edge's role.
class Decomposer {
 public:
  Decomposer(const std::vector<Point>& points, const std::vector<std::pair<int, int>>& edges)
      : graph_(points, edges), edge_count_(static_cast<int>(edges.size())), on_loop_(points.size(), 0),
        is_leader_(edges.size(), 0), walked_(points.size(), 0) {}

  /// Fills result.loops and returns the leader edges' flags; stops at a pinch.
  void run(Decomposition& result);
  const std::vector<char>& leader_flags() const { return is_leader_; }
  const std::vector<char>& loop_vertex_flags() const { return on_loop_; }

 private:
  bool has_free_end(int v) const { return graph_.degree(v) > 0 && (graph_.degree(v) == 1 || on_loop_[v]); }
  void take_as_leader(int e) {
    is_leader_[e] = 1;
    graph_.remove_edge(e);
  }
  void peel_free_ends();
  void remove_bridges();
  std::vector<std::vector<int>> components() const;
  bool extract_outer_loop(const std::vector<int>& component, Decomposition& result);

  PlanarGraph graph_;
  int edge_count_;
  std::vector<char> on_loop_;
  std::vector<char> is_leader_;
  std::vector<int> peel_queue_;
  std::vector<int> walked_;  ///< == walk_stamp_ for vertices of the walk in progress
  int walk_stamp_ = 0;
};

void Decomposer::peel_free_ends() {
  while (!peel_queue_.empty()) {
    const int v = peel_queue_.back();
    peel_queue_.pop_back();
    while (has_free_end(v)) {
      const int h = graph_.first_out(v);
      const int w = graph_.target(h);
      take_as_leader(h >> 1);
      if (has_free_end(w)) peel_queue_.push_back(w);
    }
  }
}

void Decomposer::remove_bridges() {
  // Iterative Tarjan: discovery times and low links over the live edges.
  const int n = graph_.vertex_count();
  std::vector<int> discovered(n, -1), low(n, 0);
  struct Frame {
    int vertex, parent_edge, next_half_edge, left;
  };
  std::vector<Frame> stack;
  std::vector<int> bridges;
  int time = 0;
  for (int root = 0; root < n; ++root) {
    if (graph_.degree(root) == 0 || discovered[root] >= 0) continue;
    discovered[root] = low[root] = time++;
    stack.push_back({root, -1, graph_.first_out(root), graph_.degree(root)});
    while (!stack.empty()) {
      Frame& top = stack.back();
      if (top.left == 0) {
        const Frame done = top;
        stack.pop_back();
        if (!stack.empty()) {
          const int parent = stack.back().vertex;
          low[parent] = std::min(low[parent], low[done.vertex]);
          if (low[done.vertex] > discovered[parent]) bridges.push_back(done.parent_edge);
        }
        continue;
      }
      const int h = top.next_half_edge;
      top.next_half_edge = graph_.ccw_next(h);
      --top.left;
      if ((h >> 1) == top.parent_edge) continue;
      const int w = graph_.target(h);
      if (discovered[w] < 0) {
        discovered[w] = low[w] = time++;
        stack.push_back({w, h >> 1, graph_.first_out(w), graph_.degree(w)});  // invalidates `top`
      } else {
        low[top.vertex] = std::min(low[top.vertex], discovered[w]);
      }
    }
  }
  for (int e : bridges) {
    const int a = graph_.origin(2 * e), b = graph_.target(2 * e);
    take_as_leader(e);
    peel_queue_.push_back(a);
    peel_queue_.push_back(b);
  }
}

std::vector<std::vector<int>> Decomposer::components() const {
  const int n = graph_.vertex_count();
  std::vector<char> seen(n, 0);
  std::vector<std::vector<int>> result;
  for (int root = 0; root < n; ++root) {
    if (graph_.degree(root) == 0 || seen[root]) continue;
    std::vector<int> members{root};
    seen[root] = 1;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const int first = graph_.first_out(members[k]);
      int h = first;
      do {
        const int w = graph_.target(h);
        if (!seen[w]) {
          seen[w] = 1;
          members.push_back(w);
        }
        h = graph_.ccw_next(h);
      } while (h != first);
    }
    result.push_back(std::move(members));
  }
  return result;
}

bool Decomposer::extract_outer_loop(const std::vector<int>& component, Decomposition& result) {
  // The lowest-leftmost vertex touches the outer face on its west side; the
  // half-edge leaving it furthest counter-clockwise (seen from straight down)
  // has that face on its left. All its neighbours lie in the closed half-plane
  // east of it, so orient2d orders their directions.
  const auto lex_less = [&](int l, int r) {
    return std::tie(graph_.point(l).x, graph_.point(l).y) < std::tie(graph_.point(r).x, graph_.point(r).y);
  };
  const int corner = *std::min_element(component.begin(), component.end(), lex_less);
  const Point& c = graph_.point(corner);
  int start = graph_.first_out(corner);
  for (int h = graph_.ccw_next(start); h != graph_.first_out(corner); h = graph_.ccw_next(h))
    if (orient2d(c, graph_.point(graph_.target(start)), graph_.point(graph_.target(h))) > 0) start = h;

  Chain loop;
  ++walk_stamp_;
  int h = start;
  do {
    const int v = graph_.origin(h);
    if (walked_[v] == walk_stamp_) {
      result.pinch_vertex = v;
      result.pinch_degree = graph_.degree(v);
      return false;
    }
    walked_[v] = walk_stamp_;
    loop.vertices.push_back(v);
    loop.segments.push_back(h >> 1);
    h = graph_.face_next(h);
  } while (h != start && static_cast<int>(loop.segments.size()) <= edge_count_);

  for (int e : loop.segments) graph_.remove_edge(e);
  for (int v : loop.vertices) {
    on_loop_[v] = 1;
    peel_queue_.push_back(v);
  }
  result.loops.push_back(std::move(loop));
  return true;
}

void Decomposer::run(Decomposition& result) {
  for (int v = 0; v < graph_.vertex_count(); ++v)
    if (has_free_end(v)) peel_queue_.push_back(v);
  while (true) {
    peel_free_ends();
    remove_bridges();
    peel_free_ends();
    const std::vector<std::vector<int>> parts = components();
    if (parts.empty()) return;
    for (const std::vector<int>& part : parts)
      if (!extract_outer_loop(part, result)) return;
  }
}

// ---------------------------------------------------------------------------
// Leader chains.

class ChainBuilder {
 public:
  ChainBuilder(const std::vector<std::pair<int, int>>& edges, const std::vector<char>& is_leader,
               const std::vector<char>& on_loop);
  std::vector<Chain> build();

 private:
  int other_end(int e, int v) const { return edges_[e].first == v ? edges_[e].second : edges_[e].first; }
  bool is_break(int v) const { return on_loop_[v] || (start_[v + 1] - start_[v]) != 2; }
  /// Walks unused leader edges from v along e until a break vertex (or back to v).
  Chain walk(int v, int e);

  const std::vector<std::pair<int, int>>& edges_;
  const std::vector<char>& on_loop_;
  std::vector<int> start_, incident_;  // CSR: leader edges per vertex
  std::vector<char> used_;
};

ChainBuilder::ChainBuilder(const std::vector<std::pair<int, int>>& edges, const std::vector<char>& is_leader,
                           const std::vector<char>& on_loop)
    : edges_(edges), on_loop_(on_loop), start_(on_loop.size() + 1, 0), used_(edges.size(), 0) {
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (is_leader[e]) {
      ++start_[edges[e].first + 1];
      ++start_[edges[e].second + 1];
    }
  for (std::size_t v = 0; v < on_loop.size(); ++v) start_[v + 1] += start_[v];
  incident_.resize(start_.back());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (is_leader[e]) {
      incident_[fill[edges[e].first]++] = static_cast<int>(e);
      incident_[fill[edges[e].second]++] = static_cast<int>(e);
    }
}

Chain ChainBuilder::walk(int v, int e) {
  Chain chain{{v}, {}};
  int at = v;
  while (true) {
    used_[e] = 1;
    at = other_end(e, at);
    chain.vertices.push_back(at);
    chain.segments.push_back(e);
    if (at == v || is_break(at)) return chain;
    int next = -1;
    for (int k = start_[at]; k < start_[at + 1]; ++k)
      if (!used_[incident_[k]]) next = incident_[k];
    if (next < 0) return chain;
    e = next;
  }
}

std::vector<Chain> ChainBuilder::build() {
  std::vector<Chain> chains;
  const auto walk_all_from = [&](int v) {
    for (int k = start_[v]; k < start_[v + 1]; ++k)
      if (!used_[incident_[k]]) chains.push_back(walk(v, incident_[k]));
  };
  const int n = static_cast<int>(on_loop_.size());
  for (int v = 0; v < n; ++v)
    if (is_break(v)) walk_all_from(v);
  for (int v = 0; v < n; ++v) walk_all_from(v);  // what is left are closed cycles

  // Cut closed chains in two so that every leader is an open chain.
  std::vector<Chain> open;
  for (Chain& chain : chains) {
    if (chain.vertices.front() != chain.vertices.back()) {
      open.push_back(std::move(chain));
      continue;
    }
    const std::size_t middle = chain.segments.size() / 2;
    open.push_back({{chain.vertices.begin(), chain.vertices.begin() + static_cast<std::ptrdiff_t>(middle) + 1},
                    {chain.segments.begin(), chain.segments.begin() + static_cast<std::ptrdiff_t>(middle)}});
    open.push_back({{chain.vertices.begin() + static_cast<std::ptrdiff_t>(middle), chain.vertices.end()},
                    {chain.segments.begin() + static_cast<std::ptrdiff_t>(middle), chain.segments.end()}});
  }
  return open;
}

/// Rotates a loop to start at its lowest-numbered segment and orients it along
/// that segment's direction in the input.
void normalize_loop(Chain& loop, const std::vector<std::pair<int, int>>& edges) {
  const std::size_t n = loop.segments.size();
  const auto lowest = std::min_element(loop.segments.begin(), loop.segments.end()) - loop.segments.begin();
  std::rotate(loop.vertices.begin(), loop.vertices.begin() + lowest, loop.vertices.end());
  std::rotate(loop.segments.begin(), loop.segments.begin() + lowest, loop.segments.end());
  if (loop.vertices[0] == edges[loop.segments[0]].first) return;
  // Reverse: vertex k becomes the old vertex (1 - k) mod n, edge k the old edge (-k) mod n.
  Chain reversed;
  for (std::size_t k = 0; k < n; ++k) {
    reversed.vertices.push_back(loop.vertices[(n + 1 - k) % n]);
    reversed.segments.push_back(loop.segments[(n - k) % n]);
  }
  loop = std::move(reversed);
}

std::size_t lowest_segment(const Chain& chain) {
  return static_cast<std::size_t>(*std::min_element(chain.segments.begin(), chain.segments.end()));
}

void sort_by_first_segment(std::vector<Chain>& chains) {
  std::sort(chains.begin(), chains.end(),
            [](const Chain& l, const Chain& r) { return lowest_segment(l) < lowest_segment(r); });
}

}  // namespace

Decomposition decompose(const std::vector<Point>& points, const std::vector<std::pair<int, int>>& segments) {
  Decomposition result;
  Decomposer decomposer(points, segments);
  decomposer.run(result);
  if (result.pinch_vertex >= 0) return result;
  for (Chain& loop : result.loops) normalize_loop(loop, segments);
  sort_by_first_segment(result.loops);
  result.leaders = ChainBuilder(segments, decomposer.leader_flags(), decomposer.loop_vertex_flags()).build();
  sort_by_first_segment(result.leaders);
  return result;
}

}  // namespace quadsplit::detail::poly
