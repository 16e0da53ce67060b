// read_poly: Triangle's .poly format to a quadsplit::Domain.
//
// Pipeline: parse (poly_parse) -> check the segments' geometry exactly
// (poly_checks) -> split the segment graph into loops and leaders
// (poly_graph) -> nesting, leader and hole-point checks (poly_nesting) ->
// edge tags -> optional subdivision with even boundary counts -> Domain.
//
// Choices made here:
//  * Tags. If the segments carry markers and at least one is non-zero, every
//    edge's tag is its segment's marker; tag_names[m] is "boundary_<m>" when
//    m is used on a loop, else "leader_<m>". Without markers (or all 0) tags
//    are per chain, in order of first appearance in the file: outer loops
//    (even nesting depth) get 1, 2, ... named "outer", "outer_2", ...; holes
//    get the next tags named "hole_1", "hole_2", ...; leader chains get
//    B+1, B+2, ... named "leader_1", ..., where B = 1000 (or the next
//    multiple of 1000 above the loop tags when there are 1000 or more loops).
//  * Parity, fixed boundary (size 0): checked per region (an outer loop with
//    the holes directly inside it), which for one region is the total loop
//    edge count; an all-quad mesh of a region needs an even count and leader
//    edges, counted twice, never change it. Leaders that cut a region into
//    parts need every part even as well: checked here when the region's holes
//    are all joined to its outer loop by segments (then each face walk is a
//    whole part), otherwise left to the mesher's own check.
//  * Parity with options.size = H > 0: each segment gets k = max(1,
//    round(len/H)) equal pieces, then every face walk of the domain (loop and
//    leader edges around one face, leaders seen from both sides) is made even
//    by one more piece on a few segments, longest first: for a plain region
//    that is its longest segment; a chord leader may take the extra piece.
//    (Each walk is made even on its own, which can cost one needless piece
//    when a hole and the walk around it are both odd.)
//  * Loops start at their lowest-numbered segment and run in its direction;
//    loops that touch at a vertex, leaders outside the meshed region and hole
//    points that are not in a hole are errors.
//  * Coordinates must be finite and at most 1e150 in magnitude (so the exact
//    predicates cannot overflow); header counts are never trusted for
//    allocation (a count beyond the file's lines fails at the end of file).
//  * After a loop is found, the other segments at its vertices are leaders
//    (they hang off the boundary); so a closed shape drawn against the
//    boundary is a constraint inside the region, not a hole.

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <filesystem>
#include <istream>

#include "io/poly_checks.hpp"
#include "io/poly_graph.hpp"
#include "io/poly_nesting.hpp"
#include "io/poly_parity.hpp"
#include "io/poly_parse.hpp"
#include "io/poly_text.hpp"
#include "quadsplit/errors.hpp"
#include "quadsplit/io.hpp"

