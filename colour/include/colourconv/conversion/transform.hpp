// Transform: the compiled conversion of pixels, built once from
// (from, to, options) and applied to spans of interleaved pixels in uint8,
// uint16 and float.
//
// The plan folds every matrix of the path into one (linear RGB → linear RGB,
// or → XYZ), tabulates the decoding transfer function for 8- and 16-bit
// input (256 and 65 536 entries), and works in float between; float samples
// and the float outputs' encodings go through the curves' piecewise cubics
// (piecewise_cubic_transfer.hpp), not pow, and CIELAB through the lstar
// curve's. 8-bit RGB →
// 8-bit RGB is correctly rounded: each output code is decided from the float
// value by the encoding's thresholds in linear light (code_thresholds.hpp)
// with a bound on the float's error, and the rare sample that lies within
// that bound of a threshold (2–6 in 10⁴ of all 8-bit colours) is computed again by the
// double-precision Conversion. The bound: the decoded samples and the folded
// matrix are float roundings of the double values (2⁻²⁴ relative each), the
// three products and two sums add a rounding each, and the fixed-point
// threshold is within 3·2⁻²⁴ of T; all are relative to
// S = |m₀|x₀ + |m₁|x₁ + |m₂|x₂ (a row of the matrix against the decoded
// pixel), so that |v − V| + |T' − T| ≤ 8·2⁻²⁴·S, and the kernel asks the
// double path within 2⁻²⁰·S, twice that — plus 2⁻⁴⁰ of the pixel's samples
// for the double path's own rounding, which is relative to the pixel, not to
// S (a colour whose channel cancels to nearly 0 between spaces of the same
// primaries).
//
// CMY and CMYK (models/cmyk.hpp) are compiled too: RGB (any space) → CMY or
// CMYK, CMY or CMYK → RGB, and CMY/CMYK → CMY/CMYK. They are over the
// encoded RGB of their own space (ColourSpace::rgb, sRGB unless named). When
// the RGB space at the other end is that same space (primaries, white and a
// transfer function whose round trip is exact: not rec709-oetf or
// rec2020-oetf, whose segments leave a gap), the RGB → XYZ → RGB round trip,
// the identity to rounding in the double path, is removed and the formulas
// work on the samples; otherwise the path is decode, the folded matrix and
// encode (both transfer functions computed, in double), then the formula.
// The formulas are CMY_to_CMYK's and CMYK_to_CMY's in float, written over
// encoded R, G, B (R = 1 − C) and w = 1 − K, so that nothing cancels in the
// dark, where 1 − K is small:
//   max = max(R, G, B) = 1 − n, after clamping R, G, B (so C, M, Y) to 0–1;
//   w = 1 while n ≤ S (black start), else (1 − F) + F·max/(1 − S) (F the
//   black fraction), and at least max: 1 − w is K₀ = F·(n − S)/(1 − S) ≤ n;
//   normalised  K = 1 − w, C' = (w − R)/w, and 0 at w = 0 (K = 1);
//   textbook    K = 1 − w, C' = w − R;
//   none        K = 0,     C' = 1 − R;
// and back: normalised R = (1 − K)(1 − C'), textbook R = (1 − K) − C',
// none R = 1 − C'. A NaN component makes all four of C', M', Y', K NaN, as
// CMY_to_CMYK does. The ink limit (options.cmyk.ink_limit_percent) is a
// colorimetric search, not a per-pixel formula: a pair with a CMYK target
// and an ink limit runs the double Conversion per pixel (compiled() false).
// Example: float sRGB (0.25, 0.5, 0.75) → CMYK over sRGB is CMY (0.75, 0.5,
// 0.25), normalised (2/3, 1/3, 0, 0.25) to float rounding.
//
// Other pairs without a matrix path (integer Lab, HSV, HLS, xyY, …, and
// CMY/CMYK to or from XYZ or Lab) run the double-precision Conversion per
// pixel, so every pair of spaces works.
//
// Agreement with the double path (Conversion), tested:
//   uint8 → uint8   RGB → RGB exactly round(255·v) (every 8-bit input is
//                   tested for sRGB ↔ Adobe RGB, Display P3 and Rec.2020);
//                   CMY/CMYK over the same space: the nearest code but within
//                   float rounding of a tie (the model has exact ties)
//   uint16 → uint16 RGB → RGB or XYZ exactly round(65535·v): the decoding
//                   and the folded matrix in double; the code from the
//                   encoding's float cubic where its bound (2·10⁻⁷, and
//                   K·2⁻²⁴ for rounding v to float, K the curve's
//                   elasticity bound) and the bound on v (2⁻⁴⁶·S + 2⁻⁴⁴ of
//                   the pixel in linear light, through K) cannot cross a
//                   half code, else from the encoding in double under the
//                   second bound alone, else the double Conversion; except
//                   into the camera OETFs, whose gap makes decode() no
//                   inverse there: within 1 code
//   float → float   within 2e-6 absolute for values in 0–1 (float rounding
//                   over a decode, a 3×3 product and an encode; for Lab,
//                   2e-6 of its 0–100 scale, and ΔE76 within 1e-4 from
//                   8-bit sRGB); CMY/CMYK over the same RGB
//                   space within 5e-7 (a few float roundings of values ≤ 1,
//                   and C' = 1 − R/w depends on ratios, which float keeps to
//                   2⁻²⁴ relative however dark the colour)
// Integer outputs are clamped to their range and rounded to nearest; NaN
// becomes 0. Float outputs are not clamped (CMYK clamps its CMY input, as
// CMY_to_CMYK does). ±Inf inputs are not promised to agree with the double
// path, whose RGB → XYZ → RGB matrices turn them into NaN; where the
// same-space round trip is removed, an infinite RGB component clamps like
// any other out-of-range one. apply() is const and thread-safe.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "colourconv/conversion/code_thresholds.hpp"
#include "colourconv/conversion/colour_space.hpp"
#include "colourconv/models/piecewise_cubic_transfer.hpp"

