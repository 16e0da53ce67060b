// Tests of the domain stage through the public API: quadsplit::mesh on
// hand-built domains with holes, islands and every kind of leader, and the
// InputError raised for each kind of bad input.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "quadsplit/check.hpp"
#include "quadsplit/domain.hpp"
#include "quadsplit/errors.hpp"
#include "quadsplit/mesh.hpp"

namespace quadsplit {
namespace {

/// Axis-aligned rectangle [x0, x1] x [y0, y1] with k edges per side, counter-clockwise from (x0, y0).
Loop rect(double x0, double y0, double x1, double y1, int k) {
  Loop loop;
  for (int i = 0; i < k; ++i) loop.nodes.push_back({x0 + (x1 - x0) * i / k, y0});
  for (int i = 0; i < k; ++i) loop.nodes.push_back({x1, y0 + (y1 - y0) * i / k});
  for (int i = 0; i < k; ++i) loop.nodes.push_back({x1 - (x1 - x0) * i / k, y1});
  for (int i = 0; i < k; ++i) loop.nodes.push_back({x0, y1 - (y1 - y0) * i / k});
  return loop;
}

Loop reversed(Loop loop) {
  std::reverse(loop.nodes.begin(), loop.nodes.end());
  return loop;
}

Leader leader(std::vector<Point> nodes) { return Leader{std::move(nodes), {}}; }

Domain dom(std::vector<Loop> loops, std::vector<Leader> leaders = {}, std::vector<Point> hole_points = {}) {
  Domain d;
  d.loops = std::move(loops);
  d.leaders = std::move(leaders);
  d.hole_points = std::move(hole_points);
  return d;
}

double domain_area(const Domain& d) {
  // Outer loops count positive, holes negative (depth parity).
  double total = 0.0;
  for (const Loop& l : d.loops) {
    double a = 0.0;
    for (std::size_t i = 0; i < l.nodes.size(); ++i) {
      const Point& u = l.nodes[i];
      const Point& v = l.nodes[(i + 1) % l.nodes.size()];
      a += u.x * v.y - u.y * v.x;
    }
    total += std::fabs(a) / 2;
  }
  return total;
}

/// Meshes the domain and checks it: valid against the domain, every leader
/// edge in leader_edges and used by a quad, and a quad count in [lo, hi].
QuadMesh mesh_and_check(const Domain& domain, std::size_t lo, std::size_t hi) {
  QuadMesh m;
  try {
    m = mesh(domain);
  } catch (const Error& e) {
    ADD_FAILURE() << "mesh() threw: " << e.what();
    return m;
  }
  const CheckReport report = check_mesh(m, domain);
  for (const std::string& p : report.problems) ADD_FAILURE() << p;
  EXPECT_GE(m.quads.size(), lo);
  EXPECT_LE(m.quads.size(), hi);
  // Leader edges: one per input leader edge, joining the right coordinates.
  std::size_t want = 0;
  for (const Leader& l : domain.leaders) want += l.nodes.size() - 1;
  EXPECT_EQ(m.leader_edges.size(), want);
  std::set<std::pair<std::int32_t, std::int32_t>> quad_edges;
  for (const auto& q : m.quads)
    for (int k = 0; k < 4; ++k) quad_edges.insert({q[k], q[(k + 1) % 4]});
  for (const Leader& l : domain.leaders) {
    for (std::size_t k = 0; k + 1 < l.nodes.size(); ++k) {
      const Point a = l.nodes[k], b = l.nodes[k + 1];
      const bool listed = std::any_of(m.leader_edges.begin(), m.leader_edges.end(), [&](const TaggedEdge& e) {
        const Point& p = m.nodes[e.a];
        const Point& q = m.nodes[e.b];
        return (p == a && q == b) || (p == b && q == a);
      });
      EXPECT_TRUE(listed) << "leader edge (" << a.x << ", " << a.y << ")-(" << b.x << ", " << b.y << ")";
    }
  }
  for (const TaggedEdge& e : m.leader_edges) {
    // Inside the region a leader edge is shared by two quads, one each way.
    EXPECT_EQ(quad_edges.count({e.a, e.b}), 1u);
    EXPECT_EQ(quad_edges.count({e.b, e.a}), 1u);
  }
  // Boundary edges: one per input loop edge.
  std::size_t loop_edges = 0;
  for (const Loop& l : domain.loops) loop_edges += l.nodes.size();
  EXPECT_EQ(m.boundary_edges.size(), loop_edges);
  EXPECT_EQ(m.boundary_edges.size(), boundary_edge_count(domain));
  return m;
}

// ---------------------------------------------------------------- valid domains

TEST(DomainPrep, UnitSquare) {
  const Domain d = dom({rect(0, 0, 1, 1, 4)});
  const QuadMesh m = mesh_and_check(d, 12, 24);  // 16 quads of 1/4 x 1/4 at the boundary spacing
  EXPECT_EQ(m.boundary_edges.size(), 16u);
}

TEST(DomainPrep, UnitSquareEitherOrientation) {
  const Domain d = dom({reversed(rect(0, 0, 1, 1, 4))});
  const QuadMesh m = mesh_and_check(d, 12, 24);
  // Boundary edges have the domain on their left: counter-clockwise.
  double a = 0;
  for (const TaggedEdge& e : m.boundary_edges) {
    a += m.nodes[e.a].x * m.nodes[e.b].y - m.nodes[e.a].y * m.nodes[e.b].x;
  }
  EXPECT_NEAR(a / 2, 1.0, 1e-12);
}

TEST(DomainPrep, SquareHole) {
  const Domain d = dom({rect(0, 0, 1, 1, 8), rect(0.375, 0.375, 0.625, 0.625, 2)});
  mesh_and_check(d, 40, 100);  // (1 - 1/16) / (1/8)^2 = 60 quads at the boundary spacing
}

TEST(DomainPrep, HoleGivenClockwiseAndCounterClockwise) {
  for (bool flip : {false, true}) {
    Loop hole = rect(0.375, 0.375, 0.625, 0.625, 2);
    if (flip) hole = reversed(hole);
    const Domain d = dom({rect(0, 0, 1, 1, 8), hole}, {}, {{0.5, 0.5}});
    mesh_and_check(d, 40, 100);
  }
}

TEST(DomainPrep, ThreeHoles) {
  const Domain d = dom({rect(0, 0, 4, 2, 8), rect(0.5, 0.5, 1, 1, 1), rect(1.75, 0.75, 2.25, 1.25, 2),
                  reversed(rect(3, 0.5, 3.5, 1.5, 2))},
                 {},
                 {});
  // Area 8 - 0.25 - 0.25 - 0.5 = 7, spacing 0.25 .. 0.5: 28 .. 112 quads.
  mesh_and_check(d, 40, 160);
}

TEST(DomainPrep, IslandInsideAHole) {
  const Domain d = dom({rect(0, 0, 4, 4, 8), rect(1, 1, 3, 3, 4), rect(1.5, 1.5, 2.5, 2.5, 2)});
  // Annulus 16 - 4 at spacing 0.5 (48 quads) plus the island (4 quads).
  const QuadMesh m = mesh_and_check(d, 30, 100);
  // The island is meshed (its centre is covered), the gap around it is not.
  auto covered = [&](Point p) {
    for (const auto& q : m.quads) {
      int inside = 0;
      for (int k = 0; k < 4; ++k) {
        const Point& a = m.nodes[q[k]];
        const Point& b = m.nodes[q[(k + 1) % 4]];
        inside += (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) > 0;
      }
      if (inside == 4) return true;
    }
    return false;
  };
  EXPECT_TRUE(covered({2.01, 1.98}));   // island
  EXPECT_FALSE(covered({1.25, 2.01}));  // the hole's gap
  EXPECT_TRUE(covered({0.51, 2.01}));   // the annulus
  EXPECT_FALSE(covered({5, 5}));
}

TEST(DomainPrep, LeaderWithAFreeEnd) {
  // From boundary node (0.5, 0) inward, 2 edges.
  const Domain d = dom({rect(0, 0, 1, 1, 4)}, {leader({{0.5, 0}, {0.5, 0.25}, {0.5, 0.5}})});
  mesh_and_check(d, 12, 40);
}

TEST(DomainPrep, FreeLeader) {
  const Domain d = dom({rect(0, 0, 1, 1, 4)}, {leader({{0.3, 0.5}, {0.5, 0.5}, {0.7, 0.5}})});
  mesh_and_check(d, 12, 40);
}

TEST(DomainPrep, ChordLeaderSplitsTheSquare) {
  // From (0.5, 0) to (0.5, 1) in 4 edges: each half has 8 loop edges + 4 leader edges.
  const Domain d = dom({rect(0, 0, 1, 1, 4)},
                 {leader({{0.5, 0}, {0.5, 0.25}, {0.5, 0.5}, {0.5, 0.75}, {0.5, 1}})},
                 {});
  const QuadMesh m = mesh_and_check(d, 12, 32);
  // No quad straddles the chord.
  for (const auto& q : m.quads) {
    bool left = false, right = false;
    for (auto v : q) {
      left |= m.nodes[v].x < 0.5;
      right |= m.nodes[v].x > 0.5;
    }
    EXPECT_FALSE(left && right);
  }
}

TEST(DomainPrep, ChordLeaderOddPartIsRefused) {
  // The same chord in 3 edges leaves each half with 11 edges.
  const Domain d = dom({rect(0, 0, 1, 1, 4)}, {leader({{0.5, 0}, {0.5, 1.0 / 3}, {0.5, 2.0 / 3}, {0.5, 1}})});
  try {
    mesh(d);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("odd"), std::string::npos) << e.what();
  }
}

TEST(DomainPrep, LeaderJoiningAHoleToTheOuterLoop) {
  const Domain d = dom({rect(0, 0, 4, 4, 8), rect(1.5, 1.5, 2.5, 2.5, 2)},
                 {leader({{2, 0}, {2, 0.5}, {2, 1}, {2, 1.5}})},
                 {});
  mesh_and_check(d, 40, 100);  // 15 / 0.25 = 60 quads at the boundary spacing
}

TEST(DomainPrep, LeadersMeetingAtANode) {
  // Two leaders from opposite sides sharing their inner end, plus a branch.
  const Domain d = dom({rect(0, 0, 2, 2, 4)},
                 {leader({{0, 1}, {0.5, 1}, {1, 1}}), leader({{2, 1}, {1.5, 1}, {1, 1}}),
                  leader({{1, 1}, {1, 1.5}})},
                 {});
  mesh_and_check(d, 12, 40);
}

TEST(DomainPrep, QuadAreaMatchesDomainArea) {
  const Domain d = dom({rect(0, 0, 3, 2, 6), rect(1, 0.5, 2, 1.5, 2)});
  const QuadMesh m = mesh_and_check(d, 15, 50);
  double area = 0.0;
  for (const auto& q : m.quads) {
    for (int k = 0; k < 4; ++k) {
      const Point& a = m.nodes[q[k]];
      const Point& b = m.nodes[q[(k + 1) % 4]];
      area += (a.x * b.y - a.y * b.x) / 2;
    }
  }
  EXPECT_NEAR(area, 6.0 - 1.0, 1e-9);
  EXPECT_NEAR(domain_area(dom({rect(0, 0, 3, 2, 6)})), 6.0, 1e-12);
}

TEST(DomainPrep, TagsReachTheMesh) {
  Loop outer = rect(0, 0, 1, 1, 2);
  outer.edge_tags = {1, 2, 3, 4, 5, 6, 7, 8};
  Leader l = leader({{0.5, 0}, {0.5, 0.5}, {0.5, 1}});
  l.edge_tags = {11, 12};
  Domain d = dom({outer}, {l});
  d.tag_names = {{11, "crack"}};
  const QuadMesh m = mesh_and_check(d, 2, 12);
  // Each boundary edge keeps its tag: edge k starts at outer.nodes[k] (counter-clockwise input).
  for (const TaggedEdge& e : m.boundary_edges) {
    const auto k = std::find(outer.nodes.begin(), outer.nodes.end(), m.nodes[e.a]) - outer.nodes.begin();
    ASSERT_LT(k, 8);
    EXPECT_EQ(m.nodes[e.b], outer.nodes[(k + 1) % 8]);
    EXPECT_EQ(e.tag, outer.edge_tags[k]);
  }
  for (const TaggedEdge& e : m.leader_edges) {
    const double ymid = (m.nodes[e.a].y + m.nodes[e.b].y) / 2;
    EXPECT_EQ(e.tag, ymid < 0.5 ? 11 : 12);
  }
  EXPECT_EQ(m.tag_names, d.tag_names);
}

Loop scaled(Loop l, double s) {
  for (Point& p : l.nodes) p = {p.x * s, p.y * s};
  return l;
}

TEST(DomainPrep, LargeAndSmallScales) {
  for (double s : {1e-100, 1e-6, 1e6, 1e100}) {
    SCOPED_TRACE(::testing::Message() << "scale " << s);
    mesh_and_check(dom({scaled(rect(0, 0, 1, 1, 4), s), scaled(rect(0.25, 0.25, 0.75, 0.75, 2), s)}), 8, 40);
  }
}

// BUG: valid input at tiny scale fails with MeshingError (which errors.hpp
// reserves for bugs). At 1e-160 the check's area sum lands in the subnormal
// range ("area mismatch: quads cover 1.004e-320, the domain's area is
// 1e-320"); at 1e-170 orient2d's exact stage underflows (see
// Orient2d.DISABLED_ExactForTinyCoordinates) and the loop cannot be
// quadrangulated. Either mesh it (e.g. rescale internally) or refuse tiny
// coordinates with an InputError as read_poly refuses huge ones.
TEST(DomainPrep, TinyScaleMeshesOrIsRefused) {
  for (double s : {1e-160, 1e-170}) {
    SCOPED_TRACE(::testing::Message() << "scale " << s);
    try {
      const QuadMesh m = mesh(dom({scaled(rect(0, 0, 1, 1, 4), s)}));
      EXPECT_TRUE(check_mesh(m, dom({scaled(rect(0, 0, 1, 1, 4), s)})).ok());
    } catch (const InputError&) {
      // Refusing is acceptable.
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

// ---------------------------------------------------------------- errors

/// mesh(d) must throw InputError whose text contains every one of `words`.
void expect_input_error(const Domain& d, std::initializer_list<const char*> words) {
  try {
    mesh(d);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const char* w : words) EXPECT_NE(what.find(w), std::string::npos) << "'" << w << "' not in: " << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
  }
}

TEST(DomainPrepErrors, OddBoundaryEdgeCount) {
  Loop five{{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}, {}};
  expect_input_error(dom({five}), {"odd", "5 boundary edges"});
  // Odd only in total with a hole: 16 + 3.
  expect_input_error(dom({rect(0, 0, 4, 4, 4), Loop{{{1, 1}, {2, 1}, {1.5, 2}}, {}}}), {"odd", "19"});
}

// BUG (src/domain/prepare_domain.cpp, odd-region error): the parity that
// matters is the length of the region's walk, which counts leader edges,
// but the message reports only the loop edges: a corner cut off by a
// 3-edge leader (4 loop + 3 leader edges) is refused with "has 4 boundary
// edges, an odd number", and the 3-edge chord below with "has 8 boundary
// edges, an odd number". The count must be the odd one (and say leader
// edges count), or the user cannot see what to fix.
TEST(DomainPrepErrors, OddPartMessageCountsLeaderEdges) {
  expect_input_error(dom({rect(0, 0, 4, 4, 8)}, {leader({{1, 0}, {1, 0.5}, {0.5, 1}, {0, 1}})}), {"7", "leader"});
  expect_input_error(dom({rect(0, 0, 1, 1, 4)}, {leader({{0.5, 0}, {0.5, 1.0 / 3}, {0.5, 2.0 / 3}, {0.5, 1}})}),
                     {"11", "leader"});
}

TEST(DomainPrepErrors, CrossingLoops) {
  expect_input_error(dom({rect(0, 0, 2, 2, 2), rect(1.1, 1.3, 3, 3, 2)}), {"crosses", "loop 1", "loop 2"});
}

TEST(DomainPrepErrors, SelfIntersectingLoop) {
  Loop bow{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, {}};
  expect_input_error(dom({bow}), {"intersects itself"});
}

TEST(DomainPrepErrors, HoleTouchingTheOuterLoopAtANode) {
  // Hole with a corner on the outer loop's node (0, 1).
  Loop hole{{{0, 1}, {1, 0.5}, {1.5, 1}, {1, 1.5}}, {}};
  expect_input_error(dom({rect(0, 0, 2, 2, 2), hole}), {"touch", "(0, 1)"});
}

TEST(DomainPrepErrors, HoleTouchingTheOuterLoopInsideAnEdge) {
  // Hole corner in the middle of the outer edge (0,0)-(2,0).
  Loop hole{{{1, 0}, {1.5, 0.5}, {1, 1}, {0.5, 0.5}}, {}};
  expect_input_error(dom({rect(0, 0, 2, 2, 1), hole}), {"touches"});
}

TEST(DomainPrepErrors, LeaderOutsideTheDomain) {
  expect_input_error(dom({rect(0, 0, 1, 1, 2)}, {leader({{2, 2}, {3, 2}})}), {"leader", "outside"});
  // In a hole.
  expect_input_error(dom({rect(0, 0, 4, 4, 4), rect(1, 1, 3, 3, 2)}, {leader({{1.5, 2}, {2.5, 2}})}),
                     {"leader", "outside"});
}

TEST(DomainPrepErrors, LeaderCrossingTheBoundary) {
  expect_input_error(dom({rect(0, 0, 1, 1, 2)}, {leader({{0.5, 0.5}, {1.5, 0.6}})}), {"cross"});
}

TEST(DomainPrepErrors, LoopOfTwoNodes) {
  Loop two{{{0, 0}, {1, 0}}, {}};
  expect_input_error(dom({two}), {"at least 3", "2"});
  // A closing repeat of the first node does not count.
  Loop closed{{{0, 0}, {1, 0}, {0, 0}}, {}};
  expect_input_error(dom({closed}), {"at least 3"});
}

TEST(DomainPrepErrors, NaNCoordinate) {
  Loop l = rect(0, 0, 1, 1, 2);
  l.nodes[3].y = std::numeric_limits<double>::quiet_NaN();
  expect_input_error(dom({l}), {"finite"});
  Loop inf = rect(0, 0, 1, 1, 2);
  inf.nodes[5].x = std::numeric_limits<double>::infinity();
  expect_input_error(dom({inf}), {"finite"});
  expect_input_error(dom({rect(0, 0, 1, 1, 2)}, {leader({{0.5, 0.5}, {0.5, std::nan("")}})}), {"finite"});
}

TEST(DomainPrepErrors, HolePointInsideTheMeshedRegion) {
  expect_input_error(dom({rect(0, 0, 1, 1, 2)}, {}, {{0.5, 0.5}}), {"hole point", "(0.5, 0.5)"});
  // In the annulus rather than the hole.
  expect_input_error(dom({rect(0, 0, 4, 4, 4), rect(1, 1, 3, 3, 2)}, {}, {{0.5, 0.5}}), {"hole point"});
}

// BUG (contract mismatch, src/domain/face_classes.cpp vs domain.hpp): the
// header says of hole_points "each must lie in a hole, else it is an
// error", but a point outside every loop is silently accepted (only points
// inside the meshed region are refused). Either the doc or the check is wrong.
TEST(DomainPrepErrors, HolePointOutsideEveryLoop) {
  expect_input_error(dom({rect(0, 0, 4, 4, 8)}, {}, {{5, 5}}), {"hole point", "(5, 5)"});
}

TEST(DomainPrepErrors, NoLoopAndDuplicates) {
  expect_input_error(dom({}, {leader({{0, 0}, {1, 0}})}), {"no boundary loop"});
  Loop dup{{{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0.5}}, {}};
  expect_input_error(dom({dup}), {"zero-length"});
  // The same edge as a loop edge and a leader.
  expect_input_error(dom({rect(0, 0, 1, 1, 2)}, {leader({{0, 0}, {0.5, 0}})}), {"twice"});
}

}  // namespace
}  // namespace quadsplit
