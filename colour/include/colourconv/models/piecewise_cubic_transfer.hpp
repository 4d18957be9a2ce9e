// PiecewiseCubicTransfer: one direction of a transfer function evaluated in
// float without pow, for the float pixel paths.
//
// |x| from 2⁻³⁰ to 16 is cut into 2^m segments an octave (m ≥ 4, Table),
// indexed by the float's exponent and top m mantissa bits, so finding the
// segment is a shift. On each the curve is the cubic through it at the four
// Chebyshev nodes, fitted in double, its coefficients rounded to float and
// the constant kept as a float pair (hi + lo), so that the one rounding
// that matters is the last add:
//   f(x) ≈ c₀ + (c₀' + t·(c₁ + t·(c₂ + t·c₃))),  x = 2ᵉ·(1 + (j + ½ + t)/2ᵐ),
// with t ∈ [−½, ½) read exactly from the mantissa. Interpolation's error on
// a segment of relative half-width h = 2⁻ᵐ⁻¹ is |f⁗|·(xh)⁴/(2³·4!): for
// x^2.4 and m = 4, f⁗ = 0.81 x^−1.6 gives 4·10⁻⁹ of the value, far below
// float's 2⁻²⁴, so the result is the double curve's to about half a float
// ulp plus the rounding of the product. Every float of the domain is tested
// within 2·10⁻⁷ relative of the double function, for each curve and both
// directions: the largest is 1.24·10⁻⁷, PQ's EOTF near its foot, and below
// 9·10⁻⁸ for every other curve.
//
// A segment whose cubic misses 10⁻⁷ at 33 probes (one holding a curve's
// breakpoint: sRGB's 0.04045, HLG's 1/12, …) or whose values leave 2⁻¹⁰⁰
// to 2¹²⁷ (a power of 10 deep in the dark) is marked (c₁ = NaN). Such a
// segment, 0, NaN, ±Inf and |x| outside the domain go to the double
// function, so every input gets float(f(x)) or is within 2·10⁻⁷ of f(x). m
// is the least from 4 to 7 that leaves at most kMarkedAllowed segments from
// 2⁻¹² to 1 marked for their fit (16 serve every named curve but PQ's EOTF
// and HLG's inverse, which take 64 and 32; a power of 10 takes 128).
// Negative x is mirrored, as TransferFunction does (f(−x) = −f(x)).
//
// The tables are built once per curve and direction (11 KiB at m = 4) and
// shared.
#pragma once

#include <bit>
#include <cstdint>
#include <memory>
#include <vector>

#include "colourconv/models/transfer.hpp"

namespace colourconv {

class PiecewiseCubicTransfer {
 public:
  static constexpr int kLowestExponent = -30, kHighestExponent = 4;  // |x| ∈ [2⁻³⁰, 2⁴)
  static constexpr std::uint32_t kLowestBits = std::uint32_t(127 + kLowestExponent) << 23;

  // The identity (a linear curve) until assigned.
  PiecewiseCubicTransfer() = default;
  static PiecewiseCubicTransfer encoding(const TransferFunction& curve);
  static PiecewiseCubicTransfer decoding(const TransferFunction& curve);

  bool is_identity() const noexcept { return !table_; }

  float operator()(float x) const noexcept {
    if (!table_) return x;
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    const std::uint32_t magnitude = bits & 0x7FFFFFFFu;
    const std::uint32_t s = (magnitude - kLowestBits) >> table_->shift;
    if (s < table_->segments) {
      const float y = evaluate(*table_, s, magnitude);
      if (y == y)
        return std::bit_cast<float>(std::bit_cast<std::uint32_t>(y) | (bits & 0x80000000u));
    }
    return exact(x);
  }

  // The coefficients, `segments` of each, for vector kernels that compute
  // what operator() computes: c0 + (c0lo + t·(c1 + t·(c2 + t·c3))).
  struct Table {
    int segments_per_octave_log2 = 4;
    std::uint32_t shift = 19;  // 23 − m: the segment is (bits − kLowestBits) >> shift
    std::uint32_t segments = 0;
    std::vector<float> c0, c0lo, c1, c2, c3;
  };
  static constexpr int kMarkedAllowed = 4;
  const Table* table() const noexcept { return table_.get(); }

  // The double curve on x, as a float: what a marked segment gives.
  float exact(float x) const noexcept;

  // t ∈ [−½, ½): the position of |x| (as bits) in its segment, exactly.
  static float position(const Table& c, std::uint32_t magnitude) noexcept {
    const std::uint32_t low = magnitude & ((1u << c.shift) - 1);
    return std::bit_cast<float>((low << c.segments_per_octave_log2) | 0x3F800000u) - 1.5f;
  }
  // Segment s's cubic at t, in float: what every value of the segment gets,
  // and what the builder's probes check.
  static float cubic(const Table& c, std::uint32_t s, float t) noexcept {
    return c.c0[s] + (c.c0lo[s] + t * (c.c1[s] + t * (c.c2[s] + t * c.c3[s])));
  }
  static float evaluate(const Table& c, std::uint32_t s, std::uint32_t magnitude) noexcept {
    return cubic(c, s, position(c, magnitude));
  }

 private:
  PiecewiseCubicTransfer(const TransferFunction& curve, bool encode);
  TransferFunction curve_;
  bool encode_ = true;
  std::shared_ptr<const Table> table_;
};

}  // namespace colourconv
