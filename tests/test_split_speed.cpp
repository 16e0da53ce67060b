// The fast split search against the exhaustive one, and the parallel
// splitting against the sequential one.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "domain/prepare_domain.hpp"
#include "quadsplit/mesh.hpp"
#include "split/recursive_split.hpp"
#include "split/split_search.hpp"
#include "support/domain_generator.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Unit square with n boundary edges per side.
Domain square(int n) {
  Domain d;
  Loop loop;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / n;
      const Point p[4] = {{t, 0}, {1, t}, {1 - t, 1}, {0, 1 - t}};
      loop.nodes.push_back(p[side]);
    }
  d.loops.push_back(loop);
  return d;
}

// A 3 x 1 rectangle with a round hole off-centre and a wavy top.
Domain wavy_plate(int n) {
  Domain d;
  Loop outer;
  for (int i = 0; i < 3 * n; ++i) outer.nodes.push_back({3.0 * i / (3 * n), 0.0});
  for (int i = 0; i < n; ++i) outer.nodes.push_back({3.0, (1.0 + 0.15 * std::sin(12.0)) * i / n});
  for (int i = 0; i < 3 * n; ++i) {
    const double x = 3.0 - 3.0 * i / (3 * n);
    outer.nodes.push_back({x, 1.0 + 0.15 * std::sin(4 * x)});
  }
  for (int i = 0; i < n; ++i) outer.nodes.push_back({0.0, 1.0 - 1.0 * i / n});
  d.loops.push_back(outer);
  Loop hole;
  const int m = 2 * static_cast<int>(std::lround(kPi * 0.3 * n / 2));
  for (int i = 0; i < m; ++i) {
    const double a = -2 * kPi * i / m;
    hole.nodes.push_back({0.9 + 0.3 * std::cos(a), 0.5 + 0.3 * std::sin(a)});
  }
  d.loops.push_back(hole);
  return d;
}

// An L-shaped region with n edges per unit.
Domain l_shape(int n) {
  Domain d;
  Loop l;
  const Point corners[6] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (int c = 0; c < 6; ++c) {
    const Point a = corners[c], b = corners[(c + 1) % 6];
    const int k = static_cast<int>(std::lround(std::hypot(b.x - a.x, b.y - a.y) * n));
    for (int i = 0; i < k; ++i) l.nodes.push_back({a.x + (b.x - a.x) * i / k, a.y + (b.y - a.y) * i / k});
  }
  d.loops.push_back(l);
  return d;
}

std::vector<Domain> comparison_domains() {
  std::vector<Domain> out{square(60), square(150), wavy_plate(24), l_shape(40)};
  for (std::uint64_t seed = 0; seed < 12; ++seed) out.push_back(testing::random_domain(seed));
  return out;
}

struct Gap {
  int searches = 0;
  int equal = 0;
  double worst = 0.0;  // largest fast - exhaustive cost
  double sum = 0.0;
  double cost_sum = 0.0;  // of the exhaustive choices
  double worst_relative = 0.0;
};

// Follows the exhaustive choices down the recursion and, on every loop the
// fast search treats differently (more than a few dozen nodes), compares
// the cost of both choices.
void compare(const Domain& domain, Gap& gap) {
  WorkMesh work;
  const PreparedDomain prep = prepare_domain(domain, work);
  std::vector<Walk> stack = prep.loops;
  const CostWeights w;
  while (!stack.empty() && gap.searches < 4000) {
    const Walk walk = std::move(stack.back());
    stack.pop_back();
    if (walk.size() <= 24) continue;
    const auto exhaustive = find_split(walk, work, w, prep.diagonal, SplitSearchMode::Exhaustive);
    const auto fast = find_split(walk, work, w, prep.diagonal, SplitSearchMode::Fast);
    ASSERT_EQ(exhaustive.has_value(), fast.has_value());
    if (!exhaustive) continue;
    ++gap.searches;
    const double d = fast->cost - exhaustive->cost;
    EXPECT_GE(d, -1e-12) << "the exhaustive search missed a cheaper valid line";
    if (d <= 1e-12) ++gap.equal;
    gap.worst = std::max(gap.worst, d);
    gap.sum += d;
    gap.cost_sum += exhaustive->cost;
    gap.worst_relative = std::max(gap.worst_relative, d / std::max(exhaustive->cost, 1e-9));
    auto [first, second] = split_walk(walk, *exhaustive, work);
    stack.push_back(std::move(second));
    stack.push_back(std::move(first));
  }
}

