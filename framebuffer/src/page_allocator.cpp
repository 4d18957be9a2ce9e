#include "colourconv/fb/page_allocator.hpp"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace colourconv::fb::detail {

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;

constexpr std::size_t rounded_up(std::size_t bytes) noexcept {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}
}  // namespace

void* allocate_pixel_bytes(std::size_t bytes) {
  if (bytes < kHugePage) return ::operator new(bytes);
  if (bytes > static_cast<std::size_t>(-1) - kHugePage) throw std::bad_alloc();
  // aligned_alloc wants a multiple of the alignment; the rounding is
  // address space, and only the pages touched are ever given memory.
  void* p = std::aligned_alloc(kHugePage, rounded_up(bytes));
  if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Advice only: where it is refused (no THP), the pages are small ones.
  (void)madvise(p, rounded_up(bytes), MADV_HUGEPAGE);
#endif
  return p;
}

void deallocate_pixel_bytes(void* p, std::size_t bytes) noexcept {
  if (bytes < kHugePage)
    ::operator delete(p);
  else
    std::free(p);
}

}  // namespace colourconv::fb::detail
