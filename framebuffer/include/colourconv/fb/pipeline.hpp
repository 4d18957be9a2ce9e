// Pipeline: the compiled plan of pixel work between two image descriptions,
// built once — validated, optimised, immutable — and run over any number of
// images of those descriptions, from any number of threads, as Little CMS
// runs a transform and OpenColorIO an optimised CPU processor.
//
// Inside, a plan is
//     unpack ──▶ ops over rows ──▶ pack
// - unpack and pack are the row codecs of the two pixel formats, one table
//   indexed by format (each built-in format compiled with its fields as
//   constants);
// - the ops work on canonical rows of R, G, B, A — float lanes, or the
//   integer codes where every op is exact in integers:
//     unpremultiply   colour / α (pre-multiplied sources whose colour changes)
//     transform       the colour library's compiled Transform between spaces
//     luma            colour → grey by LumaWeights in Domain
//     premultiply     colour · α (pre-multiplied destinations)
//     nearest         the palette entry of a colour (NearestColour), packed
//                     as indices
// - the optimiser removes what is the identity and cancels pairs: the
//   transform between two spaces of the same encoding, premultiply of an
//   opaque source, unpremultiply followed by premultiply with nothing
//   between (the pre-multiplied colour passes unchanged, emissive pixels
//   included), and float decode followed by float encode of unsigned codes
//   (the samples stay integers, rescaled by sample_rules.hpp). Indices go
//   straight across between equal palettes;
// - a plan left doing nothing but re-encode 8-bit samples is replaced whole
//   by a fast row kernel where one exists (fast_paths, simd); a plan from
//   8-bit colour to a palette maps through RGB888 rows and NearestColour's
//   table of 8-bit colours. Each replacement gives the bytes of the general
//   plan (tested).
// What convert.hpp documents of convert() — rounding, alpha, palettes,
// padding — is the plan's behaviour; convert() is a front door that builds a
// plan and runs it.
//
// Running: rows are independent, so a run splits the image into strips of
// rows and runs them on a oneTBB arena of RunOptions::threads workers (0 =
// every core; 1 = the calling thread alone). The bytes written are the same
// for every thread count. An index beyond its palette is reported for the
// first such pixel in raster order, whatever the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "colourconv/adaptation/chromatic_adaptation.hpp"
#include "colourconv/fb/domain.hpp"
#include "colourconv/fb/image.hpp"
#include "colourconv/fb/nearest_colour.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

// Luma weights for colour → grey: the Y row of the image space's matrix (the
// default: relative luminance in that space), or the fixed Rec.601 and
// Rec.709 weights that video formats and many tools use (ITU-T H.273
// Table 4, MatrixCoefficients 5/6 and 1).
enum class LumaWeights : std::uint8_t { Space, Rec601, Rec709 };
// In the Linear domain (domain.hpp) luma is Y of the decoded values,
// re-encoded with the grey image's transfer function — the grey shows the
// colour's luminance; in the Encoded domain the weights apply to the encoded
// values, as video luma Y' is.

enum class SimdLevel : std::uint8_t { Scalar, AVX2, AVX512, Best };

// The alpha policy of a colour conversion (a change of space, colour to grey
// or a palette) of pre-multiplied pixels: unpremultiply (colour / α),
// convert, premultiply (colour · α). A pixel of α = 0 has no colour to
// recover by division; what it means is the choice here:
// - Clear: transparent black, colour 0 (the default; what a straight-alpha
//   pipeline would hold).
// - KeepEmissive: its pre-multiplied colour is light added without covering
//   anything (a 'glow' pixel, as in additive effects); it is converted as a
//   colour and kept, not multiplied by its α of 0. Only for pixels that were
//   pre-multiplied in the source: a straight-alpha source's α = 0 colour is
//   invisible and still premultiplies to 0.
enum class ZeroAlpha : std::uint8_t { Clear, KeepEmissive };

// Called with the fraction of rows done, 0–1 (at least every 64 rows, and
// with 1 at the end); for a progress bar.
using ProgressCallback = std::function<void(double fraction)>;

// What a plan does between its two ends.
struct PipelineOptions {
  LumaWeights luma = LumaWeights::Space;
  Domain luma_domain = Domain::Linear;
  AdaptationMethod adaptation = AdaptationMethod::bradford;
  MatchSpace match = MatchSpace::OKLab;  // for an indexed destination
  bool fast_paths = true;                // false: always the general plan
  SimdLevel simd = SimdLevel::Best;      // the widest the CPU has, at most this
  ZeroAlpha zero_alpha = ZeroAlpha::Clear;
};

// One end of a plan: how its pixels are stored and what colours they are.
struct ImageDescription {
  PixelFormat format;
  RgbSpace space = sRGB_space();
  std::shared_ptr<const Palette> palette;  // indexed formats; null otherwise

  static ImageDescription of(const ConstImageView& view);
};

struct RunOptions {
  unsigned threads = 0;       // 0: every core; 1: the calling thread only
  ProgressCallback progress;  // empty: none; called from one thread at a time
  std::size_t first_row = 0;  // the views' row 0 in messages (a strip of a larger image)
};

struct RunReport {
  std::string path;  // what ran: "general/float", a fast path's name, …
};

class Pipeline {
 public:
  // Fails where no conversion exists: an indexed end without a palette, a
  // destination palette larger than its format holds, spaces the colour
  // library cannot convert.
  static Result<Pipeline> make(const ImageDescription& src, const ImageDescription& dst,
                               const PipelineOptions& options = {});
  static Result<Pipeline> make(const ConstImageView& src, const ConstImageView& dst,
                               const PipelineOptions& options = {});

  // Runs the plan from src into dst, which must have the same width and
  // height, not overlap, and match the plan's descriptions (format layout,
  // space encoding, palette contents).
  Result<RunReport> run(const ConstImageView& src, const ImageView& dst,
                        const RunOptions& run = {}) const;

  const ImageDescription& source() const noexcept;
  const ImageDescription& destination() const noexcept;
  // The route after optimisation ("general/float", "general/integer",
  // "general/indices", "indices-by-8-bit-codes" or a fast path's name) and
  // its ops in order ("unpack:RGBA8888_PRE", "unpremultiply", "transform",
  // "pack:RGB888", …), for reports and tests.
  std::string_view path() const noexcept;
  std::vector<std::string> ops() const;

  struct Plan;

 private:
  explicit Pipeline(std::shared_ptr<const Plan> plan) : plan_(std::move(plan)) {}
  std::shared_ptr<const Plan> plan_;
};

// The number of workers `threads` asks for on this machine (0: every core).
unsigned resolve_threads(unsigned threads) noexcept;

}  // namespace colourconv::fb
