#include "colourconv/conversion/code_thresholds.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace colourconv {
namespace {

// transform.hpp's rule for an encoded value as an 8-bit code.
int code_of(const TransferFunction& encoding, double linear) noexcept {
  const double e = encoding.encode(linear);
  if (!(e > 0)) return 0;
  if (e >= 1) return 255;
  return static_cast<int>(std::lround(e * 255));
}

// #{k : T_k < x}.
std::uint32_t codes_below(const std::array<double, 255>& t, double x) noexcept {
  return static_cast<std::uint32_t>(std::lower_bound(t.begin(), t.end(), x) - t.begin());
}

}  // namespace

std::optional<CodeThresholds> CodeThresholds::make(const TransferFunction& encoding) {
  if (code_of(encoding, 0) != 0 || code_of(encoding, 1) != 255) return {};
  CodeThresholds t;
  std::array<double, 255> T{};
  // Bisection over the bit patterns of non-negative doubles, which order as
  // the values do: T_k is the last double of code ≤ k.
  std::uint64_t low = 0;
  const std::uint64_t one = std::bit_cast<std::uint64_t>(1.0);
  for (int k = 0; k < 255; ++k) {
    std::uint64_t high = one;
    while (high - low > 1) {
      const std::uint64_t mid = low + (high - low) / 2;
      (code_of(encoding, std::bit_cast<double>(mid)) <= k ? low : high) = mid;
    }
    T[static_cast<std::size_t>(k)] = std::bit_cast<double>(low);
  }
  if (!std::is_sorted(T.begin(), T.end()) || !(T[0] > 0)) return {};

  // The first cell's start: a power of two at most T₀/2, no smaller than 2⁻⁴⁰.
  const int first_exponent = std::max(-40, static_cast<int>(std::floor(std::log2(T[0] / 2))));
  t.first_ = std::ldexp(1.0f, first_exponent);
  t.first_bits_ = std::bit_cast<std::uint32_t>(t.first_);
  // The fixed-point threshold of cell 0 is off by at most first·2⁻²² for
  // values below `first` (transform.cpp states the whole bound).
  t.floor_noise_ = std::ldexp(t.first_, -21);
  t.lowest_ = static_cast<float>(T[0] * (1 - 0x1p-22));
  t.highest_ = static_cast<float>(T[254] * (1 + 0x1p-22));
  const std::uint32_t octaves = static_cast<std::uint32_t>(-first_exponent);

  // The cells at 2^m per octave, for the smallest m that leaves none
  // undecided (else 10).
  for (int m = 6; m <= 10; ++m) {
    const int shift = 23 - m;
    const double margin = std::ldexp(1.0, -m - 3);
    const std::uint32_t count = octaves << m;
    std::vector<std::uint32_t> cells(count);
    std::size_t undecided = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
      const double a = std::bit_cast<float>(t.first_bits_ + (i << shift));
      const double b =
          i + 1 < count ? std::bit_cast<float>(t.first_bits_ + ((i + 1) << shift)) : 1.0;
      const double low_end = i == 0 ? 0.0 : a, window = a * margin;
      const std::uint32_t c = codes_below(T, low_end - window);
      std::uint32_t word = c << kCodeShift;
      if (c < 255) {
        const bool second = c + 1 < 255 && T[c + 1] <= b + window;
        if (second) {
          word |= kUndecided;
          ++undecided;
        }
        const double f = std::round(T[c] / a * 0x1p22);
        word |= f >= kFractionMask ? kFractionMask : static_cast<std::uint32_t>(f);
      } else {
        word |= kFractionMask;  // no code above: never reached
      }
      cells[i] = word;
    }
    if (undecided == 0 || m == 10) {
      t.shift_ = shift;
      t.margin_ = static_cast<float>(margin);
      t.last_cell_ = count - 1;
      t.cells_ = std::move(cells);
      t.undecided_ = undecided;
      return t;
    }
  }
  return {};  // not reached: m = 10 returns
}

}  // namespace colourconv
