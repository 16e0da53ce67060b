// Tests of read_poly: the .poly syntax, the split of segments into loops and
// leaders, tags, subdivision and parity, and one test per error path checking
// that the message names the line and says what to change.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/predicates.hpp"
#include "io/poly_checks.hpp"
#include "io/poly_graph.hpp"
#include "quadsplit/errors.hpp"
#include "quadsplit/io.hpp"

namespace quadsplit {
namespace {

// ---------------------------------------------------------------------------
// Helpers.

Domain read(const std::string& text, const PolyReadOptions& options = {},
            std::vector<std::string>* warnings = nullptr) {
  std::istringstream in(text);
  return read_poly(in, "test.poly", options, warnings);
}

/// The InputError message of reading `text` (a test failure if it reads fine).
std::string error_of(const std::string& text, const PolyReadOptions& options = {}) {
  try {
    read(text, options);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return {};
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\"\n  does not contain \"" << part << "\"";
}

/// Messages are one line "FILE:LINE: what is wrong and what to change".
::testing::AssertionResult IsLineError(const std::string& text, int line) {
  const std::string prefix = "test.poly:" + std::to_string(line) + ": ";
  if (text.rfind(prefix, 0) != 0)
    return ::testing::AssertionFailure() << "\"" << text << "\"\n  does not start with \"" << prefix << "\"";
  if (text.find('\n') != std::string::npos) return ::testing::AssertionFailure() << "message has several lines";
  return ::testing::AssertionSuccess();
}

/// Processor time of this process in seconds: unlike wall time it does not
/// grow when other jobs share the machine.
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// Time limits hold for optimized builds; sanitizer or debug builds only run the checks.
#ifdef NDEBUG
constexpr bool kCheckTimes = true;
#else
constexpr bool kCheckTimes = false;
#endif

/// A .poly text: 1-based ids unless told, no attributes or markers unless given.
struct PolySpec {
  std::vector<Point> vertices;
  std::vector<std::array<int, 2>> segments;  ///< 0-based vertex indices
  std::vector<int> markers;                  ///< one per segment, or empty
  std::vector<Point> holes;
  int first_id = 1;
};

std::string poly_text(const PolySpec& spec) {
  std::ostringstream out;
  out.precision(17);
  out << spec.vertices.size() << " 2 0 0\n";
  for (std::size_t i = 0; i < spec.vertices.size(); ++i)
    out << spec.first_id + static_cast<int>(i) << " " << spec.vertices[i].x << " " << spec.vertices[i].y << "\n";
  out << spec.segments.size() << " " << (spec.markers.empty() ? 0 : 1) << "\n";
  for (std::size_t i = 0; i < spec.segments.size(); ++i) {
    out << spec.first_id + static_cast<int>(i) << " " << spec.first_id + spec.segments[i][0] << " "
        << spec.first_id + spec.segments[i][1];
    if (!spec.markers.empty()) out << " " << spec.markers[i];
    out << "\n";
  }
  out << spec.holes.size() << "\n";
  for (std::size_t i = 0; i < spec.holes.size(); ++i)
    out << spec.first_id + static_cast<int>(i) << " " << spec.holes[i].x << " " << spec.holes[i].y << "\n";
  return out.str();
}

/// Adds a closed polygon (vertices and segments) to `spec`; returns its first vertex index.
int add_polygon(PolySpec& spec, const std::vector<Point>& corners) {
  const int first = static_cast<int>(spec.vertices.size());
  const int n = static_cast<int>(corners.size());
  for (const Point& p : corners) spec.vertices.push_back(p);
  for (int k = 0; k < n; ++k) spec.segments.push_back({first + k, first + (k + 1) % n});
  return first;
}

std::vector<Point> square(double x0, double y0, double side) {
  return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

std::vector<Point> reversed(std::vector<Point> points) {
  std::reverse(points.begin(), points.end());
  return points;
}

int add_segment(PolySpec& spec, Point a, Point b) {
  auto index_of = [&](Point p) {
    for (std::size_t i = 0; i < spec.vertices.size(); ++i)
      if (spec.vertices[i] == p) return static_cast<int>(i);
    spec.vertices.push_back(p);
    return static_cast<int>(spec.vertices.size() - 1);
  };
  const int ia = index_of(a);
  const int ib = index_of(b);
  spec.segments.push_back({ia, ib});
  return static_cast<int>(spec.segments.size() - 1);
}

bool has_node(const std::vector<Point>& nodes, Point p) {
  return std::find(nodes.begin(), nodes.end(), p) != nodes.end();
}

const char* const kUnitSquare =
    "4 2 0 0\n"
    "1 0 0\n"
    "2 1 0\n"
    "3 1 1\n"
    "4 0 1\n"
    "4 0\n"
    "1 1 2\n"
    "2 2 3\n"
    "3 3 4\n"
    "4 4 1\n"
    "0\n";

// ---------------------------------------------------------------------------
// Syntax.

TEST(PolyReaderSyntax, SquareWithMarkersTagsEdgesByMarker) {
  const Domain d = read(
      "4 2 0 1\n"
      "1 0 0 1\n"
      "2 2 0 1\n"
      "3 2 2 1\n"
      "4 0 2 1\n"
      "4 1\n"
      "1 1 2 5\n"
      "2 2 3 6\n"
      "3 3 4 7\n"
      "4 4 1 5\n"
      "0\n");
  ASSERT_EQ(d.loops.size(), 1u);
  EXPECT_TRUE(d.leaders.empty());
  const std::vector<Point> expected{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_EQ(d.loops[0].nodes, expected);  // starts at segment 1, in its direction
  EXPECT_EQ(d.loops[0].edge_tags, (std::vector<int>{5, 6, 7, 5}));
  const std::map<int, std::string> names{{5, "boundary_5"}, {6, "boundary_6"}, {7, "boundary_7"}};
  EXPECT_EQ(d.tag_names, names);
}

TEST(PolyReaderSyntax, ZeroAndOneBasedIdsGiveTheSameDomain) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 1));
  add_polygon(spec, reversed(square(0.25, 0.25, 0.5)));
  spec.holes = {{0.5, 0.5}};
  spec.first_id = 1;
  const Domain one = read(poly_text(spec));
  spec.first_id = 0;
  const Domain zero = read(poly_text(spec));
  ASSERT_EQ(one.loops.size(), 2u);
  ASSERT_EQ(zero.loops.size(), 2u);
  for (std::size_t l = 0; l < 2; ++l) {
    EXPECT_EQ(one.loops[l].nodes, zero.loops[l].nodes);
    EXPECT_EQ(one.loops[l].edge_tags, zero.loops[l].edge_tags);
  }
  EXPECT_EQ(one.hole_points, zero.hole_points);
}

TEST(PolyReaderSyntax, CommentsAndBlankLinesAnywhere) {
  const Domain d = read(
      "# a unit square\n"
      "\n"
      "4 2 0 0   # header\n"
      "   # indented comment\n"
      "1 0 0#no space before the comment\n"
      "2 1 0\n"
      "\t\n"
      "3 1 1 # third\n"
      "4 0 1\r\n"
      "# segments follow\n"
      "4 0\n"
      "1 1 2\n"
      "2 2 3\n"
      "\n"
      "3 3 4\n"
      "4 4 1\n"
      "0 # no holes\n"
      "# trailing comment");
  ASSERT_EQ(d.loops.size(), 1u);
  EXPECT_EQ(d.loops[0].nodes.size(), 4u);
}

TEST(PolyReaderSyntax, CommentedFixtureFile) {
  const Domain d = read_poly(std::string(QUADSPLIT_TEST_DATA) + "/poly/commented.poly");
  ASSERT_EQ(d.loops.size(), 2u);
  EXPECT_EQ(d.loops[0].nodes.size(), 4u);
  EXPECT_EQ(d.loops[1].nodes.size(), 4u);
  EXPECT_EQ(d.hole_points, (std::vector<Point>{{2, 2}}));
}

TEST(PolyReaderSyntax, MissingHolesSectionMeansNoHoles) {
  const Domain d = read(
      "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n"
      "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n");
  ASSERT_EQ(d.loops.size(), 1u);
  EXPECT_TRUE(d.hole_points.empty());
}

TEST(PolyReaderSyntax, AttributesVertexMarkersAndNumberFormsAreAccepted) {
  const Domain d = read(
      "4 2 2 1\n"
      "1 +0 0.0e0 7.5 nan 3\n"
      "2 1e0 0 1 2 0\n"
      "3 1. 1 1 2 0\n"
      "4 .0 +1 1 2 0\n"
      "4\n"  // segment marker flag missing: defaults to 0
      "1 1 2\n2 2 3\n3 3 4\n4 4 1\n"
      "0\n");
  ASSERT_EQ(d.loops.size(), 1u);
  EXPECT_EQ(d.loops[0].nodes, (std::vector<Point>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
}

TEST(PolyReaderSyntax, RegionalAttributesAreIgnored) {
  const Domain d = read(std::string(kUnitSquare) + "1\n1 0.5 0.5 3 0.1\n");
  EXPECT_EQ(d.loops.size(), 1u);
}

TEST(PolyReaderSyntax, VerticesFromNodeFileBesideThePoly) {
  const std::string dir = std::string(QUADSPLIT_TEST_DATA) + "/poly/";
  const Domain d = read_poly(dir + "square_node.poly");
  ASSERT_EQ(d.loops.size(), 1u);
  EXPECT_EQ(d.loops[0].nodes, (std::vector<Point>{{0, 0}, {3, 0}, {3, 3}, {0, 3}}));
}

TEST(PolyReaderSyntax, UnusedVerticesAreIgnoredWithAWarning) {
  std::vector<std::string> warnings;
  const Domain d = read(
      "6 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.5 0.5\n6 9 9\n"
      "4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n",
      {}, &warnings);
  EXPECT_EQ(d.loops.size(), 1u);
  EXPECT_EQ(warnings, (std::vector<std::string>{"test.poly: 2 vertices are on no segment and were ignored"}));
}

TEST(PolyReaderSyntax, NoWarningWhenEveryVertexIsUsed) {
  std::vector<std::string> warnings;
  read(kUnitSquare, {}, &warnings);
  EXPECT_TRUE(warnings.empty());
}

// ---------------------------------------------------------------------------
// Loops, holes and leaders.

TEST(PolyReaderLoops, SquareWithSquareHoleInEitherOrientation) {
  for (bool hole_clockwise : {false, true}) {
    PolySpec spec;
    add_polygon(spec, square(0, 0, 4));
    add_polygon(spec, hole_clockwise ? reversed(square(1, 1, 2)) : square(1, 1, 2));
    spec.holes = {{2, 2}};
    const Domain d = read(poly_text(spec));
    ASSERT_EQ(d.loops.size(), 2u);
    EXPECT_EQ(d.loops[0].nodes, square(0, 0, 4));
    EXPECT_EQ(d.loops[0].edge_tags, (std::vector<int>(4, 1)));
    EXPECT_EQ(d.loops[1].edge_tags, (std::vector<int>(4, 2)));
    EXPECT_EQ(d.tag_names, (std::map<int, std::string>{{1, "outer"}, {2, "hole_1"}}));
    EXPECT_EQ(d.hole_points, (std::vector<Point>{{2, 2}}));
  }
}

TEST(PolyReaderLoops, IslandInsideHoleIsAnotherOuterBoundary) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 10));
  add_polygon(spec, square(2, 2, 6));
  add_polygon(spec, square(4, 4, 2));
  spec.holes = {{3, 3}};  // in the hole, outside the island
  const Domain d = read(poly_text(spec));
  ASSERT_EQ(d.loops.size(), 3u);
  EXPECT_EQ(d.loops[0].edge_tags.front(), 1);
  EXPECT_EQ(d.loops[2].edge_tags.front(), 2);
  EXPECT_EQ(d.loops[1].edge_tags.front(), 3);
  EXPECT_EQ(d.tag_names, (std::map<int, std::string>{{1, "outer"}, {2, "outer_2"}, {3, "hole_1"}}));
}

TEST(PolyReaderLoops, TwoSeparateRegions) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 1));
  add_polygon(spec, square(3, 0, 1));
  const Domain d = read(poly_text(spec));
  ASSERT_EQ(d.loops.size(), 2u);
  EXPECT_EQ(d.tag_names, (std::map<int, std::string>{{1, "outer"}, {2, "outer_2"}}));
}

