// Regression tests for bugs the stress campaign (tests/stress) and the fuzz
// targets (fuzz/) found: each input failed before its fix.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/work_mesh.hpp"
#include "quadsplit/quadsplit.hpp"
#include "geometry/convex_quad.hpp"
#include "split/channel_ladder.hpp"
#include "split/direct_quadrangulation.hpp"
#include "split/free_node_placement.hpp"
#include "split/loop_clearance.hpp"
#include "split/triangle_fallback.hpp"
#include "support/adversarial_domains.hpp"

namespace {

const std::string kData = QUADSPLIT_TEST_DATA;

// Meshes tests/data/regressions/NAME: a valid mesh of more than min_quads quads.
void expect_valid_mesh(const std::string& name, std::size_t min_quads = 100) {
  const quadsplit::Domain domain = quadsplit::read_poly(kData + "/regressions/" + name);
  const quadsplit::QuadMesh mesh = quadsplit::mesh(domain);
  EXPECT_TRUE(quadsplit::check_mesh(mesh, domain).ok()) << name;
  EXPECT_GT(mesh.quads.size(), min_quads) << name;
}

// The triangle fallback tries ear clipping twice (with, then without the
// sliver clearance); the second pass used to append its triangles to the
// first pass's, so a loop that only the second pass can do always failed.
TEST(Regression, FallbackSecondPassStartsFromScratch) {
  // A channel 7.5e-9 wide between a hole and the boundary, closed by a split
  // line: every quad is thinner than the clearance 4e-8.
  const quadsplit::Point channel[] = {
      {0.06318849487392536, -1.3955581225068476}, {0.054542740020679374, -1.4048899196429594},
      {0.046616558240367589, -1.4134450454466996}, {0.2174701191411591, -1.2309373449858161},
      {0.38832368004195056, -1.0484296445249326}, {0.55917724094274202, -0.86592194406404932},
      {0.73003080184353353, -0.68341424360316594}, {0.72936397992954949, -0.68412653927847578},
      {0.42475533744702837, -1.0095129262340123}, {0.12014669496450725, -1.334899313189549}};
  quadsplit::detail::WorkMesh work;
  quadsplit::detail::Walk walk;
  for (const quadsplit::Point& p : channel) walk.push_back(work.add_node(p, 0.1, true, 2));
  work.clearance = 4e-8;
  ASSERT_TRUE(quadsplit::detail::quadrangulate_by_triangles(walk, work));
  EXPECT_GT(work.quads.size(), 0u);
}

TEST(Regression, HoleNearlyTouchingTwoSidesMeshes) {
  expect_valid_mesh("touching_holes_gap_7e-9.poly");
}

// touching_holes seed 187: a 10-node channel loop (holes 1e-9..1e-3 of the
// box apart) for which every triangulation has a needle that rounding cannot
// split; the fallback now tries quads from the loop's own nodes. Since the
// per-loop clearance (session 9) it needs far fewer quads (318 -> 66, mean
// scaled Jacobian 0.095 -> 0.259, qmcheck PASS both).
TEST(Regression, TouchingHolesChannelByDirectQuads) {
  expect_valid_mesh("touching_holes_187_direct_quads.poly", 50);
}

// touching_holes seed 148 (offset 1.2e13): no triangulation and no quads from
// its own nodes fit a 10-node loop, but a bare diagonal cuts it into two that
// the fallback can do.
TEST(Regression, TouchingHolesLoopCutByBareDiagonal) {
  expect_valid_mesh("touching_holes_148_diagonal_cut.poly");
}

// touching_holes seed 199: a 14-node loop between holes nearly touching;
// neither triangles, nor quads from its own nodes, nor diagonal cuts into
// such pieces fit, until the pieces of a cut could also be 6-node loops
// done by a 6-node pattern without the sliver clearance.
TEST(Regression, TouchingHolesSlitMouthBySixNodePattern) {
  expect_valid_mesh("touching_holes_199_six_node_half.poly");
}

// touching_holes seed 353: a 24-node channel loop that needs cuts of cuts of
// cuts (two levels were not enough) before its pieces can be done.
TEST(Regression, TouchingHolesChannelByThreeLevelsOfCuts) {
  expect_valid_mesh("touching_holes_353_three_cuts.poly");
}

// touching_holes seeds 37, 718 and 1649: channels between nearly touching
// holes (seed 37: a 40-node loop 650 ulps high and 2.2e-2 long at y = 153,
// a slit of 5e-11 opening into it) where every earlier resort failed; the
// triangulation whose new nodes are placed by free_node_placement fits them.
// Seed 37 also needs quads whose rounded shoelace area is not positive (too
// small for the sum's rounding at y = 153), which check_mesh (exact) accepts.
TEST(Regression, TouchingHolesChannelByFreeNodePlacement) {
  expect_valid_mesh("touching_holes_37_free_nodes.poly");
}

TEST(Regression, TouchingHolesOffsetChannelsByFreeNodePlacement) {
  expect_valid_mesh("touching_holes_718_free_nodes.poly");   // scale 4.8e3, offset 3.6e8
  expect_valid_mesh("touching_holes_1649_free_nodes.poly");  // scale 2.9e5, offset 2.3e11
}

// Channels under 0.1 ulp high at the clusters of their walls (seed 712:
// nodes 1e-11 apart facing nodes 1e-5 apart across 2e-11; seed 977: a strip
// 31 ulps high at offset 3.6e8 whose walls are exactly straight, 9 nodes on
// one and 3 on the other): no triangulation's new nodes fit, nor do quads
// from the loop's own nodes; a ring of quads with one new node per loop node
// and the inner loop quadrangulated (split/channel_ring.hpp) does. Seeds
// 2382 (a loop of 36 nodes), 2429 (46 nodes, scale 3.5e-5, offset 8.5) and
// 2954 (8 nodes, scale 3.4e-3, offset 2.7e3) failed the same way.
TEST(Regression, TouchingHolesChannelByRingOfQuads) {
  expect_valid_mesh("touching_holes_712_ring.poly");
  expect_valid_mesh("touching_holes_977_ring.poly");
  expect_valid_mesh("touching_holes_2382_ring.poly");
  expect_valid_mesh("touching_holes_2429_ring.poly");
  expect_valid_mesh("touching_holes_2954_ring.poly");
}

// Seed 713: a channel 1,780 ulps high whose single long top edge has corners
// of 2e-3 and 4e-3 rad at its ends, where the loop dips into pockets past the
// ends of the far wall. The ring nodes of those corners, placed along the
// bisector by the room at the node divided by the sine of half the corner,
// lay in the pockets, so the ring quad on the top edge crossed the far wall;
// starts kept within the clearance of each node's two edges mesh it. Seeds
// 1316 (38 nodes, an L-shaped channel) and 3864 (26 nodes, offset 1.25e5)
// needed the same starts.
TEST(Regression, TouchingHolesRingWithinEdgeClearance) {
  expect_valid_mesh("touching_holes_713_ring_clearance.poly");
  expect_valid_mesh("touching_holes_1316_ring_clearance.poly");
  expect_valid_mesh("touching_holes_3864_ring_clearance.poly");
}

// Seed 1316 meshed (ring of quads) but over its stress CPU bound (0.5 s +
// 200 us per input node and quad = 0.75 s; 0.63-0.84 s measured). Its
// fallback loops went through every cut of the cut search, which met the
// same failing sub-loops again and again, and through every triangulation's
// free-node placement twice, the second time (without the shoelace test)
// also for the placements that had never got their corners right. Failed
// sub-loops are now not done again and those placements not run again
// (same meshes where they succeeded); counted, not timed, the fallback's
// effort (loops tried by the cut search plus placements) on this domain is
// 1,559 against 2,382 without that. With the thin-gap cuts (below) it meshes
// 713 quads in about 0.36 CPU s.
TEST(Regression, TouchingHoles1316FallbackEffortBounded) {
  const quadsplit::Domain domain = quadsplit::read_poly(kData + "/regressions/touching_holes_1316_ring_clearance.poly");
  quadsplit::MeshOptions options;
  options.threads = 1;  // the effort is counted per thread
  quadsplit::detail::fallback_effort() = 0;
  const quadsplit::QuadMesh mesh = quadsplit::mesh(domain, options);
  const std::size_t effort = quadsplit::detail::fallback_effort();
  EXPECT_TRUE(quadsplit::check_mesh(mesh, domain).ok());
  EXPECT_LT(effort, 2000u) << effort;
}

// Two rectangular holes 1e-9 apart (of a unit square), their facing sides'
// nodes exactly opposite: the split search refuses lines across the gap
// (under its sliver clearance), so the gap went to the fallback, which put
// 38 free nodes into it, all within the independent checker's hanging-node
// tolerance (1e-9 of the diagonal) of a wall. Now the loop is first cut by
// bare edges between facing wall nodes and each cell is one quad, wall to wall.
TEST(Regression, GapBelowCheckerToleranceMeshedWallToWall) {
  const quadsplit::Domain domain = quadsplit::read_poly(kData + "/regressions/holes_gap_1e-9_aligned.poly");
  const quadsplit::QuadMesh mesh = quadsplit::mesh(domain);
  EXPECT_TRUE(quadsplit::check_mesh(mesh, domain).ok());
  int in_gap = 0;
  for (const quadsplit::Point& p : mesh.nodes) in_gap += p.x > 0.4999999995 && p.x < 0.5000000005 && p.y > 0.3 && p.y < 0.7;
  EXPECT_EQ(in_gap, 0);
}

// touching_holes seeds 4865 and 2905: a channel 3 ulps wide (4865, at x =
// 4.4e10, walls of 13 and 6 nodes, opening into a triangle) or 292 ulps wide
// (2905, walls of 3 and 8 nodes) left a loop that no triangulation, no quads
// from its own nodes and no placement of free nodes could do: MeshingError.
// Now the loop is a ladder across the channel with one zigzag row of free
// nodes (split/channel_ladder.hpp). The independent checker still reports
// hanging nodes there: the inputs' own vertices lie within its tolerance
// (1e-9 of the diagonal) of the other wall's segments.
TEST(Regression, TouchingHolesUlpChannelLadder) {
  for (const char* name : {"touching_holes_4865_channel_ladder.poly", "touching_holes_2905_channel_ladder.poly"}) {
    const quadsplit::Domain domain = quadsplit::read_poly(kData + "/regressions/" + name);
    quadsplit::QuadMesh mesh;
    EXPECT_NO_THROW(mesh = quadsplit::mesh(domain)) << name;
    EXPECT_TRUE(quadsplit::check_mesh(mesh, domain).ok()) << name;
    EXPECT_GT(mesh.quads.size(), 100u) << name;
  }
}

// The 14-node loop of seed 2905 that threw: walls 292 ulps apart at x =
// -14219.19717158, one of 3 nodes (1..3) and one of 8 (5..12), a triangle at
// the top (node 4) and a sliver at the bottom (13, 0). The ladder's quads
// are strictly convex and cover the loop exactly once (their areas add up to
// the loop's).
TEST(Regression, ChannelLadderTilesUlpChannelLoop) {
  const quadsplit::Point loop[] = {
      {-14219.197181557316, 26423.944470026872}, {-14219.197171584563, 26423.936879708312},
      {-14219.197171584563, 26424.417861663649}, {-14219.197171584563, 26424.898843618983},
      {-14219.2581312107, 26424.837090613342},   {-14219.197171585094, 26424.803487439971},
      {-14219.197171585094, 26424.639376704923}, {-14219.197171585094, 26424.475265969872},
      {-14219.197171585094, 26424.311155234824}, {-14219.197171585094, 26424.311152641469},
      {-14219.197171585094, 26424.205501839824}, {-14219.197171585094, 26424.09985103818},
      {-14219.197171585094, 26423.994200236535}, {-14219.197180409323, 26423.987378375856}};
  quadsplit::detail::WorkMesh work;
  quadsplit::detail::Walk walk;
  for (const quadsplit::Point& p : loop) walk.push_back(work.add_node(p, 0.1, true, 2));
  ASSERT_TRUE(quadsplit::detail::channel_ladder(walk, work));
  ASSERT_GT(work.quads.size(), 6u);
  // Areas about the first node (small coordinates, little cancellation).
  const quadsplit::Point o = loop[0];
  auto twice_area = [&](const std::vector<quadsplit::Point>& p) {
    long double a = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const quadsplit::Point &u = p[k], &v = p[(k + 1) % p.size()];
      a += static_cast<long double>(u.x - o.x) * (v.y - o.y) - static_cast<long double>(v.x - o.x) * (u.y - o.y);
    }
    return a;
  };
  long double covered = 0;
  for (const auto& q : work.quads) {
    const auto& p = work.pts;
    EXPECT_TRUE(quadsplit::detail::strictly_convex(p[q[0]], p[q[1]], p[q[2]], p[q[3]]));
    covered += twice_area({p[q[0]], p[q[1]], p[q[2]], p[q[3]]});
  }
  const long double whole = twice_area(std::vector<quadsplit::Point>(std::begin(loop), std::end(loop)));
  EXPECT_NEAR(static_cast<double>(covered / whole), 1.0, 1e-6);
}

