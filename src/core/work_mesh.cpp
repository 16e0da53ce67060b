#include "core/work_mesh.hpp"

#include <algorithm>
#include <cstdint>
#include <thread>
#include <utility>
#include <vector>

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

void populate_pages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  constexpr std::uintptr_t kPage = 4096;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kPage - 1) & ~(kPage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kPage - 1);
  if (data && last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);  // a hint
#else
  (void)data;
  (void)bytes;
#endif
}

void prefault_pages(void* data, std::size_t bytes, int threads) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  constexpr std::uintptr_t kPage = 4096, kHuge = std::uintptr_t{2} << 20;
  constexpr std::size_t kBytesPerThread = std::size_t{4} << 20;  // below this a thread costs more than it saves
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kPage - 1) & ~(kPage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kPage - 1);
  if (!data || last <= first) return;
  std::size_t t = threads > 0 ? static_cast<std::size_t>(threads) : std::max(1u, std::thread::hardware_concurrency());
  t = std::max<std::size_t>(1, std::min(t, (last - first) / kBytesPerThread));
  if (t <= 1) return;  // one thread gains nothing over faulting on first use
  // Ranges cut at huge-page boundaries: each huge page is faulted by one thread.
  auto cut = [&](std::size_t k) {
    if (k == 0) return first;
    if (k == t) return last;
    const std::uintptr_t c = (first + (last - first) / t * k) & ~(kHuge - 1);
    return std::max(first, c);
  };
  auto populate = [&](std::size_t k) {
    const std::uintptr_t b = cut(k), e = cut(k + 1);
    if (e > b) madvise(reinterpret_cast<void*>(b), e - b, MADV_POPULATE_WRITE);  // a hint: failure only costs speed
  };
  std::vector<std::thread> pool;
  pool.reserve(t - 1);
  for (std::size_t k = 1; k < t; ++k) pool.emplace_back(populate, k);
  populate(0);
  for (std::thread& th : pool) th.join();
#else
  (void)data;
  (void)bytes;
  (void)threads;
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
