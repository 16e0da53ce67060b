#include "core/work_mesh.hpp"

#include <cstdint>

#include "geometry/convex_quad.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace quadsplit::detail {

void hint_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  if (data && last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

bool WorkMesh::good_quad(NodeId a, NodeId b, NodeId c, NodeId d) const {
  return strictly_convex(pts[a], pts[b], pts[c], pts[d]) && quad_clearance(pts[a], pts[b], pts[c], pts[d]) > clearance;
}

}  // namespace quadsplit::detail
