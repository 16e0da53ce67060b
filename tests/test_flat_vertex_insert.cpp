// Quad insertion at a flat input vertex (src/cleanup/flat_vertex_insert.hpp):
// an input vertex near 180 degrees in one quad gets a second one from a new
// interior node.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cleanup/flat_vertex_insert.hpp"
#include "quadsplit/quadsplit.hpp"
#include "core/work_mesh.hpp"
#include "smooth/ring_quality.hpp"
#include "support/quad_mesh_checks.hpp"
#include "support/work_mesh_checks.hpp"

namespace quadsplit::detail {
namespace {

using quadsplit::testing::min_quality;
using quadsplit::testing::conforming;
using quadsplit::testing::quads_at;

// The hexagon b, p, x, y, q, r (counter-clockwise) cut by p-q: the input
// vertex b (170 degrees) is a corner of (b, p, q, r) only; y and q are no
// input vertices, so p-q may be removed.
WorkMesh hexagon() {
  WorkMesh w;
  const NodeId b = w.add_node({0.0, 0.0}, 1.0, true, 2);
  const NodeId p = w.add_node({1.0, 0.09}, 1.0, true, 2);
  const NodeId x = w.add_node({1.2, 1.2}, 1.0, true, 2);
  const NodeId y = w.add_node({0.0, 1.6}, 1.0, false, 2);
  const NodeId q = w.add_node({-1.2, 1.2}, 1.0, false, 2);
  const NodeId r = w.add_node({-1.0, 0.09}, 1.0, true, 2);
  w.quads = {{b, p, q, r}, {p, x, y, q}};
  w.clearance = 1e-6;
  return w;
}

TEST(FlatVertexInsert, FlatInputVertexGetsASecondQuad) {
  WorkMesh w = hexagon();
  const double before = min_quality(w);
  ASSERT_LT(before, 0.5);  // the 170 degree corner
  ASSERT_EQ(quads_at(w, 0), 1);
  const std::vector<Point> pts = w.pts;
  const FlatInsertStats s = insert_at_flat_vertices(w);
  EXPECT_EQ(s.candidates, 1u);
  EXPECT_GE(s.moves, 1u);
  EXPECT_EQ(s.nodes, w.size() - pts.size());
  EXPECT_EQ(w.quads.size(), 2u + s.nodes);  // one more quad per new node
  EXPECT_EQ(quads_at(w, 0), 2);
  EXPECT_GT(min_quality(w), 0.5);
  EXPECT_TRUE(conforming(w));
  for (std::size_t v = 0; v < pts.size(); ++v) {  // the old nodes stay (all on this piece's rim)
    EXPECT_EQ(w.pts[v].x, pts[v].x);
    EXPECT_EQ(w.pts[v].y, pts[v].y);
  }
  for (std::size_t v = pts.size(); v < w.size(); ++v) {
    EXPECT_FALSE(w.fixed[v]);
    EXPECT_EQ(quads_at(w, static_cast<NodeId>(v)), 3);
  }
}

// A regular grid (every corner 90 degrees) has no candidate and stays as it is.
TEST(FlatVertexInsert, NoCandidateNoChange) {
  WorkMesh w;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) w.add_node({1.0 * i, 1.0 * j}, 1.0, i == 0 || j == 0 || i == 3 || j == 3, 4);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) w.quads.push_back({4 * j + i, 4 * j + i + 1, 4 * j + i + 5, 4 * j + i + 4});
  w.clearance = 1e-6;
  const std::vector<Quad> quads = w.quads;
  const FlatInsertStats s = insert_at_flat_vertices(w);
  EXPECT_EQ(s.candidates, 0u);
  EXPECT_EQ(w.quads, quads);
  EXPECT_EQ(w.size(), 16u);
}

// b at about 118 degrees: one quad is what it wants, no candidate.
TEST(FlatVertexInsert, ObtuseButNotFlatIsNoCandidate) {
  WorkMesh w = hexagon();
  w.pts[0] = {0.0, -0.6};
  const std::vector<Quad> quads = w.quads;
  const FlatInsertStats s = insert_at_flat_vertices(w);
  EXPECT_EQ(s.candidates, 0u);
  EXPECT_EQ(w.quads, quads);
}

// The only hexagon's shared edge p-q joins two input nodes (it may be a
// leader's): never removed, whatever the insertion would gain.
TEST(FlatVertexInsertGuard, EdgeBetweenTwoInputNodesStays) {
  WorkMesh w = hexagon();
  w.fixed[4] = 1;  // q
  const std::vector<Quad> quads = w.quads;
  const FlatInsertStats s = insert_at_flat_vertices(w);
  EXPECT_EQ(s.candidates, 1u);
  EXPECT_EQ(s.moves, 0u);
  EXPECT_EQ(w.quads, quads);
  EXPECT_EQ(w.size(), 6u);
}