namespace colourconv {

class Transform {
 public:
  static Result<Transform> make(const ColourSpace& from, const ColourSpace& to,
                                const ConversionOptions& options = {});

  // `in` holds whole pixels of from.channels() samples and `out` as many
  // pixels of to.channels(); the pixel count is in.size() / from.channels().
  // Integer samples are full-range codes (0–255, 0–65535) for 0–1; L* and
  // the other unbounded quantities are written unscaled in float.
  void apply(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) const noexcept;
  void apply(std::span<const std::uint16_t> in, std::span<std::uint16_t> out) const noexcept;
  void apply(std::span<const float> in, std::span<float> out) const noexcept;
  void apply(std::span<const std::uint8_t> in, std::span<float> out) const noexcept;

  // The float path in two steps, for a caller that decodes its samples from
  // a table of its own (a frame buffer of 8-bit codes holds 256 values):
  // decode_sample(v) is the linear value apply(float) finds for a sample v,
  // and apply_decoded() on those values writes what apply(float) writes —
  // bit for bit. Only for the folded matrix path (matrix_path()).
  bool matrix_path() const noexcept { return compiled_ && !device_; }
  float decode_sample(float v) const noexcept { return decode_float_(v); }
  void apply_decoded(std::span<const float> linear, std::span<float> out) const noexcept;

  // What apply(uint8 → uint8) computes for RGB → RGB, for vector kernels
  // that reproduce it: per pixel x = decode[code], v = matrix·x and
  // noise = noise·x (rows of three, the sums left to right), each v clamped to
  // 0–1 and decided by thresholds->decide(v, noise); where any of the three
  // is near, apply_exactly() gives the pixel. `thresholds` is null for other
  // pairs. The pointers are into this Transform.
  struct EightBitPlan {
    const float* decode = nullptr;
    const float* matrix = nullptr;
    const float* noise = nullptr;
    const CodeThresholds* thresholds = nullptr;
  };
  EightBitPlan eight_bit_plan() const noexcept {
    if (!thresholds8_) return {};
    return {decode8_->data(), matrix_, noise_, thresholds8_.get()};
  }
  // One 8-bit RGB pixel by the double path, round(255·v).
  void apply_exactly(const std::uint8_t* in, std::uint8_t* out) const noexcept;

  const Conversion& conversion() const noexcept { return conversion_; }
  // Whether the folded matrix path or the CMY/CMYK formulas serve this
  // pair (else per-pixel double).
  bool compiled() const noexcept { return compiled_; }

 private:
  Transform() = default;

  Conversion conversion_;
  bool compiled_ = false;
  bool to_rgb_ = false;  // the compiled path ends in RGB (else XYZ or Lab)
  bool to_lab_ = false;  // float outputs only; integer Lab runs per pixel

  // Matrix, then encode (RGB, XYZ) or CIELAB, into out[0..2].
  void finish(float r, float g, float b, float* out) const noexcept;
  float matrix_[9] = {};
  TransferFunction decode_, encode_;
  // The float path's curves (piecewise_cubic_transfer.hpp).
  PiecewiseCubicTransfer decode_float_, encode_float_;
  PiecewiseCubicTransfer lab_lightness_;  // L*/100 of Y/Yₙ: the lstar curve
  std::shared_ptr<const std::vector<float>> decode8_, decode16_;  // code → linear
  float noise_[9] = {};  // |matrix|·2⁻²⁰: the rows of the float error bound
  std::shared_ptr<const CodeThresholds> thresholds8_;  // RGB → RGB only
  // 16-bit RGB → RGB or XYZ: the folded matrix in double, and the decoding
  // in double, tabulated on first use.
  double matrix_d_[9] = {};
  struct SixteenBit;
  std::shared_ptr<SixteenBit> sixteen_;
  const SixteenBit& sixteen_bit() const;

  // The CMY/CMYK path: block by block, samples → RGB → samples.
  template <typename In, typename Out>
  void apply_device(std::span<const In> in, std::span<Out> out, float max_in,
                    float max_out) const noexcept;
  bool device_ = false;    // CMY or CMYK at one end (or both), RGB or CMY/CMYK at the other
  bool same_rgb_ = false;  // both ends over the same RGB encoding: no matrix, no transfer
  BlackGeneration generation_ = BlackGeneration::normalised;
  // The black of CMY_to_CMYK over max = max(R, G, B):
  // w = 1 − K = min(black_base_ + black_slope_·max, 1).
  float black_base_ = 0, black_slope_ = 1;
};

}  // namespace colourconv
