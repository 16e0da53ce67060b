// Tests of check_mesh: a valid grid passes, and each kind of violation is
// reported on a mesh that is valid except for that one defect.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "check/domain_area.hpp"
#include "check/node_grid.hpp"
#include "quadsplit/check.hpp"

namespace quadsplit {
namespace {

std::int32_t grid_node(int nx, int i, int j) { return j * (nx + 1) + i; }

/// The counter-clockwise boundary nodes of an nx x ny grid, from (0, 0).
std::vector<std::int32_t> grid_boundary(int nx, int ny) {
  std::vector<std::int32_t> ring;
  for (int i = 0; i < nx; ++i) ring.push_back(grid_node(nx, i, 0));
  for (int j = 0; j < ny; ++j) ring.push_back(grid_node(nx, nx, j));
  for (int i = nx; i > 0; --i) ring.push_back(grid_node(nx, i, ny));
  for (int j = ny; j > 0; --j) ring.push_back(grid_node(nx, 0, j));
  return ring;
}

/// A valid mesh of unit squares covering [0, nx] x [0, ny].
QuadMesh grid_mesh(int nx, int ny) {
  QuadMesh mesh;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) mesh.nodes.push_back({static_cast<double>(i), static_cast<double>(j)});
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      mesh.quads.push_back({grid_node(nx, i, j), grid_node(nx, i + 1, j), grid_node(nx, i + 1, j + 1),
                            grid_node(nx, i, j + 1)});
    }
  }
  const auto ring = grid_boundary(nx, ny);
  for (std::size_t k = 0; k < ring.size(); ++k) {
    mesh.boundary_edges.push_back({ring[k], ring[(k + 1) % ring.size()], 1});
  }
  return mesh;
}

/// The domain of grid_mesh: one loop through its boundary nodes.
Domain grid_domain(int nx, int ny) {
  const QuadMesh mesh = grid_mesh(nx, ny);
  Loop loop;
  for (std::int32_t i : grid_boundary(nx, ny)) loop.nodes.push_back(mesh.nodes[i]);
  Domain domain;
  domain.loops.push_back(loop);
  return domain;
}

std::int32_t center_of_2x2() { return grid_node(2, 1, 1); }

bool has_problem(const CheckReport& report, const std::string& kind) {
  return std::any_of(report.problems.begin(), report.problems.end(),
                     [&](const std::string& p) { return p.rfind(kind + ":", 0) == 0; });
}

std::string listing(const CheckReport& report) {
  std::string text;
  for (const std::string& p : report.problems) text += p + "\n";
  return text;
}

#define EXPECT_PROBLEM(report, kind) EXPECT_TRUE(has_problem(report, kind)) << listing(report)

TEST(CheckMesh, ValidGridPasses) {
  const QuadMesh mesh = grid_mesh(2, 2);
  EXPECT_TRUE(check_mesh(mesh).ok()) << listing(check_mesh(mesh));
  EXPECT_TRUE(check_mesh(mesh, grid_domain(2, 2)).ok()) << listing(check_mesh(mesh, grid_domain(2, 2)));
}

TEST(CheckMesh, DomainLoopOrientationIsFree) {
  Domain domain = grid_domain(2, 2);
  std::reverse(domain.loops[0].nodes.begin(), domain.loops[0].nodes.end());
  EXPECT_TRUE(check_mesh(grid_mesh(2, 2), domain).ok());
}

TEST(CheckMesh, LargeValidGridPasses) {
  const QuadMesh mesh = grid_mesh(300, 200);
  const CheckReport report = check_mesh(mesh, grid_domain(300, 200));
  EXPECT_TRUE(report.ok()) << listing(report);
}

TEST(CheckMesh, ClockwiseQuad) {
  QuadMesh mesh;
  mesh.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.quads = {{0, 3, 2, 1}};
  EXPECT_PROBLEM(check_mesh(mesh), "clockwise quad");
}

TEST(CheckMesh, NonConvexQuad) {
  QuadMesh mesh = grid_mesh(2, 2);
  mesh.nodes[center_of_2x2()] = {1.9, 1.9};  // dents the top-right quad
  const CheckReport report = check_mesh(mesh, grid_domain(2, 2));
  EXPECT_PROBLEM(report, "non-convex quad");
  EXPECT_EQ(report.problems.size(), 1u) << listing(report);
}