TEST(PolyReaderLoops, LeaderWithAFreeEnd) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 4));
  add_segment(spec, {4, 4}, {2, 2});
  const Domain d = read(poly_text(spec));
  ASSERT_EQ(d.loops.size(), 1u);
  ASSERT_EQ(d.leaders.size(), 1u);
  EXPECT_EQ(d.loops[0].nodes.size(), 4u);
  const std::vector<Point>& nodes = d.leaders[0].nodes;
  ASSERT_EQ(nodes.size(), 2u);
  EXPECT_TRUE(has_node(nodes, {4, 4}));  // shares the corner exactly
  EXPECT_TRUE(has_node(nodes, {2, 2}));
  EXPECT_EQ(d.leaders[0].edge_tags, (std::vector<int>{1001}));
  EXPECT_EQ(d.tag_names.at(1001), "leader_1");
}

TEST(PolyReaderLoops, FreeLeaderIsOneChain) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 4));
  add_segment(spec, {1, 1}, {2, 1});
  add_segment(spec, {2, 1}, {2, 2});
  add_segment(spec, {2, 2}, {3, 3});
  const Domain d = read(poly_text(spec));
  ASSERT_EQ(d.loops.size(), 1u);
  ASSERT_EQ(d.leaders.size(), 1u);
  EXPECT_EQ(d.leaders[0].nodes.size(), 4u);
  EXPECT_EQ(d.leaders[0].edge_tags.size(), 3u);
}

