// The best of split-cost variants on small meshes (MeshOptions::split_variants,
// src/split_variants.*): never worse than the default split, respected
// custom weights, the same result for every thread count.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "quadsplit/quadsplit.hpp"
#include "support/quad_mesh_checks.hpp"

namespace {

using quadsplit::Domain;
using quadsplit::MeshOptions;
using quadsplit::QuadMesh;

Domain example(const std::string& name) {
  return quadsplit::read_json_domain(std::string(QUADSPLIT_EXAMPLES) + "/" + name);
}

struct Judged {
  double min_sj;
  double irregular_share;
  int below_half;
};

Judged judge(const QuadMesh& m) {
  const quadsplit::QualitySummary q = quadsplit::summarize_quality(m);
  int bad = 0;
  for (double sj : quadsplit::scaled_jacobians(m)) bad += sj < 0.5 ? 1 : 0;
  return {q.min_scaled_jacobian, q.irregular_vertex_fraction, bad};
}

QuadMesh mesh_with(const Domain& d, bool variants, int threads = 1) {
  MeshOptions o;
  o.split_variants = variants;
  o.threads = threads;
  return quadsplit::mesh(d, o);
}

using quadsplit::testing::same_mesh;

const std::vector<std::string> kSmallExamples = {"bracket.json",        "circle.json",
                                                 "rectangle_hole_leader.json", "square_graded.json",
                                                 "square_size_source.json",    "square_uniform.json"};

TEST(SplitVariants, NeverWorseThanTheDefaultSplit) {
  for (const std::string& name : kSmallExamples) {
    SCOPED_TRACE(name);
    const Domain d = example(name);
    const Judged on = judge(mesh_with(d, true)), off = judge(mesh_with(d, false));
    EXPECT_GE(on.min_sj, off.min_sj - 1e-9);
    EXPECT_LE(on.irregular_share, off.irregular_share + 1e-12);
    EXPECT_LE(on.below_half, off.below_half);
  }
}

TEST(SplitVariants, TakeABetterSplitWhereThereIsOne) {
  // With the default weights the size source's refinement leaves 17 % of
  // the interior nodes irregular (measured); a variant does better.
  const Domain d = example("square_size_source.json");
  const QuadMesh on = mesh_with(d, true), off = mesh_with(d, false);
  EXPECT_FALSE(same_mesh(on, off));
  const Judged a = judge(on), b = judge(off);
  EXPECT_LT(a.irregular_share, b.irregular_share);
  EXPECT_GE(a.min_sj, b.min_sj);
}

TEST(SplitVariants, CustomWeightsAreKept) {
  const Domain d = example("square_size_source.json");
  MeshOptions custom;
  custom.threads = 1;
  custom.weights.length = 0.2;
  const QuadMesh with = quadsplit::mesh(d, custom);
  custom.split_variants = false;
  EXPECT_TRUE(same_mesh(with, quadsplit::mesh(d, custom)));
}

// A coarse J of our own (tests/data/quality/hook_bar.poly): its top bar, a
// 3200 x 895 box with single-edge top and sides, is a 6-node leaf of the
// splitting whose best table pattern leaves a 158 degree corner (min SJ 0.369
// after the stages, every cost variant too). The ring variant gives the bar's
// corners two quads each: 0.49, and a lower irregular share.
TEST(SplitVariants, TheRingVariantMendsAHookBar) {
  const Domain d = quadsplit::read_poly(std::string(QUADSPLIT_TEST_DATA) + "/quality/hook_bar.poly");
  const QuadMesh on = mesh_with(d, true), off = mesh_with(d, false);
  const Judged a = judge(on), b = judge(off);
  EXPECT_LT(b.min_sj, 0.4);
  EXPECT_GE(a.min_sj, 0.45);
  EXPECT_LT(a.irregular_share, b.irregular_share);
  EXPECT_TRUE(quadsplit::check_mesh(on, d).ok());
  EXPECT_TRUE(same_mesh(on, mesh_with(d, true, 2)));
}

TEST(SplitVariants, SameResultForEveryThreadCount) {
  const Domain d = example("square_size_source.json");
  const QuadMesh one = mesh_with(d, true, 1);
  EXPECT_TRUE(same_mesh(one, mesh_with(d, true, 2)));
  EXPECT_TRUE(same_mesh(one, mesh_with(d, true, 3)));
}

}  // namespace
