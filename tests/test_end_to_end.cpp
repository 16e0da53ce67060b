// End-to-end: the project's own .poly inputs through read_poly and mesh(),
// each result judged by the invariant check and by quality floors.

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "quadsplit/quadsplit.hpp"

namespace {

using quadsplit::QuadMesh;

struct Case {
  const char* file;
  std::size_t min_quads, max_quads;
  double min_sj;     // floor on the minimum scaled Jacobian
  double mean_sj;    // floor on the mean scaled Jacobian
};

// Quad counts bracket what the boundary spacing implies (area / h^2, within
// a factor of about two); quality floors sit a little below what the mesher
// gives today, so a regression fails.
const Case kCases[] = {
    {"square.poly", 90, 130, 0.99, 0.99},
    {"l_bracket.poly", 250, 400, 0.5, 0.95},
    {"rect_rect_hole.poly", 600, 900, 0.5, 0.95},
    {"circle_eccentric_hole.poly", 150, 450, 0.3, 0.85},
    {"square_two_holes.poly", 200, 500, 0.3, 0.85},
    {"comb.poly", 40, 140, 0.15, 0.85},  // 1-cell slots: the slot ends are tight
    {"square_leader.poly", 90, 150, 0.5, 0.9},
    {"graded_square.poly", 80, 400, 0.3, 0.85},
    {"thin_channel.poly", 250, 400, 0.5, 0.9},
    {"spiky_star.poly", 60, 400, 0.1, 0.6},
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

class EndToEnd : public ::testing::TestWithParam<Case> {};

TEST_P(EndToEnd, ValidAllQuadMeshWithQualityFloors) {
  const Case& c = GetParam();
  const std::string path = std::string(QUADSPLIT_TEST_DATA) + "/e2e/" + c.file;
  const quadsplit::Domain domain = quadsplit::read_poly(path);
  const QuadMesh mesh = quadsplit::mesh(domain);
  const auto report = quadsplit::check_mesh(mesh, domain);
  ASSERT_TRUE(report.ok()) << c.file << ": " << report.problems.front();
  EXPECT_GE(mesh.quads.size(), c.min_quads) << c.file;
  EXPECT_LE(mesh.quads.size(), c.max_quads) << c.file;
  const auto q = quadsplit::summarize_quality(mesh);
  EXPECT_GE(q.min_scaled_jacobian, c.min_sj) << c.file;
  EXPECT_GE(q.mean_scaled_jacobian, c.mean_sj) << c.file;
  EXPECT_EQ(mesh.boundary_edges.size(), quadsplit::boundary_edge_count(domain)) << c.file;
}

TEST_P(EndToEnd, UnsmoothedMeshIsValidToo) {
  const Case& c = GetParam();
  const quadsplit::Domain domain = quadsplit::read_poly(std::string(QUADSPLIT_TEST_DATA) + "/e2e/" + c.file);
  quadsplit::MeshOptions options;
  options.smooth_sweeps = 0;
  const QuadMesh mesh = quadsplit::mesh(domain, options);
  EXPECT_TRUE(quadsplit::check_mesh(mesh, domain).ok()) << c.file;
}

TEST_P(EndToEnd, SameInputGivesTheSameMesh) {
  const Case& c = GetParam();
  const quadsplit::Domain domain = quadsplit::read_poly(std::string(QUADSPLIT_TEST_DATA) + "/e2e/" + c.file);
  const QuadMesh a = quadsplit::mesh(domain);
  const QuadMesh b = quadsplit::mesh(domain);
  ASSERT_EQ(a.quads, b.quads);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) ASSERT_EQ(a.nodes[i], b.nodes[i]);
}

INSTANTIATE_TEST_SUITE_P(Inputs, EndToEnd, ::testing::ValuesIn(kCases), [](const ::testing::TestParamInfo<Case>& tp) {
  std::string name = tp.param.file;
  name = name.substr(0, name.find('.'));
  return name;
});

TEST(EndToEnd, LeaderEdgesAreMeshEdges) {
  const quadsplit::Domain domain = quadsplit::read_poly(std::string(QUADSPLIT_TEST_DATA) + "/e2e/square_leader.poly");
  ASSERT_EQ(domain.leaders.size(), 1u);
  const QuadMesh mesh = quadsplit::mesh(domain);
  EXPECT_EQ(mesh.leader_edges.size(), 4u);
  EXPECT_TRUE(quadsplit::check_mesh(mesh, domain).ok());
}

TEST(EndToEnd, SubdividedBoundaryWithSize) {
  quadsplit::PolyReadOptions read;
  read.size = 0.05;
  const quadsplit::Domain domain = quadsplit::read_poly(std::string(QUADSPLIT_TEST_DATA) + "/e2e/l_bracket.poly", read);
  const QuadMesh mesh = quadsplit::mesh(domain);
  EXPECT_TRUE(quadsplit::check_mesh(mesh, domain).ok());
  EXPECT_GT(mesh.quads.size(), 1000u);
}

}  // namespace
