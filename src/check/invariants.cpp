// check_mesh: the invariants every mesh must satisfy, checked exactly and in
// O(n log n) for n quads (sorted edge table, uniform node grid).

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "check/domain_area.hpp"
#include "check/edge_table.hpp"
#include "check/node_grid.hpp"
#include "check/problem_log.hpp"
#include "core/work_mesh.hpp"
#include "geometry/predicates.hpp"
#include "quadsplit/check.hpp"

namespace quadsplit {
namespace {

using detail::on_segment;
using detail::orient2d;
using detail::checking::CompensatedSum;
using detail::checking::EdgeRecord;
using detail::checking::EdgeTable;
using detail::checking::NodeGrid;
using detail::checking::ProblemLog;

constexpr double kAreaTolerance = 1e-9;  // relative

// ---- message text ---------------------------------------------------------

std::string number(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string point_text(const Point& p) {
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "(" + std::string.
  std::string text(1, '(');
  text += number(p.x);
  text += ", ";
  text += number(p.y);
  text += ')';
  return text;
}

std::string node_text(const QuadMesh& mesh, std::int32_t i) {
  return "node " + std::to_string(i) + " " + point_text(mesh.nodes[i]);
}

std::string quad_text(const QuadMesh& mesh, std::size_t q) {
  const auto& quad = mesh.quads[q];
  return "quad " + std::to_string(q) + " [" + std::to_string(quad[0]) + " " + std::to_string(quad[1]) + " " +
         std::to_string(quad[2]) + " " + std::to_string(quad[3]) + "]";
}

std::string edge_text(std::int32_t a, std::int32_t b) {
  return "edge " + std::to_string(a) + "-" + std::to_string(b);
}

// ---- helpers --------------------------------------------------------------

bool valid_index(const QuadMesh& mesh, std::int32_t i) {
  return i >= 0 && static_cast<std::size_t>(i) < mesh.nodes.size();
}

bool finite(const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

bool coordinate_less(const Point& p, const Point& q) { return p.x != q.x ? p.x < q.x : p.y < q.y; }

/// Twice the signed area of a quad: the shoelace formula for four corners
/// reduces to the cross product of the diagonals.
double twice_quad_area(const QuadMesh& mesh, std::size_t q) {
  const auto& quad = mesh.quads[q];
  const Point& p0 = mesh.nodes[quad[0]];
  const Point& p1 = mesh.nodes[quad[1]];
  const Point& p2 = mesh.nodes[quad[2]];
  const Point& p3 = mesh.nodes[quad[3]];
  return (p2.x - p0.x) * (p3.y - p1.y) - (p2.y - p0.y) * (p3.x - p1.x);
}

/// What the mesh-only checks learn and the domain checks reuse.
struct MeshFacts {
  std::vector<bool> usable_quad;            ///< four distinct valid indices, finite corners
  std::vector<std::uint64_t> nodes_by_hash;  ///< finite nodes by coordinate hash (nodes_by_coordinate_hash)
  std::optional<EdgeTable> edges;
};

// ---- checks of the mesh alone ---------------------------------------------

void check_node_coordinates(const QuadMesh& mesh, ProblemLog& log) {
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    if (!finite(mesh.nodes[i])) log.add("non-finite node", node_text(mesh, static_cast<std::int32_t>(i)));
  }
}

/// Marks the quads whose geometry can be checked: four distinct valid node
/// indices with finite coordinates. Reports the others.
std::vector<bool> check_quad_nodes(const QuadMesh& mesh, ProblemLog& log) {
  std::vector<bool> usable(mesh.quads.size(), false);
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    const auto& quad = mesh.quads[q];
    if (!std::all_of(quad.begin(), quad.end(), [&](std::int32_t i) { return valid_index(mesh, i); })) {
      log.add("invalid node index", quad_text(mesh, q));
      continue;
    }
    const bool distinct = quad[0] != quad[1] && quad[0] != quad[2] && quad[0] != quad[3] && quad[1] != quad[2] &&
                          quad[1] != quad[3] && quad[2] != quad[3];
    if (!distinct) {
      log.add("repeated node in quad", quad_text(mesh, q));
      continue;
    }
    usable[q] = std::all_of(quad.begin(), quad.end(), [&](std::int32_t i) { return finite(mesh.nodes[i]); });
  }
  return usable;
}

/// Every corner must turn strictly left: orient2d(prev, corner, next) > 0.
void check_corners(const QuadMesh& mesh, const std::vector<bool>& usable, ProblemLog& log) {
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    if (!usable[q]) continue;
    const auto& quad = mesh.quads[q];
    int right_turns = 0;
    int straight = 0;
    std::string corners;
    for (std::size_t k = 0; k < 4; ++k) {
      const int o = orient2d(mesh.nodes[quad[(k + 3) % 4]], mesh.nodes[quad[k]], mesh.nodes[quad[(k + 1) % 4]]);
      if (o > 0) continue;
      (o < 0 ? right_turns : straight)++;
      corners += ' ';
      corners += std::to_string(k);
    }
    if (right_turns == 4) {
      log.add("clockwise quad", quad_text(mesh, q));
    } else if (right_turns > 0) {
      log.add("non-convex quad", quad_text(mesh, q) + ", corners" + corners);
    } else if (straight > 0) {
      log.add("degenerate corner", quad_text(mesh, q) + ", corners" + corners + " (0 or 180 degrees)");
    }
  }
}

/// Conformity of quad sides: an edge is in one quad, or in two that run it in
/// opposite directions.
void check_edge_uses(const EdgeTable& edges, ProblemLog& log) {
  for (const EdgeRecord& e : edges.edges()) {
    if (e.uses > 2) {
      log.add("edge in more than two quads", edge_text(e.lo, e.hi) + " is in " + std::to_string(e.uses) + " quads");
    } else if (e.uses == 2 && e.forward != 1) {
      log.add("edge used twice in the same direction",
              edge_text(e.lo, e.hi) + " (quad " + std::to_string(e.first_quad) + " and another)");
    }
  }
}

/// No node may lie on a mesh edge it does not end: exact on_segment on the
/// nodes a uniform grid finds near each edge.
void check_hanging_nodes(const QuadMesh& mesh, const EdgeTable& edges, ProblemLog& log) {
  const NodeGrid grid(mesh.nodes);
  for (const EdgeRecord& e : edges.edges()) {
    const Point& a = mesh.nodes[e.lo];
    const Point& b = mesh.nodes[e.hi];
    const double x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x);
    const double y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
    grid.for_each_near_segment(a, b, [&](std::int32_t i) {
      const Point& p = mesh.nodes[i];
      // on_segment's own box test first: most nodes the grid finds are
      // outside the box, and then no exact orientation is needed.
      const bool in_box = x0 <= p.x && p.x <= x1 && y0 <= p.y && p.y <= y1;
      if (in_box && i != e.lo && i != e.hi && on_segment(p, a, b)) {
        log.add("hanging node", node_text(mesh, i) + " lies on " + edge_text(e.lo, e.hi));
      }
    });
  }
}

