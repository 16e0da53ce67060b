// The best-of choice between clean-up variants (src/cleanup/best_of_stages.*)
// and the variant rules themselves: the count it judges by, that it is never
// worse than the default stages on any end-to-end input (min SJ, irregular
// nodes, quads below 0.5), and that
// the high-valence rule leaves no more crowded interior nodes than the default rules.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "cleanup/best_of_stages.hpp"
#include "cleanup/topological_cleanup.hpp"
#include "core/work_mesh.hpp"
#include "domain/prepare_domain.hpp"
#include "quadsplit/quadsplit.hpp"
#include "smooth/quality_stages.hpp"
#include "split/recursive_split.hpp"
#include "support/work_mesh_grid.hpp"

namespace quadsplit::detail {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> e2e_inputs() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fs::path(QUADSPLIT_TEST_DATA) / "e2e"))
    if (e.path().extension() == ".poly") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The split mesh of an input, before any quality stage.
WorkMesh split_mesh(const std::string& path) {
  const Domain domain = read_domain(path);
  WorkMesh work;
  const PreparedDomain prep = prepare_domain(domain, work);
  split_all(prep.loops, work, MeshOptions{}, prep.diagonal);
  return work;
}

TEST(CountIrregular, GridHasOnlyRegularInteriorNodes) {
  const IrregularCount c = count_irregular(quadsplit::testing::work_mesh_grid(4));
  EXPECT_EQ(c.interior, 9u);
  EXPECT_EQ(c.irregular, 0u);
}

TEST(CountIrregular, HexagonOfThreeQuadsHasOneIrregularCentre) {
  // A regular hexagon cut into three quads at its centre (node 6): the
  // centre is interior with 3 quads, the six corners are on the boundary.
  WorkMesh w;
  for (int k = 0; k < 6; ++k) {
    const double a = k * 3.14159265358979323846 / 3.0;
    w.add_node({std::cos(a), std::sin(a)}, 1.0, true, 2);
  }
  w.add_node({0.0, 0.0}, 1.0, false, 4);
  w.quads = {{6, 0, 1, 2}, {6, 2, 3, 4}, {6, 4, 5, 0}};
  const IrregularCount c = count_irregular(w);
  EXPECT_EQ(c.interior, 1u);
  EXPECT_EQ(c.irregular, 1u);
  // Unused nodes (merged away by the clean-up) do not count.
  w.add_node({5.0, 5.0}, 1.0, false, 4);
  EXPECT_EQ(count_irregular(w).interior, 1u);
}

std::size_t below_half(const WorkMesh& m) {
  std::size_t n = 0;
  for (const Quad& q : m.quads) n += scaled_jacobian({m.pts[q[0]], m.pts[q[1]], m.pts[q[2]], m.pts[q[3]]}) < 0.5 ? 1 : 0;
  return n;
}

class EveryE2e : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryE2e, BestOfIsNeverWorseThanTheDefaultStages) {
  const WorkMesh split = split_mesh(GetParam());
  ASSERT_LE(split.quads.size(), kBestOfMaxQuads);
  WorkMesh plain = split, best = split;
  const MeshOptions o;
  improve_quality(plain, o);
  const std::vector<StageReport> stages = improve_quality_best_of(best, o);
  const double sj_plain = min_scaled_jacobian(plain), sj_best = min_scaled_jacobian(best);
  const IrregularCount ip = count_irregular(plain), ib = count_irregular(best);
  EXPECT_GE(sj_best, sj_plain - 1e-9);
  EXPECT_LE(ib.irregular, ip.irregular);
  EXPECT_LE(below_half(best), below_half(plain));
  // The reports are those of the mesh returned.
  ASSERT_EQ(stages.size(), 4u);
  EXPECT_EQ(stages.front().name, "cleanup");
  EXPECT_EQ(stages.back().name, "flat_insert");
  EXPECT_DOUBLE_EQ(stages.back().min_sj_after, sj_best);
  for (const StageReport& s : stages) EXPECT_GE(s.min_sj_after, s.min_sj_before) << s.name;
}

// Free nodes with more than `above` quads.
std::size_t crowded_nodes(const WorkMesh& m, int above) {
  std::vector<int> c(m.size(), 0);
  for (const Quad& q : m.quads)
    for (NodeId v : q) ++c[v];
  std::size_t n = 0;
  for (std::size_t v = 0; v < m.size(); ++v) n += !m.fixed[v] && c[v] > above ? 1 : 0;
  return n;
}

// Default rules and the valence-4 rule on an input's split mesh: the number
// of free nodes with more than 4 quads after each (and neither lowers the minimum).
std::pair<std::size_t, std::size_t> crowded_after_cleanup(const std::string& path) {
  const WorkMesh split = split_mesh(path);
  WorkMesh plain = split, ruled = split;
  topological_cleanup(plain, 3);
  CleanupRules r;
  r.high_valence_above = 4;
  topological_cleanup(ruled, 3, -2.0, r);
  EXPECT_GE(min_scaled_jacobian(ruled), min_scaled_jacobian(split)) << path;
  return {crowded_nodes(plain, 4), crowded_nodes(ruled, 4)};
}

TEST_P(EveryE2e, HighValenceRuleLeavesNoMoreCrowdedNodes) {
  const auto [plain, ruled] = crowded_after_cleanup(GetParam());
  EXPECT_LE(ruled, plain);
}

TEST(HighValenceRule, LeavesFewerValenceFiveNodesAroundAnEccentricHole) {
  // Default rules: 20 free nodes with 5 or more quads, the rule: 18.
  const auto [plain, ruled] = crowded_after_cleanup(std::string(QUADSPLIT_TEST_DATA) + "/e2e/circle_eccentric_hole.poly");
  EXPECT_LT(ruled, plain);
}

INSTANTIATE_TEST_SUITE_P(Inputs, EveryE2e, ::testing::ValuesIn(e2e_inputs()),
                         [](const ::testing::TestParamInfo<std::string>& tp) {
                           std::string name = fs::path(tp.param).stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace quadsplit::detail
