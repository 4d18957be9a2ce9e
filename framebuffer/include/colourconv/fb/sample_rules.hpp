// The rounding rules between sample depths, one definition for the general
// conversion, the SIMD fast paths and the tests:
// - widening n → m bits (m > n) repeats the n-bit pattern (bit replication:
//   5-bit v → 8 bits is v << 3 | v >> 2), so 0 and full scale stay exact;
// - narrowing n → m bits is round(v·(2^m − 1)/(2^n − 1)), in integers; the
//   denominator is odd, so there is never a tie;
// - integer → float is v / (2^n − 1), one correctly rounded float division;
// - float → integer clamps to 0–1 (NaN → 0), then takes the nearest code,
//   as ⌊x·(2^m − 1) + ½⌋ in float.
#pragma once

#include <cstdint>

namespace colourconv::fb {

constexpr std::uint32_t max_code(int bits) noexcept {
  return bits >= 32 ? 0xFFFFFFFFu : (1u << bits) - 1;
}

constexpr std::uint32_t rescale_code(std::uint32_t v, int from_bits, int to_bits) noexcept {
  if (from_bits == to_bits) return v;
  if (to_bits > from_bits) {
    std::uint32_t r = 0;
    int filled = 0;
    while (filled < to_bits) r = (r << from_bits) | v, filled += from_bits;
    return r >> (filled - to_bits);
  }
  const std::uint64_t from_max = max_code(from_bits), to_max = max_code(to_bits);
  return static_cast<std::uint32_t>((2 * v * to_max + from_max) / (2 * from_max));
}

constexpr float code_to_float(std::uint32_t v, int bits) noexcept {
  return static_cast<float>(v) / static_cast<float>(max_code(bits));
}

constexpr std::uint32_t float_to_code(float f, int bits) noexcept {
  const float clamped_low = f > 0 ? f : 0.0f;  // NaN fails the test: 0
  const float x = clamped_low < 1 ? clamped_low : 1.0f;
  return static_cast<std::uint32_t>(x * static_cast<float>(max_code(bits)) + 0.5f);
}

}  // namespace colourconv::fb