TEST(PolyReaderLoops, SquareWithDiagonalChord) {
  // Midpoints on the bottom and top sides make both triangles 4 edges.
  const std::vector<Point> hexagon{{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0, 1}};
  PolySpec spec;
  add_polygon(spec, hexagon);
  add_segment(spec, {0, 0}, {1, 1});
  const Domain d = read(poly_text(spec));
  ASSERT_EQ(d.loops.size(), 1u);
  ASSERT_EQ(d.leaders.size(), 1u);
  EXPECT_EQ(d.loops[0].nodes, hexagon);
  EXPECT_EQ(d.leaders[0].nodes, (std::vector<Point>{{0, 0}, {1, 1}}));
}

TEST(PolyReaderLoops, HoleJoinedByOneBridgeLeader) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 4));
  add_polygon(spec, square(1, 1, 2));
  add_segment(spec, {0, 0}, {1, 1});
  const Domain d = read(poly_text(spec));
  ASSERT_EQ(d.loops.size(), 2u);
  ASSERT_EQ(d.leaders.size(), 1u);
  EXPECT_EQ(d.leaders[0].nodes, (std::vector<Point>{{0, 0}, {1, 1}}));
}

TEST(PolyReaderLoops, HoleJoinedByTwoLinesGivesTwoLoopsAndTwoLeaders) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 4));
  add_polygon(spec, square(1, 1, 2));
  add_segment(spec, {0, 0}, {1, 1});
  add_segment(spec, {4, 4}, {3, 3});
  const Domain d = read(poly_text(spec));
  ASSERT_EQ(d.loops.size(), 2u);
  EXPECT_EQ(d.loops[0].nodes, square(0, 0, 4));
  EXPECT_EQ(d.loops[1].nodes, square(1, 1, 2));
  ASSERT_EQ(d.leaders.size(), 2u);
  EXPECT_EQ(d.tag_names.at(2), "hole_1");
}

TEST(PolyReaderLoops, TwoLinesFromOneBoundaryVertexToAHole) {
  // Both lines start at the outer corner (0,0): still a hole plus two leaders.
  PolySpec spec;
  add_polygon(spec, square(0, 0, 6));
  add_polygon(spec, square(2, 2, 2));
  add_segment(spec, {0, 0}, {4, 2});
  add_segment(spec, {0, 0}, {2, 4});
  const Domain d = read(poly_text(spec));
  ASSERT_EQ(d.loops.size(), 2u);
  EXPECT_EQ(d.loops[1].nodes, square(2, 2, 2));
  EXPECT_EQ(d.leaders.size(), 2u);
}

TEST(PolyReaderLoops, CrossInsideASquareGivesFourLeaders) {
  PolySpec spec;
  add_polygon(spec, {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}});
  for (Point end : {Point{1, 0}, Point{2, 1}, Point{1, 2}, Point{0, 1}}) add_segment(spec, {1, 1}, end);
  const Domain d = read(poly_text(spec));
  ASSERT_EQ(d.loops.size(), 1u);
  EXPECT_EQ(d.loops[0].nodes.size(), 8u);
  ASSERT_EQ(d.leaders.size(), 4u);
  for (const Leader& leader : d.leaders) {
    EXPECT_EQ(leader.nodes.size(), 2u);
    EXPECT_TRUE(has_node(leader.nodes, {1, 1}));
  }
}

TEST(PolyReaderLoops, ClosedShapeAgainstTheBoundaryBecomesOpenLeaders) {
  // A quadrilateral hanging from corner (0,0) cannot be a hole (it would
  // touch the boundary); it is a constraint, cut into open chains. (Whether
  // a part enclosed by leaders alone can be meshed is the mesher's call.)
  PolySpec spec;
  add_polygon(spec, square(0, 0, 4));
  add_segment(spec, {0, 0}, {2, 1});
  add_segment(spec, {2, 1}, {2, 2});
  add_segment(spec, {2, 2}, {1, 2});
  add_segment(spec, {1, 2}, {0, 0});
  const Domain d = read(poly_text(spec));
  ASSERT_EQ(d.loops.size(), 1u);
  ASSERT_EQ(d.leaders.size(), 2u);
  std::size_t edges = 0;
  for (const Leader& leader : d.leaders) {
    EXPECT_NE(leader.nodes.front(), leader.nodes.back());
    edges += leader.edge_tags.size();
  }
  EXPECT_EQ(edges, 4u);
}

TEST(PolyReaderLoops, LeaderMarkersAreNamedLeader) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 4));
  add_segment(spec, {1, 1}, {2, 2});
  spec.markers = {1, 1, 1, 1, 9};
  const Domain d = read(poly_text(spec));
  ASSERT_EQ(d.leaders.size(), 1u);
  EXPECT_EQ(d.leaders[0].edge_tags, (std::vector<int>{9}));
  EXPECT_EQ(d.tag_names, (std::map<int, std::string>{{1, "boundary_1"}, {9, "leader_9"}}));
}

TEST(PolyReaderLoops, AllZeroMarkersFallBackToChainTags) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 4));
  add_polygon(spec, square(1, 1, 2));
  spec.markers = std::vector<int>(8, 0);
  const Domain d = read(poly_text(spec));
  EXPECT_EQ(d.tag_names, (std::map<int, std::string>{{1, "outer"}, {2, "hole_1"}}));
}

// ---------------------------------------------------------------------------
// Subdivision and parity.

