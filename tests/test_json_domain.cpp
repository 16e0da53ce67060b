// Tests of the .json domain format: pieces, node control, chaining, leaders,
// names, size sources and parity; one test per error path checking that the
// message is one line naming the file, the place (line:column, JSON pointer)
// and what to change; every example meshes; graded and size-source examples
// show the sizes they ask for; a few errors through the CLI.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "check/domain_area.hpp"
#include "geometry/predicates.hpp"
#include "io/json_curves.hpp"
#include "io/json_text.hpp"
#include "quadsplit/quadsplit.hpp"
#include "quadsplit/json_domain.hpp"

namespace quadsplit {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// Helpers.

Domain read(const std::string& text, const DiscretizeOptions& options = {}) {
  std::istringstream in(text);
  return read_json_domain(in, "test.json", options);
}

std::string error_of(const std::string& text, const DiscretizeOptions& options = {}) {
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

/// One line "test.json:LINE:COL (POINTER): ..." (pointer optional).
::testing::AssertionResult IsAt(const std::string& text, const std::string& line_column,
                                const std::string& pointer = "") {
  std::string prefix = "test.json:" + line_column;
  if (!pointer.empty()) prefix += " (" + pointer + ")";
  prefix += ": ";
  if (text.rfind(prefix, 0) != 0)
    return ::testing::AssertionFailure() << "\"" << text << "\"\n  does not start with \"" << prefix << "\"";
  if (text.find('\n') != std::string::npos) return ::testing::AssertionFailure() << "message has several lines";
  return ::testing::AssertionSuccess();
}

/// Same, without checking the line and column.
::testing::AssertionResult IsAtPointer(const std::string& text, const std::string& pointer) {
  const std::string part = " (" + pointer + "): ";
  if (text.rfind("test.json:", 0) != 0 || text.find(part) == std::string::npos)
    return ::testing::AssertionFailure() << "\"" << text << "\"\n  is not located at \"" << pointer << "\"";
  if (text.find('\n') != std::string::npos) return ::testing::AssertionFailure() << "message has several lines";
  return ::testing::AssertionSuccess();
}

double seconds_of(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double length(const Point& a, const Point& b) { return std::hypot(b.x - a.x, b.y - a.y); }

/// Edge lengths of a loop.
std::vector<double> edge_lengths(const Loop& loop) {
  std::vector<double> out;
  for (std::size_t k = 0; k < loop.nodes.size(); ++k)
    out.push_back(length(loop.nodes[k], loop.nodes[(k + 1) % loop.nodes.size()]));
  return out;
}

using detail::checking::signed_area;  // check/domain_area.hpp

bool has_node(const std::vector<Point>& nodes, const Point& p) {
  return std::find(nodes.begin(), nodes.end(), p) != nodes.end();
}

const std::string kSquare = R"([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]])";

/// A domain text: loops and optional extras spliced in.
std::string doc(const std::string& loops, const std::string& extra = "") {
  return "{" + extra + (extra.empty() ? "" : ", ") + "\"loops\": [" + loops + "]}";
}

std::string square_loop(double size = 0.25) {
  std::ostringstream text;
  text << R"({"pieces": [{"type": "polyline", "points": )" << kSquare << R"(, "size": )" << size << "}]}";
  return text.str();
}

// ---------------------------------------------------------------------------
// Pieces and node control.

TEST(JsonDomain, ClosedPolylineWithSize) {
  const Domain d = read(doc(square_loop(0.25)));
  ASSERT_EQ(d.loops.size(), 1u);
  EXPECT_EQ(d.loops[0].nodes.size(), 16u);
  for (double len : edge_lengths(d.loops[0])) EXPECT_NEAR(len, 0.25, 1e-12);
  EXPECT_GT(signed_area(d.loops[0].nodes), 0.0) << "the outer loop is counter-clockwise";
  for (const Point& corner : {Point{0, 0}, Point{1, 0}, Point{1, 1}, Point{0, 1}})
    EXPECT_TRUE(has_node(d.loops[0].nodes, corner));
}

TEST(JsonDomain, ClockwiseOuterLoopIsReversed) {
  const Domain d = read(doc(R"({"pieces": [{"type": "polyline", "points": [[0,0],[0,1],[1,1],[1,0],[0,0]], "size": 0.5}]})"));
  EXPECT_GT(signed_area(d.loops[0].nodes), 0.0);
  EXPECT_EQ(d.loops[0].nodes.size(), 8u);
}

TEST(JsonDomain, PiecesMayRunEitherWay) {
  // The second and third pieces are given backwards.
  const Domain d = read(doc(R"({"size": 0.5, "pieces": [
      {"type": "line", "points": [[0, 0], [1, 0]]},
      {"type": "line", "points": [[1, 1], [1, 0]]},
      {"type": "line", "points": [[0, 1], [1, 1]]},
      {"type": "line", "points": [[0, 1], [0, 0]]}]})"));
  EXPECT_EQ(d.loops[0].nodes.size(), 8u);
  EXPECT_NEAR(signed_area(d.loops[0].nodes), 1.0, 1e-12);
}

TEST(JsonDomain, NodesFixTheEdgeCount) {
  const Domain d = read(doc(R"({"pieces": [
      {"type": "line", "points": [[0, 0], [3, 0]], "nodes": 3},
      {"type": "line", "points": [[3, 0], [3, 1]], "nodes": 1},
      {"type": "line", "points": [[3, 1], [0, 1]], "nodes": 5},
      {"type": "line", "points": [[0, 1], [0, 0]], "nodes": 1}]})"));
  EXPECT_EQ(d.loops[0].nodes.size(), 10u);
  EXPECT_TRUE(has_node(d.loops[0].nodes, {1, 0}));
  EXPECT_TRUE(has_node(d.loops[0].nodes, {2, 0}));
}

TEST(JsonDomain, FixedPolylineCountIsSharedBySegmentLength) {
  const Domain d = read(doc(R"({"pieces": [
      {"type": "polyline", "points": [[0, 0], [3, 0], [3, 1]], "nodes": 8},
      {"type": "line", "points": [[3, 1], [0, 1]], "nodes": 6},
      {"type": "line", "points": [[0, 1], [0, 0]], "nodes": 2}]})"));
  const std::vector<double> lens = edge_lengths(d.loops[0]);
  EXPECT_EQ(lens.size(), 16u);
  // 8 edges over lengths 3 and 1: 6 and 2.
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(lens[k], 0.5, 1e-12);
  EXPECT_NEAR(lens[6], 0.5, 1e-12);
  EXPECT_NEAR(lens[7], 0.5, 1e-12);
}

TEST(JsonDomain, GradedSizeIsAGeometricProgression) {
  const Domain d = read(doc(R"({"pieces": [
      {"type": "line", "points": [[0, 0], [1, 0]], "size": [0.01, 0.1]},
      {"type": "polyline", "points": [[1, 0], [1, 1], [0, 1], [0, 0]], "nodes": 3}]})"));
  std::vector<double> lens = edge_lengths(d.loops[0]);
  lens.resize(lens.size() - 3);
  ASSERT_GE(lens.size(), 20u);
  // n = L ln(b/a) / (b - a) = ln(10) / 0.09 = 25.6
  EXPECT_NEAR(static_cast<double>(lens.size()), 25.6, 1.0);
  const double ratio = lens[1] / lens[0];
  for (std::size_t k = 1; k < lens.size(); ++k) EXPECT_NEAR(lens[k] / lens[k - 1], ratio, 1e-9);
  EXPECT_NEAR(lens.front(), 0.01, 0.002);
  EXPECT_NEAR(lens.back(), 0.1, 0.01);
}

