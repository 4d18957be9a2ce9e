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
// convert() builds the plan of pipeline.hpp for the two views and runs it
// (on options.threads workers, the same bytes for every count); a caller
// converting many images of one description builds the Pipeline once and
// passes it to the second overload.
//
// The views must not overlap. Padding bytes of dst are never written.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "colourconv/fb/image.hpp"
#include "colourconv/fb/pipeline.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

struct ConvertOptions : PipelineOptions {
  unsigned threads = 0;       // RunOptions::threads: 0 every core, 1 the calling thread
  ProgressCallback progress;  // empty: none
};

struct ConvertReport {
  std::string path;  // "general", or the fast path: "rgb888-bgr888/avx512", …
};

// Builds the plan of the two views and runs it.
Result<ConvertReport> convert(ConstImageView src, ImageView dst,
                              const ConvertOptions& options = {});
// Runs a prebuilt plan (pipeline.hpp), as OpenImageIO's colorconvert takes a
// ColorProcessor: the views must match its descriptions.
Result<ConvertReport> convert(const Pipeline& plan, ConstImageView src, ImageView dst,
                              const RunOptions& run = {});

// The widest SIMD level this CPU supports (AVX512 needs AVX-512 F, BW, VL and VBMI).
SimdLevel cpu_simd_level() noexcept;
std::string_view simd_level_name(SimdLevel level) noexcept;

// Luma weights (R, G, B) for a space and a choice of weights.
std::array<double, 3> luma_weights(const RgbSpace& space, LumaWeights weights);

}  // namespace colourconv::fb
