// Size sources: nodes the mesher places inside the domain follow them.

#include <gtest/gtest.h>

#include <cmath>

#include "quadsplit/quadsplit.hpp"

namespace {

quadsplit::Domain unit_square(int per_side) {
  quadsplit::Domain d;
  quadsplit::Loop loop;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < per_side; ++i) {
      const double t = static_cast<double>(i) / per_side;
      const quadsplit::Point p[4] = {{t, 0}, {1, t}, {1 - t, 1}, {0, 1 - t}};
      loop.nodes.push_back(p[side]);
    }
  d.loops.push_back(loop);
  return d;
}

// Mean length of the mesh edges whose midpoints lie within r of c (or beyond r when outside).
double mean_edge_length(const quadsplit::QuadMesh& m, quadsplit::Point c, double r, bool inside) {
  double sum = 0;
  int n = 0;
  for (const auto& q : m.quads)
    for (int i = 0; i < 4; ++i) {
      const auto& a = m.nodes[q[i]];
      const auto& b = m.nodes[q[(i + 1) % 4]];
      const double d = std::hypot((a.x + b.x) / 2 - c.x, (a.y + b.y) / 2 - c.y);
      if ((d < r) == inside) {
        sum += std::hypot(b.x - a.x, b.y - a.y);
        ++n;
      }
    }
  return n ? sum / n : 0.0;
}

TEST(SizeSources, InteriorEdgesAreFinerNearTheSource) {
  quadsplit::Domain d = unit_square(10);
  const quadsplit::QuadMesh plain = quadsplit::mesh(d);
  d.size_sources.push_back({{0.5, 0.5}, 0.02, 1.3});
  const quadsplit::QuadMesh refined = quadsplit::mesh(d);
  ASSERT_TRUE(quadsplit::check_mesh(refined, d).ok());
  // Splitting stops at 4- and 6-node loops, so the source refines the
  // interior only as far as the lines it places reach (see docs/algorithm.md).
  EXPECT_GT(refined.quads.size(), plain.quads.size() * 13 / 10);
  const double near = mean_edge_length(refined, {0.5, 0.5}, 0.1, true);
  const double far = mean_edge_length(refined, {0.5, 0.5}, 0.4, false);
  EXPECT_GT(near, 0.0);
  EXPECT_LT(near, 0.7 * far) << "near " << near << " far " << far;
  EXPECT_GT(mean_edge_length(plain, {0.5, 0.5}, 0.1, true), 0.8 * mean_edge_length(plain, {0.5, 0.5}, 0.4, false));
}

TEST(SizeSources, BadSourceIsAnInputError) {
  quadsplit::Domain d = unit_square(4);
  d.size_sources.push_back({{0.5, 0.5}, 0.0, 1.3});
  EXPECT_THROW(quadsplit::mesh(d), quadsplit::InputError);
  d.size_sources[0] = {{0.5, 0.5}, 0.1, 0.5};
  EXPECT_THROW(quadsplit::mesh(d), quadsplit::InputError);
  d.size_sources[0] = {{NAN, 0.5}, 0.1, 1.2};
  EXPECT_THROW(quadsplit::mesh(d), quadsplit::InputError);
}

}  // namespace
