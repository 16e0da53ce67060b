// The quality stages (clean-up, smoothers, optimisation): on every
// end-to-end input and example, with every smoother and with and without
// clean-up, no stage lowers the minimum scaled Jacobian it was given, and
// the result is a valid mesh. Plus unit tests of the node rings, the angle
// smoother and the clean-up moves.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cleanup/topological_cleanup.hpp"
#include "core/work_mesh.hpp"
#include "quadsplit/json_domain.hpp"
#include "quadsplit/quadsplit.hpp"
#include "smooth/node_rings.hpp"
#include "smooth/quality_stages.hpp"
#include "smooth/smoothing_sweeps.hpp"
#include "support/work_mesh_grid.hpp"

namespace {

namespace fs = std::filesystem;
using quadsplit::MeshOptions;
using quadsplit::Smoother;

std::vector<std::string> inputs() {
  std::vector<std::string> out;
  for (const fs::path& dir : {fs::path(QUADSPLIT_TEST_DATA) / "e2e", fs::path(QUADSPLIT_EXAMPLES)})
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".poly" || e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

class EveryInput : public ::testing::TestWithParam<std::string> {};

// The moves maximise corner sines, which do not see edge lengths: without
// the edge floor of core/edge_floor.hpp they walked nodes onto neighbours
// (examples/two_holes.json: an edge 1/887 of its quad's longest; bracket.json
// 1/1.9e6). No stage may leave a much more stretched quad than splitting made.
TEST_P(EveryInput, NoStageCollapsesAnEdge) {
  const quadsplit::Domain domain = quadsplit::read_domain(GetParam());
  MeshOptions raw;
  raw.smooth_sweeps = 0;
  raw.cleanup = false;
  const double split_ar = quadsplit::summarize_quality(quadsplit::mesh(domain, raw)).max_aspect_ratio;
  for (Smoother smoother : {Smoother::laplace, Smoother::angle, Smoother::optimize}) {
    MeshOptions o;
    o.smoother = smoother;
    const double ar = quadsplit::summarize_quality(quadsplit::mesh(domain, o)).max_aspect_ratio;
    EXPECT_LE(ar, std::max(2.0 * split_ar, 20.0)) << "smoother " << static_cast<int>(smoother);
  }
}

TEST_P(EveryInput, NoStageLowersTheMinimumScaledJacobian) {
  const quadsplit::Domain domain = quadsplit::read_domain(GetParam());
  for (Smoother smoother : {Smoother::laplace, Smoother::angle, Smoother::optimize})
    for (bool cleanup : {true, false}) {
      MeshOptions o;
      o.smoother = smoother;
      o.cleanup = cleanup;
      const quadsplit::QuadMesh mesh = quadsplit::mesh(domain, o);
      ASSERT_TRUE(quadsplit::check_mesh(mesh, domain).ok());
      // With the clean-up: cleanup first and flat_insert last (src/cleanup/flat_vertex_insert.hpp).
      const std::size_t want = (cleanup ? 2u : 0u) + (smoother == Smoother::optimize ? 1u : 2u);
      ASSERT_EQ(mesh.stages.size(), want);
      for (std::size_t i = 0; i < mesh.stages.size(); ++i) {
        const quadsplit::StageReport& s = mesh.stages[i];
        EXPECT_GE(s.min_sj_after, s.min_sj_before)
            << s.name << " (smoother " << static_cast<int>(smoother) << ", cleanup " << cleanup << ")";
        if (i > 0) {
          EXPECT_EQ(s.min_sj_before, mesh.stages[i - 1].min_sj_after);
        }
      }
      EXPECT_DOUBLE_EQ(mesh.stages.back().min_sj_after, quadsplit::summarize_quality(mesh).min_scaled_jacobian);
    }
}

TEST_P(EveryInput, DefaultStagesDoNotRaiseIrregularity) {
  const quadsplit::Domain domain = quadsplit::read_domain(GetParam());
  MeshOptions without;
  without.cleanup = false;
  const auto a = quadsplit::summarize_quality(quadsplit::mesh(domain));
  const auto b = quadsplit::summarize_quality(quadsplit::mesh(domain, without));
  // Collapses remove nodes, so compare counts rather than shares: at most the same share plus rounding.
  EXPECT_LE(a.irregular_vertex_fraction, b.irregular_vertex_fraction + 0.005) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Inputs, EveryInput, ::testing::ValuesIn(inputs()),
                         [](const ::testing::TestParamInfo<std::string>& tp) {
                           const fs::path p(tp.param);
                           std::string name = p.parent_path().filename().string() + "_" + p.filename().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(QualityStages, CleanupLowersIrregularityOnACircleWithAHole) {
  const quadsplit::Domain domain =
      quadsplit::read_domain(std::string(QUADSPLIT_TEST_DATA) + "/e2e/circle_eccentric_hole.poly");
  MeshOptions without;
  without.cleanup = false;
  const quadsplit::QuadMesh with_cleanup = quadsplit::mesh(domain);
  ASSERT_EQ(with_cleanup.stages.front().name, "cleanup");
  EXPECT_GT(with_cleanup.stages.front().moves, 0u);
  const auto a = quadsplit::summarize_quality(with_cleanup);
  const auto b = quadsplit::summarize_quality(quadsplit::mesh(domain, without));
  EXPECT_LT(a.irregular_vertex_fraction, b.irregular_vertex_fraction);
}

TEST(QualityStages, BadOptionsAreInputErrors) {
  const quadsplit::Domain domain = quadsplit::read_domain(std::string(QUADSPLIT_TEST_DATA) + "/e2e/square.poly");
  MeshOptions o;
  o.weights.ramp_start = 120.0;
  o.weights.ramp_end = 90.0;
  EXPECT_THROW(quadsplit::mesh(domain, o), quadsplit::InputError);
  MeshOptions bad_smoother;
  bad_smoother.smoother = static_cast<Smoother>(7);
  EXPECT_THROW(quadsplit::mesh(domain, bad_smoother), quadsplit::InputError);
}

}  // namespace

namespace quadsplit::detail {
namespace {

WorkMesh grid(int n) { return quadsplit::testing::work_mesh_grid(n); }

TEST(NodeRings, SlotsListTheQuadsCounterClockwise) {
  const WorkMesh w = grid(3);
  const NodeRings r(w);
  for (NodeId v = 0; v < static_cast<NodeId>(w.size()); ++v) {
    EXPECT_EQ(r.movable[v] != 0, !w.fixed[v]) << v;
    if (!r.movable[v]) continue;
    ASSERT_EQ(r.end(v) - r.begin(v), 4);
    for (std::int32_t i = r.begin(v); i < r.end(v); ++i) {
      const NodeId next = r.slots[i + 1 < r.end(v) ? i + 1 : r.begin(v)].nbr;
      const Quad& q = w.quads[r.slots[i].quad];
      // The slot's quad is (v, nbr, opp, next) up to rotation.
      const auto at = std::find(q.begin(), q.end(), v) - q.begin();
      ASSERT_LT(at, 4);
      EXPECT_EQ(q[(at + 1) % 4], r.slots[i].nbr);
      EXPECT_EQ(q[(at + 2) % 4], r.slots[i].opp);
      EXPECT_EQ(q[(at + 3) % 4], next);
    }
  }
}

TEST(Smoothers, BothReturnADisplacedNodeToTheGridAndKeepTheMinimum) {
  for (SweepKind kind : {SweepKind::laplace, SweepKind::angle}) {
    WorkMesh w = grid(2);
    w.pts[4] = {1.3, 0.8};
    const double before = min_scaled_jacobian(w);
    const NodeRings r(w);
    SweepOptions o;
    o.kind = kind;
    o.sweeps = 30;
    o.tolerance = 1e-9;
    const SmoothStats s = smoothing_sweeps(w, r, o);
    EXPECT_GT(s.moves, 0u);
    EXPECT_NEAR(w.pts[4].x, 1.0, 1e-6) << static_cast<int>(kind);
    EXPECT_NEAR(w.pts[4].y, 1.0, 1e-6) << static_cast<int>(kind);
    EXPECT_GE(min_scaled_jacobian(w), before);
  }
}

TEST(Smoothers, TheQualityGuardRefusesAMoveThatLowersTheWorstQuad) {
  // A chevron: the centre's neighbour mean inverts or flattens quads; with the
  // guard the minimum never drops below what it was.
  WorkMesh w = grid(2);
  for (Point& p : w.pts) p.y += 3.0 * std::fabs(p.x - 1.0);
  const double before = min_scaled_jacobian(w);
  const NodeRings r(w);
  SweepOptions o;
  o.sweeps = 20;
  o.tolerance = 1e-6;
  smoothing_sweeps(w, r, o);
  EXPECT_GE(min_scaled_jacobian(w), before);
}

// A 4 x 4 grid where the centre 2 x 2 block is re-meshed so that one quad sits
// between two valence-3 nodes: the clean-up removes it.
TEST(Cleanup, CollapsesAQuadBetweenTwoValence3Nodes) {
  WorkMesh w = grid(4);
  // Replace the four centre quads around node 12 (2,2) by a diamond pattern:
  // nodes 6 (1,1), 8 (3,1), 16 (1,3), 18 (3,3) stay; 12 is split into 12 and a new node.
  const NodeId c = 12;
  std::vector<Quad> keep;
  for (const Quad& q : w.quads)
    if (std::find(q.begin(), q.end(), c) == q.end()) keep.push_back(q);
  ASSERT_EQ(keep.size(), 12u);
  // The 2 x 2 block [1,3]^2 has boundary 6,7,8,13,18,17,16,11. Put two nodes
  // a (1.6, 2) and b (2.4, 2) inside: quads (6,7,b,a), (7,8,13,b), (b,13,18,17),
  // (a,b,17,16), (6,a,16,11): a and b each get valence 3... (a: 6, b, 16, 11 -> 4).
  // Simpler: a and b of valence 3 with the quad (a, 7, b, 17) between them.
  const NodeId a = w.add_node({1.5, 2.0}, 1.0, false, 4);
  const NodeId b = w.add_node({2.5, 2.0}, 1.0, false, 4);
  w.pts[c] = {2.0, 2.0};
  keep.push_back({6, 7, a, 11});   // lower left
  keep.push_back({7, 8, 13, b});   // lower right
  keep.push_back({b, 13, 18, 17}); // upper right
  keep.push_back({11, a, 17, 16}); // upper left
  keep.push_back({a, 7, b, 17});   // the diamond between a and b
  w.quads = keep;
  w.fixed[c] = 0;
  // Node 12 is now unused; a and b have valence 3, 7 and 17 have 5.
  WorkMesh before = w;
  const CleanupStats s = topological_cleanup(w);
  EXPECT_EQ(s.collapses, 1u);
  EXPECT_EQ(w.quads.size(), before.quads.size() - 1);
  for (const Quad& q : w.quads) {
    const Point &p0 = w.pts[q[0]], &p1 = w.pts[q[1]], &p2 = w.pts[q[2]], &p3 = w.pts[q[3]];
    EXPECT_GT((p1.x - p0.x) * (p3.y - p0.y) - (p1.y - p0.y) * (p3.x - p0.x), 0.0);
    EXPECT_GT((p2.x - p1.x) * (p0.y - p1.y) - (p2.y - p1.y) * (p0.x - p1.x), 0.0);
  }
  // Every used interior node is now regular.
  std::map<NodeId, int> count;
  for (const Quad& q : w.quads)
    for (NodeId v : q) ++count[v];
  for (const auto& [v, k] : count)
    if (!w.fixed[v]) {
      EXPECT_EQ(k, 4) << "node " << v;
    }
  for (std::size_t v = 0; v < w.size(); ++v)
    if (w.fixed[v]) {
      EXPECT_EQ(w.pts[v], before.pts[v]);
    }
}

TEST(QualityStages, MinimumScaledJacobianIsTheSameForEveryThreadCount) {
  WorkMesh w = grid(400);  // 160,000 quads: large enough to be split into ranges
  // A mildly and a badly distorted node, the worst near the end of the quad list.
  w.pts[static_cast<std::size_t>(10 * 401 + 10)].x += 0.2;
  w.pts[static_cast<std::size_t>(398 * 401 + 390)].x += 0.6;
  double expected = 2.0;
  for (const Quad& q : w.quads)
    expected = std::min(expected, scaled_jacobian({w.pts[q[0]], w.pts[q[1]], w.pts[q[2]], w.pts[q[3]]}));
  ASSERT_LT(expected, 0.9);
  for (int threads : {1, 2, 3, 0}) EXPECT_EQ(min_scaled_jacobian(w, threads), expected) << threads << " threads";
}

TEST(Cleanup, LeavesARegularGridAlone) {
  WorkMesh w = grid(5);
  const WorkMesh before = w;
  const CleanupStats s = topological_cleanup(w);
  EXPECT_EQ(s.collapses + s.swaps, 0u);
  EXPECT_EQ(w.quads, before.quads);
}

}  // namespace
}  // namespace quadsplit::detail
