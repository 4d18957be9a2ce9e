// The row kernels behind composite()'s fast path: src-over of a row of
// RGBA8888 or BGRA8888 pixels, straight or pre-multiplied, onto a row of the
// same channel order — pre-multiplied or opaque (RGB888, BGR888) in 8-bit
// arithmetic, straight-alpha in float lanes — written once with Highway for
// every SIMD target (simd_targets.hpp). Each writes the bytes the general
// path writes (tested on every target the machine has): onto pre-multiplied
// and opaque rows its 8-bit rule (premultiply exactly, then src-over); onto
// straight rows its float route, where the division of a pre-multiplied
// result by its alpha would magnify 8-bit rounding.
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
