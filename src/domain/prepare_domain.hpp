#pragma once
// The domain stage: from the user's Domain to closed walks ready for splitting.

#include <vector>

#include "core/work_mesh.hpp"
#include "quadsplit/domain.hpp"
#include "quadsplit/mesh.hpp"

namespace quadsplit::detail {

struct PreparedDomain {
  std::vector<Walk> loops;                 ///< one walk per meshed face, region on the left
  std::vector<TaggedEdge> boundary_edges;  ///< input loop edges, domain on the left
  std::vector<TaggedEdge> leader_edges;    ///< input leader edges
  double area = 0.0;                       ///< area of the meshed region
  double diagonal = 0.0;                   ///< bounding-box diagonal of the input
};

/// Validates the domain, fills `work` with its nodes (and the nodes of hole
/// bridges), and returns one walk per face. Throws InputError. threads > 1
/// (0: every core) searches the bridges on threads; the same result.
PreparedDomain prepare_domain(const Domain& domain, WorkMesh& work, int threads = 1);

}  // namespace quadsplit::detail
