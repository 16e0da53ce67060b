#include "quadsplit/mesh.hpp"

#include "quadsplit/errors.hpp"

namespace quadsplit {

QuadMesh mesh(const Domain&, const MeshOptions&) {
  throw MeshingError("not implemented yet", "");
}

}  // namespace quadsplit