// A needle spike from the side of a unit square whose base is 2 ulps wide:
// only one quad can hold its tip, and that quad's fourth corner must lie in
// the spike's cone beyond the base, inside the square (cut_off_spike).
TEST(Regression, SubUlpNeedleSpikeMeshes) {
  expect_valid_mesh("needle_spike_1ulp.poly");        // tip at (2, 0.5)
  expect_valid_mesh("needle_spike_1ulp_short.poly");  // tip at (1.1, 0.5)
}

// free_node_placement: a 2 x 2 square of 8 fixed nodes and one free centre
// node started at (1.5, 0.2), where quad (1,0) (2,0) (2,1) c turns the wrong
// way at c; the node moves until all four quads are strictly convex. In a
// patch where no position works (c would have to be on both sides of the
// line x = 1) it fails and leaves the node where it was.
TEST(Regression, FreeNodePlacementFixesOrRefuses) {
  using quadsplit::detail::place_free_nodes;
  using quadsplit::detail::strictly_convex;
  quadsplit::detail::WorkMesh w;
  const quadsplit::Point ring[] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  for (const quadsplit::Point& p : ring) w.add_node(p, 1.0, true, 2);
  const std::size_t first = w.size();
  const quadsplit::detail::NodeId c = w.add_node({1.5, 0.2}, 1.0, false, 4);
  w.quads = {{0, 1, c, 7}, {1, 2, 3, c}, {c, 3, 4, 5}, {7, c, 5, 6}};
  ASSERT_FALSE(strictly_convex(w.pts[1], w.pts[2], w.pts[3], w.pts[c]));
  ASSERT_TRUE(place_free_nodes(w, first, 0, true));
  for (const auto& q : w.quads) EXPECT_TRUE(strictly_convex(w.pts[q[0]], w.pts[q[1]], w.pts[q[2]], w.pts[q[3]]));

  quadsplit::detail::WorkMesh v;
  const quadsplit::Point tri[] = {{0, 0}, {1, 0}, {2, 0}, {1, 1}};
  for (const quadsplit::Point& p : tri) v.add_node(p, 1.0, true, 2);
  const quadsplit::detail::NodeId d = v.add_node({1.2, 0.4}, 1.0, false, 4);
  v.quads = {{0, 1, d, 3}, {1, 2, 3, d}};
  EXPECT_FALSE(place_free_nodes(v, 4, 0, false));
  EXPECT_EQ(v.pts[d].x, 1.2);
  EXPECT_EQ(v.pts[d].y, 0.4);
}