TEST(JsonDomain, GradedNodesKeepTheCountAndTheRatio) {
  const Domain d = read(doc(R"({"pieces": [
      {"type": "line", "points": [[0, 0], [1, 0]], "nodes": 10, "size": [1, 4]},
      {"type": "polyline", "points": [[1, 0], [1, 1], [0, 1], [0, 0]], "nodes": 4}]})"));
  const std::vector<double> lens = edge_lengths(d.loops[0]);
  EXPECT_EQ(lens.size(), 14u);
  // Equal steps of the integral of 1/h: the edges grow by (4)^(1/10) each.
  EXPECT_NEAR(lens[9] / lens[0], std::pow(4.0, 0.9), 1e-6);
}

TEST(JsonDomain, ArcByCentreAndAngles) {
  const Domain d = read(doc(R"({"size": 0.1, "pieces": [
      {"type": "line", "points": [[0, 0], [1, 0]]},
      {"type": "arc", "center": [0, 0], "radius": 1, "start": 0, "end": 90},
      {"type": "line", "points": [[0, 1], [0, 0]]}]})"));
  int on_arc = 0;
  for (const Point& p : d.loops[0].nodes)
    if (p.x > 1e-9 && p.y > 1e-9) {
      EXPECT_NEAR(std::hypot(p.x, p.y), 1.0, 1e-12);
      ++on_arc;
    }
  EXPECT_NEAR(on_arc, 15, 1);  // length pi/2 / 0.1 = 15.7 edges
  EXPECT_TRUE(has_node(d.loops[0].nodes, {1, 0}));
  EXPECT_TRUE(has_node(d.loops[0].nodes, {0, 1}));
}

TEST(JsonDomain, ClockwiseArcSweepsTheShortWay) {
  // From 90 to 0 degrees clockwise: the same quarter circle as above.
  const Domain d = read(doc(R"({"size": 0.1, "pieces": [
      {"type": "line", "points": [[0, 0], [0, 1]]},
      {"type": "arc", "center": [0, 0], "radius": 1, "start": 90, "end": 0},
      {"type": "line", "points": [[1, 0], [0, 0]]}]})"));
  EXPECT_NEAR(std::fabs(signed_area(d.loops[0].nodes)), std::numbers::pi / 4, 0.01);
}

TEST(JsonDomain, ArcThroughThreePoints) {
  const double s = std::sqrt(0.5);
  std::ostringstream text;
  text.precision(17);
  text << R"({"size": 0.1, "pieces": [{"type": "arc", "points": [[1, 0], [)" << s << ", " << s
       << R"(], [-1, 0]]}, {"type": "line", "points": [[-1, 0], [1, 0]]}]})";
  const Domain d = read(doc(text.str()));
  for (const Point& p : d.loops[0].nodes) {
    if (p.y > 1e-12) {
      EXPECT_NEAR(std::hypot(p.x, p.y), 1.0, 1e-9);
    }
  }
  EXPECT_NEAR(signed_area(d.loops[0].nodes), std::numbers::pi / 2, 0.01);
}

TEST(JsonDomain, CircleWithNodes) {
  const Domain d = read(doc(R"({"pieces": [{"type": "circle", "center": [2, 3], "radius": 0.5, "nodes": 20, "start": 90}]})"));
  ASSERT_EQ(d.loops[0].nodes.size(), 20u);
  EXPECT_EQ(d.loops[0].nodes[0], (Point{2 + 0.5 * std::cos(std::numbers::pi / 2), 3.5}));
  for (const Point& p : d.loops[0].nodes) EXPECT_NEAR(std::hypot(p.x - 2, p.y - 3), 0.5, 1e-12);
}

TEST(JsonDomain, FreeArcsGetAnEdgePerQuarterTurn) {
  EXPECT_EQ(read(doc(R"({"pieces": [{"type": "circle", "center": [0, 0], "radius": 1}]})", R"("size": 10)")).loops[0].nodes.size(), 4u);
  const Domain half = read(doc(R"({"pieces": [{"type": "arc", "center": [0, 0], "radius": 1, "start": 0, "end": 180},
                                             {"type": "line", "points": [[-1, 0], [1, 0]]}]})", R"("size": 10)"));
  EXPECT_EQ(half.loops[0].nodes.size(), 4u);
  EXPECT_TRUE(check_mesh(mesh(half), half).ok());
}

TEST(JsonDomain, SplinesPassThroughTheirPoints) {
  // Closed splines through 12 points of the unit circle approximate it.
  for (const char* method : {"catmull-rom", "natural"}) {
    std::ostringstream text;
    text.precision(17);
    text << R"({"size": 0.05, "pieces": [{"type": "spline", "method": ")" << method << R"(", "points": [)";
    for (int k = 0; k <= 12; ++k) {
      const double t = 2 * std::numbers::pi * (k % 12) / 12;
      text << (k ? ", " : "") << "[" << std::cos(t) << ", " << std::sin(t) << "]";
    }
    text << "]}]}";
    const Domain d = read(doc(text.str()));
    for (const Point& p : d.loops[0].nodes) EXPECT_NEAR(std::hypot(p.x, p.y), 1.0, 0.01) << method;
    EXPECT_NEAR(static_cast<double>(d.loops[0].nodes.size()), 2 * std::numbers::pi / 0.05, 3) << method;
  }
  // The curve itself passes through every point.
  const std::vector<Point> pts{{0, 0}, {1, 0.5}, {2, -0.3}, {3, 0.2}};
  for (SplineMethod m : {SplineMethod::CatmullRom, SplineMethod::Natural}) {
    const detail::json::Curve c = detail::json::Curve::spline(pts, m);
    for (const Point& p : pts) {
      double dist = 1.0;
      c.closest(p, &dist);
      EXPECT_LT(dist, 1e-6);
    }
    EXPECT_EQ(c.at(c.length()), pts.back());
  }
}

TEST(JsonDomain, LoopSizeAndDefaultSizes) {
  // Piece size > loop size > DiscretizeOptions::size (--size) > file size.
  const std::string loops = R"({"size": 0.5, "pieces": [
      {"type": "line", "points": [[0, 0], [1, 0]], "size": 0.25},
      {"type": "polyline", "points": [[1, 0], [1, 1], [0, 1], [0, 0]]}]})";
  EXPECT_EQ(read(doc(loops)).loops[0].nodes.size(), 4u + 6u);
  const std::string plain = R"({"pieces": [{"type": "polyline", "points": )" + kSquare + "}]}";
  EXPECT_EQ(read(doc(plain, R"("size": 0.5)")).loops[0].nodes.size(), 8u);
  EXPECT_EQ(read(doc(plain, R"("size": 0.5)"), {0.1}).loops[0].nodes.size(), 40u);
  EXPECT_EQ(read(doc(loops), {0.1}).loops[0].nodes.size(), 4u + 6u) << "the loop's size is kept";
  EXPECT_EQ(read(doc(plain), {0.1}).loops[0].nodes.size(), 40u);
  // No size anywhere: every segment one edge (free, so parity may add one).
  EXPECT_EQ(read(doc(plain)).loops[0].nodes.size(), 4u);
}

TEST(JsonDomain, CommentsAreAllowed) {
  const Domain d = read("// a square\n{ /* the boundary */ \"loops\": [" + square_loop(0.5) + "]}");
  EXPECT_EQ(d.loops[0].nodes.size(), 8u);
}

TEST(JsonDomain, HolesAreClockwiseInsideTheOuterLoop) {
  const Domain d = read(doc(square_loop(0.25) + R"(, {"pieces": [{"type": "circle", "center": [0.5, 0.5], "radius": 0.2, "nodes": 12}]})"));
  ASSERT_EQ(d.loops.size(), 2u);
  EXPECT_LT(signed_area(d.loops[1].nodes), 0.0);
  EXPECT_EQ(d.loops[1].nodes.size(), 12u);
}

