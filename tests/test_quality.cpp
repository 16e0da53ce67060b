// Quality measures against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "quadsplit/quality.hpp"

namespace quadsplit {
namespace {

constexpr double tol = 1e-12;
const double sin60 = std::sqrt(3.0) / 2.0;

using Quad = std::array<Point, 4>;
const Quad square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
const Quad rhombus60{{{0, 0}, {1, 0}, {1.5, sin60}, {0.5, sin60}}};
const Quad trapezoid{{{0, 0}, {4, 0}, {3, 1}, {1, 1}}};
// Counter-clockwise with a reflex corner at (2,1).
const Quad dart{{{0, 0}, {2, 1}, {4, 0}, {2, 3}}};

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

/// A mesh of separate quads (no shared nodes).
QuadMesh mesh_of(std::initializer_list<Quad> quads) {
  QuadMesh m;
  for (const Quad& q : quads) {
    const auto base = static_cast<std::int32_t>(m.nodes.size());
    m.nodes.insert(m.nodes.end(), q.begin(), q.end());
    m.quads.push_back({base, base + 1, base + 2, base + 3});
  }
  return m;
}

/// n-by-n unit squares.
QuadMesh grid(int n) {
  QuadMesh m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) m.nodes.push_back({static_cast<double>(i), static_cast<double>(j)});
  }
  const auto id = [n](int i, int j) { return static_cast<std::int32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  }
  return m;
}

TEST(quality_element, square_is_ideal) {
  EXPECT_NEAR(scaled_jacobian(square), 1.0, tol);
  const auto [lo, hi] = angle_range_deg(square);
  EXPECT_NEAR(lo, 90.0, tol);
  EXPECT_NEAR(hi, 90.0, tol);
  EXPECT_NEAR(aspect_ratio(square), 1.0, tol);
}

TEST(quality_element, rhombus_scaled_jacobian_is_sine_of_its_acute_angle) {
  EXPECT_NEAR(scaled_jacobian(rhombus60), sin60, tol);
  const auto [lo, hi] = angle_range_deg(rhombus60);
  EXPECT_NEAR(lo, 60.0, 1e-9);
  EXPECT_NEAR(hi, 120.0, 1e-9);
  EXPECT_NEAR(aspect_ratio(rhombus60), 1.0, tol);
}

TEST(quality_element, trapezoid) {
  EXPECT_NEAR(scaled_jacobian(trapezoid), 1.0 / std::sqrt(2.0), tol);
  const auto [lo, hi] = angle_range_deg(trapezoid);
  EXPECT_NEAR(lo, 45.0, 1e-9);
  EXPECT_NEAR(hi, 135.0, 1e-9);
  EXPECT_NEAR(aspect_ratio(trapezoid), 4.0 / std::sqrt(2.0), tol);
}

TEST(quality_element, reflex_corner_gives_negative_jacobian_and_angle_over_180) {
  // At (2,1): edges (2,-1) and (-2,-1), cross -4, lengths 5.
  EXPECT_NEAR(scaled_jacobian(dart), -0.8, tol);
  const auto [lo, hi] = angle_range_deg(dart);
  EXPECT_NEAR(lo, degrees(std::atan2(4.0, 7.0)), 1e-9);
  EXPECT_NEAR(hi, 360.0 - degrees(std::acos(-0.6)), 1e-9);
}

TEST(quality_element, clockwise_square_is_inverted) {
  const Quad clockwise{{square[0], square[3], square[2], square[1]}};
  EXPECT_NEAR(scaled_jacobian(clockwise), -1.0, tol);
}

TEST(quality_element, repeated_node_is_degenerate_not_nan) {
  const Quad collapsed{{{0, 0}, {1, 0}, {1, 0}, {0, 1}}};
  EXPECT_EQ(scaled_jacobian(collapsed), 0.0);
  EXPECT_EQ(aspect_ratio(collapsed), std::numeric_limits<double>::infinity());
}

TEST(quality_summary, empty_mesh_gives_zeros) {
  const QuadMesh empty;
  EXPECT_TRUE(scaled_jacobians(empty).empty());
  const QualitySummary s = summarize_quality(empty);
  EXPECT_EQ(s.min_scaled_jacobian, 0.0);
  EXPECT_EQ(s.mean_scaled_jacobian, 0.0);
  EXPECT_EQ(s.p5_scaled_jacobian, 0.0);
  EXPECT_EQ(s.irregular_vertex_fraction, 0.0);
}

