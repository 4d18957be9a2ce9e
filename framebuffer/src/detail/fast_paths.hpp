// The row kernels behind convert()'s fast paths. Each has a scalar loop (the
// reference the tests compare against) and AVX2 and AVX-512 versions selected
// at run time; all three write the bytes the general path writes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/pixel_format.hpp"

namespace colourconv::fb::detail {

inline constexpr std::uint8_t kOpaque = 0xFF;  // a destination byte that is always 0xFF

struct KernelParams {
  // Permutations: destination byte j of a pixel comes from source byte
  // source_byte[j] of the same pixel, or is 0xFF when that is kOpaque.
  // RGB565-like: source bytes of the high (5), middle (6) and low (5) fields.
  // 8-bit ↔ float: channels per pixel in source_byte[0].
  std::array<std::uint8_t, 4> source_byte{};
};

using RowKernel = void (*)(const std::byte* src, std::byte* dst, std::size_t width,
                           const KernelParams& params) noexcept;

struct FastPath {
  std::string name;  // "rgb888-bgr888/avx512"
  RowKernel kernel = nullptr;
  KernelParams params;
};

// The fast path for a pair of formats (same RGB space, no palette), if there
// is one, at the widest SIMD level ≤ `level` the CPU has.
std::optional<FastPath> find_fast_path(const PixelFormat& src, const PixelFormat& dst,
                                       SimdLevel level);

}  // namespace colourconv::fb::detail
