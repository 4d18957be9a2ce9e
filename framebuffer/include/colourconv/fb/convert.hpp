// convert(src, dst): any pixel format to any other, same width and height,
// each view with its own stride, scan order, RGB space and palette.
//
// The general path takes each row to a canonical form and back:
// - between unsigned formats in the same space, with the same alpha kind
//   (or no alpha on one side), the samples stay integers and each channel is
//   rescaled by the rules of sample_rules.hpp (bit replication up,
//   round(v·(2^m−1)/(2^n−1)) down); grey → RGB copies grey to R, G and B; a
//   missing alpha is opaque; padding (X) is written as all ones;
// - anything else goes through float RGBA in 0–1 with straight alpha:
//   pre-multiplied colour is divided by α (α = 0 gives colour 0), the RGB
//   spaces are converted by the colour library's Transform when they differ,
//   RGB → grey takes the luma (ConvertOptions::luma), and the result is
//   re-multiplied, then encoded (float → integer rounds to nearest, NaN → 0,
//   clamped);
// - dropping alpha keeps the straight colour (no compositing onto a
//   background: that is composite's work);
// - an indexed source is looked up in its palette (an index beyond it is an
//   error naming the pixel); an indexed destination takes the nearest entry
//   of its palette (NearestColour), or the same index when both views hold
//   equal palettes.
// The fast paths (RGB888 ↔ BGR888, 4-byte swizzles, RGB888 ↔ RGBA8888,
// RGB888 → RGB565, 8-bit ↔ float) give the same bytes as the general path,
// chosen at run time for the widest SIMD the CPU has (AVX-512, AVX2, or the
// scalar loop they are tested against).
//
// The views must not overlap. Padding bytes of dst are never written.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "colourconv/adaptation/chromatic_adaptation.hpp"
#include "colourconv/fb/image.hpp"
#include "colourconv/fb/nearest_colour.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

// Luma weights for colour → grey: the Y row of the image space's matrix (the
// default: relative luminance in that space), or the fixed Rec.601 and
// Rec.709 weights that video formats and many tools use (ITU-T H.273
// Table 4, MatrixCoefficients 5/6 and 1).
enum class LumaWeights : std::uint8_t { Space, Rec601, Rec709 };
// Linear: Y of the decoded (linear-light) values, re-encoded with the grey
// image's transfer function — the grey shows the colour's luminance.
// Encoded: the weights applied to the encoded values, as video luma Y' is.
enum class LumaDomain : std::uint8_t { Linear, Encoded };

enum class SimdLevel : std::uint8_t { Scalar, AVX2, AVX512, Best };

struct ConvertOptions {
  LumaWeights luma = LumaWeights::Space;
  LumaDomain luma_domain = LumaDomain::Linear;
  AdaptationMethod adaptation = AdaptationMethod::bradford;
  MatchSpace match = MatchSpace::OKLab;  // for an indexed destination
  bool fast_paths = true;                // false: always the general path
  SimdLevel simd = SimdLevel::Best;      // the widest the CPU has, at most this
};

struct ConvertReport {
  std::string path;  // "general", or the fast path: "rgb888-bgr888/avx512", …
};

Result<ConvertReport> convert(ConstImageView src, ImageView dst,
                              const ConvertOptions& options = {});

// The widest SIMD level this CPU supports (AVX512 needs AVX-512 F, BW, VL and VBMI).
SimdLevel cpu_simd_level() noexcept;
std::string_view simd_level_name(SimdLevel level) noexcept;

// Luma weights (R, G, B) for a space and a choice of weights.
std::array<double, 3> luma_weights(const RgbSpace& space, LumaWeights weights);

}  // namespace colourconv::fb