TEST(PolyReaderSize, SegmentsAreSplitIntoRoundedCounts) {
  PolySpec spec;
  add_polygon(spec, {{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  add_segment(spec, {1, 1}, {3.4, 1});  // free leader, 2.4 long
  const Domain d = read(poly_text(spec), PolyReadOptions{1.0});
  ASSERT_EQ(d.loops.size(), 1u);
  EXPECT_EQ(d.loops[0].nodes.size(), 12u);  // 4 + 2 + 4 + 2
  EXPECT_EQ(d.loops[0].edge_tags.size(), 12u);
  EXPECT_EQ(d.loops[0].nodes[1], (Point{1, 0}));
  EXPECT_EQ(d.loops[0].nodes[4], (Point{4, 0}));
  ASSERT_EQ(d.leaders.size(), 1u);
  EXPECT_EQ(d.leaders[0].nodes, (std::vector<Point>{{1, 1}, {2.2, 1}, {3.4, 1}}));
}

TEST(PolyReaderSize, OddRegionGetsOneMorePieceOnTheLongestSegment) {
  // Sides 3, sqrt(10) and 1 give 3 + 3 + 1 = 7 pieces: the hypotenuse gets 4.
  PolySpec spec;
  add_polygon(spec, {{0, 0}, {3, 0}, {0, 1}});
  spec.markers = {1, 2, 3};
  const Domain d = read(poly_text(spec), PolyReadOptions{1.0});
  ASSERT_EQ(d.loops.size(), 1u);
  const std::vector<int>& tags = d.loops[0].edge_tags;
  EXPECT_EQ(tags.size(), 8u);
  EXPECT_EQ(std::count(tags.begin(), tags.end(), 1), 3);
  EXPECT_EQ(std::count(tags.begin(), tags.end(), 2), 4);
  EXPECT_EQ(std::count(tags.begin(), tags.end(), 3), 1);
}

TEST(PolyReaderSize, ShortSegmentsKeepOnePiece) {
  const Domain d = read(kUnitSquare, PolyReadOptions{10.0});
  EXPECT_EQ(d.loops[0].nodes.size(), 4u);
}

TEST(PolyReaderSize, EachRegionIsMadeEven) {
  // Two separate triangles of 7 pieces each: 14 in total, but each is odd.
  PolySpec spec;
  add_polygon(spec, {{0, 0}, {3, 0}, {0, 1}});
  add_polygon(spec, {{10, 0}, {13, 0}, {10, 1}});
  const Domain d = read(poly_text(spec), PolyReadOptions{1.0});
  ASSERT_EQ(d.loops.size(), 2u);
  EXPECT_EQ(d.loops[0].nodes.size(), 8u);
  EXPECT_EQ(d.loops[1].nodes.size(), 8u);
}

/// Edge counts of the two faces of a square cut by its diagonal (0,0)-(s,s):
/// the loop edges below the diagonal (x >= y) or above it, plus the chord's
/// edges, which border both faces.
std::array<std::size_t, 2> chord_face_counts(const Domain& d, Point chord_a, Point chord_b) {
  std::array<std::size_t, 2> counts{0, 0};
  const std::vector<Point>& nodes = d.loops.at(0).nodes;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Point& p = nodes[k];
    const Point& q = nodes[(k + 1) % nodes.size()];
    const bool below = p.x >= p.y && q.x >= q.y;
    ++counts[below ? 0 : 1];
  }
  std::size_t chord_edges = 0;
  for (const Leader& leader : d.leaders)
    if (has_node(leader.nodes, chord_a) && has_node(leader.nodes, chord_b)) chord_edges = leader.edge_tags.size();
  counts[0] += chord_edges;
  counts[1] += chord_edges;
  return counts;
}

TEST(PolyReaderSize, ChordLeaderTakesThePieceThatMakesBothFacesEven) {
  // Sides 1 (1 piece each) and diagonal sqrt(2) (1 piece): each triangle has
  // 3 edges. One more piece on the diagonal makes both 4.
  PolySpec spec;
  add_polygon(spec, square(0, 0, 1));
  add_segment(spec, {0, 0}, {1, 1});
  const Domain d = read(poly_text(spec), PolyReadOptions{1.0});
  ASSERT_EQ(d.loops.size(), 1u);
  ASSERT_EQ(d.leaders.size(), 1u);
  EXPECT_EQ(d.loops[0].nodes.size(), 4u);
  EXPECT_EQ(d.leaders[0].nodes, (std::vector<Point>{{0, 0}, {0.5, 0.5}, {1, 1}}));
  const auto counts = chord_face_counts(d, {0, 0}, {1, 1});
  EXPECT_EQ(counts[0] % 2, 0u);
  EXPECT_EQ(counts[1] % 2, 0u);
}

TEST(PolyReaderSize, OddFacesBesideAChordAreFixedOnTheBoundary) {
  // Square of side 2 with a diagonal: sides 2 pieces, diagonal round(2.83) = 3:
  // each triangle 2 + 2 + 3 = 7. The diagonal (longest) gets a fourth piece.
  PolySpec spec;
  add_polygon(spec, square(0, 0, 2));
  add_segment(spec, {0, 0}, {2, 2});
  const Domain d = read(poly_text(spec), PolyReadOptions{1.0});
  ASSERT_EQ(d.leaders.size(), 1u);
  EXPECT_EQ(d.leaders[0].edge_tags.size(), 4u);
  EXPECT_EQ(d.loops[0].nodes.size(), 8u);
}

TEST(PolyReaderSize, FaceWithAHoleIsMadeEven) {
  // Outer square of 40 pieces around a triangular hole of 3 + 1 + 3 pieces
  // (sides 3, 1 and sqrt(10)): the hole's hypotenuse gets a fourth.
  PolySpec spec;
  add_polygon(spec, square(0, 0, 10));
  add_polygon(spec, {{2, 2}, {5, 2}, {2, 3}});
  spec.markers = {1, 1, 1, 1, 2, 3, 4};
  spec.holes = {{2.5, 2.5}};
  const Domain d = read(poly_text(spec), PolyReadOptions{1.0});
  ASSERT_EQ(d.loops.size(), 2u);
  EXPECT_EQ(d.loops[0].nodes.size(), 40u);
  const std::vector<int>& tags = d.loops[1].edge_tags;
  EXPECT_EQ(tags.size(), 8u);
  EXPECT_EQ(std::count(tags.begin(), tags.end(), 3), 4);
}

TEST(PolyReaderSize, FixedEvenBoundaryIsKeptAsGiven) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 4));
  add_polygon(spec, square(1, 1, 2));
  const Domain d = read(poly_text(spec));
  EXPECT_EQ(boundary_edge_count(d), 8u);
}

// ---------------------------------------------------------------------------
// Errors: one test per path. Each checks the location and the remedy.

