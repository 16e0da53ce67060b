#pragma once
// A fixed-size array of trivially copyable values in memory that asks the
// kernel for transparent huge pages (Linux, madvise mode): a ring table of
// 10^6 quads is 64 MB, and faulting it in 4 KB pages costs more than
// filling it. Elsewhere (or if refused) it is plain memory. Not zeroed.

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace quadsplit::detail {

template <class T>
class HugePageArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

 public:
  HugePageArray() = default;
  explicit HugePageArray(std::size_t n) : size_(n) {
    if (n == 0) return;
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    // Huge-page alignment only where a huge page is worth it; aligned_alloc
    // needs the size to be a multiple of the alignment.
    const std::size_t raw = n * sizeof(T);
    const std::size_t align = raw >= kHuge ? kHuge : alignof(std::max_align_t);
    const std::size_t bytes = (raw + align - 1) / align * align;
    void* p = std::aligned_alloc(align, bytes);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= kHuge) madvise(p, bytes, MADV_HUGEPAGE);  // a hint: failure only costs speed
#endif
    data_.reset(static_cast<T*>(p));
  }
  T& operator[](std::size_t i) { return data_.get()[i]; }
  const T& operator[](std::size_t i) const { return data_.get()[i]; }
  std::size_t size() const { return size_; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> data_;
  std::size_t size_ = 0;
};

}  // namespace quadsplit::detail
