// The CLI's global operator new: blocks of 4 MiB and more are aligned to
// 2 MiB and offered to the kernel as transparent huge pages (madvise mode).
//
// Why: a 10^6-quad run touches about 170 MB of fresh memory, and on the
// virtual machines we measured, faulting it in 4 KiB pages (one trap each)
// costs a fifth of the whole run. With 2 MiB pages the same memory needs
// 512 times fewer faults. Only the command-line program does this; the
// library leaves allocation to its user (who can do the same, or run with
// GLIBC_TUNABLES=glibc.malloc.hugetlb=1). Not built under the sanitizers,
// which bring their own operator new.
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kHugeFrom = std::size_t{4} << 20;

void* allocate(std::size_t bytes) noexcept {
  if (bytes == 0) bytes = 1;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= kHugeFrom) {
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    if (void* p = std::aligned_alloc(kHugePage, rounded)) {
      madvise(p, rounded, MADV_HUGEPAGE);  // a hint: if refused, plain pages
      return p;
    }
    return nullptr;
  }
#endif
  return std::malloc(bytes);
}

void* allocate_or_throw(std::size_t bytes) {
  for (;;) {
    if (void* p = allocate(bytes)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t bytes) { return allocate_or_throw(bytes); }
void* operator new[](std::size_t bytes) { return allocate_or_throw(bytes); }
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept { return allocate(bytes); }
void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept { return allocate(bytes); }
// aligned_alloc and malloc blocks are both released by free.
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