namespace quadsplit {
namespace {

using detail::poly::Chain;
using detail::poly::Decomposition;
using detail::poly::fail_at;
using detail::poly::fail_in;
using detail::poly::format_number;
using detail::poly::format_point;
using detail::poly::LoopLocator;
using detail::poly::Nesting;
using detail::poly::RawPoly;

/// Above this many boundary nodes a --size is refused before any allocation.
constexpr double kMaxEstimatedNodes = 5e7;

struct Geometry {
  std::vector<Point> points;                  // all vertices of the file
  std::vector<std::pair<int, int>> segments;  // vertex index pairs
  std::vector<double> lengths;                // per segment
};

Geometry geometry_of(const RawPoly& raw) {
  Geometry g;
  g.points.reserve(raw.vertices.size());
  for (const auto& v : raw.vertices) g.points.push_back(v.p);
  g.segments.reserve(raw.segments.size());
  g.lengths.reserve(raw.segments.size());
  for (const auto& s : raw.segments) {
    g.segments.emplace_back(s.a, s.b);
    g.lengths.push_back(std::hypot(g.points[s.b].x - g.points[s.a].x, g.points[s.b].y - g.points[s.a].y));
  }
  return g;
}

void check_size_option(const RawPoly& raw, double size) {
  if (!std::isfinite(size) || size < 0.0)
    fail_in(raw.file, "the target size is " + format_number(size) +
                          "; use a positive size H (--size H), or 0 to keep every segment as one edge");
}

void warn_unused_vertices(const RawPoly& raw, std::vector<std::string>* warnings) {
  std::vector<char> used(raw.vertices.size(), 0);
  for (const auto& s : raw.segments) used[s.a] = used[s.b] = 1;
  const auto unused = std::count(used.begin(), used.end(), 0);
  if (unused > 0 && warnings != nullptr)
    warnings->push_back(raw.file + ": " + std::to_string(unused) + " vertices are on no segment and were ignored");
}

Decomposition decompose_checked(const RawPoly& raw, const Geometry& g) {
  Decomposition d = detail::poly::decompose(g.points, g.segments);
  if (d.pinch_vertex >= 0) {
    const auto& v = raw.vertices[d.pinch_vertex];
    throw InputError(raw.describe_vertex(d.pinch_vertex) + " at " + format_point(v.p) + " has " +
                         std::to_string(d.pinch_degree) +
                         " boundary segments: loops touch there, which cannot be split into separate "
                         "loops or meshed; move the loops apart so they share no vertex",
                     raw.vertex_file + ":" + std::to_string(v.line));
  }
  if (d.loops.empty()) {
    const std::string what = raw.segments.empty()
                                 ? "there are no segments, so the domain is empty"
                                 : "the segments form no closed loop (only open chains), so the domain is empty";
    fail_at(raw.file, raw.segment_header_line, what + "; add segments that close the boundary");
  }
  return d;
}

/// Every leader must run inside the meshed region (inside an odd number of loops).
void check_leaders_inside(const RawPoly& raw, const Geometry& g, const Decomposition& d, LoopLocator& locator) {
  std::vector<char> on_loop(g.points.size(), 0);
  for (const Chain& loop : d.loops)
    for (int v : loop.vertices) on_loop[v] = 1;
  for (const Chain& leader : d.leaders) {
    // A vertex off every loop is strictly inside or outside each loop; a
    // chord with no such vertex is judged by its first edge's midpoint.
    const auto free_vertex = std::find_if(leader.vertices.begin(), leader.vertices.end(), [&](int v) { return !on_loop[v]; });
    Point probe;
    if (free_vertex != leader.vertices.end()) {
      probe = g.points[*free_vertex];
    } else {
      const Point& a = g.points[leader.vertices[0]];
      const Point& b = g.points[leader.vertices[1]];
      probe = {a.x + 0.5 * (b.x - a.x), a.y + 0.5 * (b.y - a.y)};
    }
    const auto where = locator.locate(probe);
    if (where.on_segment >= 0 || where.inside.size() % 2 == 1) continue;
    const int s = *std::min_element(leader.segments.begin(), leader.segments.end());
    fail_at(raw.file, raw.segments[s].line,
            raw.describe_segment(s) + " is part of an open chain of segments outside the meshed region (" +
                (where.inside.empty() ? "outside every loop" : "inside a hole") +
                "); remove it, or close the chain into a loop");
  }
}

/// Each hole point must lie in a hole: inside an even number (>= 2) of loops.
void check_hole_points(const RawPoly& raw, LoopLocator& locator) {
  for (const auto& hole : raw.holes) {
    const auto where = locator.locate(hole.p);
    const std::string point = "hole point " + format_point(hole.p);
    if (where.on_segment >= 0)
      fail_at(raw.file, hole.line, point + " lies on " + raw.describe_segment(where.on_segment) +
                                       "; move it strictly inside the hole");
    if (where.inside.size() % 2 == 1)
      fail_at(raw.file, hole.line, point + " lies inside the meshed region, not in a hole; remove it or fix the loops");
    if (where.inside.empty())
      fail_at(raw.file, hole.line, point + " lies outside every loop, not in a hole; remove it or move it into a hole");
  }
}

// ---------------------------------------------------------------------------
// Tags.

struct Tags {
  std::vector<int> per_segment;
  std::map<int, std::string> names;
};

bool uses_markers(const RawPoly& raw) {
  return raw.segment_markers &&
         std::any_of(raw.segments.begin(), raw.segments.end(), [](const auto& s) { return s.marker != 0; });
}

Tags marker_tags(const RawPoly& raw, const Decomposition& d) {
  Tags tags;
  tags.per_segment.resize(raw.segments.size());
  for (std::size_t s = 0; s < raw.segments.size(); ++s) tags.per_segment[s] = raw.segments[s].marker;
  for (const Chain& loop : d.loops)
    for (int s : loop.segments) tags.names[raw.segments[s].marker] = "boundary_" + std::to_string(raw.segments[s].marker);
  for (const Chain& leader : d.leaders)
    for (int s : leader.segments) tags.names.try_emplace(raw.segments[s].marker, "leader_" + std::to_string(raw.segments[s].marker));
  return tags;
}

Tags chain_tags(const RawPoly& raw, const Decomposition& d, const Nesting& nesting) {
  Tags tags;
  tags.per_segment.assign(raw.segments.size(), 0);
  const auto outer_count = static_cast<int>(std::count_if(nesting.depth.begin(), nesting.depth.end(), [](int depth) { return depth % 2 == 0; }));
  int outers = 0, holes = 0;
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    const bool outer = nesting.depth[l] % 2 == 0;
    const int tag = outer ? ++outers : outer_count + ++holes;
    tags.names[tag] = outer ? (outers == 1 ? "outer" : "outer_" + std::to_string(outers)) : "hole_" + std::to_string(holes);
    for (int s : d.loops[l].segments) tags.per_segment[s] = tag;
  }
  int base = 1000;
  while (base <= static_cast<int>(d.loops.size())) base += 1000;
  for (std::size_t k = 0; k < d.leaders.size(); ++k) {
    const int tag = base + static_cast<int>(k) + 1;
    tags.names[tag] = "leader_" + std::to_string(k + 1);
    for (int s : d.leaders[k].segments) tags.per_segment[s] = tag;
  }
  return tags;
}

// ---------------------------------------------------------------------------
// Edge counts per segment and parity per region.

/// Region of each loop: itself for an outer loop, its parent for a hole.
std::vector<int> regions_of(const Nesting& nesting) {
  std::vector<int> region(nesting.depth.size());
  for (std::size_t l = 0; l < region.size(); ++l)
    region[l] = nesting.depth[l] % 2 == 0 ? static_cast<int>(l) : nesting.parent[l];
  return region;
}

/// A large count as digits while they are meaningful ("4000000000"), else "1e+30".
std::string count_text(double count) {
  return count < 1e15 ? std::to_string(std::llround(count)) : format_number(count);
}

std::vector<int> subdivision_counts(const RawPoly& raw, const Geometry& g, double size) {
  std::vector<int> pieces(raw.segments.size(), 1);
  if (size == 0.0) return pieces;
  double estimate = 0.0;
  for (double len : g.lengths) estimate += len / size;
  if (!(estimate <= kMaxEstimatedNodes))
    fail_in(raw.file, "--size " + format_number(size) + " is too small: it would give about " +
                          count_text(estimate) + " boundary nodes; use a larger size");
  for (std::size_t s = 0; s < pieces.size(); ++s)
    pieces[s] = std::max(1, static_cast<int>(std::lround(g.lengths[s] / size)));
  return pieces;
}

std::string odd_count_message(const RawPoly& raw, const Decomposition& d, const std::vector<int>& region,
                              const std::vector<int>& pieces, int r, long long total) {
  std::string counts;
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    if (region[l] != r) continue;
    long long n = 0;
    for (int s : d.loops[l].segments) n += pieces[s];
    counts += (counts.empty() ? "" : ", ") + std::to_string(n);
  }
  const bool single_region = std::count(region.begin(), region.end(), region[0]) == static_cast<long>(region.size());
  const std::string subject =
      single_region ? "the boundary has " + std::to_string(total) + " edges"
                    : "the region whose outer loop starts at " +
                          raw.describe_segment(d.loops[r].segments.front()) + " has " + std::to_string(total) +
                          " boundary edges";
  return subject + " (loops: " + counts +
         "), an odd number; an all-quad mesh needs an even count: add or remove one vertex on a loop, "
         "or mesh with --size H to subdivide";
}