// Quads straight from the loop's nodes: a 3 x 1 strip of 8 nodes gives its 3
// squares; a triangle with a node in the middle of one side has only a quad
// with a straight corner, which is refused (nothing appended).
TEST(Regression, DirectQuadsUseOnlyStrictlyConvexQuads) {
  using quadsplit::detail::quadrangulate_directly;
  quadsplit::detail::WorkMesh strip;
  quadsplit::detail::Walk strip_walk;
  const quadsplit::Point line[] = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {2, 1}, {1, 1}, {0, 1}};
  for (const quadsplit::Point& p : line) strip_walk.push_back(strip.add_node(p, 1.0, true, 2));
  ASSERT_TRUE(quadrangulate_directly(strip_walk, strip));
  ASSERT_EQ(strip.quads.size(), 3u);
  for (const auto& q : strip.quads) {
    double area = 0;
    for (int k = 0; k < 4; ++k) {
      const quadsplit::Point &u = strip.pts[q[k]], &v = strip.pts[q[(k + 1) % 4]];
      area += u.x * v.y - v.x * u.y;
    }
    EXPECT_DOUBLE_EQ(area, 2.0);  // twice the unit square's area
  }
  quadsplit::detail::WorkMesh tri;
  quadsplit::detail::Walk tri_walk;
  const quadsplit::Point corners[] = {{0, 0}, {1, 0}, {2, 0}, {1, 1}};
  for (const quadsplit::Point& p : corners) tri_walk.push_back(tri.add_node(p, 1.0, true, 2));
  EXPECT_FALSE(quadrangulate_directly(tri_walk, tri));
  EXPECT_TRUE(tri.quads.empty());
}

}  // namespace

