#include "core/work_mesh.hpp"

#include "geometry/convex_quad.hpp"

namespace quadsplit::detail {

bool WorkMesh::good_quad(NodeId a, NodeId b, NodeId c, NodeId d) const {
  return strictly_convex(pts[a], pts[b], pts[c], pts[d]) && quad_clearance(pts[a], pts[b], pts[c], pts[d]) > clearance;
}

}  // namespace quadsplit::detail
