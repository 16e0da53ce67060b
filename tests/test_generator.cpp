// Property tests of the domain generator: every generated domain is a valid
// meshing input (simple, non-touching loops, holes inside, even edge count)
// and the same seed gives the same domain.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "check/domain_area.hpp"
#include "geometry/predicates.hpp"
#include "support/domain_generator.hpp"

namespace quadsplit::testing {
namespace {

constexpr std::uint64_t kSeeds = 200;

struct Edge {
  Point a, b;
  std::size_t loop, index;
};

std::vector<Edge> loop_edges(const Domain& domain) {
  std::vector<Edge> edges;
  for (std::size_t l = 0; l < domain.loops.size(); ++l) {
    const auto& nodes = domain.loops[l].nodes;
    for (std::size_t k = 0; k < nodes.size(); ++k) edges.push_back({nodes[k], nodes[(k + 1) % nodes.size()], l, k});
  }
  return edges;
}

bool boxes_overlap(const Edge& e, const Edge& f) {
  return std::max(std::min(e.a.x, e.b.x), std::min(f.a.x, f.b.x)) <=
             std::min(std::max(e.a.x, e.b.x), std::max(f.a.x, f.b.x)) &&
         std::max(std::min(e.a.y, e.b.y), std::min(f.a.y, f.b.y)) <=
             std::min(std::max(e.a.y, e.b.y), std::max(f.a.y, f.b.y));
}

/// Consecutive edges a->b, b->c meet only at b unless they fold back onto each other.
bool folds_back(const Point& a, const Point& b, const Point& c) {
  return detail::orient2d(a, b, c) == 0 && (detail::on_segment(c, a, b) || detail::on_segment(a, b, c));
}

/// The first pair of loop edges that meet where they should not, as text; empty if none.
std::string first_contact(const Domain& domain) {
  const std::vector<Edge> edges = loop_edges(domain);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      const Edge& e = edges[i];
      const Edge& f = edges[j];
      if (!boxes_overlap(e, f)) continue;
      const std::size_t n = domain.loops[e.loop].nodes.size();
      const bool f_follows_e = e.loop == f.loop && f.index == (e.index + 1) % n;
      const bool e_follows_f = e.loop == f.loop && e.index == (f.index + 1) % n;
      const bool touch = f_follows_e   ? folds_back(e.a, e.b, f.b)
                         : e_follows_f ? folds_back(f.a, f.b, e.b)
                                       : detail::segments_intersect(e.a, e.b, f.a, f.b);
      if (touch) {
        return "loop " + std::to_string(e.loop) + " edge " + std::to_string(e.index) + " meets loop " +
               std::to_string(f.loop) + " edge " + std::to_string(f.index);
      }
    }
  }
  return {};
}

double length(const Point& a, const Point& b) { return std::hypot(b.x - a.x, b.y - a.y); }

/// Longest over shortest edge of a loop.
double edge_length_ratio(const Loop& loop) {
  double shortest = INFINITY;
  double longest = 0.0;
  for (std::size_t k = 0; k < loop.nodes.size(); ++k) {
    const double l = length(loop.nodes[k], loop.nodes[(k + 1) % loop.nodes.size()]);
    shortest = std::min(shortest, l);
    longest = std::max(longest, l);
  }
  return longest / shortest;
}

bool same_domain(const Domain& d, const Domain& e) {
  if (d.loops.size() != e.loops.size() || !(d.hole_points == e.hole_points)) return false;
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    if (d.loops[l].nodes != e.loops[l].nodes || d.loops[l].edge_tags != e.loops[l].edge_tags) return false;
  }
  return true;
}

/// Checks every generated domain must pass, whatever its kind.
void expect_valid_domain(const Domain& domain, std::uint64_t seed) {
  SCOPED_TRACE("seed " + std::to_string(seed));
  ASSERT_FALSE(domain.loops.empty());
  for (const Loop& loop : domain.loops) {
    ASSERT_GE(loop.nodes.size(), 3u);
    EXPECT_EQ(loop.edge_tags.size(), loop.nodes.size());
    EXPECT_LE(edge_length_ratio(loop), 2.5);
  }
  EXPECT_EQ(boundary_edge_count(domain) % 2, 0u);
  EXPECT_EQ(first_contact(domain), "");
  // Loop 0 is the outer boundary, counter-clockwise; every other loop a
  // clockwise hole directly inside it, with its hole point inside.
  std::vector<int> expected_depths(domain.loops.size(), 1);
  expected_depths[0] = 0;
  EXPECT_EQ(detail::checking::nesting_depths(domain), expected_depths);
  EXPECT_GT(detail::checking::signed_area(domain.loops[0].nodes), 0.0);
  ASSERT_EQ(domain.hole_points.size(), domain.loops.size() - 1);
  for (std::size_t h = 1; h < domain.loops.size(); ++h) {
    EXPECT_LT(detail::checking::signed_area(domain.loops[h].nodes), 0.0);
    EXPECT_EQ(domain.loops[h].edge_tags[0], static_cast<int>(h) + 1);
    EXPECT_EQ(detail::checking::locate(domain.hole_points[h - 1], domain.loops[h].nodes),
              detail::checking::Location::Inside);
  }
  EXPECT_GT(detail::checking::domain_area(domain), 0.0);
}

