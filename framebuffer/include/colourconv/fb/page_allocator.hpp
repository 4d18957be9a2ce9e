// The allocator of pixel storage. Buffers of 2 MiB or more are placed on
// 2 MiB boundaries and advised for transparent huge pages (Linux's
// madvise(MADV_HUGEPAGE)), so that their first touch costs one page fault
// every 2 MiB rather than one every 4 KiB. On a virtual machine a 4 KiB
// fault measured 9 µs — writing a fresh 4 MiB image cost more in faults than
// decoding the PNG it came from — and a huge page a twentieth of that per
// byte. Smaller buffers, and systems without the advice, get operator new's
// memory. The memory of an allocation is not cleared, and a std::vector
// with this allocator does not clear what it resizes to either.
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace colourconv::fb {

namespace detail {
void* allocate_pixel_bytes(std::size_t bytes);
void deallocate_pixel_bytes(void* p, std::size_t bytes) noexcept;
}  // namespace detail

template <typename T>
struct PageAllocator {
  using value_type = T;
  PageAllocator() noexcept = default;
  template <typename U>
  PageAllocator(const PageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(detail::allocate_pixel_bytes(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    detail::deallocate_pixel_bytes(p, n * sizeof(T));
  }
  // A value-less construct default-initialises, so that resize() leaves the
  // bytes untouched: a decoder's image costs memory only as its rows are
  // written, and a file that claims more rows than it holds fails before
  // its size in pages is touched. (Image::make clears its storage itself.)
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  template <typename U>
  bool operator==(const PageAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace colourconv::fb
