#pragma once
// A fixed-size array of trivially copyable values in memory that asks the
// kernel for transparent huge pages (Linux, madvise mode): a ring table of
// 10^6 quads is 64 MB, and faulting it in 4 KB pages costs more than
// filling it. Elsewhere (or if refused) it is plain memory. Not zeroed.
//
// Blocks of a huge page and more are recycled (huge_page_pool below): a
// freed block is kept and handed to the next array that fits in it, so a
// 10^6-quad run's scratch arrays (the mapped patch's grid, the sweeps'
// queues, the optimiser's marks) reuse pages already faulted in instead of
// having the kernel zero fresh ones (on the virtual machines we measured,
// fresh pages cost more than the work done in them).

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <new>
#include <type_traits>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace quadsplit::detail {

namespace huge_page_pool {

inline constexpr std::size_t kHuge = std::size_t{2} << 20;
/// Most bytes kept in free blocks: beyond it a freed block goes back to the system.
inline constexpr std::size_t kMaxPooledBytes = std::size_t{128} << 20;
/// A block serves a request of at least 1/kMaxWaste of its size.
inline constexpr std::size_t kMaxWaste = 8;

struct Block {
  void* p;
  std::size_t bytes;
};
struct Pool {
  std::mutex mutex;
  std::vector<Block> blocks;
  std::size_t bytes = 0;
  Pool() = default;
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;
  ~Pool() {  // at exit: the blocks still kept are freed, not leaked
    for (const Block& b : blocks) std::free(b.p);
  }
};
inline Pool& pool() {
  static Pool p;
  return p;
}

/// The smallest free block of at least `bytes` (a multiple of kHuge), or nullptr.
inline void* take(std::size_t bytes, std::size_t& got) {
  Pool& p = pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  std::size_t best = p.blocks.size();
  for (std::size_t i = 0; i < p.blocks.size(); ++i)
    if (p.blocks[i].bytes >= bytes && p.blocks[i].bytes / kMaxWaste <= bytes &&
        (best == p.blocks.size() || p.blocks[i].bytes < p.blocks[best].bytes))
      best = i;
  if (best == p.blocks.size()) return nullptr;
  const Block b = p.blocks[best];
  p.blocks.erase(p.blocks.begin() + static_cast<std::ptrdiff_t>(best));
  p.bytes -= b.bytes;
  got = b.bytes;
  return b.p;
}

/// Keeps a freed block for reuse, or frees it if the pool is full.
inline void give(void* block, std::size_t bytes) {
  if (!block) return;
  if (bytes >= kHuge) {
    Pool& p = pool();
    std::lock_guard<std::mutex> lock(p.mutex);
    if (p.bytes + bytes <= kMaxPooledBytes) {
      p.blocks.push_back({block, bytes});
      p.bytes += bytes;
      return;
    }
  }
  std::free(block);
}

/// Frees every kept block (the end of a run's scratch arrays: the memory
/// then goes back before the next stage's peak).
inline void release() {
  std::vector<Block> blocks;
  {
    Pool& p = pool();
    std::lock_guard<std::mutex> lock(p.mutex);
    blocks.swap(p.blocks);
    p.bytes = 0;
  }
  for (const Block& b : blocks) std::free(b.p);
}

}  // namespace huge_page_pool

template <class T>
class HugePageArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

 public:
  HugePageArray() = default;
  explicit HugePageArray(std::size_t n) : size_(n) {
    if (n == 0) return;
    using huge_page_pool::kHuge;
    // Huge-page alignment only where a huge page is worth it; aligned_alloc
    // needs the size to be a multiple of the alignment.
    const std::size_t raw = n * sizeof(T);
    const std::size_t align = raw >= kHuge ? kHuge : alignof(std::max_align_t);
    std::size_t bytes = (raw + align - 1) / align * align;
    void* p = bytes >= kHuge ? huge_page_pool::take(bytes, bytes) : nullptr;
    if (!p) {
      p = std::aligned_alloc(align, bytes);
      if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
      if (bytes >= kHuge) madvise(p, bytes, MADV_HUGEPAGE);  // a hint: failure only costs speed
#endif
    }
    data_ = std::unique_ptr<T, Free>(static_cast<T*>(p), Free{bytes});
  }
  T& operator[](std::size_t i) { return data_.get()[i]; }
  const T& operator[](std::size_t i) const { return data_.get()[i]; }
  std::size_t size() const { return size_; }

 private:
  struct Free {
    std::size_t bytes = 0;
    void operator()(T* p) const { huge_page_pool::give(p, bytes); }
  };
  std::unique_ptr<T, Free> data_;
  std::size_t size_ = 0;
};

}  // namespace quadsplit::detail
