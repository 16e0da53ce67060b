#include "core/work_mesh.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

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

void WorkMesh::set_input_edges(std::vector<std::uint64_t> keys) {
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  input_edges = std::move(keys);
  input_edges_known = true;
}

bool WorkMesh::recorded_input_edge(NodeId a, NodeId b) const {
  return std::binary_search(input_edges.begin(), input_edges.end(), edge_key(a, b));
}

}  // namespace quadsplit::detail