/// Fixed boundary: every region's loop edge count must already be even.
void check_regions_even(const RawPoly& raw, const Decomposition& d, const Nesting& nesting,
                        const std::vector<int>& pieces) {
  const std::vector<int> region = regions_of(nesting);
  std::vector<long long> total(d.loops.size(), 0);
  for (std::size_t l = 0; l < d.loops.size(); ++l)
    for (int s : d.loops[l].segments) total[region[l]] += pieces[s];
  for (std::size_t r = 0; r < d.loops.size(); ++r)
    if (total[r] % 2 != 0) fail_in(raw.file, odd_count_message(raw, d, region, pieces, static_cast<int>(r), total[r]));
}

/// Fixed boundary: leaders that cut a region into parts need each part even.
void check_parts_even(const RawPoly& raw, const Geometry& g, const Decomposition& d, const Nesting& nesting,
                      const std::vector<int>& pieces) {
  const auto odd = detail::poly::odd_faces(g.points, g.segments, d, nesting.depth, regions_of(nesting), pieces);
  if (odd.empty()) return;
  const detail::poly::OddFace& face = odd.front();
  std::vector<char> is_loop_segment(raw.segments.size(), 0);
  for (const Chain& loop : d.loops)
    for (int s : loop.segments) is_loop_segment[s] = 1;
  constexpr std::size_t kListed = 6;
  std::string around;
  for (std::size_t k = 0; k < face.segments.size() && k < kListed; ++k)
    around += (k == 0 ? "" : ", ") + raw.describe_segment(face.segments[k]);
  if (face.segments.size() > kListed) around += ", ...";
  // Located at its first leader segment: a leader is what cuts the part off.
  const auto leader = std::find_if(face.segments.begin(), face.segments.end(), [&](int s) { return !is_loop_segment[s]; });
  const int at = leader != face.segments.end() ? *leader : face.segments.front();
  fail_at(raw.file, raw.segments[at].line,
          "leaders cut a region into parts, and the part bounded by " + around + " has " +
              std::to_string(face.edges) +
              " edges (a leader edge counts on both of its sides), an odd number; an all-quad mesh needs an "
              "even count in every part: add or remove one vertex on that part's boundary, or mesh with "
              "--size H to subdivide");
}