void check_unused_nodes(const QuadMesh& mesh, ProblemLog& log) {
  std::vector<bool> used(mesh.nodes.size(), false);
  for (const auto& quad : mesh.quads) {
    for (std::int32_t i : quad) {
      if (valid_index(mesh, i)) used[static_cast<std::size_t>(i)] = true;
    }
  }
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (!used[i]) log.add("unused node", node_text(mesh, static_cast<std::int32_t>(i)));
  }
}

// Finite nodes as (hash of the coordinates << 32 | node), sorted: nodes of
// equal coordinates are neighbours (in node order), found in linear time by
// a stable LSD radix sort of the 32-bit hash in two 16-bit digits. Far less
// memory traffic than sorting by (x, y) itself, which needs 8 such passes
// over 24-byte items.
std::uint32_t coordinate_hash(const Point& p) {
  std::uint64_t x, y;
  const double px = p.x == 0.0 ? 0.0 : p.x, py = p.y == 0.0 ? 0.0 : p.y;  // -0 == +0
  std::memcpy(&x, &px, sizeof x);
  std::memcpy(&y, &py, sizeof y);
  std::uint64_t h = (x * 0x9E3779B97F4A7C15ull) ^ (y + 0x632BE59BD9B4E019ull + (x >> 29));
  h ^= h >> 32;
  h *= 0xD6E8FEB86659FD93ull;
  h ^= h >> 32;
  h *= 0xD6E8FEB86659FD93ull;
  return static_cast<std::uint32_t>(h >> 32);
}

