// The size field of a splitting line's nodes (graded_line_fractions,
// src/core/line_nodes.*): a walk node moderately finer than the line and
// close to it grades the line's nodes; a much finer or a far one does not.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/line_nodes.hpp"
#include "core/work_mesh.hpp"

namespace quadsplit::detail {
namespace {

struct Line {
  WorkMesh work;
  Walk walk;
  NodeId a = 0, b = 0;
};

// A line from (0, 0) to (40, 0) with spacing 4 at both ends, one more walk
// node at `p` with spacing `h`, and (if `graded`) a far node of spacing 0.5,
// which makes the walk's spacing range 8 (above kLineNodeWalkRatio).
Line make_line(Point p, double h, bool graded = true) {
  Line l;
  l.a = l.work.add_node({0, 0}, 4.0, true, 2);
  l.b = l.work.add_node({40, 0}, 4.0, true, 2);
  const NodeId v = l.work.add_node(p, h, true, 2);
  l.walk = {l.a, v, l.b};
  if (graded) l.walk.push_back(l.work.add_node({20, -200}, 0.5, true, 2));
  return l;
}

TEST(LineSizeField, CloseModeratelyFinerNodeGradesTheLine) {
  Line l = make_line({20, 1}, 2.5);  // 1.6 times finer (<= kLineNodeRatio), 1 away
  std::vector<double> f, s, f0, s0;
  graded_line_fractions(l.work, l.walk, l.a, l.b, 10, f, s);
  line_node_fractions(l.work, l.a, l.b, 10, f0, s0);
  ASSERT_EQ(f.size(), 9u);
  ASSERT_EQ(s.size(), 9u);
  for (std::size_t t = 0; t < f.size(); ++t) {
    EXPECT_GT(f[t], t == 0 ? 0.0 : f[t - 1]);
    EXPECT_LT(f[t], 1.0);
    EXPECT_NEAR(s0[t], 4.0, 1e-9);  // the linear rule: uniform
  }
  // Symmetric about the middle, the middle node there, finer there.
  EXPECT_NEAR(f[4], 0.5, 1e-9);
  for (std::size_t t = 0; t < 4; ++t) EXPECT_NEAR(f[t], 1.0 - f[8 - t], 1e-9);
  EXPECT_LT(s[4], 3.2);
  EXPECT_GT(s[4], 2.5 + kLineNodeGrowth * 1.0 - 1e-9);  // the cap: spacing + growth x distance
  // Gaps shrink towards the finer node.
  EXPECT_LT(f[5] - f[4], f[1] - f[0]);
  EXPECT_LT(s[4], *std::min_element(s.begin(), s.begin() + 2));
}

TEST(LineSizeField, MuchFinerNodeIsLeftToTheAdmissibilityRule) {
  Line l = make_line({20, 1}, 1.0);  // 4 times finer: beyond kLineNodeRatio
  std::vector<double> f, s, f0, s0;
  graded_line_fractions(l.work, l.walk, l.a, l.b, 10, f, s);
  line_node_fractions(l.work, l.a, l.b, 10, f0, s0);
  EXPECT_EQ(f, f0);
  EXPECT_EQ(s, s0);
}

TEST(LineSizeField, FarNodeLeavesTheLineAlone) {
  Line l = make_line({20, 10}, 2.5);  // cap 2.5 + 0.5 x 10 = 7.5 > 4 everywhere
  std::vector<double> f, s, f0, s0;
  graded_line_fractions(l.work, l.walk, l.a, l.b, 10, f, s);
  line_node_fractions(l.work, l.a, l.b, 10, f0, s0);
  EXPECT_EQ(f, f0);
  EXPECT_EQ(s, s0);
}

TEST(LineSizeField, EvenlySpacedWalkKeepsTheLinearRule) {
  Line l = make_line({20, 1}, 2.5, false);  // the same node, but spacing range 1.6 < kLineNodeWalkRatio
  std::vector<double> f, s, f0, s0;
  graded_line_fractions(l.work, l.walk, l.a, l.b, 10, f, s);
  line_node_fractions(l.work, l.a, l.b, 10, f0, s0);
  EXPECT_EQ(f, f0);
  EXPECT_EQ(s, s0);
}

}  // namespace
}  // namespace quadsplit::detail