namespace {

// fuzz_mesh: a loop whose last node repeats its first is accepted by the
// domain stage (the closing node is dropped), but check_mesh still wanted the
// zero-length closing edge 0-0 in the mesh, so mesh() threw MeshingError.
TEST(Regression, LoopClosedByRepeatingItsFirstNodeMeshes) {
  quadsplit::Domain d;
  d.loops.push_back({{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}, {0, 0}}, {}});
  EXPECT_EQ(quadsplit::boundary_edge_count(d), 6u);
  const quadsplit::QuadMesh mesh = quadsplit::mesh(d);
  EXPECT_EQ(mesh.quads.size(), 2u);
  EXPECT_EQ(mesh.boundary_edges.size(), 6u);
  EXPECT_TRUE(quadsplit::check_mesh(mesh, d).ok());
  // An odd count stays an input error with the closing node repeated too.
  d.loops[0].nodes.insert(d.loops[0].nodes.begin() + 1, {0.5, 0});
  EXPECT_THROW(quadsplit::mesh(d), quadsplit::InputError);
}

}  // namespace

namespace {

// A strip 1 x w with 12 edges along each long side and 3 across each end
// (stress thin_channel): a line from an end node to the opposite end wanted
// 1 / (w / 3) edges (432 for w = 0.0069, 17,715 for a narrower strip), every
// cell cut off later wanted 36 along it, and the mesh had about 3,000 quads
// (100 us per quad); the narrowest ran for minutes. Lines finer than the
// boundary they separate are now limited by it.
quadsplit::Domain strip(double w, int along, int across) {
  quadsplit::Domain d;
  std::vector<quadsplit::Point> p;
  for (int i = 0; i < along; ++i) p.push_back({static_cast<double>(i) / along, 0});
  for (int i = 0; i < across; ++i) p.push_back({1, w * i / across});
  for (int i = 0; i < along; ++i) p.push_back({1 - static_cast<double>(i) / along, w});
  for (int i = 0; i < across; ++i) p.push_back({0, w - w * i / across});
  d.loops.push_back({p, {}});
  return d;
}

TEST(Regression, ThinStripLinesAreNotFinerThanItsBoundary) {
  for (const double w : {0.0069, 1e-4, 1e-6}) {
    SCOPED_TRACE(w);
    const quadsplit::Domain d = strip(w, 12, 3);
    const quadsplit::QuadMesh mesh = quadsplit::mesh(d);
    EXPECT_TRUE(quadsplit::check_mesh(mesh, d).ok());
    // 36 quads would be a structured strip; before the fix 3,000 and more.
    EXPECT_LT(mesh.quads.size(), 400u);
  }
}

}  // namespace