TEST(PolyReaderErrors, TruncatedVertexList) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n");
  EXPECT_TRUE(IsLineError(msg, 1));
  EXPECT_TRUE(Contains(msg, "the file ends after 3 vertices"));
  EXPECT_TRUE(Contains(msg, "declares 4"));
  EXPECT_TRUE(Contains(msg, "add the missing vertex lines or correct the count"));
}

TEST(PolyReaderErrors, TruncatedSegmentList) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n");
  EXPECT_TRUE(IsLineError(msg, 6));
  EXPECT_TRUE(Contains(msg, "ends after 2 segments but this header declares 4"));
}

TEST(PolyReaderErrors, MissingSegmentSection) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n");
  EXPECT_TRUE(IsLineError(msg, 5));
  EXPECT_TRUE(Contains(msg, "add the segments"));
}

TEST(PolyReaderErrors, AbsurdVertexCountFailsFast) {
  const double start = cpu_seconds();
  const std::string msg = error_of("2000000000 2 0 0\n1 0 0\n2 1 0\n");
  const double seconds = cpu_seconds() - start;
  EXPECT_TRUE(IsLineError(msg, 1));
  EXPECT_TRUE(Contains(msg, "ends after 2 vertices but this header declares 2000000000"));
  if (kCheckTimes) {
    EXPECT_LT(seconds, 0.1);
  }
}

TEST(PolyReaderErrors, AbsurdSegmentAndHoleCountsFailFast) {
  const std::string segments = error_of("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n9000000000000000000 0\n1 1 2\n");
  EXPECT_TRUE(IsLineError(segments, 6));
  EXPECT_TRUE(Contains(segments, "ends after 1 segment but"));
  const std::string holes = error_of(std::string(kUnitSquare).replace(std::string(kUnitSquare).size() - 2, 1, "2147483647"));
  EXPECT_TRUE(IsLineError(holes, 11));
  EXPECT_TRUE(Contains(holes, "ends after 0 holes"));
}

TEST(PolyReaderErrors, NonNumericCoordinate) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1,5 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n");
  EXPECT_TRUE(IsLineError(msg, 3));
  EXPECT_TRUE(Contains(msg, "expected a number for the x coordinate of vertex 2, found '1,5'"));
}

TEST(PolyReaderErrors, NaNCoordinate) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 0\n3 1 nan\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n");
  EXPECT_TRUE(IsLineError(msg, 4));
  EXPECT_TRUE(Contains(msg, "y coordinate of vertex 3 is 'nan', not a finite number; give a finite value"));
}

TEST(PolyReaderErrors, InfiniteCoordinate) {
  const std::string msg = error_of("4 2 0 0\n1 -inf 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n");
  EXPECT_TRUE(IsLineError(msg, 2));
  EXPECT_TRUE(Contains(msg, "not a finite number"));
}

TEST(PolyReaderErrors, HugeCoordinate) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1e200 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n");
  EXPECT_TRUE(IsLineError(msg, 3));
  EXPECT_TRUE(Contains(msg, "x coordinate of vertex 2 is '1e200', too large for exact geometry"));
  EXPECT_TRUE(Contains(msg, "rescale the coordinates"));
}

TEST(PolyReaderErrors, ExtraTokensOnAVertexLine) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 0 junk\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n");
  EXPECT_TRUE(IsLineError(msg, 3));
  EXPECT_TRUE(Contains(msg, "remove the extra 'junk' or correct the header at line 1"));
}

TEST(PolyReaderErrors, MissingTokenOnASegmentLine) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 1\n1 1 2 1\n2 2 3\n3 3 4 1\n4 4 1 1\n");
  EXPECT_TRUE(IsLineError(msg, 8));
  EXPECT_TRUE(Contains(msg, "(<id> <v1> <v2> <marker>): add the missing value"));
}

TEST(PolyReaderErrors, GarbageAfterTheLastSection) {
  const std::string msg = error_of(std::string(kUnitSquare) + "0\nleftover\n");
  EXPECT_TRUE(IsLineError(msg, 13));
  EXPECT_TRUE(Contains(msg, "unexpected line"));
  const std::string holes = error_of(std::string(kUnitSquare) + "junk\n");
  EXPECT_TRUE(IsLineError(holes, 12));
  EXPECT_TRUE(Contains(holes, "expected an integer for the number of regional attributes, found 'junk'"));
}

TEST(PolyReaderErrors, DimensionNotTwo) {
  const std::string msg = error_of("4 3 0 0\n");
  EXPECT_TRUE(IsLineError(msg, 1));
  EXPECT_TRUE(Contains(msg, "the dimension is 3; only 2D files are supported: the second header value must be 2"));
}

TEST(PolyReaderErrors, NegativeCount) {
  const std::string msg = error_of("-4 2 0 0\n");
  EXPECT_TRUE(IsLineError(msg, 1));
  EXPECT_TRUE(Contains(msg, "the number of vertices is -4; a count cannot be negative"));
}

TEST(PolyReaderErrors, MarkerFlagNotZeroOrOne) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 2\n");
  EXPECT_TRUE(IsLineError(msg, 6));
  EXPECT_TRUE(Contains(msg, "must be 0 or 1"));
}

TEST(PolyReaderErrors, IdsNotConsecutive) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 0\n4 1 1\n5 0 1\n");
  EXPECT_TRUE(IsLineError(msg, 4));
  EXPECT_TRUE(Contains(msg, "vertex id 4 is out of sequence: expected 3"));
  EXPECT_TRUE(Contains(msg, "renumber the vertices"));
}

TEST(PolyReaderErrors, FirstIdNotZeroOrOne) {
  const std::string msg = error_of("4 2 0 0\n5 0 0\n");
  EXPECT_TRUE(IsLineError(msg, 2));
  EXPECT_TRUE(Contains(msg, "ids must start at 0 or 1"));
}

TEST(PolyReaderErrors, SegmentIndexOutOfRange) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 9\n4 4 1\n");
  EXPECT_TRUE(IsLineError(msg, 9));
  EXPECT_TRUE(Contains(msg, "segment 3 refers to vertex 9, which does not exist: vertex ids run from 1 to 4"));
}

TEST(PolyReaderErrors, ZeroBasedIndexInOneBasedFile) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 0\n");
  EXPECT_TRUE(IsLineError(msg, 10));
  EXPECT_TRUE(Contains(msg, "refers to vertex 0"));
}

TEST(PolyReaderErrors, SegmentJoiningAVertexToItself) {
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0\n1 1 2\n2 2 3\n3 3 3\n");
  EXPECT_TRUE(IsLineError(msg, 9));
  EXPECT_TRUE(Contains(msg, "segment 3 joins vertex 3 to itself; remove it or fix its second vertex"));
}