// ---------------------------------------------------------------------------
// Output chains.

/// Appends the nodes from `a` up to (not including) `b` split into `pieces`.
void append_pieces(const Point& a, const Point& b, int pieces, int tag, std::vector<Point>& nodes,
                   std::vector<int>& tags) {
  nodes.push_back(a);
  for (int i = 1; i < pieces; ++i) {
    const double t = static_cast<double>(i) / pieces;
    nodes.push_back({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t});
  }
  tags.insert(tags.end(), static_cast<std::size_t>(pieces), tag);
}

Loop make_loop(const Chain& chain, const Geometry& g, const std::vector<int>& pieces, const Tags& tags) {
  Loop loop;
  const std::size_t n = chain.vertices.size();
  for (std::size_t k = 0; k < n; ++k) {
    const int s = chain.segments[k];
    append_pieces(g.points[chain.vertices[k]], g.points[chain.vertices[(k + 1) % n]], pieces[s],
                  tags.per_segment[s], loop.nodes, loop.edge_tags);
  }
  return loop;
}

Leader make_leader(const Chain& chain, const Geometry& g, const std::vector<int>& pieces, const Tags& tags) {
  Leader leader;
  for (std::size_t k = 0; k < chain.segments.size(); ++k) {
    const int s = chain.segments[k];
    append_pieces(g.points[chain.vertices[k]], g.points[chain.vertices[k + 1]], pieces[s], tags.per_segment[s],
                  leader.nodes, leader.edge_tags);
  }
  leader.nodes.push_back(g.points[chain.vertices.back()]);
  return leader;
}

