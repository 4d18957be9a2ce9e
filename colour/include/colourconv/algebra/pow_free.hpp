// pow_free: x^y, 2^y, log₂ x, e^y and ln x in double without the C
// library's calls, inline, for the pixel loops that evaluate transfer
// functions (TransferFunction::encode_pow_free): a few dozen multiplies and
// adds with no table, which a compiler can interleave across samples.
//
// Method: x = 2^e·m with m ∈ [√½, √2) from the bits; ln m = 2·atanh(s),
// s = (m − 1)/(m + 1) (|s| ≤ 0.1716), by its odd series to s²¹ (the first
// term left out is below 2⁻⁵⁸ of the sum); 2^y = 2^n·e^(f·ln 2) with n the
// nearest integer and |f| ≤ ½, e^t by its Taylor series to t¹³ (the
// remainder below 2⁻⁵⁷ for |t| ≤ ln2/2); the power as 2^(y·log₂ x).
// Accuracy, measured against the C library over dense samples
// (tests/colour/algebra/pow_free_test.cpp): log₂ within 2⁻⁵¹ absolute plus
// 2⁻⁵² relative; 2^y within 2⁻⁵⁰ relative; x^y within 2⁻⁴⁴ relative where
// |y·log₂ x| ≤ 128 — the error of y·log₂ x grows with its size — some 2²⁰
// times finer than the float pixels the transforms write (2⁻²⁴).
// Outside the normal doubles (0, subnormals, ±Inf, NaN, negative x) and for
// 2^y outside ±1022, each is the C library's function, so every special
// value behaves as the standard says.
//
// Example: fast_pow(0.5, 2.4) = 0.18946457081379978 (std::pow gives the same
// to 1 ulp).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace colourconv {

namespace detail {
inline constexpr std::uint64_t kExponentMask = 0x7FF0'0000'0000'0000u;
inline constexpr std::uint64_t kMantissaMask = 0x000F'FFFF'FFFF'FFFFu;
inline constexpr double kLn2 = 0.69314718055994530942;
inline constexpr double kLog2e = 1.44269504088896340736;
inline constexpr double kSqrt2 = 1.41421356237309504880;

// ln m for m ∈ [√½, √2).
inline double ln_near_one(double m) noexcept {
  const double s = (m - 1) / (m + 1), z = s * s;
  double p = 1.0 / 21;
  p = p * z + 1.0 / 19;
  p = p * z + 1.0 / 17;
  p = p * z + 1.0 / 15;
  p = p * z + 1.0 / 13;
  p = p * z + 1.0 / 11;
  p = p * z + 1.0 / 9;
  p = p * z + 1.0 / 7;
  p = p * z + 1.0 / 5;
  p = p * z + 1.0 / 3;
  p = p * z + 1;
  return 2 * s * p;
}

// e^t for |t| ≤ ln2/2.
inline double exp_near_zero(double t) noexcept {
  double p = 1.0 / 6227020800;  // 1/13!
  p = p * t + 1.0 / 479001600;
  p = p * t + 1.0 / 39916800;
  p = p * t + 1.0 / 3628800;
  p = p * t + 1.0 / 362880;
  p = p * t + 1.0 / 40320;
  p = p * t + 1.0 / 5040;
  p = p * t + 1.0 / 720;
  p = p * t + 1.0 / 120;
  p = p * t + 1.0 / 24;
  p = p * t + 1.0 / 6;
  p = p * t + 0.5;
  p = p * t + 1;
  return p * t + 1;
}

// Whether x is a positive normal double.
inline bool positive_normal(double x) noexcept {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  return (bits >> 63) == 0 && (bits & kExponentMask) != 0 &&
         (bits & kExponentMask) != kExponentMask;
}
}  // namespace detail

inline double fast_log2(double x) noexcept {
  if (!detail::positive_normal(x)) return std::log2(x);
  const auto bits = std::bit_cast<std::uint64_t>(x);
  int e = static_cast<int>(bits >> 52) - 1023;
  double m = std::bit_cast<double>((bits & detail::kMantissaMask) | 0x3FF0'0000'0000'0000u);
  if (m > detail::kSqrt2) m *= 0.5, ++e;
  return e + detail::ln_near_one(m) * detail::kLog2e;
}

inline double fast_exp2(double y) noexcept {
  if (!(y > -1022 && y < 1022)) return std::exp2(y);  // also NaN
  // The nearest integer by the 1.5·2⁵² shift (exact for |y| < 2⁵¹).
  constexpr double kShift = 0x1.8p52;
  const double shifted = y + kShift;
  const double n = shifted - kShift;
  const auto scale =
      std::bit_cast<double>(static_cast<std::uint64_t>(static_cast<std::int64_t>(n) + 1023) << 52);
  return detail::exp_near_zero((y - n) * detail::kLn2) * scale;
}

inline double fast_pow(double x, double y) noexcept {
  if (!detail::positive_normal(x)) return std::pow(x, y);
  return fast_exp2(y * fast_log2(x));
}

inline double fast_log(double x) noexcept {
  return detail::positive_normal(x) ? fast_log2(x) * detail::kLn2 : std::log(x);
}

inline double fast_exp(double y) noexcept {
  return fast_exp2(y * detail::kLog2e);
}

}  // namespace colourconv
