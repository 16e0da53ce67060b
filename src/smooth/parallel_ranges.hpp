#pragma once
// Runs f over [0, n) split into contiguous chunks, one std::thread per chunk
// (the calling thread takes the first). The chunks depend on n and the
// thread count only, so a pass whose chunks write disjoint data gives the
// same result for every thread count.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>
#include <vector>

namespace quadsplit::detail {

/// Threads to use for `n` items: `threads` (0 = every core), but at most one
/// per `min_per_thread` items, at least 1.
inline std::size_t chunk_count(std::size_t n, int threads, std::size_t min_per_thread) {
  std::size_t t = threads > 0 ? static_cast<std::size_t>(threads) : std::max(1u, std::thread::hardware_concurrency());
  return std::max<std::size_t>(1, std::min(t, n / std::max<std::size_t>(1, min_per_thread)));
}

/// Calls f(begin, end, chunk) for `chunks` contiguous ranges covering [0, n)
/// (chunk k is [n k / chunks, n (k+1) / chunks)), in parallel when chunks > 1.
template <class F>
void for_chunks(std::size_t n, std::size_t chunks, F&& f) {
  if (chunks <= 1) {
    f(std::size_t{0}, n, std::size_t{0});
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(chunks - 1);
  for (std::size_t k = 1; k < chunks; ++k) pool.emplace_back([&f, n, chunks, k] { f(n * k / chunks, n * (k + 1) / chunks, k); });
  f(std::size_t{0}, n / chunks, std::size_t{0});
  for (std::thread& th : pool) th.join();
}

/// for_chunks with chunk_count(n, threads, min_per_thread) chunks.
template <class F>
void parallel_ranges(std::size_t n, int threads, std::size_t min_per_thread, F&& f) {
  for_chunks(n, chunk_count(n, threads, min_per_thread), f);
}

/// Calls f(item, worker) for every item of [0, n), `workers` threads taking
/// the next item as they finish one (for items of uneven cost). Which
/// worker runs an item varies from run to run: only for items that write
/// disjoint data and per-worker sums.
template <class F>
void for_each_item(std::size_t n, std::size_t workers, F&& f) {
  if (workers <= 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i, std::size_t{0});
    return;
  }
  std::atomic<std::size_t> next{0};
  for_chunks(workers, workers, [&](std::size_t, std::size_t, std::size_t worker) {
    for (std::size_t i = next.fetch_add(1); i < n; i = next.fetch_add(1)) f(i, worker);
  });
}

/// The order in which for_each_item's workers take the blocks of a sweep:
/// the blocks that took longest in the previous sweep first (the first in
/// block order), so that no long block is left to one worker at the end
/// while the other waits. (Sweeps after the first move the few nodes near
/// what moved before, often in a few blocks of the highest node ids, which
/// came last.) The blocks are independent, so the order changes the time
/// only, never the result.
class BlockSchedule {
 public:
  explicit BlockSchedule(std::size_t blocks) : order_(blocks), seconds_(blocks, 0.0) {
    for (std::size_t b = 0; b < blocks; ++b) order_[b] = b;
  }
  /// Calls f(block, worker) for every block, on chunk_count(blocks, threads, 1) workers.
  template <class F>
  void run(int threads, F&& f) {
    const std::size_t n = order_.size();
    const std::size_t workers = chunk_count(n, threads, 1);
    if (workers <= 1) {
      for (std::size_t b = 0; b < n; ++b) f(b, std::size_t{0});
      return;
    }
    for_each_item(n, workers, [&](std::size_t i, std::size_t worker) {
      const std::size_t b = order_[i];
      const auto t0 = std::chrono::steady_clock::now();
      f(b, worker);
      seconds_[b] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    });
    std::stable_sort(order_.begin(), order_.end(), [&](std::size_t x, std::size_t y) { return seconds_[x] > seconds_[y]; });
  }

 private:
  std::vector<std::size_t> order_;
  std::vector<double> seconds_;
};

}  // namespace quadsplit::detail
