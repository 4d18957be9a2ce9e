// CodeThresholds: the 8-bit code of a linear-light value under a transfer
// function, decided exactly from a float approximation of the value.
//
// The code of a linear value V is round(255·encode(V)) (transform.hpp's
// rule: clamped, ties away from zero), a step function of V that changes at
// 255 thresholds T₀ < … < T₂₅₄ — T_k the largest double whose code is k, so
// that code(V) = #{k : T_k < V}. They are found by bisection over the
// doubles with the transfer function itself, so they are the double path's
// own, not an inverse formula's.
//
// A pixel kernel has a float v and a bound `noise` on |v − V|. The float
// line from `first` (a power of two at most T₀/2) to 1 is cut into cells of
// 2^m per octave, indexed by the float's bits, (bits(v) − bits(first)) >>
// (23 − m); values below `first` fall in cell 0. Each cell [a, b) has a
// window, [a − w, b + w] with w = a·2⁻ᵐ⁻³ (an eighth of its width), and m is
// chosen so that at most one threshold lies in the window; the cell stores
// the code c of the values below the window and that one threshold T as a
// 32-bit word: c in the top 8 bits, a flag bit, and T/a in 23 bits of fixed
// point (T = a·f·2⁻²², so T ∈ [0, 2a); a threshold farther up is stored as
// the largest such f, which no value in the cell reaches). Then
//   code = c + (v ≥ T), exact unless |v − T| ≤ noise or noise > w,
// where the caller falls back to the double path — unless the whole interval
// v ± noise lies below T₀ or above T₂₅₄ (code 0 or 255 whatever the cell:
// colours out of the target's gamut, clamped, with a large noise). A window
// in proportion to the cell, not one noise bound for every value, keeps dark
// colours (whose noise is as small as they are) decided by the cells even
// where the codes are denser than the noise of bright ones. A cell that
// holds two thresholds whatever m (only for curves steeper than any colour
// space's, such as a 0.1 power at white) has the flag set: always the
// fallback. The tests check every 8-bit input of the common spaces against
// the double path.
#pragma once

#include <bit>
#include <cstdint>
#include <optional>
#include <vector>

#include "colourconv/models/transfer.hpp"

namespace colourconv {

class CodeThresholds {
 public:
  // Cell words: the code, the always-fall-back flag, the fixed-point T/a.
  static constexpr int kCodeShift = 24;
  static constexpr std::uint32_t kUndecided = 1u << 23;
  static constexpr std::uint32_t kFractionMask = kUndecided - 1;
  static constexpr float kFractionUnit = 0x1p-22f;  // T = a·f·2⁻²²

  // The thresholds of `encoding`; nullopt when the curve does not map 0 and
  // 1 to codes 0 and 255 monotonically.
  static std::optional<CodeThresholds> make(const TransferFunction& encoding);

  struct Decision {
    std::uint32_t code;
    bool near;  // within `noise` of a threshold, or an undecided cell: ask the double path
  };
  // The code of v ∈ [0, 1] (already clamped) whose error is at most `noise`.
  Decision decide(float v, float noise) const noexcept {
    const std::uint32_t i = cell(v);
    const std::uint32_t w = cells_[i];
    const float a = std::bit_cast<float>(first_bits_ + (i << shift_));
    const float t = a * (static_cast<float>(w & kFractionMask) * kFractionUnit);
    const float distance = v < t ? t - v : v - t;
    const float bound = noise + floor_noise_;
    const bool clear = v + bound < lowest_ || v - bound > highest_;
    return {(w >> kCodeShift) + (v >= t ? 1u : 0u),
            (w & kUndecided) != 0 || (!clear && (distance <= bound || bound > a * margin_))};
  }
  std::uint32_t cell(float v) const noexcept {
    const float key = v > first_ ? v : first_;
    const std::uint32_t i = (std::bit_cast<std::uint32_t>(key) - first_bits_) >> shift_;
    return i < last_cell_ ? i : last_cell_;
  }

  // The layout, for vector kernels that compute decide() themselves.
  float first() const noexcept { return first_; }
  std::uint32_t first_bits() const noexcept { return first_bits_; }
  int shift() const noexcept { return shift_; }
  float margin() const noexcept { return margin_; }  // 2⁻ᵐ⁻³: the window is a·margin
  std::uint32_t last_cell() const noexcept { return last_cell_; }
  const std::uint32_t* cells() const noexcept { return cells_.data(); }
  std::size_t cell_count() const noexcept { return cells_.size(); }
  // The absolute noise decide() adds for the fixed-point threshold of the
  // cell below `first` (whose values may lie below a).
  float floor_noise() const noexcept { return floor_noise_; }
  // T₀ and T₂₅₄ as floats moved 2⁻²² outward: v + noise below the first, or
  // v − noise above the second, decides code 0 or 255 (rounding included).
  float lowest() const noexcept { return lowest_; }
  float highest() const noexcept { return highest_; }
  std::size_t undecided_cells() const noexcept { return undecided_; }

 private:
  CodeThresholds() = default;
  float first_ = 0;
  std::uint32_t first_bits_ = 0;
  int shift_ = 0;
  float margin_ = 0;
  std::uint32_t last_cell_ = 0;
  float floor_noise_ = 0;
  float lowest_ = 0, highest_ = 0;
  std::size_t undecided_ = 0;
  std::vector<std::uint32_t> cells_;
};

}  // namespace colourconv