TEST(PolyReaderErrors, DuplicateSegment) {
  const std::string msg =
      error_of("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 3 2\n");
  EXPECT_TRUE(IsLineError(msg, 11));
  EXPECT_TRUE(Contains(msg, "segment 5 (line 11) repeats segment 2 (line 8): both join vertices 2 and 3; remove one"));
}

TEST(PolyReaderErrors, DuplicateVertices) {
  const std::string msg =
      error_of("5 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 1 0\n4 0\n1 1 5\n2 2 3\n3 3 4\n4 4 1\n");
  EXPECT_TRUE(IsLineError(msg, 6));
  EXPECT_TRUE(Contains(msg, "vertex 5 (line 6) and vertex 2 (line 3) both lie at (1, 0)"));
  EXPECT_TRUE(Contains(msg, "use one id for both"));
}

TEST(PolyReaderErrors, CrossingSegments) {
  // The vertices in bow-tie order: segments 1 and 3 cross at (0.5, 0.5).
  const std::string msg = error_of("4 2 0 0\n1 0 0\n2 1 1\n3 1 0\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n");
  EXPECT_TRUE(IsLineError(msg, 9));
  EXPECT_TRUE(Contains(msg, "segment 3 (line 9) and segment 1 (line 7) cross each other"));
  EXPECT_TRUE(Contains(msg, "add a vertex at the crossing and split both"));
}

TEST(PolyReaderErrors, OverlappingSegments) {
  // Segment 5 runs along the bottom side from its end.
  const std::string msg =
      error_of("5 2 0 0\n1 0 0\n2 2 0\n3 2 2\n4 0 2\n5 1 0\n5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 2 5\n");
  EXPECT_TRUE(IsLineError(msg, 12));
  EXPECT_TRUE(Contains(msg, "segment 5 (line 12) and segment 1 (line 8) overlap"));
}

TEST(PolyReaderErrors, CollinearOverlapWithoutSharedVertex) {
  const std::string msg = error_of(
      "6 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4\n5 1 0\n6 3 0\n5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n");
  EXPECT_TRUE(IsLineError(msg, 13));
  EXPECT_TRUE(Contains(msg, "overlap along a line"));
}

TEST(PolyReaderErrors, VertexInsideASegment) {
  // A leader from (2,2) ends on the bottom side at (2,0) without splitting it.
  const std::string msg =
      error_of("6 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4\n5 2 2\n6 2 0\n5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n");
  EXPECT_TRUE(IsLineError(msg, 13));
  EXPECT_TRUE(Contains(msg, "vertex 6 (line 7) lies inside segment 1 (line 9)"));
  EXPECT_TRUE(Contains(msg, "split segment 1 (line 9) into two segments at that vertex"));
}

TEST(PolyReaderErrors, LoopsTouchingAtAVertex) {
  // Two squares sharing corner (1, 1), vertex 3.
  PolySpec merged;
  add_polygon(merged, square(0, 0, 1));
  merged.vertices.push_back({2, 1});
  merged.vertices.push_back({2, 2});
  merged.vertices.push_back({1, 2});
  merged.segments.push_back({2, 4});
  merged.segments.push_back({4, 5});
  merged.segments.push_back({5, 6});
  merged.segments.push_back({6, 2});
  const std::string msg = error_of(poly_text(merged));
  EXPECT_TRUE(IsLineError(msg, 4));
  EXPECT_TRUE(Contains(msg, "vertex 3 (line 4) at (1, 1) has 4 boundary segments: loops touch there"));
  EXPECT_TRUE(Contains(msg, "move the loops apart"));
}

TEST(PolyReaderErrors, NoClosedLoop) {
  const std::string msg = error_of("3 2 0 0\n1 0 0\n2 1 0\n3 1 1\n2 0\n1 1 2\n2 2 3\n");
  EXPECT_TRUE(IsLineError(msg, 5));
  EXPECT_TRUE(Contains(msg, "the segments form no closed loop"));
  EXPECT_TRUE(Contains(msg, "add segments that close the boundary"));
}

TEST(PolyReaderErrors, NoSegments) {
  const std::string msg = error_of("3 2 0 0\n1 0 0\n2 1 0\n3 1 1\n0 0\n");
  EXPECT_TRUE(IsLineError(msg, 5));
  EXPECT_TRUE(Contains(msg, "there are no segments"));
}

TEST(PolyReaderErrors, OddFixedBoundaryCount) {
  PolySpec spec;
  add_polygon(spec, {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 2}});
  add_polygon(spec, square(1, 1, 2));
  const std::string msg = error_of(poly_text(spec));
  EXPECT_EQ(msg, "test.poly: the boundary has 9 edges (loops: 5, 4), an odd number; an all-quad mesh needs an even "
                 "count: add or remove one vertex on a loop, or mesh with --size H to subdivide");
}

TEST(PolyReaderErrors, OddFixedCountInOneOfTwoRegions) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 1));
  add_polygon(spec, {{3, 0}, {4, 0}, {3, 1}});
  const std::string msg = error_of(poly_text(spec));
  EXPECT_TRUE(Contains(msg, "test.poly: the region whose outer loop starts at segment 5 (line 14) has 3 boundary edges"));
  EXPECT_TRUE(Contains(msg, "--size H"));
}

TEST(PolyReaderErrors, OddPartCutOffByAChord) {
  // The diagonal cuts the square (4 edges, even) into two triangles of 3.
  PolySpec spec;
  add_polygon(spec, square(0, 0, 1));
  add_segment(spec, {0, 0}, {1, 1});
  const std::string msg = error_of(poly_text(spec));
  EXPECT_TRUE(IsLineError(msg, 11));
  EXPECT_TRUE(Contains(msg, "leaders cut a region into parts, and the part bounded by segment 1 (line 7), "
                            "segment 2 (line 8), segment 5 (line 11) has 3 edges"));
  EXPECT_TRUE(Contains(msg, "add or remove one vertex on that part's boundary, or mesh with --size H"));
}

TEST(PolyReaderErrors, EvenPartsBesideAChordAreAccepted) {
  // A vertex on the diagonal makes both triangles 4: accepted.
  PolySpec spec;
  add_polygon(spec, square(0, 0, 1));
  add_segment(spec, {0, 0}, {0.5, 0.5});
  add_segment(spec, {0.5, 0.5}, {1, 1});
  const Domain d = read(poly_text(spec));
  EXPECT_EQ(d.leaders.size(), 1u);
  // A hole floating beside a leader tree: the region total decides (5 + 5).
  PolySpec floating;
  add_polygon(floating, {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 2}});
  add_polygon(floating, {{1, 1}, {2, 1}, {2.5, 2}, {2, 3}, {1, 3}});
  add_segment(floating, {4, 4}, {3, 3});
  EXPECT_EQ(read(poly_text(floating)).loops.size(), 2u);
}