// With the input's edges recorded the chord p-q between two input nodes may
// go; recorded as a leader edge it stays.
TEST(FlatVertexInsertGuard, RecordedLeaderStaysChordIsRemoved) {
  for (const bool leader : {true, false}) {
    WorkMesh w = hexagon();
    w.fixed[4] = 1;  // q
    std::vector<std::uint64_t> input = {WorkMesh::edge_key(0, 1), WorkMesh::edge_key(1, 2), WorkMesh::edge_key(5, 0)};
    if (leader) input.push_back(WorkMesh::edge_key(4, 1));
    w.set_input_edges(input);
    const std::vector<Quad> quads = w.quads;
    const FlatInsertStats s = insert_at_flat_vertices(w);
    EXPECT_EQ(s.candidates, 1u);
    if (leader) {
      EXPECT_EQ(s.moves, 0u);
      EXPECT_EQ(w.quads, quads);
      EXPECT_EQ(w.size(), 6u);
    } else {
      EXPECT_GE(s.moves, 1u);
      EXPECT_EQ(quads_at(w, 0), 2);
      EXPECT_TRUE(conforming(w));
    }
  }
}

// The new node has three quads, all its edges inner ones: an irregular
// interior node. With none allowed the insertion is refused and the mesh
// restored exactly (quads, nodes, points).
TEST(FlatVertexInsertGuard, IrregularLimitRefusesAndRestores) {
  WorkMesh w = hexagon();
  const std::vector<Quad> quads = w.quads;
  const std::vector<Point> pts = w.pts;
  const FlatInsertStats s = insert_at_flat_vertices(w, 0);
  EXPECT_EQ(s.candidates, 1u);
  EXPECT_EQ(s.moves, 0u);
  EXPECT_EQ(w.quads, quads);
  ASSERT_EQ(w.size(), pts.size());
  for (std::size_t v = 0; v < pts.size(); ++v) EXPECT_TRUE(w.pts[v] == pts[v]);
  EXPECT_EQ(w.spacing.size(), pts.size());
}

// End to end on a lens of our own (tests/data/quality/flat_lens.poly): on
// main (e807c91) its vertex 5, 155 degrees, lay in one quad and the mesh's
// minimum SJ was 0.415 (with or without the split variants); with the
// insertion it has two quads and no quad has an angle outside 30-150 degrees
// (the lens tips are not sharper than 85). Without the split variants the
// insertion itself is what lifts it (0.794); with them a variant split wins
// the comparison it now faces (0.849).
TEST(FlatVertexInsert, LensVertexGetsASecondQuadEndToEnd) {
  const Domain d = quadsplit::read_poly(std::string(QUADSPLIT_TEST_DATA) + "/quality/flat_lens.poly");
  const Point v5{5.7336, -2.6587};
  for (const bool variants : {false, true}) {
    MeshOptions o;
    o.threads = 1;
    o.split_variants = variants;
    const QuadMesh m = quadsplit::mesh(d, o);
    EXPECT_TRUE(quadsplit::check_mesh(m, d).ok());
    EXPECT_GE(quadsplit::summarize_quality(m).min_scaled_jacobian, 0.5) << variants;
    int at = 0;
    for (const auto& q : m.quads)
      for (std::int32_t c : q) at += std::fabs(m.nodes[c].x - v5.x) < 1e-9 && std::fabs(m.nodes[c].y - v5.y) < 1e-9 ? 1 : 0;
    EXPECT_EQ(at, 2) << variants;
    bool inserted = false;
    for (const quadsplit::StageReport& s : m.stages) inserted = inserted || (s.name == "flat_insert" && s.moves > 0);
    if (!variants) {
      EXPECT_TRUE(inserted);
    }
    o.threads = 2;
    const QuadMesh two = quadsplit::mesh(d, o);
    EXPECT_TRUE(quadsplit::testing::same_mesh(two, m));
  }
}

// A graded ellipse of our own (tests/data/quality/graded_ellipse.poly):
// flat input vertices with too many quads whose chords to other input nodes
// the clean-up's swaps could not rotate while every edge between two input
// nodes counted as a possible leader edge. With the input's edges recorded
// (WorkMesh::input_edges) they may: min SJ 0.256 -> 0.367 and quads below
// 0.5 10 -> 4 (0.316 and 7 without the split variants), the same mesh with 2 threads.
TEST(InputEdges, GradedEllipseChordsRotateEndToEnd) {
  const Domain d = quadsplit::read_poly(std::string(QUADSPLIT_TEST_DATA) + "/quality/graded_ellipse.poly");
  for (const bool variants : {false, true}) {
    MeshOptions o;
    o.threads = 1;
    o.split_variants = variants;
    const QuadMesh m = quadsplit::mesh(d, o);
    EXPECT_TRUE(quadsplit::check_mesh(m, d).ok());
    EXPECT_GE(quadsplit::summarize_quality(m).min_scaled_jacobian, variants ? 0.35 : 0.3) << variants;
    o.threads = 2;
    const QuadMesh two = quadsplit::mesh(d, o);
    EXPECT_TRUE(quadsplit::testing::same_mesh(two, m));
  }
}

}  // namespace
}  // namespace quadsplit::detail