namespace {

// Stress thin_channel seed 599 (scale 0.15): a 0.6 x 1e-4 strip whose first
// line wanted 17,715 nodes; it ran for minutes.
TEST(Regression, StressThinChannel599MeshesQuickly) {
  const auto c = quadsplit::testing::adversarial_domain(quadsplit::testing::StressKind::ThinChannel, 599, 0.15);
  const quadsplit::QuadMesh mesh = quadsplit::mesh(c.domain);
  EXPECT_TRUE(quadsplit::check_mesh(mesh, c.domain).ok());
  EXPECT_LT(mesh.quads.size(), 200u);
}

}  // namespace

// Stress leaders seed 2004: a boundary-fan rotation (cleanup/boundary_fan.*)
// removed an edge between two input nodes that was a leader's, and the
// invariant check then refused the mesh; such an edge is never rotated now.
TEST(Regression, BoundaryFanKeepsLeaderEdges) {
  const quadsplit::Domain domain = quadsplit::read_poly(kData + "/regressions/leaders_2004_fan_keeps_leader.poly");
  ASSERT_EQ(domain.leaders.size(), 1u);
  const quadsplit::QuadMesh mesh = quadsplit::mesh(domain);  // threw "leader edge not a mesh edge"
  EXPECT_TRUE(quadsplit::check_mesh(mesh, domain).ok());
  EXPECT_GT(mesh.quads.size(), 50u);
}