TEST(PolyReaderErrors, HolePointInsideTheDomain) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 4));
  add_polygon(spec, square(1, 1, 2));
  spec.holes = {{2, 2}, {0.5, 0.5}};
  const std::string msg = error_of(poly_text(spec));
  EXPECT_TRUE(IsLineError(msg, 21));
  EXPECT_TRUE(Contains(msg, "hole point (0.5, 0.5) lies inside the meshed region, not in a hole; remove it or fix the loops"));
}

TEST(PolyReaderErrors, HolePointOnASegment) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 4));
  add_polygon(spec, square(1, 1, 2));
  spec.holes = {{1, 2}};
  const std::string msg = error_of(poly_text(spec));
  EXPECT_TRUE(IsLineError(msg, 20));
  EXPECT_TRUE(Contains(msg, "hole point (1, 2) lies on segment 8 (line 18); move it strictly inside the hole"));
}

TEST(PolyReaderErrors, HolePointOutsideEverything) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 4));
  spec.holes = {{9, 9}};
  const std::string msg = error_of(poly_text(spec));
  EXPECT_TRUE(IsLineError(msg, 12));
  EXPECT_TRUE(Contains(msg, "lies outside every loop"));
}

TEST(PolyReaderErrors, LeaderInsideAHole) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 6));
  add_polygon(spec, square(2, 2, 2));
  add_segment(spec, {2.5, 2.5}, {3.5, 3.5});
  const std::string msg = error_of(poly_text(spec));
  EXPECT_TRUE(IsLineError(msg, 21));
  EXPECT_TRUE(Contains(msg, "segment 9 (line 21) is part of an open chain of segments outside the meshed region (inside a hole)"));
}

TEST(PolyReaderErrors, LeaderOutsideTheBoundary) {
  PolySpec spec;
  add_polygon(spec, square(0, 0, 1));
  add_segment(spec, {1, 1}, {2, 2});
  const std::string msg = error_of(poly_text(spec));
  EXPECT_TRUE(IsLineError(msg, 12));
  EXPECT_TRUE(Contains(msg, "(outside every loop); remove it, or close the chain into a loop"));
}

TEST(PolyReaderErrors, SizeTooSmall) {
  const double start = cpu_seconds();
  const std::string msg = error_of(kUnitSquare, PolyReadOptions{1e-9});
  if (kCheckTimes) {
    EXPECT_LT(cpu_seconds() - start, 0.1);
  }
  EXPECT_EQ(msg, "test.poly: --size 1e-09 is too small: it would give about 4000000000 boundary nodes; use a larger size");
}

TEST(PolyReaderErrors, NegativeSize) {
  const std::string msg = error_of(kUnitSquare, PolyReadOptions{-1.0});
  EXPECT_TRUE(Contains(msg, "test.poly: the target size is -1; use a positive size H"));
}

TEST(PolyReaderErrors, ZeroVerticesFromAStream) {
  const std::string msg = error_of("0 2 0 0\n4 0\n1 1 2\n");
  EXPECT_TRUE(IsLineError(msg, 3));
  EXPECT_TRUE(Contains(msg, "they are in a .node file, which only read_poly(path) can read"));
}

TEST(PolyReaderErrors, MissingNodeFile) {
  const std::string path = std::string(QUADSPLIT_TEST_DATA) + "/poly/no_node_beside.poly";
  try {
    read_poly(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), path + ":2: the header declares 0 vertices, so they must be in"));
    EXPECT_TRUE(Contains(e.what(), "no_node_beside.node, which cannot be opened"));
  }
}

TEST(PolyReaderErrors, ErrorInNodeFileNamesTheNodeFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "quadsplit_poly_reader_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.poly") << "0 2 0 0\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n";
  std::ofstream(dir / "bad.node") << "4 2 0 0\n1 0 0\n2 1 0\n3 1 x\n4 0 1\n";
  try {
    read_poly((dir / "bad.poly").string());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), (dir / "bad.node").string() + ":4");
    EXPECT_TRUE(Contains(e.message(), "found 'x'"));
  }
  std::filesystem::remove_all(dir);
}

TEST(PolyReaderErrors, MissingFile) {
  try {
    read_poly("/nonexistent/dir/none.poly");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/none.poly: cannot open the file; check the path and its permissions");
  }
}

TEST(PolyReaderErrors, EmptyFile) {
  const std::string msg = error_of("# nothing\n\n");
  EXPECT_TRUE(Contains(msg, "test.poly: the file is empty"));
}

// ---------------------------------------------------------------------------
// Robustness.