TEST(Random, IsTheStandardEngineWithPortableDistributions) {
  // mt19937_64's first output for seed 5489 is fixed by the standard; an
  // integer range of 2^31 takes it modulo 2^31 without rejection.
  EXPECT_EQ(Random(5489).integer(0, 2147483647), static_cast<int>(14514284786278117030ull % 2147483648ull));
  EXPECT_EQ(Random(5489).uniform(0.0, 1.0), static_cast<double>(14514284786278117030ull >> 11) * 0x1p-53);
}

TEST(Random, StaysInRangeAndCoversIt) {
  Random random(7);
  std::array<int, 5> seen{};
  for (int k = 0; k < 1000; ++k) {
    const int v = random.integer(-2, 2);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 2);
    ++seen[static_cast<std::size_t>(v + 2)];
    const double u = random.uniform(3.0, 4.0);
    ASSERT_GE(u, 3.0);
    ASSERT_LT(u, 4.0);
  }
  for (int count : seen) EXPECT_GT(count, 150);
  EXPECT_EQ(random.integer(9, 9), 9);
}

TEST(Generator, StarDomainsAreValid) {
  std::array<int, 4> by_holes{};
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const Domain domain = random_star_domain(seed);
    expect_valid_domain(domain, seed);
    EXPECT_GE(domain.loops[0].nodes.size(), 8u);
    EXPECT_LE(domain.loops[0].nodes.size(), 201u);  // 200 plus a midpoint
    ++by_holes.at(domain.loops.size() - 1);
  }
  for (int count : by_holes) EXPECT_GT(count, 0) << "every hole count 0..3 occurs";
}

TEST(Generator, PolyominoDomainsAreValid) {
  std::array<int, 4> by_holes{};
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const Domain domain = random_polyomino_domain(seed);
    expect_valid_domain(domain, seed);
    ++by_holes.at(domain.loops.size() - 1);
    // The outline walks the grid in axis-parallel unit steps between integer
    // points, but for one step halved to make the edge count even.
    const auto& outline = domain.loops[0].nodes;
    int half_steps = 0;
    for (std::size_t k = 0; k < outline.size(); ++k) {
      const Point& a = outline[k];
      const Point& b = outline[(k + 1) % outline.size()];
      ASSERT_TRUE(a.x == b.x || a.y == b.y) << "seed " << seed << " edge " << k;
      const double step = std::fabs(b.x - a.x) + std::fabs(b.y - a.y);
      ASSERT_TRUE(step == 1.0 || step == 0.5) << "seed " << seed << " edge " << k;
      if (step == 0.5) ++half_steps;
    }
    EXPECT_TRUE(half_steps == 0 || half_steps == 2) << "seed " << seed;
  }
  for (int count : by_holes) EXPECT_GT(count, 0) << "every hole count 0..3 occurs";
}

TEST(Generator, SameSeedSameDomain) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    EXPECT_TRUE(same_domain(random_domain(seed), random_domain(seed))) << seed;
    EXPECT_FALSE(same_domain(random_domain(seed), random_domain(seed + 2))) << seed;
  }
}

TEST(Generator, RandomDomainAlternatesKinds) {
  EXPECT_TRUE(same_domain(random_domain(4), random_star_domain(4)));
  EXPECT_TRUE(same_domain(random_domain(5), random_polyomino_domain(5)));
}

TEST(WritePoly, WritesSharedNodesOnce) {
  Domain domain;
  domain.loops.push_back(Loop{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {1, 1, 1, 1}});
  domain.leaders.push_back(Leader{{{1, 0}, {0.5, 0.25}}, {}});
  domain.hole_points.push_back({0.1, 0.2});
  std::ostringstream out;
  write_poly(domain, out);
  EXPECT_EQ(out.str(),
            "# written by quadsplit::testing::write_poly: 1 loops, 1 leaders\n"
            "5 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.5 0.25\n"
            "5 1\n1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1\n5 2 5 0\n"
            "1\n1 0.1 0.2\n");
}

}  // namespace
}  // namespace quadsplit::testing