Domain build_domain(const RawPoly& raw, const PolyReadOptions& options, std::vector<std::string>* warnings) {
  check_size_option(raw, options.size);
  detail::poly::check_segment_geometry(raw);
  warn_unused_vertices(raw, warnings);
  const Geometry g = geometry_of(raw);
  const Decomposition d = decompose_checked(raw, g);

  LoopLocator locator(g.points, d.loops);
  const Nesting nesting = detail::poly::compute_nesting(locator, g.points, d.loops);
  check_leaders_inside(raw, g, d, locator);
  check_hole_points(raw, locator);

  const Tags tags = uses_markers(raw) ? marker_tags(raw, d) : chain_tags(raw, d, nesting);
  std::vector<int> pieces = subdivision_counts(raw, g, options.size);
  if (options.size == 0.0) {
    check_regions_even(raw, d, nesting, pieces);
    check_parts_even(raw, g, d, nesting, pieces);
  } else {
    detail::poly::make_face_walks_even(g.points, g.segments, g.lengths, d, nesting.depth, pieces);
  }

  Domain domain;
  domain.loops.reserve(d.loops.size());
  for (const Chain& chain : d.loops) domain.loops.push_back(make_loop(chain, g, pieces, tags));
  domain.leaders.reserve(d.leaders.size());
  for (const Chain& chain : d.leaders) domain.leaders.push_back(make_leader(chain, g, pieces, tags));
  for (const auto& hole : raw.holes) domain.hole_points.push_back(hole.p);
  domain.tag_names = tags.names;
  return domain;
}

std::string read_all(std::istream& in, const std::string& name) {
  std::string content;
  std::array<char, 1 << 16> chunk;
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) content.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  if (in.bad()) fail_in(name, "reading failed; check that the file is readable");
  return content;
}

std::string read_file(const std::string& path, const std::string& reported_as) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_in(reported_as, "cannot open the file; check the path and its permissions");
  return read_all(in, reported_as);
}

}  // namespace

Domain read_poly(std::istream& in, const std::string& name, const PolyReadOptions& options,
                 std::vector<std::string>* warnings) {
  detail::poly::PolyText text(read_all(in, name), name);
  return build_domain(detail::poly::parse_poly(text, {}), options, warnings);
}

Domain read_poly(const std::string& path, const PolyReadOptions& options, std::vector<std::string>* warnings) {
  detail::poly::PolyText text(read_file(path, path), path);
  // A vertex count of 0 means the vertices are in the .node file beside it.
  const auto load_node = [&path](int header_line) {
    const std::string node_path = std::filesystem::path(path).replace_extension(".node").string();
    std::ifstream in(node_path, std::ios::binary);
    if (!in)
      fail_at(path, header_line, "the header declares 0 vertices, so they must be in " + node_path +
                                     ", which cannot be opened; create it or list the vertices in this file");
    detail::poly::PolyText node_text(read_all(in, node_path), node_path);
    return detail::poly::parse_node(node_text);
  };
  return build_domain(detail::poly::parse_poly(text, load_node), options, warnings);
}

}  // namespace quadsplit