TEST(quality_summary, square_and_rhombus) {
  const QualitySummary s = summarize_quality(mesh_of({square, rhombus60}));
  EXPECT_NEAR(s.min_scaled_jacobian, sin60, tol);
  EXPECT_NEAR(s.mean_scaled_jacobian, (1.0 + sin60) / 2.0, tol);
  // Linear interpolation between the two ranks at position 0.05 * (2 - 1).
  EXPECT_NEAR(s.p5_scaled_jacobian, sin60 + 0.05 * (1.0 - sin60), tol);
  EXPECT_NEAR(s.min_angle_deg, 60.0, 1e-9);
  EXPECT_NEAR(s.max_angle_deg, 120.0, 1e-9);
  EXPECT_EQ(s.fraction_angles_45_135, 1.0);
  EXPECT_NEAR(s.max_aspect_ratio, 1.0, tol);
  EXPECT_EQ(s.irregular_vertex_fraction, 0.0);  // no interior nodes at all
}

TEST(quality_summary, p5_of_twenty_one_values_is_the_second_smallest) {
  QuadMesh m = grid(1);
  m.quads.assign(20, m.quads[0]);
  const QuadMesh sheared = mesh_of({rhombus60});
  m.nodes.insert(m.nodes.end(), sheared.nodes.begin(), sheared.nodes.end());
  m.quads.push_back({4, 5, 6, 7});
  // 21 values: one sin60 and twenty 1s; position 0.05 * 20 = 1 is exactly a 1.
  EXPECT_NEAR(summarize_quality(m).p5_scaled_jacobian, 1.0, tol);
  EXPECT_NEAR(summarize_quality(m).min_scaled_jacobian, sin60, tol);
}

TEST(quality_summary, angle_fraction_counts_quads_with_all_angles_in_45_135) {
  const QualitySummary s = summarize_quality(mesh_of({square, dart}));
  EXPECT_EQ(s.fraction_angles_45_135, 0.5);
  EXPECT_NEAR(s.max_aspect_ratio, std::sqrt(13.0) / std::sqrt(5.0), tol);
  EXPECT_NEAR(s.mean_aspect_ratio, (1.0 + std::sqrt(13.0) / std::sqrt(5.0)) / 2.0, tol);
}

TEST(quality_summary, grid_2x2_has_one_regular_interior_node) {
  // Boundary nodes have valence 2 or 3 and must not count.
  EXPECT_EQ(summarize_quality(grid(2)).irregular_vertex_fraction, 0.0);
}

/// A triangle split into three quads: corners, edge midpoints, centroid (node 6, valence 3).
QuadMesh triangle_of_three_quads() {
  QuadMesh m;
  m.nodes = {{0, 0}, {2, 0}, {1, 1.7}, {1, 0}, {1.5, 0.85}, {0.5, 0.85}, {1, 1.7 / 3}};
  m.quads = {{0, 3, 6, 5}, {3, 1, 4, 6}, {6, 4, 2, 5}};
  return m;
}

TEST(quality_summary, triangle_split_into_three_quads_has_irregular_centre) {
  EXPECT_EQ(summarize_quality(triangle_of_three_quads()).irregular_vertex_fraction, 1.0);
}

TEST(quality_summary, irregular_fraction_is_over_interior_nodes_only) {
  // The triangle's centre (valence 3) plus a separate 2x2 grid's centre (valence 4).
  QuadMesh m = triangle_of_three_quads();
  const QuadMesh g = grid(2);
  const auto base = static_cast<std::int32_t>(m.nodes.size());
  m.nodes.insert(m.nodes.end(), g.nodes.begin(), g.nodes.end());
  for (auto q : g.quads) {
    for (auto& id : q) id += base;
    m.quads.push_back(q);
  }
  EXPECT_EQ(summarize_quality(m).irregular_vertex_fraction, 0.5);
}