TEST(CheckMesh, StraightCornerIsDegenerate) {
  QuadMesh mesh = grid_mesh(2, 2);
  // On the line from (2, 1) to (1, 2): a 180-degree corner of the top-right quad.
  mesh.nodes[center_of_2x2()] = {1.5, 1.5};
  const CheckReport report = check_mesh(mesh, grid_domain(2, 2));
  EXPECT_PROBLEM(report, "degenerate corner");
  EXPECT_EQ(report.problems.size(), 1u) << listing(report);
}

TEST(CheckMesh, TriangleWithRepeatedNode) {
  QuadMesh mesh;
  mesh.nodes = {{0, 0}, {1, 0}, {0, 1}};
  mesh.quads = {{0, 1, 2, 2}};
  EXPECT_PROBLEM(check_mesh(mesh), "repeated node in quad");
}

TEST(CheckMesh, InvalidNodeIndex) {
  QuadMesh mesh = grid_mesh(2, 2);
  mesh.quads[0][2] = 9;
  EXPECT_PROBLEM(check_mesh(mesh), "invalid node index");
  mesh.quads[0][2] = -1;
  EXPECT_PROBLEM(check_mesh(mesh), "invalid node index");
}

TEST(CheckMesh, EdgeInThreeQuads) {
  QuadMesh mesh;
  mesh.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, -1}, {1, -1}, {1, 2}, {0, 2}};
  mesh.quads = {{0, 1, 2, 3}, {1, 0, 4, 5}, {0, 1, 6, 7}};
  EXPECT_PROBLEM(check_mesh(mesh), "edge in more than two quads");
}

TEST(CheckMesh, EdgeTwiceInTheSameDirection) {
  QuadMesh mesh;
  // Two quads above the edge 0-1, overlapping: both run it 0 -> 1.
  mesh.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {1, 2}, {0, 2}};
  mesh.quads = {{0, 1, 2, 3}, {0, 1, 4, 5}};
  EXPECT_PROBLEM(check_mesh(mesh), "edge used twice in the same direction");
}

TEST(CheckMesh, HangingNode) {
  QuadMesh mesh;
  // A tall quad on the left, two on the right: node 4 = (1, 1) hangs on edge 1-2.
  mesh.nodes = {{0, 0}, {1, 0}, {1, 2}, {0, 2}, {1, 1}, {2, 0}, {2, 1}, {2, 2}};
  mesh.quads = {{0, 1, 2, 3}, {1, 5, 6, 4}, {4, 6, 7, 2}};
  EXPECT_PROBLEM(check_mesh(mesh), "hanging node");
}

TEST(CheckMesh, HangingNodeFoundInLargeMesh) {
  QuadMesh mesh = grid_mesh(200, 200);
  // Merge the quads left and right of the vertical edge x = 100, y in [50, 51]
  // into a wide one whose bottom edge passes through node (100, 50).
  const auto n = [](int i, int j) { return grid_node(200, i, j); };
  const auto quad_at = [](int i, int j) { return static_cast<std::size_t>(j * 200 + i); };
  mesh.quads[quad_at(99, 50)] = {n(99, 50), n(101, 50), n(101, 51), n(99, 51)};
  mesh.quads.erase(mesh.quads.begin() + static_cast<std::ptrdiff_t>(quad_at(100, 50)));
  const CheckReport report = check_mesh(mesh);
  EXPECT_PROBLEM(report, "hanging node");
  EXPECT_NE(listing(report).find("node " + std::to_string(n(100, 50)) + " "), std::string::npos) << listing(report);
}

TEST(CheckMesh, UnusedNode) {
  QuadMesh mesh = grid_mesh(2, 2);
  mesh.nodes.push_back({5, 5});
  EXPECT_PROBLEM(check_mesh(mesh), "unused node");
}

// The node sort keys coordinates by their bits: -0 must still equal +0, and
// negative coordinates must sort below positive ones.
TEST(CheckMesh, DuplicateNodeCoordinatesAcrossSignedZero) {
  QuadMesh mesh = grid_mesh(2, 2);
  for (Point& p : mesh.nodes) p = {p.x - 1.0, p.y - 1.0};  // nodes (-1..1, -1..1), (0, 0) in the middle
  const CheckReport valid = check_mesh(mesh);
  EXPECT_TRUE(valid.ok()) << listing(valid);
  mesh.nodes.push_back({-0.0, 0.0});
  const CheckReport report = check_mesh(mesh);
  EXPECT_PROBLEM(report, "duplicate node coordinates");
}

