// The row kernels behind composite()'s fast path: every Porter–Duff
// operator and `plus` on a row of RGBA8888 or BGRA8888 pixels, straight or
// pre-multiplied, onto a row of the same channel order — pre-multiplied in
// 8-bit arithmetic, straight-alpha in float lanes, and opaque (RGB888,
// BGR888) for the operators whose result stays opaque there — written once
// with Highway for every SIMD target (simd_targets.hpp). Each writes the
// bytes the general path writes (tested on every target the machine has,
// every operator): onto pre-multiplied and opaque rows its 8-bit rule
// (premultiply exactly, then round((c_A·F_A + c_B·F_B)/255) once); onto
// straight rows its float route, where the division of a pre-multiplied
// result by its alpha would magnify 8-bit rounding.
//
// The factors of composite.hpp's table are each F = k₀ + k₁·α with (k₀, k₁)
// one of (0, 0), (1, 0), (0, 1), (1, −1), so one kernel serves every
// operator: in float 1 + 0·α is exactly 1, α exactly α and 1 + (−α)
// exactly 1 − α, the factor_value() the general path uses.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "colourconv/fb/composite.hpp"
#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/pixel_format.hpp"
#include "detail/simd_targets.hpp"

namespace colourconv::fb::detail {

// An operator's factors as k₀ + k₁·α (F_A over α_B, F_B over α_A).
struct CompositeFactors {
  CompositeOperator op = CompositeOperator::SrcOver;
  int a_constant = 1, a_slope = 0;   // F_A = a_constant + a_slope·α_B
  int b_constant = 1, b_slope = -1;  // F_B = b_constant + b_slope·α_A
  bool plus = false;                 // the sum clamped to 1 (255)
};
constexpr CompositeFactors composite_factors(CompositeOperator op) noexcept {
  const PorterDuff& p = porter_duff(op);
  const auto split = [](Factor f, int& constant, int& slope) {
    constant = f == Factor::One || f == Factor::OneMinusAlphaA || f == Factor::OneMinusAlphaB;
    slope = f == Factor::AlphaA || f == Factor::AlphaB                   ? 1
            : f == Factor::OneMinusAlphaA || f == Factor::OneMinusAlphaB ? -1
                                                                         : 0;
  };
  CompositeFactors c;
  c.op = op;
  split(p.fa, c.a_constant, c.a_slope);
  split(p.fb, c.b_constant, c.b_slope);
  c.plus = op == CompositeOperator::Plus;
  return c;
}

// bg[x] = fg[x] op bg[x] for `width` pixels (bg's pixels of its format's
// size: 4 or 3 bytes).
using CompositeKernel = void (*)(const std::byte* fg, std::byte* bg, std::size_t width,
                                 const CompositeFactors& factors);

struct CompositePath {
  std::string name;  // "src-over-rgba8888/avx2": the operator, the formats, the target
  CompositeKernel kernel = nullptr;
  CompositeFactors factors;
  void operator()(const std::byte* fg, std::byte* bg, std::size_t width) const noexcept {
    kernel(fg, bg, width, factors);
  }
};

// The kernel for `op` and these two formats at the best target `level`
// allows (simd_target_for), or at `target`, if the fast path takes them.
std::optional<CompositePath> find_composite_kernel(CompositeOperator op, const PixelFormat& fg,
                                                   const PixelFormat& bg, SimdLevel level);
std::optional<CompositePath> find_composite_kernel(CompositeOperator op, const PixelFormat& fg,
                                                   const PixelFormat& bg, const SimdTarget& target);

}  // namespace colourconv::fb::detail