std::vector<std::uint64_t> nodes_by_coordinate_hash(const QuadMesh& mesh) {
  std::vector<std::uint64_t> items, spare;
  items.reserve(mesh.nodes.size());
  detail::hint_huge_pages(items);
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const Point& p = mesh.nodes[i];
    if (finite(p)) items.push_back((std::uint64_t{coordinate_hash(p)} << 32) | static_cast<std::uint32_t>(i));
  }
  spare.reserve(items.size());
  detail::hint_huge_pages(spare);
  spare.resize(items.size());
  std::vector<std::uint32_t> count(std::size_t{1} << 16);
  for (int shift : {32, 48}) {
    auto digit = [&](std::uint64_t it) { return static_cast<std::size_t>((it >> shift) & 0xffffu); };
    std::fill(count.begin(), count.end(), 0u);
    for (std::uint64_t it : items) ++count[digit(it)];
    std::uint32_t sum = 0;
    for (std::uint32_t& c : count) {
      const std::uint32_t here = c;
      c = sum;
      sum += here;
    }
    for (std::uint64_t it : items) spare[count[digit(it)]++] = it;
    items.swap(spare);
  }
  return items;
}

std::int32_t item_node(std::uint64_t item) { return static_cast<std::int32_t>(item & 0xffffffffu); }
std::uint32_t item_hash(std::uint64_t item) { return static_cast<std::uint32_t>(item >> 32); }

void check_duplicate_nodes(const QuadMesh& mesh, const std::vector<std::uint64_t>& by_hash, ProblemLog& log) {
  std::vector<std::int32_t> run;
  for (std::size_t k = 0; k < by_hash.size();) {
    std::size_t end = k + 1;
    while (end < by_hash.size() && item_hash(by_hash[end]) == item_hash(by_hash[k])) ++end;
    if (end - k > 1) {
      // Equal hashes: equal coordinates (or a rare collision) in node order.
      run.clear();
      for (std::size_t i = k; i < end; ++i) run.push_back(item_node(by_hash[i]));
      std::stable_sort(run.begin(), run.end(),
                       [&](std::int32_t a, std::int32_t b) { return coordinate_less(mesh.nodes[a], mesh.nodes[b]); });
      for (std::size_t i = 1; i < run.size(); ++i)
        if (mesh.nodes[run[i - 1]] == mesh.nodes[run[i]])
          log.add("duplicate node coordinates", node_text(mesh, run[i]) + " equals node " + std::to_string(run[i - 1]));
    }
    k = end;
  }
}

/// The record of listed edge a-b, or nullopt after reporting why there is none.
std::optional<std::size_t> find_listed_edge(const QuadMesh& mesh, const EdgeTable& edges, const TaggedEdge& edge,
                                            const std::string& what, ProblemLog& log) {
  if (!valid_index(mesh, edge.a) || !valid_index(mesh, edge.b) || edge.a == edge.b) {
    log.add("invalid " + what, edge_text(edge.a, edge.b));
    return std::nullopt;
  }
  const auto found = edges.find(edge.a, edge.b);
  if (!found) log.add(what + " not a mesh edge", edge_text(edge.a, edge.b));
  return found;
}