// ---------------------------------------------------------------------------
// Leaders.

TEST(JsonDomain, FreeLeader) {
  const Domain d = read(doc(square_loop(0.25), R"("leaders": [{"pieces": [{"type": "line", "points": [[0.25, 0.5], [0.75, 0.5]], "nodes": 4}]}])"));
  ASSERT_EQ(d.leaders.size(), 1u);
  EXPECT_EQ(d.leaders[0].nodes.size(), 5u);
  EXPECT_EQ(d.leaders[0].nodes.front(), (Point{0.25, 0.5}));
}

TEST(JsonDomain, LeaderEndOnALoopPieceSplitsIt) {
  // The leader ends in the middle of the right side (within the tolerance):
  // the loop gets a node exactly at the leader's end.
  const Domain d = read(doc(R"({"pieces": [{"type": "polyline", "points": [[0,0],[1,0],[1,1],[0,1],[0,0]], "nodes": 6}]})",
                            R"("leaders": [{"pieces": [{"type": "line", "points": [[0.5, 0.5], [1.0000000001, 0.4]], "nodes": 2}]}])"));
  const Point end = d.leaders[0].nodes.back();
  EXPECT_EQ(end, (Point{1, 0.4}));
  EXPECT_TRUE(has_node(d.loops[0].nodes, end));
  // The 6 edges are shared by the 5 parts (4 sides, one cut at the leader).
  EXPECT_EQ(d.loops[0].nodes.size(), 6u);
}

TEST(JsonDomain, BidirectionalLeaderJoinsHoleAndOuterLoop) {
  const Domain d = read(doc(R"({"pieces": [{"type": "polyline", "points": [[0,0],[4,0],[4,2],[0,2],[0,0]]}]},
                               {"pieces": [{"type": "polyline", "points": [[1.5,0.75],[2.5,0.75],[2.5,1.25],[1.5,1.25],[1.5,0.75]]}]})",
                            R"("size": 0.25, "leaders": [{"pieces": [{"type": "line", "points": [[2.5, 1], [4, 1]]}]}])"));
  EXPECT_TRUE(has_node(d.loops[0].nodes, {4, 1}));
  EXPECT_TRUE(has_node(d.loops[1].nodes, {2.5, 1}));
  EXPECT_EQ(d.leaders[0].nodes.front(), (Point{2.5, 1}));
  EXPECT_EQ(d.leaders[0].nodes.back(), (Point{4, 1}));
  const QuadMesh m = mesh(d);
  EXPECT_TRUE(check_mesh(m, d).ok());
}

TEST(JsonDomain, LeaderEndingOnAnotherLeader) {
  const Domain d = read(doc(square_loop(0.25), R"("leaders": [
      {"pieces": [{"type": "line", "points": [[0.2, 0.5], [0.8, 0.5]], "nodes": 3}]},
      {"pieces": [{"type": "line", "points": [[0.5, 0.5], [0.5, 0.8]], "nodes": 2}]}])"));
  EXPECT_TRUE(has_node(d.leaders[0].nodes, {0.5, 0.5}));
  EXPECT_EQ(d.leaders[1].nodes.front(), (Point{0.5, 0.5}));
  EXPECT_TRUE(check_mesh(mesh(d), d).ok());
}

TEST(JsonDomain, LeaderAtALoopCorner) {
  const Domain d = read(doc(square_loop(0.25), R"("leaders": [{"pieces": [{"type": "line", "points": [[0, 0], [0.5, 0.5]], "size": 0.1}]}])"));
  EXPECT_EQ(d.leaders[0].nodes.front(), (Point{0, 0}));
  EXPECT_EQ(d.loops[0].nodes.size(), 16u);
  EXPECT_TRUE(check_mesh(mesh(d), d).ok());
}

// ---------------------------------------------------------------------------
// Names, tags, size sources.

TEST(JsonDomain, NamesBecomeTags) {
  const Domain d = read(doc(R"({"name": "wall", "pieces": [
      {"type": "line", "points": [[0, 0], [1, 0]], "name": "inlet"},
      {"type": "polyline", "points": [[1, 0], [1, 1], [0, 1]]},
      {"type": "line", "points": [[0, 1], [0, 0]], "name": "inlet"}]},
      {"pieces": [{"type": "circle", "center": [0.5, 0.5], "radius": 0.1, "nodes": 8}]})",
                            R"("size": 0.5, "leaders": [{"pieces": [{"type": "line", "points": [[0.2, 0.2], [0.3, 0.3]], "nodes": 1}]}])"));
  std::set<std::string> names;
  for (const auto& [tag, name] : d.tag_names) names.insert(name);
  EXPECT_EQ(names, (std::set<std::string>{"inlet", "wall", "hole_1", "leader_1"}));
  const auto tag_of = [&](const std::string& name) {
    for (const auto& [tag, n] : d.tag_names)
      if (n == name) return tag;
    return -1;
  };
  const std::vector<int>& tags = d.loops[0].edge_tags;
  ASSERT_EQ(tags.size(), d.loops[0].nodes.size());
  EXPECT_EQ(std::count(tags.begin(), tags.end(), tag_of("inlet")), 4);
  EXPECT_EQ(std::count(tags.begin(), tags.end(), tag_of("wall")), 4);
  EXPECT_EQ(d.loops[1].edge_tags, std::vector<int>(8, tag_of("hole_1")));
  EXPECT_EQ(d.leaders[0].edge_tags, std::vector<int>(1, tag_of("leader_1")));
  const QuadMesh m = mesh(d);
  EXPECT_EQ(m.tag_names, d.tag_names);
}

TEST(JsonDomain, SizeSourcesReachTheDomain) {
  const Domain d = read(doc(square_loop(0.25), R"("size_sources": [
      {"point": [0.5, 0.5], "size": 0.05, "growth": 1.5},
      {"line": [[0.2, 0.2], [0.8, 0.2]], "size": 0.1}])"));
  ASSERT_GE(d.size_sources.size(), 3u);
  EXPECT_EQ(d.size_sources[0].at, (Point{0.5, 0.5}));
  EXPECT_EQ(d.size_sources[0].size, 0.05);
  EXPECT_EQ(d.size_sources[0].growth, 1.5);
  // The line becomes points along it with the default growth.
  EXPECT_EQ(d.size_sources[1].at, (Point{0.2, 0.2}));
  EXPECT_EQ(d.size_sources.back().at, (Point{0.8, 0.2}));
  EXPECT_EQ(d.size_sources.back().growth, 1.2);
}

TEST(JsonDomain, SizeSourcesRefineDefaultSizedPieces) {
  // A source on the bottom side refines it; the explicit size on the top is kept.
  const Domain d = read(doc(R"({"pieces": [
      {"type": "line", "points": [[0, 0], [1, 0]]},
      {"type": "polyline", "points": [[1, 0], [1, 1], [0, 1], [0, 0]], "size": 0.25}]})",
                            R"("size": 0.25, "size_sources": [{"point": [0.5, 0], "size": 0.02, "growth": 1.3}])"));
  double finest = 1.0;
  for (double len : edge_lengths(d.loops[0])) finest = std::min(finest, len);
  EXPECT_LT(finest, 0.04);
  EXPECT_TRUE(has_node(d.loops[0].nodes, {1, 0.25}));
}

// ---------------------------------------------------------------------------
// Parity.