TEST(PolyReaderRobustness, EveryPrefixOfAFileReadsOrFailsWithALocation) {
  std::ifstream in(std::string(QUADSPLIT_TEST_DATA) + "/poly/commented.poly");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  ASSERT_FALSE(text.empty());
  int read_fine = 0;
  for (std::size_t n = 0; n <= text.size(); ++n) {
    try {
      read(text.substr(0, n));
      ++read_fine;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("test.poly", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  EXPECT_GT(read_fine, 0);  // at least the whole file (and its prefixes missing only the end comments)
}

/// Brute force: do two segments meet other than at a shared end vertex?
bool any_bad_pair(const detail::poly::RawPoly& poly) {
  const auto at = [&](int v) { return poly.vertices[static_cast<std::size_t>(v)].p; };
  for (std::size_t i = 0; i < poly.segments.size(); ++i)
    for (std::size_t j = i + 1; j < poly.segments.size(); ++j) {
      const auto& s = poly.segments[i];
      const auto& t = poly.segments[j];
      const std::set<int> ends{s.a, s.b, t.a, t.b};
      if (ends.size() == 2) return true;  // the same pair twice
      if (ends.size() == 3) {
        const int shared = (s.a == t.a || s.a == t.b) ? s.a : s.b;
        const int p = s.a == shared ? s.b : s.a;
        const int q = t.a == shared ? t.b : t.a;
        if (detail::on_segment(at(p), at(shared), at(q)) || detail::on_segment(at(q), at(shared), at(p))) return true;
      } else if (detail::segments_intersect(at(s.a), at(s.b), at(t.a), at(t.b))) {
        return true;
      }
    }
  return false;
}

TEST(PolyReaderRobustness, SegmentChecksAgreeWithBruteForce) {
  // Random segments between points of a small integer lattice (many touching
  // and collinear cases), shifted far from the origin or scaled down at times.
  std::mt19937 rng(12345);
  int bad_inputs = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    detail::poly::RawPoly poly;
    poly.file = poly.vertex_file = "test.poly";
    const int lattice = 2 + trial % 7;
    const double offset = trial % 3 == 0 ? 1e6 : 0.0;
    const double scale = trial % 5 == 0 ? 1e-3 : 1.0;
    std::set<std::pair<int, int>> points;
    std::uniform_int_distribution<int> coordinate(0, lattice);
    const std::size_t wanted = std::min<std::size_t>(3 + trial % 10, static_cast<std::size_t>((lattice + 1) * (lattice + 1)));
    while (points.size() < wanted) points.insert({coordinate(rng), coordinate(rng)});
    for (const auto& [x, y] : points) poly.vertices.push_back({{offset + scale * x, offset + scale * y}, 1});
    std::uniform_int_distribution<int> vertex(0, static_cast<int>(poly.vertices.size()) - 1);
    for (int k = 0; k < 1 + trial % 9; ++k) {
      const int a = vertex(rng), b = vertex(rng);
      if (a != b) poly.segments.push_back({a, b, 0, k + 2});
    }
    bool rejected = false;
    try {
      detail::poly::check_segment_geometry(poly);
    } catch (const InputError&) {
      rejected = true;
    }
    const bool bad = any_bad_pair(poly);
    bad_inputs += bad;
    ASSERT_EQ(rejected, bad) << "trial " << trial;
  }
  EXPECT_GT(bad_inputs, 300);  // both outcomes are exercised
  EXPECT_LT(bad_inputs, 2700);
}

TEST(PolyReaderRobustness, DecompositionPartitionsRandomPlanarGraphs) {
  // Random subsets of the edges of a triangulated lattice: every edge ends in
  // exactly one loop or leader, loops are simple and share no vertex, leaders
  // are open and pass no loop vertex in their interior.
  std::mt19937 rng(777);
  int decomposed = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int n = 2 + trial % 6;
    std::vector<Point> points;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) points.push_back({static_cast<double>(i), static_cast<double>(j)});
    const auto id = [&](int i, int j) { return j * (n + 1) + i; };
    std::vector<std::pair<int, int>> edges;
    std::bernoulli_distribution keep(0.4 + 0.06 * (trial % 10));
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        if (i < n && keep(rng)) edges.emplace_back(id(i, j), id(i + 1, j));
        if (j < n && keep(rng)) edges.emplace_back(id(i, j), id(i, j + 1));
        if (i < n && j < n && keep(rng))
          edges.push_back((i + j + trial) % 2 ? std::make_pair(id(i, j), id(i + 1, j + 1))
                                              : std::make_pair(id(i + 1, j), id(i, j + 1)));
      }
    const detail::poly::Decomposition d = detail::poly::decompose(points, edges);
    if (d.pinch_vertex >= 0) continue;
    ++decomposed;
    std::vector<int> uses(edges.size(), 0);
    std::vector<char> on_loop(points.size(), 0);
    const auto joins = [&](int e, int a, int b) {
      return (edges[e].first == a && edges[e].second == b) || (edges[e].first == b && edges[e].second == a);
    };
    for (const auto& loop : d.loops) {
      const std::size_t size = loop.vertices.size();
      ASSERT_EQ(loop.segments.size(), size);
      ASSERT_GE(size, 3u);
      for (std::size_t k = 0; k < size; ++k) {
        EXPECT_TRUE(joins(loop.segments[k], loop.vertices[k], loop.vertices[(k + 1) % size]));
        ++uses[loop.segments[k]];
        EXPECT_FALSE(on_loop[loop.vertices[k]]) << "trial " << trial;
        on_loop[loop.vertices[k]] = 1;
      }
    }
    for (const auto& leader : d.leaders) {
      ASSERT_EQ(leader.vertices.size(), leader.segments.size() + 1);
      EXPECT_NE(leader.vertices.front(), leader.vertices.back());
      for (std::size_t k = 0; k < leader.segments.size(); ++k) {
        EXPECT_TRUE(joins(leader.segments[k], leader.vertices[k], leader.vertices[k + 1]));
        ++uses[leader.segments[k]];
        if (k > 0) {
          EXPECT_FALSE(on_loop[leader.vertices[k]]) << "trial " << trial;
        }
      }
    }
    for (int u : uses) ASSERT_EQ(u, 1) << "trial " << trial;
  }
  EXPECT_GT(decomposed, 300);
}

// ---------------------------------------------------------------------------
// Scale: 35,000 segments and 1,521 holes read well under a second.

TEST(PolyReaderScale, ManyHolesAndSegments) {
  PolySpec spec;
  constexpr int kGrid = 39;          // 39 x 39 = 1521 holes
  constexpr int kHoleSides = 20;     // 30,420 hole segments
  constexpr int kSidePoints = 1150;  // 4,600 outer segments
  std::vector<Point> outer;
  const double side = kGrid * 3.0;
  for (int k = 0; k < kSidePoints; ++k) outer.push_back({side * k / kSidePoints, 0});
  for (int k = 0; k < kSidePoints; ++k) outer.push_back({side, side * k / kSidePoints});
  for (int k = 0; k < kSidePoints; ++k) outer.push_back({side - side * k / kSidePoints, side});
  for (int k = 0; k < kSidePoints; ++k) outer.push_back({0, side - side * k / kSidePoints});
  add_polygon(spec, outer);
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const Point c{3.0 * i + 1.5, 3.0 * j + 1.5};
      std::vector<Point> ring;
      for (int k = 0; k < kHoleSides; ++k) {
        const double a = 2 * M_PI * k / kHoleSides;
        ring.push_back({c.x + std::cos(a), c.y + std::sin(a)});
      }
      add_polygon(spec, ring);
      spec.holes.push_back(c);
    }
  const std::string text = poly_text(spec);
  const double start = cpu_seconds();
  const Domain d = read(text);
  const double seconds = cpu_seconds() - start;
  EXPECT_EQ(d.loops.size(), 1522u);
  EXPECT_EQ(spec.segments.size(), 35020u);
  EXPECT_EQ(d.hole_points.size(), 1521u);
  EXPECT_EQ(d.tag_names.at(1522), "hole_1521");
  if (kCheckTimes) {
    EXPECT_LT(seconds, 1.0) << "reading took " << seconds << " s of processor time";
  }
}

}  // namespace
}  // namespace quadsplit
