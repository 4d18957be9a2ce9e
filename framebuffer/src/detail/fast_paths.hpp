// The row kernels behind convert()'s fast paths, written once with Highway
// for every SIMD target (simd_targets.hpp); on every target each writes the
// bytes the general path writes (tested on every target the machine has).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/pixel_format.hpp"
#include "detail/simd_targets.hpp"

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
                           const KernelParams& params);

struct FastPath {
  std::string name;  // "rgb888-bgr888/avx3": the formats and the target
  RowKernel kernel = nullptr;
  KernelParams params;
};

// The fast path for a pair of formats (same RGB space, no palette), if there
// is one, at the best target `level` allows (simd_target_for), or at `target`.
std::optional<FastPath> find_fast_path(const PixelFormat& src, const PixelFormat& dst,
                                       SimdLevel level);
std::optional<FastPath> find_fast_path(const PixelFormat& src, const PixelFormat& dst,
                                       const SimdTarget& target);

}  // namespace colourconv::fb::detail