TEST(JsonDomain, FreeCountsAreMadeEven) {
  // 3 + 1 + 3 + ... : a triangle whose sizes ask for an odd total.
  const Domain d = read(doc(R"({"pieces": [
      {"type": "line", "points": [[0, 0], [3, 0]], "size": 1},
      {"type": "line", "points": [[3, 0], [0, 2]], "nodes": 4},
      {"type": "line", "points": [[0, 2], [0, 0]], "nodes": 2}]})"));
  EXPECT_EQ(d.loops[0].nodes.size(), 10u) << "the free piece takes the extra edge";
  EXPECT_TRUE(has_node(d.loops[0].nodes, {0.75, 0}));
}

TEST(JsonDomain, ParityBumpsTheLeastHarmedPiece) {
  // Wanted counts 10.4 and 3.0 (sum rounds odd): going 10 -> 11 harms less
  // than 3 -> 4, so the long side changes.
  const Domain d = read(doc(R"({"pieces": [
      {"type": "line", "points": [[0, 0], [1.04, 0]], "size": 0.1},
      {"type": "polyline", "points": [[1.04, 0], [1.04, 0.3], [0, 0.3], [0, 0]], "nodes": 15}]})"));
  const std::vector<double> lens = edge_lengths(d.loops[0]);
  EXPECT_EQ(lens.size(), 26u);
  EXPECT_NEAR(lens[0], 1.04 / 11, 1e-12);
}

TEST(JsonDomain, EveryPartCutByALeaderIsEven) {
  // A leader across the square splits it into two faces; each must be even.
  for (int a = 1; a <= 4; ++a) {
    const std::string loops = R"({"pieces": [
        {"type": "line", "points": [[0, 0], [1, 0]], "nodes": )" + std::to_string(a) + R"(},
        {"type": "line", "points": [[1, 0], [1, 1]], "size": 0.3},
        {"type": "line", "points": [[1, 1], [0, 1]], "nodes": 3},
        {"type": "line", "points": [[0, 1], [0, 0]], "size": 0.3}]})";
    const Domain d = read(doc(loops, R"("leaders": [{"pieces": [{"type": "line", "points": [[0, 0.5], [1, 0.5]], "nodes": 3}]}])"));
    EXPECT_TRUE(check_mesh(mesh(d), d).ok()) << "bottom nodes " << a;
  }
}

TEST(JsonDomain, FixedCountsMoveAnEdgeBetweenParts) {
  // Two leaders cut the plate into a top and a bottom part. The fixed sides
  // of 3 edges are cut at the leaders into 2 + 1 each, which leaves both
  // parts odd (15 edges); moving one edge of the right side across the
  // leader makes them 14 and 16 while every side keeps its count.
  const Domain d = read(doc(R"({"pieces": [
      {"type": "line", "points": [[0, 0], [4, 0]], "nodes": 4},
      {"type": "line", "points": [[4, 0], [4, 2]], "nodes": 3},
      {"type": "line", "points": [[4, 2], [0, 2]], "nodes": 4},
      {"type": "line", "points": [[0, 2], [0, 0]], "nodes": 3}]},
    {"pieces": [{"type": "polyline", "points": [[1.5, 0.5], [2.5, 0.5], [2.5, 1.5], [1.5, 1.5], [1.5, 0.5]], "nodes": 8}]})",
                            R"("leaders": [
      {"pieces": [{"type": "line", "points": [[2.5, 1], [4, 1]], "nodes": 2}]},
      {"pieces": [{"type": "line", "points": [[1.5, 1], [0, 1]], "nodes": 2}]}])"));
  EXPECT_EQ(d.loops[0].nodes.size(), 14u);
  EXPECT_EQ(d.loops[1].nodes.size(), 8u);
  EXPECT_TRUE(check_mesh(mesh(d), d).ok());
}

TEST(JsonDomain, OddHoleAndOddOuterLoopAreEvenTogether) {
  // 5 + 7 fixed edges: each loop is odd, the region is even and meshes.
  const Domain d = read(doc(R"({"pieces": [{"type": "circle", "center": [0, 0], "radius": 1, "nodes": 7}]},
                               {"pieces": [{"type": "circle", "center": [0, 0], "radius": 0.4, "nodes": 5}]})"));
  EXPECT_EQ(d.loops[0].nodes.size(), 7u);
  EXPECT_EQ(d.loops[1].nodes.size(), 5u);
  EXPECT_TRUE(check_mesh(mesh(d), d).ok());
}

TEST(JsonDomain, ErrorOddFixedCounts) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "circle", "center": [0, 0], "radius": 1, "nodes": 7}]},
                                        {"pieces": [{"type": "circle", "center": [0, 0], "radius": 0.4, "nodes": 6}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0"));
  EXPECT_TRUE(Contains(e, "the boundary has 13 edges (/loops/0 7, /loops/1 6), an odd number"));
  EXPECT_TRUE(Contains(e, "change one piece's \"nodes\" by one"));
}

TEST(JsonDomain, ErrorOddFixedPartCutByALeader) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "polyline", "points": [[0,0],[1,0],[1,1],[0,1],[0,0]], "nodes": 5}]})",
                                     R"("leaders": [{"pieces": [{"type": "line", "points": [[0, 0], [1, 1]], "nodes": 2}]}])"));
  EXPECT_TRUE(Contains(e, "cut off by leaders"));
  EXPECT_TRUE(Contains(e, "/leaders/0"));
}

// ---------------------------------------------------------------------------
// Errors: syntax.

TEST(JsonDomainErrors, MalformedJson) {
  const std::string e = error_of("{\n  \"loops\": [\n    {\"pieces\": [}\n  ]\n}");
  EXPECT_TRUE(IsAt(e, "3:17"));
  EXPECT_TRUE(Contains(e, "invalid JSON"));
  EXPECT_TRUE(Contains(e, "missing or extra comma"));
}

TEST(JsonDomainErrors, TrailingComma) {
  const std::string e = error_of("{\"loops\": [1,]}");
  EXPECT_TRUE(IsAt(e, "1:14"));
  EXPECT_TRUE(Contains(e, "invalid JSON"));
}

TEST(JsonDomainErrors, TruncatedFile) {
  const std::string e = error_of("{\"loops\": [{\"pieces\": [");
  EXPECT_TRUE(Contains(e, "test.json:1:"));
  EXPECT_TRUE(Contains(e, "end of input"));
}

TEST(JsonDomainErrors, NumberTooLargeIsNotFinite) {
  const std::string e = error_of("{\"size\": 0.1,\n \"loops\": [{\"pieces\": [{\"type\": \"circle\", \"center\": [0, 1e999], \"radius\": 1}]}]}");
  EXPECT_TRUE(IsAt(e, "2:57"));
  EXPECT_TRUE(Contains(e, "1e999 is too large for a double"));
}

TEST(JsonDomainErrors, NanInTheModel) {
  // JSON cannot spell NaN; a program filling the model can.
  CurveDomain d;
  d.size = 0.1;
  CurvePiece circle;
  circle.kind = PieceKind::Circle;
  circle.center = {0, NAN};
  circle.radius = 1;
  d.loops.push_back({{circle}, "", 0.0});
  try {
    discretize(d);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/loops/0/pieces/0/center");
    EXPECT_TRUE(Contains(e.message(), "not finite"));
  }
}

TEST(JsonDomainErrors, RepeatedKey) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "circle", "center": [0, 0], "radius": 1, "radius": 2}]})"));
  EXPECT_TRUE(IsAt(e, "1:74", "/loops/0/pieces/0"));
  EXPECT_TRUE(Contains(e, "\"radius\" appears twice"));
}

TEST(JsonDomainErrors, NestedTooDeep) {
  std::string e;
  const double s = seconds_of([&] { e = error_of(std::string(200000, '[') + std::string(200000, ']')); });
  EXPECT_TRUE(IsAt(e, "1:65"));
  EXPECT_TRUE(Contains(e, "nested more than 64 deep"));
  EXPECT_LT(s, 0.5);
}