TEST(CheckMesh, DuplicateNodeCoordinates) {
  QuadMesh mesh = grid_mesh(1, 1);
  mesh.nodes.push_back(mesh.nodes[2]);
  mesh.quads[0][2] = 4;
  for (TaggedEdge& e : mesh.boundary_edges) {
    if (e.a == 2) e.a = 4;
    if (e.b == 2) e.b = 4;
  }
  const CheckReport report = check_mesh(mesh);
  EXPECT_PROBLEM(report, "duplicate node coordinates");
  EXPECT_PROBLEM(report, "unused node");
}

TEST(CheckMesh, MissingBoundaryEdge) {
  QuadMesh mesh = grid_mesh(2, 2);
  mesh.boundary_edges.pop_back();
  const CheckReport report = check_mesh(mesh);
  EXPECT_PROBLEM(report, "unlisted boundary edge");
  EXPECT_EQ(report.problems.size(), 1u) << listing(report);
}

TEST(CheckMesh, BoundaryEdgeAgainstItsQuad) {
  QuadMesh mesh = grid_mesh(2, 2);
  std::swap(mesh.boundary_edges[0].a, mesh.boundary_edges[0].b);
  EXPECT_PROBLEM(check_mesh(mesh), "boundary edge against its quad");
}

TEST(CheckMesh, BoundaryEdgeListedTwice) {
  QuadMesh mesh = grid_mesh(2, 2);
  mesh.boundary_edges.push_back(mesh.boundary_edges[3]);
  EXPECT_PROBLEM(check_mesh(mesh), "boundary edge listed twice");
}

TEST(CheckMesh, InteriorEdgeListedAsBoundary) {
  QuadMesh mesh = grid_mesh(2, 2);
  mesh.boundary_edges.push_back({grid_node(2, 1, 0), center_of_2x2(), 1});
  EXPECT_PROBLEM(check_mesh(mesh), "boundary edge inside the mesh");
}

TEST(CheckMesh, ListedEdgeThatIsNoMeshEdge) {
  QuadMesh mesh = grid_mesh(2, 2);
  mesh.boundary_edges.push_back({0, center_of_2x2(), 1});
  EXPECT_PROBLEM(check_mesh(mesh), "boundary edge not a mesh edge");
}

TEST(CheckMesh, LeaderEdgeMustBeInterior) {
  QuadMesh mesh = grid_mesh(2, 2);
  mesh.leader_edges.push_back({grid_node(2, 1, 0), center_of_2x2(), 0});
  EXPECT_TRUE(check_mesh(mesh).ok()) << listing(check_mesh(mesh));
  mesh.leader_edges.push_back({0, 1, 0});  // a boundary edge
  EXPECT_PROBLEM(check_mesh(mesh), "leader edge not between two quads");
}

TEST(CheckMesh, WrongArea) {
  // The domain has a hole around the center cell of a 3 x 3 grid, the mesh
  // fills it: area 9 against 8. (A mesh that passes every other check covers
  // its domain exactly, so a wrong area always comes with other problems.)
  Domain domain = grid_domain(3, 3);
  domain.loops.push_back(Loop{{{1, 1}, {1, 2}, {2, 2}, {2, 1}}, {}});
  const CheckReport report = check_mesh(grid_mesh(3, 3), domain);
  EXPECT_PROBLEM(report, "area mismatch");
  EXPECT_NE(listing(report).find("quads cover 9, the domain's area is 8"), std::string::npos) << listing(report);
}

TEST(CheckMesh, MovedBoundaryNode) {
  QuadMesh mesh = grid_mesh(2, 2);
  mesh.nodes[grid_node(2, 1, 0)].y = -1e-12;  // still valid on its own
  EXPECT_TRUE(check_mesh(mesh).ok()) << listing(check_mesh(mesh));
  const CheckReport report = check_mesh(mesh, grid_domain(2, 2));
  EXPECT_PROBLEM(report, "domain node not in the mesh");
}

TEST(CheckMesh, DomainEdgeMissingFromTheMeshBoundary) {
  Domain domain = grid_domain(2, 2);
  // Route the loop through the center: its edges there are interior or absent.
  domain.loops[0].nodes.insert(domain.loops[0].nodes.begin() + 2, Point{1, 1});
  const CheckReport report = check_mesh(grid_mesh(2, 2), domain);
  EXPECT_PROBLEM(report, "domain loop edge not in the mesh");
  EXPECT_PROBLEM(report, "domain loop edge not on the mesh boundary");
  EXPECT_PROBLEM(report, "boundary edge count");
}

