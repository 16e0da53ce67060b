#pragma once
// Best of several split-cost settings on small meshes: the recursive
// splitting is greedy, and on many real boundaries a different weighting of
// the cost terms gives a mesh that is better on every count (docs/quality.md,
// "Split variants"). Each variant splits the same prepared domain again and
// runs the same quality stages; a variant replaces the default mesh only if
// its final mesh is no worse in minimum scaled Jacobian, share of irregular
// interior nodes and quads below scaled Jacobian 0.5, and better in one of them.

#include <cstddef>
#include <vector>

#include "core/work_mesh.hpp"
#include "quadsplit/mesh.hpp"

namespace quadsplit::detail {

/// Meshes up to this many quads after the default split get the variants
/// (each costs one more split and one more run of the quality stages with
/// their best-of: about 4 times the time of a small mesh; the stress
/// campaign's per-domain CPU bound and small meshes' speed set the limit).
inline constexpr std::size_t kSplitVariantMaxQuads = 300;
/// ... and whose default mesh has at least this minimum scaled Jacobian.
inline constexpr double kSplitVariantMinSJ = 0.3;

/// Whether the variants apply: the option is on, the user kept the default
/// cost weights (a setting of their own is respected), clean-up and smoothing
/// are on.
bool split_variants_apply(const MeshOptions& options);

/// `work` holds the default split after its quality stages (`stages`);
/// `prepared` is the work mesh as it was before that split and `loops` the
/// prepared loops. Tries each variant (on their own threads when
/// options.threads allows) and moves the best result into work/stages.
/// Returns the number of the variant taken, 0 for the default. The choice is
/// made in a fixed order: the same for every thread count.
int best_of_split_variants(const WorkMesh& prepared, const std::vector<std::vector<NodeId>>& loops,
                           double diagonal, const MeshOptions& options, WorkMesh& work,
                           std::vector<StageReport>& stages);

}  // namespace quadsplit::detail