TEST(JsonDomainErrors, TopLevelNotAnObject) {
  const std::string e = error_of("[1, 2]");
  EXPECT_TRUE(Contains(e, "test.json: the top level must be an object"));
}

// ---------------------------------------------------------------------------
// Errors: keys and types.

TEST(JsonDomainErrors, UnknownTopLevelKeySuggestsTheClosest) {
  const std::string e = error_of(R"({"lops": []})");
  EXPECT_TRUE(IsAt(e, "1:10", "/lops"));
  EXPECT_TRUE(Contains(e, "unknown key \"lops\" in the top level (did you mean \"loops\"?)"));
}

TEST(JsonDomainErrors, UnknownPieceKeySuggestsTheClosest) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "circle", "center": [0, 0], "raduis": 1}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/raduis"));
  EXPECT_TRUE(Contains(e, "(did you mean \"radius\"?)"));
}

TEST(JsonDomainErrors, UnknownKeyFarFromAllListsTheValidOnes) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "line", "points": [[0,0],[1,0]], "colour": "red"}]})"));
  EXPECT_TRUE(Contains(e, "unknown key \"colour\" in a line piece (valid keys here: type, name, nodes, size, comment, points)"));
}

TEST(JsonDomainErrors, KeyOfAnotherPieceType) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "line", "points": [[0,0],[1,0]], "radius": 1}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/radius"));
  EXPECT_TRUE(Contains(e, "unknown key \"radius\" in a line piece"));
}

TEST(JsonDomainErrors, UnknownPieceType) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "circel", "center": [0, 0], "radius": 1}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/type"));
  EXPECT_TRUE(Contains(e, "unknown piece type \"circel\" (did you mean \"circle\"?)"));
}

TEST(JsonDomainErrors, MissingLoops) {
  EXPECT_TRUE(Contains(error_of(R"({"size": 1})"), "test.json: there is no \"loops\""));
  EXPECT_TRUE(Contains(error_of(R"({"loops": []})"), "\"loops\" is empty"));
}

TEST(JsonDomainErrors, MissingPieces) {
  const std::string e = error_of(doc(R"({"name": "outer"})"));
  EXPECT_TRUE(IsAt(e, "1:12", "/loops/0"));
  EXPECT_TRUE(Contains(e, "has no \"pieces\""));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": []})")), "\"pieces\" is empty"));
}

TEST(JsonDomainErrors, MissingType) {
  const std::string e = error_of(doc(R"({"pieces": [{"points": [[0,0],[1,0]]}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0"));
  EXPECT_TRUE(Contains(e, "the piece has no \"type\"; give one of line, polyline, arc, circle, spline"));
}

TEST(JsonDomainErrors, MissingField) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "arc", "center": [0,0], "radius": 1, "start": 0}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0"));
  EXPECT_TRUE(Contains(e, "the arc has no \"end\""));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "polyline"}]})")), "the polyline has no \"points\""));
}

TEST(JsonDomainErrors, MistypedFields) {
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "circle", "center": [0,0], "radius": "1"}]})")),
                       "(/loops/0/pieces/0/radius): the radius must be a number, not a string"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "line", "points": [[0,0],[1,0,2]]}]})")),
                       "(/loops/0/pieces/0/points/1): a point must be an array of two numbers [x, y], not an array of 3"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "line", "points": {"x": 1}}]})")),
                       "\"points\" must be an array [...], not an object"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "line", "points": [[0,0],[1,0]], "nodes": 2.5}]})")),
                       "(/loops/0/pieces/0/nodes): nodes is 2.5; give a whole number"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "line", "points": [[0,0],[1,0]], "name": 7}]})")),
                       "a name must be a string, not the number 7"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": 3}]})")), "the type must be a string"));
  EXPECT_TRUE(Contains(error_of(doc(R"("loop")")), "the outer loop must be an object"));
  EXPECT_TRUE(Contains(error_of(doc(square_loop(), R"("size": true)")), "(/size): the size must be a number, not true"));
}

TEST(JsonDomainErrors, ArcGivenTwoWays) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "arc", "points": [[1,0],[0,1],[-1,0]], "radius": 1}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/radius"));
  EXPECT_TRUE(Contains(e, "not both"));
}

TEST(JsonDomainErrors, BadSplineMethod) {
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "spline", "method": "bezier", "points": [[0,0],[1,0]]}]})")),
                       "unknown spline method \"bezier\""));
}

TEST(JsonDomainErrors, BadVersion) {
  EXPECT_TRUE(Contains(error_of(doc(square_loop(), R"("version": 2)")), "(/version): version is 2"));
}

TEST(JsonDomainErrors, BadName) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "circle", "center": [0,0], "radius": 1, "nodes": 8, "name": "left wall"}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/name"));
  EXPECT_TRUE(Contains(e, "the name \"left wall\" cannot be a boundary name"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"name": "", "pieces": [{"type": "circle", "center": [0,0], "radius": 1, "nodes": 8}]})")), "the name is empty"));
}

// ---------------------------------------------------------------------------
// Errors: values.

TEST(JsonDomainErrors, ZeroOrNegativeRadius) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "circle", "center": [0,0], "radius": 0}]})", R"("size": 0.1)"));
  EXPECT_TRUE(IsAt(e, "1:83", "/loops/0/pieces/0/radius"));
  EXPECT_TRUE(Contains(e, "the radius is 0; give a radius > 0"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "arc", "center": [0,0], "radius": -1, "start": 0, "end": 90}]})")),
                       "(/loops/0/pieces/0/radius): the radius is -1; give a radius > 0"));
}

TEST(JsonDomainErrors, ZeroSweep) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "arc", "center": [0,0], "radius": 1, "start": 30, "end": 30}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/end"));
  EXPECT_TRUE(Contains(e, "start and end angle are both 30, so the arc sweeps nothing"));
}

TEST(JsonDomainErrors, SweepBeyondAFullTurn) {
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "arc", "center": [0,0], "radius": 1, "start": 0, "end": 400}]})")),
                       "the arc sweeps 400 degrees, more than a full turn"));
}

TEST(JsonDomainErrors, CollinearThreePointArc) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "arc", "points": [[0,0],[1,0],[2,0]]}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/points/1"));
  EXPECT_TRUE(Contains(e, "lie on one straight line"));
}

TEST(JsonDomainErrors, CircleSharingItsLoop) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "circle", "center": [0,0], "radius": 1}, {"type": "line", "points": [[1,0],[2,0]]}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0"));
  EXPECT_TRUE(Contains(e, "a circle must be the only piece of its loop"));
  EXPECT_TRUE(Contains(error_of(doc(square_loop(), R"("leaders": [{"pieces": [{"type": "circle", "center": [0.5,0.5], "radius": 0.1}]}])")),
                       "cannot be part of a leader"));
}

TEST(JsonDomainErrors, ZeroLengthLine) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "line", "points": [[1,1],[1,1]]}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/points/1"));
  EXPECT_TRUE(Contains(e, "the line starts and ends at (1, 1), so it has zero length"));
}

TEST(JsonDomainErrors, ZeroLengthPolylineSegment) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "polyline", "points": [[0,0],[1,0],[1,0],[0,1],[0,0]]}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/points/2"));
  EXPECT_TRUE(Contains(e, "repeats the one before it"));
}

TEST(JsonDomainErrors, PointCounts) {
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "line", "points": [[0,0],[1,0],[2,2]]}]})")),
                       "a line needs exactly 2 points"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "arc", "points": [[0,0],[1,0]]}]})")),
                       "(/loops/0/pieces/0/points): an arc needs exactly 3 points (start, a point on the arc, end), got 2"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "polyline", "points": [[0,0]]}]})")),
                       "needs at least 2 points"));
}

