// The row kernels behind composite()'s fast path: 8-bit src-over of a row of
// RGBA8888 or BGRA8888 pixels, straight or pre-multiplied, onto a row of the
// same channel order pre-multiplied (alpha the 4th byte) or opaque (RGB888,
// BGR888). Written once with Highway for every SIMD target
// (simd_targets.hpp); each writes the bytes of the general path's arithmetic
// pixel by pixel — premultiply exactly, then src-over (tested on every
// target the machine has). A straight-alpha background is not taken:
// composite() works on it in float, because the division of an 8-bit
// pre-multiplied result by its alpha would magnify the rounding.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/pixel_format.hpp"
#include "detail/simd_targets.hpp"

namespace colourconv::fb::detail {

// bg[x] = fg[x] over bg[x] for `width` pixels (bg's pixels of its format's
// size: 4 or 3 bytes).
using SrcOverKernel = void (*)(const std::byte* fg, std::byte* bg, std::size_t width);

struct SrcOverPath {
  std::string name;  // "src-over-rgba8888/avx2": the formats and the target
  SrcOverKernel kernel = nullptr;
};

// The kernel for these two formats at the best target `level` allows
// (simd_target_for), or at `target`, if the pair is one the fast path takes.
std::optional<SrcOverPath> find_src_over_kernel(const PixelFormat& fg, const PixelFormat& bg,
                                                SimdLevel level);
std::optional<SrcOverPath> find_src_over_kernel(const PixelFormat& fg, const PixelFormat& bg,
                                                const SimdTarget& target);

}  // namespace colourconv::fb::detail