// touching_holes seed 5507: a 4 x 3 grid of rectangular holes whose first two
// rows are 2.2e-8 apart (1.05e-8 of the diagonal, under the split clearance
// of 2e-8 of the diagonal, above the checker's tolerance). Every quad holding
// one of the slit's 2.2e-8 edges has a corner within the clearance of an
// edge, so no split half or 6-node patch holding it was accepted: the loops
// were split by corner cuts again and again (each adding two nodes) and
// ended in the fallback, 3,430 quads for 84 input nodes (mean SJ 0.075,
// 1.3 CPU s, over its stress bound). Each loop is now meshed with a
// clearance of at most a quarter of its shortest edge (loop_clearance):
// 149 quads, mean SJ 0.38.
TEST(Regression, TouchingHoles5507SlitUnderClearanceFewQuads) {
  const quadsplit::Domain domain =
      quadsplit::read_poly(kData + "/regressions/touching_holes_5507_slit_clearance.poly");
  ASSERT_EQ(domain.loops.size(), 13u);
  const quadsplit::QuadMesh mesh = quadsplit::mesh(domain);
  EXPECT_TRUE(quadsplit::check_mesh(mesh, domain).ok());
  EXPECT_LT(mesh.quads.size(), 400u);
  EXPECT_GT(quadsplit::summarize_quality(mesh).mean_scaled_jacobian, 0.25);
}

// touching_holes seed 4748, at scale 1.3e-5: a rotated 3 x 4 grid of holes
// whose corners lie 1.5e-14 apart (6.5e-10 of the diagonal, under the
// independent checker's tolerance). With the loop clearance floored at 2e-9
// of the diagonal (3e-14), a 24-node loop along the boundary with four such
// edges was in no quad and no triangulation: MeshingError. Below 4 x that
// floor the loop's own edge decides (down to 64 ulps).
TEST(Regression, TouchingHoles4748NodesUnderCheckerToleranceMesh) {
  const quadsplit::Domain domain =
      quadsplit::read_poly(kData + "/regressions/touching_holes_4748_nodes_1e-14_apart.poly");
  ASSERT_EQ(domain.loops.size(), 13u);
  const quadsplit::QuadMesh mesh = quadsplit::mesh(domain);  // threw MeshingError
  EXPECT_TRUE(quadsplit::check_mesh(mesh, domain).ok());
  EXPECT_GT(mesh.quads.size(), 50u);
}

// loop_clearance's three regimes on a unit-diagonal walk (clearance 2e-8): a
// loop of long edges keeps the clearance, a 2.2e-8 edge lowers it to a
// quarter of itself, an edge between the checker's tolerance (1e-9) and
// 8e-9 keeps the floor 2e-9, and one under the tolerance lowers it again.
TEST(Regression, LoopClearanceFollowsShortestEdge) {
  using quadsplit::detail::loop_clearance;
  auto clearance_with_edge = [](double e) {
    quadsplit::detail::WorkMesh w;
    quadsplit::detail::Walk walk;
    const quadsplit::Point ring[] = {{0, 0}, {0.5, 0}, {0.5, 0.5}, {0.5, 0.5 + e}, {0, 0.5 + e}};
    for (const quadsplit::Point& p : ring) walk.push_back(w.add_node(p, 0.5, true, 2));
    w.clearance = 2e-8;
    return loop_clearance(walk, w, 1.0);
  };
  EXPECT_EQ(clearance_with_edge(0.25), 2e-8);
  EXPECT_NEAR(clearance_with_edge(2.2e-8), 0.25 * 2.2e-8, 1e-15);  // the edge is 0.5 + e - 0.5, rounded
  EXPECT_EQ(clearance_with_edge(4e-9), 2e-9);
  EXPECT_NEAR(clearance_with_edge(4e-10), 1e-10, 1e-15);
}