/// boundary_edges must be exactly the edges of one quad, each listed once and
/// in its quad's direction (domain on the left).
void check_boundary_edges(const QuadMesh& mesh, const EdgeTable& edges, ProblemLog& log) {
  std::vector<int> listed(edges.edges().size(), 0);
  for (const TaggedEdge& edge : mesh.boundary_edges) {
    const auto found = find_listed_edge(mesh, edges, edge, "boundary edge", log);
    if (!found) continue;
    const EdgeRecord& e = edges.edges()[*found];
    if (e.uses != 1) {
      log.add("boundary edge inside the mesh", edge_text(edge.a, edge.b) + " is in " + std::to_string(e.uses) + " quads");
      continue;
    }
    if (e.single_from() != edge.a) {
      log.add("boundary edge against its quad", edge_text(edge.a, edge.b) + " runs backwards in quad " +
                                                     std::to_string(e.first_quad) + " (domain on its right)");
    }
    if (++listed[*found] == 2) log.add("boundary edge listed twice", edge_text(edge.a, edge.b));
  }
  for (std::size_t k = 0; k < listed.size(); ++k) {
    const EdgeRecord& e = edges.edges()[k];
    if (e.uses == 1 && listed[k] == 0) {
      log.add("unlisted boundary edge",
              edge_text(e.single_from(), e.single_to()) + " of quad " + std::to_string(e.first_quad));
    }
  }
}

void check_leader_edges(const QuadMesh& mesh, const EdgeTable& edges, ProblemLog& log) {
  for (const TaggedEdge& edge : mesh.leader_edges) {
    const auto found = find_listed_edge(mesh, edges, edge, "leader edge", log);
    if (found && edges.edges()[*found].uses != 2) {
      log.add("leader edge not between two quads", edge_text(edge.a, edge.b));
    }
  }
}

MeshFacts check_mesh_alone(const QuadMesh& mesh, ProblemLog& log) {
  MeshFacts facts;
  check_node_coordinates(mesh, log);
  facts.usable_quad = check_quad_nodes(mesh, log);
  check_corners(mesh, facts.usable_quad, log);
  facts.edges.emplace(mesh, facts.usable_quad);
  check_edge_uses(*facts.edges, log);
  check_hanging_nodes(mesh, *facts.edges, log);
  check_unused_nodes(mesh, log);
  facts.nodes_by_hash = nodes_by_coordinate_hash(mesh);
  check_duplicate_nodes(mesh, facts.nodes_by_hash, log);
  check_boundary_edges(mesh, *facts.edges, log);
  check_leader_edges(mesh, *facts.edges, log);
  return facts;
}

// ---- checks against the domain --------------------------------------------

/// The lowest-numbered mesh node with exactly the coordinates of p, if any.
std::optional<std::int32_t> find_node(const QuadMesh& mesh, const std::vector<std::uint64_t>& by_hash, const Point& p) {
  if (!finite(p)) return std::nullopt;
  const std::uint32_t h = coordinate_hash(p);
  for (auto it = std::lower_bound(by_hash.begin(), by_hash.end(), std::uint64_t{h} << 32);
       it != by_hash.end() && item_hash(*it) == h; ++it)
    if (mesh.nodes[item_node(*it)] == p) return item_node(*it);
  return std::nullopt;
}

/// Mesh nodes of a chain of domain nodes (nullopt where there is none, reported).
std::vector<std::optional<std::int32_t>> match_chain(const QuadMesh& mesh, const MeshFacts& facts,
                                                     const std::vector<Point>& chain, const std::string& where,
                                                     ProblemLog& log) {
  std::vector<std::optional<std::int32_t>> matched;
  matched.reserve(chain.size());
  for (std::size_t k = 0; k < chain.size(); ++k) {
    matched.push_back(find_node(mesh, facts.nodes_by_hash, chain[k]));
    if (!matched.back()) {
      log.add("domain node not in the mesh", where + " node " + std::to_string(k) + " " + point_text(chain[k]));
    }
  }
  return matched;
}

void check_loop_edges(const Domain& domain, const QuadMesh& mesh, const MeshFacts& facts, ProblemLog& log) {
  for (std::size_t l = 0; l < domain.loops.size(); ++l) {
    const std::string where = "loop " + std::to_string(l);
    const auto matched = match_chain(mesh, facts, domain.loops[l].nodes, where, log);
    const std::vector<Point>& nodes = domain.loops[l].nodes;
    const bool closed_twice = nodes.size() > 1 && nodes.front() == nodes.back();  // closing node repeated: no edge
    for (std::size_t k = 0; k + (closed_twice ? 1 : 0) < matched.size(); ++k) {
      const auto& a = matched[k];
      const auto& b = matched[(k + 1) % matched.size()];
      if (!a || !b) continue;
      const auto found = facts.edges->find(*a, *b);
      const std::string text = where + " edge " + std::to_string(k) + " (" + edge_text(*a, *b) + ")";
      if (!found) {
        log.add("domain loop edge not in the mesh", text);
      } else if (facts.edges->edges()[*found].uses != 1) {
        log.add("domain loop edge not on the mesh boundary", text);
      }
    }
  }
}

