// IEEE 754 binary16 ("half") to and from binary32, in software so that every
// machine gives the same bits: widening is exact; narrowing rounds to nearest,
// ties to even, overflows to ±Inf, keeps NaN a (quiet) NaN and makes
// subnormals — what F16C's vcvtps2ph does with rounding mode 0.
#pragma once

#include <bit>
#include <cstdint>

namespace colourconv::fb {

constexpr float half_to_float(std::uint16_t h) noexcept {
  const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
  const std::uint32_t exponent = (h >> 10) & 0x1Fu, mantissa = h & 0x3FFu;
  std::uint32_t bits;
  if (exponent == 0x1F) {
    bits = sign | 0x7F800000u | (mantissa << 13);  // Inf, NaN (payload kept)
  } else if (exponent != 0) {
    bits = sign | ((exponent + 112) << 23) | (mantissa << 13);
  } else if (mantissa == 0) {
    bits = sign;
  } else {
    // Subnormal: normalise the mantissa.
    std::uint32_t e = 113, m = mantissa;
    while ((m & 0x400u) == 0) m <<= 1, --e;
    bits = sign | (e << 23) | ((m & 0x3FFu) << 13);
  }
  return std::bit_cast<float>(bits);
}

constexpr std::uint16_t float_to_half(float f) noexcept {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
  const std::uint16_t sign = static_cast<std::uint16_t>((bits >> 16) & 0x8000u);
  const std::uint32_t magnitude = bits & 0x7FFFFFFFu;
  if (magnitude >= 0x7F800000u) {  // Inf or NaN
    const std::uint32_t nan = magnitude > 0x7F800000u ? 0x200u | ((magnitude >> 13) & 0x3FFu) : 0;
    return static_cast<std::uint16_t>(sign | 0x7C00u | nan);
  }
  if (magnitude >= 0x477FF000u) return static_cast<std::uint16_t>(sign | 0x7C00u);  // rounds to Inf
  if (magnitude < 0x38800000u) {
    // Below the smallest normal half (2^-14): a subnormal, 2^-24 a step.
    if (magnitude < 0x33000000u) return sign;  // below half the smallest subnormal
    const std::uint32_t e = magnitude >> 23, m = (magnitude & 0x7FFFFFu) | 0x800000u;
    const std::uint32_t shift = 126 - e;  // 14 + (127 − e) − 1 … bits to drop
    const std::uint32_t kept = m >> shift, rest = m & ((1u << shift) - 1),
                        halfway = 1u << (shift - 1);
    const std::uint32_t rounded = kept + (rest > halfway || (rest == halfway && (kept & 1)));
    return static_cast<std::uint16_t>(sign | rounded);
  }
  // Normal: rebias the exponent, round the 13 dropped bits to nearest even;
  // a carry out of the mantissa correctly bumps the exponent.
  const std::uint32_t rebased = magnitude - 0x38000000u;
  const std::uint32_t kept = rebased >> 13, rest = rebased & 0x1FFFu;
  const std::uint32_t rounded = kept + (rest > 0x1000u || (rest == 0x1000u && (kept & 1)));
  return static_cast<std::uint16_t>(sign | rounded);
}

}  // namespace colourconv::fb
