// Exact validity of a discretized curve domain. Every refusal names the
// chains and pieces involved as JSON pointers and the point where it happens.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <unordered_map>

#include "core/point_key.hpp"
#include "geometry/predicates.hpp"
#include "geometry/segment_grid.hpp"
#include "io/json_discrete.hpp"
#include "io/poly_nesting.hpp"
#include "io/poly_text.hpp"
#include "quadsplit/errors.hpp"

namespace quadsplit::detail::json {
namespace {

using poly::format_point;

using detail::PointKey;
using detail::PointKeyHash;
using detail::key_of;

std::string piece_pointer(const DiscreteChain& c, int piece) { return c.pointer + "/pieces/" + std::to_string(piece); }

std::string chain_role(const DiscreteChain& c) {
  if (!c.loop) return "leader " + c.pointer;
  return c.index == 0 ? "the outer boundary " + c.pointer : "hole " + c.pointer;
}

/// Piece of chain c at node k: the piece of the edge leaving it (a leader's
/// last node: the edge arriving).
int piece_at_node(const DiscreteChain& c, std::size_t k) {
  if (c.edge_piece.empty()) return 0;
  return c.edge_piece[std::min(k, c.edge_piece.size() - 1)];
}

bool is_leader_end(const DiscreteChain& c, std::size_t k) { return !c.loop && (k == 0 || k + 1 == c.nodes.size()); }

struct Occurrence {
  int chain;
  std::size_t node;
};

[[noreturn]] void fail(const std::string& pointer, const std::string& message) { throw InputError(message, pointer); }

/// Two chains (or one) share a node: allowed only where a leader ends.
void check_shared_node(const std::vector<DiscreteChain>& chains, const Occurrence& a, const Occurrence& b) {
  const DiscreteChain& ca = chains[a.chain];
  const DiscreteChain& cb = chains[b.chain];
  const Point& p = ca.nodes[a.node];
  const std::string pa = piece_pointer(ca, piece_at_node(ca, a.node));
  const std::string pb = piece_pointer(cb, piece_at_node(cb, b.node));
  if (a.chain == b.chain) {
    if (ca.loop)
      fail(pb, ca.pointer + " touches itself at " + format_point(p) + ": " + pa + " and " + pb +
                   " both pass there; a loop must be a simple closed curve, so move one of them");
    fail(pb, chain_role(ca) + " touches itself at " + format_point(p) + " (" + pa + " and " + pb +
                 "); a leader must be an open chain that does not meet itself: split it into two leaders or move a piece");
  }
  if (ca.loop && cb.loop) {
    const DiscreteChain& hole = ca.index > cb.index ? ca : cb;
    const DiscreteChain& other = ca.index > cb.index ? cb : ca;
    fail(hole.pointer, chain_role(hole) + " touches " + chain_role(other) + " at " + format_point(p) + " (" + pa +
                           " and " + pb + "); loops must not share a point: move the hole apart");
  }
  const bool a_end = is_leader_end(ca, a.node), b_end = is_leader_end(cb, b.node);
  if (ca.loop || cb.loop) {
    const DiscreteChain& leader = ca.loop ? cb : ca;
    const bool end = ca.loop ? b_end : a_end;
    if (end) return;
    fail(leader.pointer, chain_role(leader) + " touches " + chain_role(ca.loop ? ca : cb) + " at " + format_point(p) +
                             " in its middle (" + pa + ", " + pb +
                             "); a leader may meet a loop only at its ends: end it there and start a second leader");
  }
  if (a_end || b_end) return;
  fail(cb.pointer, "leaders " + ca.pointer + " and " + cb.pointer + " cross at " + format_point(p) + " (" + pa +
                       " and " + pb + "); leaders may meet only where one of them ends: split one of them there");
}

/// A point of the intersection of segments a-b and c-d (which intersect).
Point meeting_point(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double den = (b.x - a.x) * (d.y - c.y) - (b.y - a.y) * (d.x - c.x);
  if (den != 0.0) {
    const double t = ((c.x - a.x) * (d.y - c.y) - (c.y - a.y) * (d.x - c.x)) / den;
    if (std::isfinite(t)) return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
  }
  if (on_segment(c, a, b)) return c;
  if (on_segment(d, a, b)) return d;
  return on_segment(a, c, d) ? a : b;
}

[[noreturn]] void fail_crossing(const std::vector<DiscreteChain>& chains, const DiscreteGraph& g, int e, int f,
                                const Point& at, bool overlap) {
  if (g.edge_chain[e] > g.edge_chain[f] || (g.edge_chain[e] == g.edge_chain[f] && e > f)) std::swap(e, f);
  const DiscreteChain& ca = chains[g.edge_chain[e]];
  const DiscreteChain& cb = chains[g.edge_chain[f]];
  const std::string pa = piece_pointer(ca, ca.edge_piece[g.edge_in_chain[e]]);
  const std::string pb = piece_pointer(cb, cb.edge_piece[g.edge_in_chain[f]]);
  const std::string how = overlap ? " overlap" : " cross";
  const std::string near = " near " + approx_point(at);
  if (&ca == &cb) {
    if (ca.loop)
      fail(pb, ca.pointer + " intersects itself: " + (pa == pb ? pa + " crosses itself" : pa + " and " + pb + how) + near +
                   "; a loop must be a simple closed curve, so move or reshape a piece");
    fail(pb, chain_role(ca) + " intersects itself: " + (pa == pb ? pa + " crosses itself" : pa + " and " + pb + how) +
                 near + "; move or reshape a piece");
  }
  if (ca.loop && cb.loop)
    fail(cb.pointer, chain_role(cb) + " and " + chain_role(ca) + how + near + " (" + pb + " and " + pa +
                         "); a hole must lie strictly inside the outer boundary and apart from the other holes");
  if (ca.loop)
    fail(pb, chain_role(cb) + " crosses " + chain_role(ca) + near + " (" + pb + " and " + pa +
                 "); a leader must run inside the domain and may touch a loop only at its ends");
  fail(pb, "leaders " + ca.pointer + " and " + cb.pointer + how + near + " (" + pa + " and " + pb +
               "); leaders may meet only where one of them ends");
}

void check_edges(const std::vector<DiscreteChain>& chains, const DiscreteGraph& g) {
  if (g.edges.empty()) return;
  Point lo = g.points.front(), hi = lo;
  for (const Point& p : g.points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  SegmentGrid grid(lo, hi, g.edges.size());
  for (std::size_t e = 0; e < g.edges.size(); ++e)
    grid.insert(static_cast<std::int32_t>(e), g.points[g.edges[e].first], g.points[g.edges[e].second]);
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const int ia = g.edges[e].first, ib = g.edges[e].second;  // not a structured binding: clang 14 cannot capture one
    const Point &a = g.points[ia], &b = g.points[ib];
    grid.query(a, b, [&](std::int32_t f) {
      if (static_cast<std::size_t>(f) <= e) return;
      const auto [ic, id] = g.edges[f];
      const Point &c = g.points[ic], &d = g.points[id];
      const int shared = (ic == ia || id == ia) ? ia : ((ic == ib || id == ib) ? ib : -1);
      if (shared >= 0) {
        if ((ic == ia && id == ib) || (ic == ib && id == ia))
          fail_crossing(chains, g, static_cast<int>(e), f, a, true);
        // Touching at the shared node is fine; running on along a line is not.
        const Point& s = g.points[shared];
        const Point& m = g.points[shared == ia ? ib : ia];
        const Point& t = g.points[shared == ic ? id : ic];
        const double dot = (m.x - s.x) * (t.x - s.x) + (m.y - s.y) * (t.y - s.y);
        if (orient2d(s, m, t) == 0 && dot > 0.0) fail_crossing(chains, g, static_cast<int>(e), f, s, true);
        return;
      }
      if (!segments_intersect(a, b, c, d)) return;
      const bool collinear = orient2d(a, b, c) == 0 && orient2d(a, b, d) == 0;
      fail_crossing(chains, g, static_cast<int>(e), f, meeting_point(a, b, c, d), collinear);
    });
  }
}

void check_nesting(const std::vector<DiscreteChain>& chains, const DiscreteGraph& g) {
  std::vector<poly::Chain> loops;
  for (std::size_t c = 0; c < chains.size() && chains[c].loop; ++c) {
    poly::Chain chain;
    chain.vertices = g.chain_vertices[c];
    for (std::size_t k = 0; k < chain.vertices.size(); ++k) chain.segments.push_back(g.chain_first_edge[c] + static_cast<int>(k));
    loops.push_back(std::move(chain));
  }
  poly::LoopLocator locator(g.points, loops);
  for (std::size_t h = 1; h < loops.size(); ++h) {
    const auto where = locator.locate(g.points[loops[h].vertices.front()], static_cast<int>(h));
    const bool in_outer = std::find(where.inside.begin(), where.inside.end(), 0) != where.inside.end();
    if (!in_outer)
      fail(chains[h].pointer, chain_role(chains[h]) + " lies outside the outer boundary " + chains[0].pointer +
                                  "; every loop after the first is a hole and must lie inside the first");
    for (int other : where.inside)
      if (other != 0)
        fail(chains[h].pointer, chain_role(chains[h]) + " lies inside " + chain_role(chains[other]) +
                                    "; holes must not nest or overlap: remove one or move it out");
  }
  // Loop nodes, to find a probe point of each leader off every loop.
  std::vector<char> on_loop(g.points.size(), 0);
  for (const poly::Chain& loop : loops)
    for (int v : loop.vertices) on_loop[v] = 1;
  for (std::size_t c = loops.size(); c < chains.size(); ++c) {
    const std::vector<int>& vs = g.chain_vertices[c];
    const auto free_vertex = std::find_if(vs.begin(), vs.end(), [&](int v) { return !on_loop[v]; });
    Point probe;
    if (free_vertex != vs.end()) {
      probe = g.points[*free_vertex];
    } else {
      const Point &a = g.points[vs[0]], &b = g.points[vs[1]];
      probe = {a.x + 0.5 * (b.x - a.x), a.y + 0.5 * (b.y - a.y)};
    }
    const auto where = locator.locate(probe);
    if (where.on_segment >= 0) continue;  // cannot happen after the edge checks
    const bool in_outer = std::find(where.inside.begin(), where.inside.end(), 0) != where.inside.end();
    if (!in_outer)
      fail(chains[c].pointer, chain_role(chains[c]) + " lies outside the outer boundary " + chains[0].pointer +
                                  " near " + approx_point(probe) + "; leaders must run inside the domain");
    for (int other : where.inside)
      if (other != 0)
        fail(chains[c].pointer, chain_role(chains[c]) + " lies inside " + chain_role(chains[other]) + " near " +
                                    format_point(probe) + "; leaders must run inside the domain, not in a hole");
  }
}

}  // namespace

std::string approx(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string approx_point(const Point& p) {
  // Built by appending: GCC 12 reports a false -Wrestrict for "(" + string.
  std::string text("(");
  text.append(approx(p.x)).append(", ").append(approx(p.y)).push_back(')');
  return text;
}

DiscreteGraph build_discrete_graph(const std::vector<DiscreteChain>& chains) {
  DiscreteGraph g;
  std::unordered_map<PointKey, int, PointKeyHash> index;
  std::size_t total = 0;
  for (const DiscreteChain& c : chains) total += c.nodes.size();
  index.reserve(total);
  g.points.reserve(total);
  g.chain_vertices.resize(chains.size());
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const DiscreteChain& chain = chains[c];
    std::vector<int>& ids = g.chain_vertices[c];
    ids.reserve(chain.nodes.size());
    for (const Point& p : chain.nodes) {
      const auto [it, inserted] = index.try_emplace(key_of(p), static_cast<int>(g.points.size()));
      if (inserted) g.points.push_back(p);
      ids.push_back(it->second);
    }
    g.chain_first_edge.push_back(static_cast<int>(g.edges.size()));
    const std::size_t n = ids.size();
    const std::size_t edges = chain.loop ? n : n - 1;
    for (std::size_t k = 0; k < edges; ++k) {
      g.edges.emplace_back(ids[k], ids[(k + 1) % n]);
      g.edge_chain.push_back(static_cast<int>(c));
      g.edge_in_chain.push_back(static_cast<int>(k));
    }
  }
  return g;
}

void check_discrete_geometry(const std::vector<DiscreteChain>& chains, const DiscreteGraph& g) {
  // Zero-length edges (a spline or arc folding onto itself at a node).
  for (std::size_t e = 0; e < g.edges.size(); ++e)
    if (g.edges[e].first == g.edges[e].second) {
      const DiscreteChain& c = chains[g.edge_chain[e]];
      fail(piece_pointer(c, c.edge_piece[g.edge_in_chain[e]]),
           "two consecutive nodes of this piece coincide at " + format_point(g.points[g.edges[e].first]) +
               "; the piece is too short for its node count or folds back on itself: give fewer nodes or a larger size");
    }
  // Nodes shared by chains, or twice by one chain: every pair at such a node.
  std::vector<int> uses(g.points.size(), 0);
  for (const std::vector<int>& ids : g.chain_vertices)
    for (int v : ids) ++uses[v];
  std::unordered_map<int, std::vector<Occurrence>> shared;
  for (std::size_t c = 0; c < chains.size(); ++c)
    for (std::size_t k = 0; k < g.chain_vertices[c].size(); ++k) {
      const int v = g.chain_vertices[c][k];
      if (uses[v] < 2) continue;
      std::vector<Occurrence>& seen = shared[v];
      const Occurrence here{static_cast<int>(c), k};
      for (const Occurrence& before : seen) check_shared_node(chains, before, here);
      seen.push_back(here);
    }
  check_edges(chains, g);
  check_nesting(chains, g);
}

}  // namespace quadsplit::detail::json