TEST(JsonDomainErrors, NodesBelowOne) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "circle", "center": [0,0], "radius": 1, "nodes": 0}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/nodes"));
  EXPECT_TRUE(Contains(e, "nodes is 0; give an edge count >= 1"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "circle", "center": [0,0], "radius": 1, "nodes": -3}]})")),
                       "nodes is -3"));
}

TEST(JsonDomainErrors, NodesFewerThanSegments) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "polyline", "points": )" + kSquare + R"(, "nodes": 3}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/nodes"));
  EXPECT_TRUE(Contains(e, "nodes is 3 but the piece has 4 parts"));
}

TEST(JsonDomainErrors, SizeNotPositive) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "circle", "center": [0,0], "radius": 1, "size": 0}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/size"));
  EXPECT_TRUE(Contains(e, "the size is 0; give an edge length > 0"));
  EXPECT_TRUE(Contains(error_of(doc(square_loop(), R"("size": -2)")), "(/size): the size is -2"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "circle", "center": [0,0], "radius": 1, "size": [0.1, -1]}]})")),
                       "(/loops/0/pieces/0/size/1): the size at the end is -1"));
  EXPECT_TRUE(Contains(error_of(doc(R"({"pieces": [{"type": "circle", "center": [0,0], "radius": 1, "size": [0.1]}]})")),
                       "a graded size must be a pair [from, to]"));
}

TEST(JsonDomainErrors, NodesAndSizeTogether) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "circle", "center": [0,0], "radius": 1, "nodes": 8, "size": 0.1}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/size"));
  EXPECT_TRUE(Contains(e, "give either \"nodes\" or a single \"size\""));
}

TEST(JsonDomainErrors, CurveWithoutNodeControl) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "circle", "center": [0,0], "radius": 1}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0"));
  EXPECT_TRUE(Contains(e, "this circle has no node control"));
}

TEST(JsonDomainErrors, ToleranceOutOfRange) {
  EXPECT_TRUE(Contains(error_of(doc(square_loop(), R"("tolerance": 0.5)")), "(/tolerance): the tolerance is 0.5"));
}

// ---------------------------------------------------------------------------
// Errors: geometry.

TEST(JsonDomainErrors, LoopNotClosed) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "polyline", "points": [[0,0],[1,0],[1,1],[0,1]]}]})", R"("size": 0.1)"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0"));
  EXPECT_TRUE(Contains(e, "the loop /loops/0 is not closed: /loops/0/pieces/0 ends at (0, 1) but the loop starts at (0, 0)"));
  EXPECT_TRUE(Contains(e, "a gap of 1 (tolerance 1.41421e-06)"));
}

