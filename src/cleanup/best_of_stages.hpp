#pragma once
// The quality stages, run more than once on small meshes with different
// clean-up rules, keeping the best final mesh: the stages are greedy, and a
// different clean-up leaves the smoothers a different local optimum.

#include <cstddef>
#include <vector>

#include "core/work_mesh.hpp"
#include "quadsplit/mesh.hpp"
#include "quality/irregular_vertices.hpp"

namespace quadsplit::detail {

/// Meshes up to this many quads (after splitting) get the alternatives: they
/// triple the time of the quality stages, which above this size would cost
/// the 20x lead over Gmsh at 10^4 quads (two_holes_1e4: smooth 0.13 s with
/// them, against Gmsh 0.9 s for the whole mesh).
inline constexpr std::size_t kBestOfMaxQuads = 5000;

/// Irregular interior nodes of a mesh (quality/irregular_vertices.hpp, as
/// the report counts them).
IrregularCount count_irregular(const WorkMesh& work);

/// What the best-of choices compare: the final minimum scaled Jacobian,
/// the irregular interior nodes (their count, and their share of the
/// interior nodes, which the report gives) and the quads with scaled
/// Jacobian below 0.5 (an angle outside 30-150 degrees).
struct FinalQuality {
  double min_sj = 0.0;
  std::size_t irregular = 0;
  std::size_t interior = 0;
  std::size_t below_half = 0;
};
FinalQuality judge_final_quality(const WorkMesh& work);
/// a is at least as good as b in minimum SJ, irregular count and quads
/// below 0.5, and better in one of them (meshes of the same split: the
/// interior node counts differ by the clean-up's collapses only).
bool pareto_better(const FinalQuality& a, const FinalQuality& b);

/// improve_quality(work, options), and, if the clean-up is on, smoothing is
/// on and the mesh has at most kBestOfMaxQuads quads, the same stages after
/// each alternative clean-up (CleanupRules variants: the valence-5 and
/// valence-4 rules, the pair moves, the pair moves with the valence-5 rule). An alternative replaces
/// the result only if it is no worse in final minimum scaled Jacobian,
/// irregular interior nodes and quads with an angle outside 30-150 degrees,
/// and better in one of them. Then, with the clean-up and smoothing on, the
/// mesh chosen gets the flat-vertex insertions (cleanup/flat_vertex_insert.hpp,
/// stage "flat_insert"); where one was made (meshes up to kBestOfMaxQuads),
/// the clean-up with the pair moves and the smoothing stages run once more
/// from there, kept by the same rule. The stage reports are those of the mesh returned.
std::vector<StageReport> improve_quality_best_of(WorkMesh& work, const MeshOptions& options);

}  // namespace quadsplit::detail