void check_leader_chain_edges(const Domain& domain, const QuadMesh& mesh, const MeshFacts& facts, ProblemLog& log) {
  for (std::size_t l = 0; l < domain.leaders.size(); ++l) {
    const std::string where = "leader " + std::to_string(l);
    const auto matched = match_chain(mesh, facts, domain.leaders[l].nodes, where, log);
    for (std::size_t k = 0; k + 1 < matched.size(); ++k) {
      if (!matched[k] || !matched[k + 1]) continue;
      if (!facts.edges->find(*matched[k], *matched[k + 1])) {
        log.add("domain leader edge not in the mesh",
                where + " edge " + std::to_string(k) + " (" + edge_text(*matched[k], *matched[k + 1]) + ")");
      }
    }
  }
}

void check_boundary_count(const Domain& domain, const MeshFacts& facts, ProblemLog& log) {
  const auto mesh_count = static_cast<std::size_t>(std::count_if(
      facts.edges->edges().begin(), facts.edges->edges().end(), [](const EdgeRecord& e) { return e.uses == 1; }));
  const std::size_t domain_count = boundary_edge_count(domain);
  if (mesh_count != domain_count) {
    log.add("boundary edge count", "the mesh has " + std::to_string(mesh_count) + " boundary edges, the domain " +
                                       std::to_string(domain_count) + " loop edges");
  }
}

// Areas of very small (or large) domains under- (over-)flow: compare them
// after scaling every coordinate by one power of two, which is exact.
int area_scale_exponent(const Domain& domain) {
  double m = 0.0;
  for (const Loop& l : domain.loops)
    for (const Point& p : l.nodes)
      if (std::isfinite(p.x) && std::isfinite(p.y)) m = std::max({m, std::fabs(p.x), std::fabs(p.y)});
  if (m == 0.0) return 0;
  const int e = std::ilogb(m);
  return (e < -100 || e > 100) ? -e : 0;
}

void check_area(const Domain& domain, const QuadMesh& mesh, const MeshFacts& facts, ProblemLog& log) {
  if (const int k = area_scale_exponent(domain); k != 0) {
    auto s = [k](Point& p) { p = {std::ldexp(p.x, k), std::ldexp(p.y, k)}; };
    Domain d = domain;
    for (Loop& l : d.loops)
      for (Point& p : l.nodes) s(p);
    QuadMesh m;
    m.nodes = mesh.nodes;
    m.quads = mesh.quads;
    for (Point& p : m.nodes) s(p);
    check_area(d, m, facts, log);
    return;
  }
  CompensatedSum twice;
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    if (facts.usable_quad[q]) twice.add(twice_quad_area(mesh, q));
  }
  const double mesh_area = 0.5 * twice.value();
  const double expected = detail::checking::domain_area(domain);
  if (!(std::fabs(mesh_area - expected) <= kAreaTolerance * std::fabs(expected))) {
    log.add("area mismatch", "quads cover " + number(mesh_area) + ", the domain's area is " + number(expected));
  }
}

}  // namespace

CheckReport check_mesh(const QuadMesh& mesh) {
  ProblemLog log;
  check_mesh_alone(mesh, log);
  return CheckReport{log.finish()};
}

CheckReport check_mesh(const QuadMesh& mesh, const Domain& domain) {
  ProblemLog log;
  const MeshFacts facts = check_mesh_alone(mesh, log);
  check_loop_edges(domain, mesh, facts, log);
  check_leader_chain_edges(domain, mesh, facts, log);
  check_boundary_count(domain, facts, log);
  check_area(domain, mesh, facts, log);
  return CheckReport{log.finish()};
}

}  // namespace quadsplit