TEST(JsonDomainErrors, PiecesDoNotMeet) {
  const std::string e = error_of(doc(R"({"size": 0.1, "pieces": [
      {"type": "line", "points": [[0, 0], [1, 0]]},
      {"type": "line", "points": [[1, 0], [1, 1]]},
      {"type": "line", "points": [[1, 1.5], [0, 1]]},
      {"type": "line", "points": [[0, 1], [0, 0]]}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/2"));
  EXPECT_TRUE(Contains(e, "the loop /loops/0 is broken: /loops/0/pieces/1 ends at (1, 1) but the nearest end of /loops/0/pieces/2 is (1, 1.5), 0.5 away"));
}

TEST(JsonDomainErrors, GapWithinTheToleranceIsClosed) {
  const Domain d = read(doc(R"({"size": 0.5, "pieces": [
      {"type": "polyline", "points": [[0, 0], [1, 0], [1, 1]]},
      {"type": "polyline", "points": [[1, 1.0000001], [0, 1], [0, 0]]}]})", R"("tolerance": 1e-6)"));
  EXPECT_EQ(d.loops[0].nodes.size(), 8u);
}

TEST(JsonDomainErrors, SelfIntersectingLoop) {
  const std::string e = error_of(doc(R"({"size": 0.25, "pieces": [
      {"type": "line", "points": [[0, 0], [1, 1]], "nodes": 3},
      {"type": "line", "points": [[1, 1], [1, 0]]},
      {"type": "line", "points": [[1, 0], [0, 1]], "nodes": 3},
      {"type": "line", "points": [[0, 1], [0, 0]]}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/2"));
  EXPECT_TRUE(Contains(e, "/loops/0 intersects itself: /loops/0/pieces/0 and /loops/0/pieces/2 cross near (0.5, 0.5)"));
}

TEST(JsonDomainErrors, SelfTouchingLoop) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "polyline", "nodes": 6, "points": [[0,0],[2,0],[1,1],[2,2],[0,2],[1,1],[0,0]]}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0"));
  EXPECT_TRUE(Contains(e, "/loops/0 touches itself at (1, 1)"));
}

TEST(JsonDomainErrors, HoleOutside) {
  const std::string e = error_of(doc(square_loop() + R"(, {"pieces": [{"type": "circle", "center": [3, 0], "radius": 0.5, "nodes": 8}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/1"));
  EXPECT_TRUE(Contains(e, "hole /loops/1 lies outside the outer boundary /loops/0"));
}

TEST(JsonDomainErrors, HoleCrossingTheBoundary) {
  const std::string e = error_of(doc(square_loop() + R"(, {"pieces": [{"type": "circle", "center": [1, 0.5], "radius": 0.3, "nodes": 8}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/1"));
  EXPECT_TRUE(Contains(e, "hole /loops/1 and the outer boundary /loops/0 cross near"));
}

TEST(JsonDomainErrors, HoleTouchingTheBoundary) {
  const std::string e = error_of(doc(square_loop() + R"(, {"pieces": [{"type": "polyline", "points": [[0, 0.5], [0.5, 0.25], [0.5, 0.75], [0, 0.5]]}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/1"));
  EXPECT_TRUE(Contains(e, "hole /loops/1 touches the outer boundary /loops/0 at (0, 0.5)"));
}

TEST(JsonDomainErrors, HolesOverlapping) {
  const std::string e = error_of(doc(square_loop() + R"(, {"pieces": [{"type": "circle", "center": [0.4, 0.5], "radius": 0.2, "nodes": 8}]},
                                                        {"pieces": [{"type": "circle", "center": [0.6, 0.5], "radius": 0.2, "nodes": 8}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/2"));
  EXPECT_TRUE(Contains(e, "hole /loops/2 and hole /loops/1 cross near"));
}

TEST(JsonDomainErrors, HoleInsideAHole) {
  const std::string e = error_of(doc(square_loop() + R"(, {"pieces": [{"type": "circle", "center": [0.5, 0.5], "radius": 0.3, "nodes": 8}]},
                                                        {"pieces": [{"type": "circle", "center": [0.5, 0.5], "radius": 0.1, "nodes": 8}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/2"));
  EXPECT_TRUE(Contains(e, "hole /loops/2 lies inside hole /loops/1"));
}

TEST(JsonDomainErrors, LeaderCrossingTheBoundary) {
  const std::string e = error_of(doc(square_loop(), R"("leaders": [{"pieces": [{"type": "line", "points": [[0.5, 0.5], [1.5, 0.6]], "nodes": 3}]}])"));
  EXPECT_TRUE(IsAtPointer(e, "/leaders/0/pieces/0"));
  EXPECT_TRUE(Contains(e, "leader /leaders/0 crosses the outer boundary /loops/0 near (1, 0.55)"));
}

TEST(JsonDomainErrors, LeaderCrossingALeader) {
  const std::string e = error_of(doc(square_loop(), R"("leaders": [
      {"pieces": [{"type": "line", "points": [[0.2, 0.45], [0.8, 0.45]], "nodes": 3}]},
      {"pieces": [{"type": "line", "points": [[0.5, 0.2], [0.5, 0.8]], "nodes": 2}]}])"));
  EXPECT_TRUE(IsAtPointer(e, "/leaders/1/pieces/0"));
  EXPECT_TRUE(Contains(e, "leaders /leaders/0 and /leaders/1 cross near (0.5, 0.45)"));
}

TEST(JsonDomainErrors, LeaderInAHole) {
  const std::string e = error_of(doc(square_loop() + R"(, {"pieces": [{"type": "circle", "center": [0.5, 0.5], "radius": 0.3, "nodes": 8}]})",
                                     R"("leaders": [{"pieces": [{"type": "line", "points": [[0.45, 0.5], [0.55, 0.5]], "nodes": 1}]}])"));
  EXPECT_TRUE(IsAtPointer(e, "/leaders/0"));
  EXPECT_TRUE(Contains(e, "leader /leaders/0 lies inside hole /loops/1"));
}

TEST(JsonDomainErrors, LeaderOutside) {
  const std::string e = error_of(doc(square_loop(), R"("leaders": [{"pieces": [{"type": "line", "points": [[2, 2], [3, 3]], "nodes": 1}]}])"));
  EXPECT_TRUE(Contains(e, "leader /leaders/0 lies outside the outer boundary /loops/0"));
}

TEST(JsonDomainErrors, ClosedLeader) {
  const std::string e = error_of(doc(square_loop(), R"("leaders": [{"pieces": [{"type": "polyline", "points": [[0.2, 0.2], [0.8, 0.2], [0.5, 0.8], [0.2, 0.2]], "nodes": 3}]}])"));
  EXPECT_TRUE(IsAtPointer(e, "/leaders/0"));
  EXPECT_TRUE(Contains(e, "the leader ends where it starts"));
}

TEST(JsonDomainErrors, LeaderTouchingALoopInItsMiddle) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "polyline", "points": )" + kSquare + R"(, "nodes": 4}]})",
                                     R"("leaders": [{"pieces": [{"type": "polyline", "points": [[0.5, 0.5], [1, 0], [0.5, 0.2]], "nodes": 2}]}])"));
  EXPECT_TRUE(IsAtPointer(e, "/leaders/0"));
  EXPECT_TRUE(Contains(e, "touches the outer boundary /loops/0 at (1, 0) in its middle"));
}

// ---------------------------------------------------------------------------
// Errors: sizes too small, refused fast.

TEST(JsonDomainErrors, TooManyBoundaryNodes) {
  std::string e;
  const double s = seconds_of([&] {
    e = error_of(doc(R"({"pieces": [{"type": "line", "points": [[0, 0], [1, 0]], "nodes": 30000000},
                                     {"type": "polyline", "points": [[1, 0], [0, 1], [0, 0]], "nodes": 30000000}]})"));
  });
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/nodes"));
  EXPECT_TRUE(Contains(e, "about 60000000 boundary nodes, more than the limit of 50000000"));
  EXPECT_LT(s, 0.5);
}

TEST(JsonDomainErrors, TinySizeIsRefusedFast) {
  std::string e;
  const double s = seconds_of([&] { e = error_of(doc(square_loop(1e-9))); });
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/size"));
  EXPECT_TRUE(Contains(e, "the size 1e-09 is below 1.41421e-07 (1e-07 of the domain's extent 1.41421)"));
  EXPECT_LT(s, 0.5);
  // The same through the default size (the CLI's --size).
  const std::string plain = R"({"pieces": [{"type": "polyline", "points": )" + kSquare + "}]}";
  const std::string by_option = error_of(doc(plain), {1e-9});
  EXPECT_TRUE(Contains(by_option, "test.json: the default size 1e-09 is below"));
  EXPECT_TRUE(Contains(by_option, "use a larger size (--size)"));
}

TEST(JsonDomainErrors, TooManyQuads) {
  std::string e;
  const std::string plain = R"({"pieces": [{"type": "polyline", "points": )" + kSquare + "}]}";
  const double s = seconds_of([&] { e = error_of(doc(plain, R"("size": 1e-5)")); });
  EXPECT_TRUE(IsAtPointer(e, "/size"));
  EXPECT_TRUE(Contains(e, "the mesh would have about 10000000000 quads, more than the limit of 2^31"));
  EXPECT_LT(s, 0.5);
  // A size source that never grows asks for its size everywhere.
  const double s2 = seconds_of([&] {
    e = error_of(doc(square_loop(), R"("size_sources": [{"point": [0.5, 0.5], "size": 2e-5, "growth": 1}])"));
  });
  EXPECT_TRUE(IsAtPointer(e, "/size_sources/0/size"));
  EXPECT_TRUE(Contains(e, "quads, more than the limit of 2^31; size source /size_sources/0"));
  EXPECT_LT(s2, 0.5);
}

TEST(JsonDomainErrors, SizeBelowTheMeshersResolution) {
  const std::string e = error_of(doc(R"({"pieces": [{"type": "line", "points": [[0,0],[1,0]], "size": [1e-9, 0.1]},
                                        {"type": "polyline", "points": [[1,0],[1,1],[0,1],[0,0]], "size": 0.1}]})"));
  EXPECT_TRUE(IsAtPointer(e, "/loops/0/pieces/0/size/0"));
  EXPECT_TRUE(Contains(e, "finer than the mesher resolves"));
  EXPECT_TRUE(Contains(error_of(doc(square_loop(), R"("size_sources": [{"point": [0.5, 0.5], "size": 1e-9}])")),
                       "(/size_sources/0/size): the size source's size 1e-09 is below"));
}

TEST(JsonDomainErrors, BadSizeSources) {
  EXPECT_TRUE(Contains(error_of(doc(square_loop(), R"("size_sources": [{"point": [0.5, 0.5]}])")),
                       "the size source has no \"size\""));
  EXPECT_TRUE(Contains(error_of(doc(square_loop(), R"("size_sources": [{"point": [0.5, 0.5], "size": 0.1, "growth": 0.5}])")),
                       "(/size_sources/0/growth): the growth is 0.5; give a rate >= 1"));
  EXPECT_TRUE(Contains(error_of(doc(square_loop(), R"("size_sources": [{"point": [0.5, 0.5], "line": [[0,0],[1,1]], "size": 0.1}])")),
                       "exactly one of \"point\""));
  EXPECT_TRUE(Contains(error_of(doc(square_loop(), R"("size_sources": [{"line": [[0,0],[0,0]], "size": 0.1}])")),
                       "(/size_sources/0/line/1): the line's two points are the same"));
}