// A grid of 230 x 230 quads (more than one of the overview's chunks) whose
// interior nodes are shifted pseudo-randomly, with one dart (non-convex)
// quad and one degenerate quad, so every branch of the pass is used.
QuadMesh irregular_sample() {
  QuadMesh m = grid(230);
  std::uint64_t state = 12345;
  const auto next = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
  };
  for (int j = 1; j < 230; ++j)
    for (int i = 1; i < 230; ++i) {
      Point& p = m.nodes[static_cast<std::size_t>(j * 231 + i)];
      p.x += 0.6 * next();
      p.y += 0.6 * next();
    }
  const auto base = static_cast<std::int32_t>(m.nodes.size());
  m.nodes.insert(m.nodes.end(), dart.begin(), dart.end());
  m.quads.push_back({base, base + 1, base + 2, base + 3});
  m.nodes.insert(m.nodes.end(), {{0, 0}, {0, 0}, {1, 0}, {1, 1}});
  m.quads.push_back({base + 4, base + 5, base + 6, base + 7});
  return m;
}

TEST(quality_overview, equals_the_per_quad_functions_and_the_histograms) {
  const QuadMesh m = irregular_sample();
  const QualityOverview o = quality_overview(m, 1);
  double min_sj = 2.0, lo = 360.0, hi = 0.0, max_ar = 0.0, sj_sum = 0.0;
  std::size_t within = 0;
  for (std::size_t i = 0; i < m.quads.size(); ++i) {
    const auto q = quad_points(m, i);
    const double sj = scaled_jacobian(q);
    min_sj = std::min(min_sj, sj);
    sj_sum += sj;
    const auto [a, b] = angle_range_deg(q);
    lo = std::min(lo, a);
    hi = std::max(hi, b);
    if (a >= 45.0 && b <= 135.0) ++within;
    max_ar = std::max(max_ar, aspect_ratio(q));
  }
  EXPECT_EQ(o.summary.min_scaled_jacobian, min_sj);
  EXPECT_EQ(o.summary.min_angle_deg, lo);
  EXPECT_EQ(o.summary.max_angle_deg, hi);
  EXPECT_GT(hi, 180.0);  // the dart's reflex corner
  EXPECT_EQ(o.summary.max_aspect_ratio, max_ar);
  EXPECT_EQ(o.summary.fraction_angles_45_135, static_cast<double>(within) / static_cast<double>(m.quads.size()));
  EXPECT_NEAR(o.summary.mean_scaled_jacobian, sj_sum / static_cast<double>(m.quads.size()), 1e-12);
  const Histogram sj = scaled_jacobian_histogram(m), angle = angle_histogram(m);
  EXPECT_EQ(o.scaled_jacobian.counts, sj.counts);
  EXPECT_EQ(o.scaled_jacobian.below, sj.below);
  EXPECT_EQ(o.angle_deg.counts, angle.counts);
  EXPECT_EQ(o.angle_deg.above, angle.above);
  EXPECT_GT(o.angle_deg.above, 0u);
  EXPECT_EQ(o.summary.irregular_vertex_fraction, 0.0);  // a perturbed grid keeps valence 4
}

TEST(quality_overview, is_the_same_for_every_thread_count) {
  const QuadMesh m = irregular_sample();
  const QualityOverview a = quality_overview(m, 1);
  for (int threads : {2, 3, 0}) {
    const QualityOverview b = quality_overview(m, threads);
    EXPECT_EQ(a.summary.mean_scaled_jacobian, b.summary.mean_scaled_jacobian) << threads;  // bit for bit
    EXPECT_EQ(a.summary.mean_aspect_ratio, b.summary.mean_aspect_ratio) << threads;
    EXPECT_EQ(a.summary.p5_scaled_jacobian, b.summary.p5_scaled_jacobian) << threads;
    EXPECT_EQ(a.summary.irregular_vertex_fraction, b.summary.irregular_vertex_fraction) << threads;
    EXPECT_EQ(a.scaled_jacobian.counts, b.scaled_jacobian.counts) << threads;
    EXPECT_EQ(a.angle_deg.counts, b.angle_deg.counts) << threads;
  }
}

TEST(quality_overview, empty_mesh_has_empty_histograms) {
  const QualityOverview o = quality_overview(QuadMesh{}, 2);
  EXPECT_EQ(o.scaled_jacobian.counts.size(), 20u);
  EXPECT_EQ(o.angle_deg.counts.size(), 36u);
  EXPECT_EQ(o.summary.min_scaled_jacobian, 0.0);
}

}  // namespace
}  // namespace quadsplit