TEST(FastSplitSearch, ChoosesLinesAsCheapAsTheExhaustiveSearch) {
  Gap gap;
  for (const Domain& d : comparison_domains()) compare(d, gap);
  ASSERT_GT(gap.searches, 200);
  const double mean = gap.sum / gap.searches;
  std::printf(
      "fast vs exhaustive split search: %d loops, %d same cost, mean cost %.3f, mean gap %.2e, worst gap %.3f "
      "(%.0f%% of that loop's best)\n",
      gap.searches, gap.equal, gap.cost_sum / gap.searches, mean, gap.worst, 100 * gap.worst_relative);
  EXPECT_GE(gap.equal, 0.9 * gap.searches);
  EXPECT_LT(mean, 2e-3);
  EXPECT_LT(gap.worst, 0.1);
}

// The searches of large loops score their candidates on several threads:
// the same line (ends, node count, cost) for every count, in both modes,
// down the recursion of loops of at least 1024 nodes.
TEST(ParallelSplitSearch, SameLineForEveryThreadCount) {
  int searches = 0;
  for (const Domain& domain : {l_shape(200), wavy_plate(140), square(300)}) {
    WorkMesh work;
    const PreparedDomain prep = prepare_domain(domain, work);
    std::vector<Walk> stack = prep.loops;
    const CostWeights w;
    while (!stack.empty()) {
      const Walk walk = std::move(stack.back());
      stack.pop_back();
      if (walk.size() < 1024) continue;
      for (const SplitSearchMode mode : {SplitSearchMode::Fast, SplitSearchMode::Exhaustive}) {
        const auto one = find_split(walk, work, w, prep.diagonal, mode, 1);
        ASSERT_TRUE(one.has_value());
        ++searches;
        for (int threads : {2, 3, 0}) {
          const auto other = find_split(walk, work, w, prep.diagonal, mode, threads);
          ASSERT_TRUE(other.has_value());
          EXPECT_EQ(one->a, other->a) << "threads " << threads;
          EXPECT_EQ(one->b, other->b) << "threads " << threads;
          EXPECT_EQ(one->m, other->m) << "threads " << threads;
          EXPECT_EQ(std::memcmp(&one->cost, &other->cost, sizeof(double)), 0) << "threads " << threads;
        }
      }
      const auto s = find_split(walk, work, w, prep.diagonal, SplitSearchMode::Fast, 2);
      auto [first, second] = split_walk(walk, *s, work);
      stack.push_back(std::move(second));
      stack.push_back(std::move(first));
    }
  }
  EXPECT_GE(searches, 6);
}

TEST(ParallelSplitting, SameMeshForEveryThreadCount) {
  std::vector<Domain> domains{square(200), wavy_plate(60), l_shape(120)};
  for (std::uint64_t seed = 0; seed < 4; ++seed) domains.push_back(testing::random_domain(seed));
  for (std::size_t k = 0; k < domains.size(); ++k) {
    MeshOptions o;
    o.threads = 1;
    const QuadMesh one = mesh(domains[k], o);
    for (int threads : {2, 4, 0}) {
      o.threads = threads;
      const QuadMesh other = mesh(domains[k], o);
      ASSERT_EQ(one.nodes.size(), other.nodes.size()) << "domain " << k << ", threads " << threads;
      ASSERT_EQ(one.quads.size(), other.quads.size()) << "domain " << k << ", threads " << threads;
      for (std::size_t i = 0; i < one.nodes.size(); ++i) {
        // Bitwise equal coordinates.
        ASSERT_EQ(std::memcmp(&one.nodes[i], &other.nodes[i], sizeof(Point)), 0)
            << "domain " << k << ", threads " << threads << ", node " << i;
      }
      EXPECT_EQ(one.quads, other.quads) << "domain " << k << ", threads " << threads;
    }
  }
}

TEST(ParallelSplitting, LargeSquareIsSplitIntoTasksAndStillValid) {
  // 4 x 300 boundary nodes: far more than one task's share.
  MeshOptions o;
  o.threads = 2;
  o.smooth_sweeps = 0;
  const QuadMesh m = mesh(square(300), o);
  EXPECT_EQ(m.quads.size(), 300u * 300u);  // a square of equal spacing becomes the grid
}

}  // namespace
}  // namespace quadsplit::detail