TEST(JsonDomainErrors, FileNotFound) {
  try {
    read_json_domain("/nonexistent/domain.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(Contains(e.what(), "/nonexistent/domain.json: cannot open the file"));
  }
}

// ---------------------------------------------------------------------------
// Text helpers.

TEST(JsonText, LocatePointer) {
  const std::string text = "{\n  \"a\": [1, {\"b~/c\": 2}],\n  // note\n  \"a\": [3, 4]\n}";
  EXPECT_EQ(detail::json::line_column(text, detail::json::locate_pointer(text, "/a/1")), "4:12");
  bool exact = true;
  const std::size_t at = detail::json::locate_pointer(text, "/a/5", &exact);
  EXPECT_FALSE(exact);
  EXPECT_EQ(detail::json::line_column(text, at), "4:8");
  const std::string t2 = R"({"a": [1, {"b~/c": 2}]})";
  EXPECT_EQ(detail::json::line_column(t2, detail::json::locate_pointer(t2, "/a/1/b~0~1c")), "1:20");
}

TEST(JsonText, SuggestKey) {
  const std::vector<std::string> keys{"center", "radius", "start", "end"};
  EXPECT_EQ(detail::json::suggest_key("centre", keys), " (did you mean \"center\"?)");
  EXPECT_EQ(detail::json::suggest_key("Radius", keys), " (did you mean \"radius\"?)");
  EXPECT_EQ(detail::json::suggest_key("zzzzzz", keys), " (valid keys here: center, radius, start, end)");
  EXPECT_EQ(detail::json::edit_distance("kitten", "sitting"), 3u);
}

// ---------------------------------------------------------------------------
// Examples.

fs::path examples_folder() { return fs::path(QUADSPLIT_TEST_DATA) / ".." / ".." / "examples"; }

std::vector<fs::path> json_examples() {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(examples_folder()))
    if (entry.path().extension() == ".json") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(JsonExamples, EveryExampleMeshesValidly) {
  const std::vector<fs::path> files = json_examples();
  EXPECT_GE(files.size(), 10u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Domain d = read_json_domain(file.string());
    const QuadMesh m = mesh(d);
    const CheckReport report = check_mesh(m, d);
    EXPECT_TRUE(report.ok()) << (report.problems.empty() ? "" : report.problems.front());
    EXPECT_GT(m.quads.size(), 0u);
  }
}

TEST(JsonExamples, EveryExampleFollowsTheSchemasKeys) {
  // The reader accepts exactly the documented keys; the examples use them.
  for (const fs::path& file : json_examples()) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NO_THROW(parse_json_domain(text.str(), file.string())) << file;
  }
}

TEST(JsonExamples, SchemaListsTheKeysTheReaderAccepts) {
  // docs/domain.schema.json and the reader agree on every object's keys: the
  // reader's "valid keys here" list for an unknown key is the schema's.
  std::ifstream in(fs::path(QUADSPLIT_TEST_DATA) / ".." / ".." / "docs" / "domain.schema.json");
  const nlohmann::json schema = nlohmann::json::parse(in);
  const auto keys_of = [](const nlohmann::json& properties) {
    std::set<std::string> keys;
    for (auto it = properties.begin(); it != properties.end(); ++it) keys.insert(it.key());
    return keys;
  };
  const auto reader_keys = [](const std::string& message) {
    std::set<std::string> keys;
    const std::size_t open = message.find("(valid keys here: ");
    if (open == std::string::npos) return keys;
    std::string list = message.substr(open + 18, message.find(')', open) - open - 18);
    std::stringstream items(list);
    for (std::string key; std::getline(items, key, ',');) keys.insert(key.substr(key.find_first_not_of(' ')));
    return keys;
  };
  const std::string bad = "\"zzzzzzzzzzzz\": 1";
  EXPECT_EQ(reader_keys(error_of("{" + bad + ", \"loops\": []}")), keys_of(schema["properties"]));
  EXPECT_EQ(reader_keys(error_of(doc("{" + bad + "}"))), keys_of(schema["$defs"]["chain"]["properties"]));
  EXPECT_EQ(reader_keys(error_of(doc(square_loop(), "\"size_sources\": [{" + bad + "}]"))),
            keys_of(schema["$defs"]["size_source"]["properties"]));
  for (const char* type : {"line", "polyline", "arc", "circle", "spline"}) {
    const std::string piece = "{\"type\": \"" + std::string(type) + "\", " + bad + "}";
    EXPECT_EQ(reader_keys(error_of(doc("{\"pieces\": [" + piece + "]}"))), keys_of(schema["$defs"][type]["properties"]))
        << type;
  }
}

/// Mean length of the mesh's edges whose midpoints lie within r of c.
double mean_edge_near(const QuadMesh& m, Point c, double r, bool inside = true) {
  double sum = 0;
  int n = 0;
  for (const auto& q : m.quads)
    for (int i = 0; i < 4; ++i) {
      const Point& a = m.nodes[q[i]];
      const Point& b = m.nodes[q[(i + 1) % 4]];
      const double d = std::hypot((a.x + b.x) / 2 - c.x, (a.y + b.y) / 2 - c.y);
      if ((d < r) == inside) {
        sum += length(a, b);
        ++n;
      }
    }
  return n ? sum / n : 0.0;
}

TEST(JsonExamples, GradedSquareIsFineAtItsCorner) {
  const Domain d = read_json_domain((examples_folder() / "square_graded.json").string());
  const QuadMesh m = mesh(d);
  const double fine = mean_edge_near(m, {0, 0}, 0.15);
  const double coarse = mean_edge_near(m, {1, 1}, 0.3);
  EXPECT_GT(fine, 0.0);
  // Asked for 0.01 at (0, 0) and 0.1 at the far corners.
  EXPECT_LT(fine, 0.4 * coarse) << "fine " << fine << " coarse " << coarse;
  EXPECT_NEAR(coarse, 0.1, 0.04);
}

TEST(JsonExamples, SizeSourceRefinesAroundIt) {
  const Domain d = read_json_domain((examples_folder() / "square_size_source.json").string());
  ASSERT_EQ(d.size_sources.size(), 1u);
  const QuadMesh m = mesh(d);
  const double near = mean_edge_near(m, {0.5, 0.5}, 0.1);
  const double far = mean_edge_near(m, {0.5, 0.5}, 0.4, false);
  EXPECT_GT(near, 0.0);
  EXPECT_LT(near, 0.5 * far) << "near " << near << " far " << far;
}

// ---------------------------------------------------------------------------
// Through the command line: exit 2, one stderr line, no output file.

#ifdef QUADSPLIT_CLI
struct CliResult {
  int exit_code = -1;
  std::string err;
};

CliResult run_cli(const std::string& args, const fs::path& folder) {
  const fs::path err = folder / "stderr.txt";
  const std::string command = std::string("'") + QUADSPLIT_CLI + "' " + args + " > /dev/null 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  r.err = text.str();
  return r;
}

TEST(JsonCli, BadInputsExitTwoWithOneLineAndNoOutput) {
  const fs::path folder = fs::temp_directory_path() / ("quadsplit_json_cli_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const fs::path data = fs::path(QUADSPLIT_TEST_DATA) / "json";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"mesh '" + (data / "syntax_error.json").string() + "' -o '" + (folder / "m.msh").string() + "'", "syntax_error.json:4:"},
      {"mesh '" + (data / "unknown_key.json").string() + "' -o '" + (folder / "m.msh").string() + "'", "did you mean \"radius\"?"},
      {"mesh '" + (data / "open_loop.json").string() + "' -o '" + (folder / "m.msh").string() + "'", "is not closed"},
      {"mesh '" + (data / "crossing_leader.json").string() + "' -o '" + (folder / "m.msh").string() + "'", "crosses"},
      {"mesh '" + (examples_folder() / "square_uniform.json").string() + "' -o '" + (folder / "m.msh").string() + "' --size 0", "--size"},
      {"mesh '" + (data / "no_size.json").string() + "' -o '" + (folder / "m.msh").string() + "' --size 1e-9", "--size"},
  };
  for (const auto& [args, expected] : cases) {
    SCOPED_TRACE(args);
    const CliResult r = run_cli(args, folder);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_TRUE(Contains(r.err, expected));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(folder / "m.msh"));
  }
  // And a good file meshes.
  const CliResult ok = run_cli("mesh '" + (data / "no_size.json").string() + "' -o '" + (folder / "m.msh").string() +
                                   "' --size 0.1",
                               folder);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(fs::exists(folder / "m.msh"));
  fs::remove_all(folder);
}
#endif

}  // namespace
}  // namespace quadsplit
