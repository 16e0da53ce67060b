// Tests of the splitting-line cost terms, the node count of a new line
// (nodes_on_split and its parity rule), the line spacing and a basic
// find_split choice.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/line_nodes.hpp"
#include "core/work_mesh.hpp"
#include "geometry/line_spacing.hpp"
#include "split/split_cost.hpp"
#include "split/split_search.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------- terms

TEST(SplitCost, AreaBalance) {
  EXPECT_DOUBLE_EQ(area_balance_term(1.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(area_balance_term(2.5, 2.5), 0.0);
  EXPECT_DOUBLE_EQ(area_balance_term(1.0, 3.0), 0.5);
  EXPECT_DOUBLE_EQ(area_balance_term(3.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(area_balance_term(1.0, 4.0), 0.6);
  EXPECT_DOUBLE_EQ(area_balance_term(0.0, 7.0), 1.0);
  EXPECT_DOUBLE_EQ(area_balance_term(1e-12, 3e-12), 0.5);  // scale free
  EXPECT_DOUBLE_EQ(area_balance_term(0.0, 0.0), 1.0);      // no area: worst
}

TEST(SplitCost, Length) {
  EXPECT_DOUBLE_EQ(length_term(3.0, 4.0), 0.75);
  EXPECT_DOUBLE_EQ(length_term(5.0, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(length_term(0.0, 5.0), 0.0);
  EXPECT_DOUBLE_EQ(length_term(2e-6, 8e-6), 0.25);
  EXPECT_DOUBLE_EQ(length_term(1.0, 0.0), 0.0);  // degenerate diagonal
}

TEST(SplitCost, CutAllowance) {
  EXPECT_DOUBLE_EQ(cut_allowance(kPi / 2), 0.0);
  EXPECT_NEAR(cut_allowance(2 * kPi / 3), 1.0, 1e-15);
  EXPECT_NEAR(cut_allowance(7 * kPi / 12), 0.5, 1e-14);  // midway
  EXPECT_NEAR(cut_allowance(kPi / 2 + 0.25 * kPi / 6), 0.25, 1e-14);
  // Clamped outside [pi/2, 2pi/3].
  EXPECT_DOUBLE_EQ(cut_allowance(0.1), 0.0);
  EXPECT_DOUBLE_EQ(cut_allowance(kPi / 3), 0.0);
  EXPECT_DOUBLE_EQ(cut_allowance(kPi), 1.0);
  EXPECT_DOUBLE_EQ(cut_allowance(1.9 * kPi), 1.0);
  // Monotone in between.
  double prev = -1.0;
  for (int k = 0; k <= 100; ++k) {
    const double z = cut_allowance(kPi / 2 + k * (kPi / 6) / 100);
    EXPECT_GE(z, prev);
    prev = z;
  }
}

TEST(SplitCost, AngleTermBisectingBothWideAnglesIsZero) {
  EXPECT_NEAR(angle_term(kPi / 2, kPi / 2, kPi / 2, kPi / 2), 0.0, 1e-15);    // straight boundary both ends
  EXPECT_NEAR(angle_term(kPi / 3, kPi / 3, 0.75 * kPi, 0.75 * kPi), 0.0, 1e-15);  // 2pi/3 and reflex 3pi/2
}

TEST(SplitCost, AngleTermSharpEndIsOne) {
  // theta1 = 2pi/5 < pi/2: the end is too sharp to cut, whatever the rest.
  EXPECT_DOUBLE_EQ(angle_term(kPi / 5, kPi / 5, kPi / 2, kPi / 2), 1.0);
  EXPECT_DOUBLE_EQ(angle_term(kPi / 2, kPi / 2, 0.1, 0.3), 1.0);
  EXPECT_DOUBLE_EQ(angle_term(0.2, 1.3, kPi / 4, kPi / 2), 1.0);  // theta1 = 1.5 < pi/2
}

TEST(SplitCost, AngleTermValues) {
  // Both ends wide: phi = psi.
  // theta1 = pi split 0.25pi / 0.75pi, theta2 = pi bisected: psi = 0.5pi / 2pi.
  EXPECT_NEAR(angle_term(0.25 * kPi, 0.75 * kPi, kPi / 2, kPi / 2), 0.25, 1e-15);
  // Cut along an edge at both ends (maximal asymmetry) of straight corners: psi = 1.
  EXPECT_NEAR(angle_term(0.0, kPi, kPi, 0.0), 1.0, 1e-15);
  // theta1 midway (z1 = 1/2), theta2 = pi bisected (z2 = 1): phi = 1/2 + psi/2.
  const double t1 = 7 * kPi / 12;
  const double psi = (0.4 * t1) / (t1 + kPi);
  EXPECT_NEAR(angle_term(0.3 * t1, 0.7 * t1, kPi / 2, kPi / 2), 0.5 + 0.5 * psi, 1e-12);
}

TEST(SplitCost, AngleTermContinuousAtTheKinks) {
  // Asymmetric at end 1 so that psi > 0, end 2 wide and bisected.
  const auto phi = [](double theta1) { return angle_term(0.3 * theta1, 0.7 * theta1, kPi / 2, kPi / 2); };
  for (double kink : {kPi / 2, 2 * kPi / 3}) {
    const double lo = phi(kink - 1e-9), hi = phi(kink + 1e-9);
    EXPECT_NEAR(lo, hi, 1e-8) << "theta1 = " << kink;
  }
  EXPECT_NEAR(phi(kPi / 2), 1.0, 1e-12);
  const double t = 2 * kPi / 3;
  EXPECT_NEAR(phi(t), 0.4 * t / (t + kPi), 1e-12);
  // And across the kinks of end 2 with end 1 wide.
  const auto phi2 = [](double theta2) { return angle_term(kPi / 2, kPi / 2, 0.2 * theta2, 0.8 * theta2); };
  for (double kink : {kPi / 2, 2 * kPi / 3}) {
    EXPECT_NEAR(phi2(kink - 1e-9), phi2(kink + 1e-9), 1e-8);
  }
}

TEST(SplitCost, AngleRampFromTheWeights) {
  const double deg = std::numbers::pi / 180.0;
  // The default ramp (90-120 degrees) is the fixed one.
  const CostWeights defaults;
  for (double a : {40.0, 50.0, 55.0, 70.0, 100.0})
    EXPECT_DOUBLE_EQ(angle_term(a * deg, 50 * deg, 60 * deg, 60 * deg, defaults),
                     angle_term(a * deg, 50 * deg, 60 * deg, 60 * deg));
  // Ramp 60-90: an end of 75 degrees is half open, so a cut bisecting both
  // ends costs 1 - z1 z2 = 1 - 0.5 * 1 = 0.5.
  CostWeights w;
  w.ramp_start = 60.0;
  w.ramp_end = 90.0;
  EXPECT_NEAR(angle_term(37.5 * deg, 37.5 * deg, 60 * deg, 60 * deg, w), 0.5, 1e-12);
  EXPECT_NEAR(cut_allowance(75 * deg, 60 * deg, 90 * deg), 0.5, 1e-12);
  // With the default ramp the same 75-degree end is too sharp to cut.
  EXPECT_DOUBLE_EQ(angle_term(37.5 * deg, 37.5 * deg, 60 * deg, 60 * deg, defaults), 1.0);
}

TEST(SplitCost, StructurePenalty) {
  // delta = (valence + 1) - ideal.
  EXPECT_DOUBLE_EQ(structure_penalty(0, 3), 4.0);   // delta -2
  EXPECT_DOUBLE_EQ(structure_penalty(2, 4), 4.0);   // delta -1
  EXPECT_DOUBLE_EQ(structure_penalty(3, 4), 4.0);   // delta 0
  EXPECT_DOUBLE_EQ(structure_penalty(4, 4), 36.0);  // delta 1
  EXPECT_DOUBLE_EQ(structure_penalty(5, 4), 36.0 * 4);  // delta 2
  EXPECT_DOUBLE_EQ(structure_penalty(6, 4), 36.0 * 9);  // delta 3
  EXPECT_DOUBLE_EQ(structure_penalty(2, 2), 36.0);
}

TEST(SplitCost, StructureTerm) {
  EXPECT_DOUBLE_EQ(structure_term(3, 4, 3, 4), 8.0 / 200);
  EXPECT_DOUBLE_EQ(structure_term(3, 4, 4, 4), 40.0 / 200);
  EXPECT_DOUBLE_EQ(structure_term(4, 4, 3, 4), 40.0 / 200);
  EXPECT_DOUBLE_EQ(structure_term(5, 4, 4, 4), 180.0 / 200);
  EXPECT_DOUBLE_EQ(structure_term(5, 4, 5, 4), 288.0 / 200);
}

// ---------------------------------------------------------------- spacing

TEST(LineSpacing, EdgesOnLine) {
  EXPECT_DOUBLE_EQ(edges_on_line(10.0, 2.0, 2.0), 5.0);
  EXPECT_NEAR(edges_on_line(10.0, 1.0, 2.0), 10.0 * std::log(2.0), 1e-12);  // integral of 1/h
  EXPECT_NEAR(edges_on_line(10.0, 2.0, 1.0), 10.0 * std::log(2.0), 1e-12);  // symmetric
  // Nearly equal ends: no 0/0, continuous with the graded formula.
  EXPECT_NEAR(edges_on_line(10.0, 1.0, 1.0 + 1e-9), 10.0 / (1.0 + 0.5e-9), 1e-9);
  EXPECT_NEAR(edges_on_line(10.0, 1.0, 1.0 + 1e-5), 10.0 * std::log(1.0 + 1e-5) / 1e-5, 1e-9);
  // A missing spacing falls back to the other end's.
  EXPECT_DOUBLE_EQ(edges_on_line(6.0, 0.0, 2.0), 3.0);
  EXPECT_DOUBLE_EQ(edges_on_line(6.0, 3.0, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(edges_on_line(6.0, 0.0, 0.0), 1.0);
}

TEST(LineSpacing, NodeOffsetsGrowGeometrically) {
  EXPECT_DOUBLE_EQ(node_offset(1, 2, 8.0, 1.0, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(node_offset(3, 4, 8.0, 1.0, 1.0), 6.0);
  // ha = 1, hb = 4 on length 3/ln4 * ... : edges grow by a constant factor.
  const double len = 10.0, ha = 1.0, hb = 4.0;
  const int k = 8;
  std::vector<double> s{0.0};
  for (int t = 1; t < k; ++t) s.push_back(node_offset(t, k, len, ha, hb));
  s.push_back(len);
  const double ratio = (s[2] - s[1]) / (s[1] - s[0]);
  EXPECT_NEAR(ratio, std::pow(hb / ha, 1.0 / k), 1e-12);
  for (int t = 1; t < k; ++t) {
    EXPECT_GT(s[t + 1], s[t]);
    EXPECT_NEAR((s[t + 1] - s[t]) / (s[t] - s[t - 1]), ratio, 1e-9);
  }
  // Reversed ends mirror the offsets.
  for (int t = 1; t < k; ++t) EXPECT_NEAR(node_offset(t, k, len, hb, ha), len - s[k - t], 1e-12);
}

// ---------------------------------------------------------------- nodes_on_split

/// A walk of n nodes on a circle of radius 10, all with spacing h.
WorkMesh circle_mesh(int n, double h) {
  WorkMesh work;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * k / n;
    work.add_node({10 * std::cos(t), 10 * std::sin(t)}, h, true, 3);
  }
  return work;
}

double chord(const WorkMesh& w, int a, int b) {
  return std::hypot(w.pts[b].x - w.pts[a].x, w.pts[b].y - w.pts[a].y);
}

/// Spacing at a and b so that the line a-b wants exactly `want` interior nodes.
void set_want(WorkMesh& w, int a, int b, double want) {
  const double h = chord(w, a, b) / (want + 1.0);
  w.spacing[a] = w.spacing[b] = h;
}

TEST(NodesOnSplit, ConcreteCounts) {
  WorkMesh w = circle_mesh(40, 1.0);
  // a = 0, b = 20: chains of 21 nodes each (at most 17 line nodes), m must be odd.
  const auto m_for = [&](double want) {
    set_want(w, 0, 20, want);
    return nodes_on_split(w, 0, 20, 0, 20, 40);
  };
  EXPECT_EQ(m_for(3.0), 3);
  EXPECT_EQ(m_for(3.4), 3);
  EXPECT_EQ(m_for(4.7), 5);
  EXPECT_EQ(m_for(5.0), 5);
  EXPECT_EQ(m_for(0.0), 1);   // at least one node
  EXPECT_EQ(m_for(0.6), 1);
  EXPECT_EQ(m_for(-0.5), 1);  // long spacing: want < 0
  EXPECT_EQ(m_for(11.2), 11);
  // a = 1, b = 21 is the same shape; a = 1, b = 20: chains of 20 and 22 nodes, m even.
  const auto m_even = [&](double want) {
    set_want(w, 1, 20, want);
    return nodes_on_split(w, 1, 20, 1, 20, 40);
  };
  EXPECT_EQ(m_even(0.0), 0);
  EXPECT_EQ(m_even(0.4), 0);
  EXPECT_EQ(m_even(2.0), 2);
  EXPECT_EQ(m_even(2.3), 2);
  EXPECT_EQ(m_even(1.7), 2);
  EXPECT_EQ(m_even(-0.9), 0);
  EXPECT_EQ(m_even(8.1), 8);
}

TEST(NodesOnSplit, ThreeNodeHalfForcesThreeNodes) {
  WorkMesh w = circle_mesh(10, 1.0);
  for (double want : {-0.5, 0.0, 0.4, 1.0, 1.6, 2.0, 2.9}) {
    set_want(w, 2, 4, want);
    EXPECT_EQ(nodes_on_split(w, 2, 4, 2, 4, 10), 3) << want;  // b - a == 2
    set_want(w, 0, 8, want);
    EXPECT_EQ(nodes_on_split(w, 0, 8, 0, 8, 10), 3) << want;  // the other half has 3 nodes
  }
  set_want(w, 2, 4, 5.2);
  EXPECT_EQ(nodes_on_split(w, 2, 4, 2, 4, 10), 5);
}

// A line that wants more edges than either chain it separates has (a thin
// strip, 3 edges across and 12 along, cut from end to end, asked for
// hundreds) gets no more than the smaller chain allows, so neither half is
// as big as the walk; any other line gets what its spacing asks for.
TEST(NodesOnSplit, LimitedWhenFinerThanBothChains) {
  WorkMesh w = circle_mesh(40, 1.0);
  for (double want : {50.0, 100.0, 1e4, 1e9}) {
    set_want(w, 0, 20, want);
    EXPECT_EQ(nodes_on_split(w, 0, 20, 0, 20, 40), 17) << want;  // chains of 21 nodes: at most 17
    set_want(w, 0, 6, want);
    EXPECT_EQ(nodes_on_split(w, 0, 6, 0, 6, 40), 3) << want;  // chains of 7 and 35 nodes
    set_want(w, 1, 5, want);
    EXPECT_EQ(nodes_on_split(w, 1, 5, 1, 5, 40), 1) << want;  // chain of 5 nodes
    set_want(w, 1, 4, want);
    EXPECT_EQ(nodes_on_split(w, 1, 4, 1, 4, 40), 0) << want;  // chain of 4 nodes: a quad
  }
  // Not finer than the longer chain: unchanged.
  set_want(w, 0, 6, 30.0);
  EXPECT_EQ(nodes_on_split(w, 0, 6, 0, 6, 40), 31);
  set_want(w, 0, 20, 12.2);
  EXPECT_EQ(nodes_on_split(w, 0, 20, 0, 20, 40), 13);
  EXPECT_DOUBLE_EQ(line_node_limit(40.0, 21, 21), 17.0);
  EXPECT_DOUBLE_EQ(line_node_limit(19.0, 21, 21), 19.0);
  EXPECT_DOUBLE_EQ(line_node_limit(1e6, 3, 10), 0.0);
}

TEST(NodesOnSplit, ParityAndRangeOverAllPairs) {
  for (int n : {6, 8, 10, 14, 20}) {
    WorkMesh w = circle_mesh(n, 1.0);
    for (int a = 0; a < n; ++a) {
      for (int b = a + 2; b < n; ++b) {
        if (a == 0 && b == n - 1) continue;  // neighbours
        for (double want : {-0.7, 0.0, 0.2, 0.5, 0.8, 1.0, 1.3, 2.5, 3.7, 4.3, 6.5, 10.1, 25.9}) {
          set_want(w, a, b, want);
          const int m = nodes_on_split(w, a, b, a, b, n);
          const int k1 = b - a + 1, k2 = n - (b - a) + 1;
          const double capped = line_node_limit(want, k1, k2);
          SCOPED_TRACE(::testing::Message() << "n=" << n << " a=" << a << " b=" << b << " want=" << want);
          ASSERT_GE(m, 0);
          EXPECT_EQ(m % 2, (b - a + 1) % 2);
          EXPECT_EQ((k1 + m) % 2, 0);
          EXPECT_EQ((k2 + m) % 2, 0);
          EXPECT_GE(k1 + m, 4);
          EXPECT_GE(k2 + m, 4);
          if (k1 == 3 || k2 == 3) {
            EXPECT_GE(m, 3);
            if (capped >= 3.0) {
              EXPECT_LE(std::fabs(m - capped), 1.5);
            }
          } else if (want >= 0.0) {
            // Never further than the second-nearest integer of the parity.
            EXPECT_LE(std::fabs(m - capped), 1.5);
            if (capped < want) {
              // Limited: neither half is as big as the walk.
              EXPECT_LT(k1 + m, n);
              EXPECT_LT(k2 + m, n);
            }
          } else {
            EXPECT_EQ(m, (b - a + 1) % 2);
          }
        }
      }
    }
  }
}

// The count nearest to what the spacing asks for, of the parity that keeps
// both halves even (want = 4.3 with odd parity gives 5, not 3).
TEST(NodesOnSplit, NearestIntegerOfTheParity) {
  WorkMesh w = circle_mesh(40, 1.0);
  set_want(w, 0, 20, 4.3);  // odd m
  EXPECT_EQ(nodes_on_split(w, 0, 20, 0, 20, 40), 5);
  set_want(w, 1, 20, 1.2);  // even m
  EXPECT_EQ(nodes_on_split(w, 1, 20, 1, 20, 40), 2);
  for (double want : {0.1, 1.1, 2.3, 3.5, 4.49, 7.2}) {
    set_want(w, 0, 20, want);
    const int m = nodes_on_split(w, 0, 20, 0, 20, 40);
    EXPECT_LE(std::fabs(m - want), 1.0) << want << " -> " << m;
  }
}

// ---------------------------------------------------------------- find_split

TEST(FindSplit, RectangleIsCutAcrossTheMiddle) {
  // 4 x 1 rectangle, unit spacing: 10 nodes, counter-clockwise.
  WorkMesh w;
  const std::vector<Point> pts{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {4, 1}, {3, 1}, {2, 1}, {1, 1}, {0, 1}};
  Walk walk;
  for (const Point& p : pts) {
    const bool corner = (p.x == 0 || p.x == 4);
    walk.push_back(w.add_node(p, 1.0, true, corner ? 2 : 3));
  }
  const double diag = std::hypot(4.0, 1.0);
  const auto s = find_split(walk, w, CostWeights{}, diag);
  ASSERT_TRUE(s.has_value());
  // The perpendicular bisector (2,0)-(2,1): balanced, bisecting, short.
  EXPECT_EQ(s->a, 2);
  EXPECT_EQ(s->b, 7);
  EXPECT_EQ(s->m, 0);
  const CostWeights cw;
  const double expect = cw.length * (1.0 / diag) + cw.structure * structure_term(0, 3, 0, 3);
  EXPECT_NEAR(s->cost, expect, 1e-9);
}

TEST(FindSplit, SquareWithMidNodesNeedsNodesOnTheCut) {
  // 2 x 2 square with 2 edges per side (8 nodes) and unit spacing: a cut
  // between opposite mid-side nodes has length 2 and wants one interior
  // node; each half has 5 walk nodes, so m is odd anyway.
  WorkMesh w;
  const std::vector<Point> pts{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  Walk walk;
  for (const Point& p : pts) walk.push_back(w.add_node(p, 1.0, true, (p.x == 1 || p.y == 1) ? 3 : 2));
  const auto s = find_split(walk, w, CostWeights{}, std::hypot(2.0, 2.0));
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->b - s->a, 4);
  EXPECT_EQ(s->m, 1);
  const Point pa = w.pts[walk[s->a]], pb = w.pts[walk[s->b]];
  EXPECT_TRUE((pa == Point{1, 0} && pb == Point{1, 2}) || (pa == Point{2, 1} && pb == Point{0, 1}));
}

}  // namespace
}  // namespace quadsplit::detail