TEST(CheckMesh, MissingLeaderEdge) {
  QuadMesh mesh = grid_mesh(2, 2);
  Domain domain = grid_domain(2, 2);
  domain.leaders.push_back(Leader{{{1, 0}, {1, 1}}, {}});
  mesh.leader_edges.push_back({grid_node(2, 1, 0), center_of_2x2(), 0});
  EXPECT_TRUE(check_mesh(mesh, domain).ok()) << listing(check_mesh(mesh, domain));
  domain.leaders[0].nodes.push_back({2, 2});  // (1, 1) -> (2, 2) is a diagonal
  EXPECT_PROBLEM(check_mesh(mesh, domain), "domain leader edge not in the mesh");
}

TEST(CheckMesh, ProblemsAreCappedPerKind) {
  QuadMesh mesh = grid_mesh(4, 4);
  for (int k = 0; k < 12; ++k) mesh.nodes.push_back({100.0 + k, 0});
  const CheckReport report = check_mesh(mesh);
  ASSERT_EQ(report.problems.size(), 6u) << listing(report);
  EXPECT_EQ(report.problems.back(), "unused node: 7 more (12 in total)");
}

TEST(DomainArea, NestingDecidesHolesAndIslands) {
  const auto square = [](double lo, double hi) {
    return Loop{{{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}}, {}};
  };
  Domain domain;
  domain.loops = {square(0, 10), square(1, 9), square(2, 8)};  // outer, hole, island
  std::reverse(domain.loops[2].nodes.begin(), domain.loops[2].nodes.end());  // orientation is ignored
  EXPECT_EQ(detail::checking::nesting_depths(domain), (std::vector<int>{0, 1, 2}));
  EXPECT_DOUBLE_EQ(detail::checking::domain_area(domain), 100.0 - 64.0 + 36.0);
}

TEST(DomainArea, LocateIsExactOnTheBoundary) {
  const std::vector<Point> triangle = {{0, 0}, {3, 0}, {0, 3}};
  using detail::checking::Location;
  EXPECT_EQ(detail::checking::locate({1, 1}, triangle), Location::Inside);
  EXPECT_EQ(detail::checking::locate({1.5, 1.5}, triangle), Location::OnBoundary);
  EXPECT_EQ(detail::checking::locate({1.5, 1.5000000000000002}, triangle), Location::Outside);
  EXPECT_EQ(detail::checking::locate({0, 3}, triangle), Location::OnBoundary);
  EXPECT_EQ(detail::checking::locate({-1, 3}, triangle), Location::Outside);
}

/// Nodes on the line through (0, 0) and (dx, dy) every step, among scattered others.
std::vector<Point> nodes_on_a_line(int dx, int dy, int steps) {
  std::vector<Point> nodes;
  for (int k = 0; k <= steps; ++k) nodes.push_back({double(k * dx), double(k * dy)});
  std::uint32_t state = 12345;
  for (int k = 0; k < 5000; ++k) {
    state = state * 1664525u + 1013904223u;
    const double x = (state >> 8) % 10000 / 10.0;
    state = state * 1664525u + 1013904223u;
    nodes.push_back({x, (state >> 8) % 10000 / 10.0});
  }
  return nodes;
}

TEST(NodeGrid, VisitsEveryNodeOnLongSegments) {
  for (const auto& [dx, dy] : {std::pair{7, 3}, std::pair{3, 7}, std::pair{10, 0}, std::pair{0, 10},
                               std::pair{10, 10}}) {
    const int steps = 95;
    const std::vector<Point> nodes = nodes_on_a_line(dx, dy, steps);
    const detail::checking::NodeGrid grid(nodes);
    std::vector<bool> seen(nodes.size(), false);
    grid.for_each_near_segment(nodes[steps], nodes[0], [&](std::int32_t i) { seen[i] = true; });
    const auto on_line_seen = std::count(seen.begin(), seen.begin() + steps + 1, true);
    EXPECT_EQ(on_line_seen, steps + 1) << "direction " << dx << ", " << dy;
    // Only a thin band is visited, not the segment's whole bounding box.
    EXPECT_LT(std::count(seen.begin(), seen.end(), true), 1000);
  }
}

}  // namespace
}  // namespace quadsplit
