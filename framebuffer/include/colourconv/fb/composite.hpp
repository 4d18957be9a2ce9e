// Compositing: the twelve Porter–Duff operators and `plus` on pre-multiplied
// RGBA, for one pixel, a row, or a foreground image (or a single colour)
// placed on a background image.
//
// Source: T. Porter and T. Duff, "Compositing Digital Images", Computer
// Graphics 18(3) (SIGGRAPH 1984), pp. 253–259, Table 1. With A the
// foreground (source) and B the background (destination), pre-multiplied,
// every operator is
//     c_o = c_A·F_A + c_B·F_B        α_o = α_A·F_A + α_B·F_B
// where F_A is one of 0, 1, α_B, 1 − α_B and F_B one of 0, 1, α_A, 1 − α_A;
// kPorterDuff below is the paper's table row by row (W3C Compositing and
// Blending Level 1 §9.1 restates it with the same factors). `plus` is the
// paper's "A plus B" (F_A = F_B = 1), clamped to 1 (255 in 8 bits) for colour
// and alpha, as fixed-point hardware and W3C `lighter` do.
//
// Arithmetic:
// - float: the formula as written, in float. Values are not clamped
//   (except `plus`): in-range inputs give in-range results.
// - 8 bits: each sample is round((c_A·F_A + c_B·F_B)/255) with the factors
//   as 8-bit codes (α_B, 255 − α_B, …), one correctly rounded division of
//   the exact integer sum (divide_255, premultiply.hpp), clamped to 255.
//   Where a factor is 0 or 255 — and so for src-over, whose c_A·255/255 is
//   exact — this is the same as rounding each product alone. It lies within
//   ½ code of the exact value of the 8-bit inputs, so within 1 code of the
//   float operator on the same inputs (tested), and equal to it where the
//   exact value is a whole code.
//
// Example (the course text's exercise, a test): (0.0, 0.25, 0.25, 0.5) OVER
// (1.0, 0.0, 1.0, 1.0) = A + (1 − 0.5)·B = (0.5, 0.25, 0.75, 1.0).
//
// Image compositing (composite(fg, bg, options)) writes bg in place, in bg's
// own pixel format, space, stride and scan order:
// - Bounded: the operator acts on the pixels of bg that the foreground
//   covers — its rectangle placed at (x, y), clipped to bg — and nowhere
//   else, whatever the operator (clear, src, src-in, … clear or replace only
//   inside that rectangle) — Cairo's "bounded" operators, and ImageMagick's
//   with -define compose:outside-overlay=false (by default ImageMagick
//   clears outside the overlay for clear, src, in, out, dst-in and
//   dst-atop, as the W3C canvas does). Offsets may be
//   negative; a foreground that misses bg entirely leaves it unchanged and is
//   not an error (the report's width and height are then 0).
// - Working form: each row of both images is converted (convert.hpp) to
//   pre-multiplied RGBA in bg's RGB space — 8-bit integers when both formats
//   have at most 8 bits a channel, the domain is Encoded (or bg's transfer
//   function is linear) and bg's alpha is not straight; float otherwise —
//   composited, and converted back to bg's format. (A straight-alpha
//   background divides the result's colour by its alpha on the way out,
//   which would magnify the rounding of 8-bit pre-multiplied values by up to
//   127.5/α codes; in float each result is within ½ code of the exact value,
//   tested for every operator.) Straight alpha is
//   pre-multiplied on the way in and divided out on the way out by the exact
//   rules of premultiply.hpp; a format without alpha is opaque in, and drops
//   the alpha out (keeping the straight colour, as convert() does).
// - A pixel whose result equals, in the working form, the background pixel
//   as it came in keeps its original bytes: a straight-alpha pixel that the
//   operator leaves alone (dst, src-over under a transparent foreground, …) is
//   not rounded through pre-multiplication, and its colour survives even at
//   α = 0.
// - Domain: Encoded (default) composites the encoded values as stored, at
//   every bit depth — what ImageMagick and browsers do and the arithmetic of
//   the course text's exercise. Linear decodes each straight colour with bg's
//   transfer function (ImageView::space()), composites in linear light, and
//   re-encodes.
// - opacity (0–1) multiplies the foreground's pre-multiplied colour and alpha
//   (an 8-bit sample c becomes round(c·opacity)).
// - Float inputs (half, float formats) are cleaned on the way in: alpha NaN
//   → 0, alpha clamped to 0–1; colour NaN → 0, ±Inf → ±FLT_MAX (so that a
//   factor of 0 gives 0, never Inf·0 = NaN). A float result may still
//   overflow to ±Inf where two huge colours are added.
// - The fast path: any operator at opacity 1 in the Encoded domain of an
//   RGBA8888 or BGRA8888 image (straight or _PRE) onto one of the same
//   channel order and space — pre-multiplied, straight, or an opaque RGB888
//   or BGR888 for the operators whose result stays opaque there (src-over,
//   dst-over, src-atop, dst, plus) — runs a SIMD row kernel (Highway, the
//   best target this CPU has) that writes the bytes the general path writes
//   (tested on every target, every operator); CompositeOptions::fast_paths
//   = false or simd = Scalar select the general path or the kernel's
//   portable fallback.
// Errors: opacity outside 0–1 or NaN; fg and bg overlapping in memory; what
// convert() refuses (an indexed image without a palette, spaces that cannot
// be converted).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/image.hpp"
#include "colourconv/fb/pipeline.hpp"
#include "colourconv/fb/premultiply.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

enum class CompositeOperator : std::uint8_t {
  Clear,
  Src,
  Dst,
  SrcOver,
  DstOver,
  SrcIn,
  DstIn,
  SrcOut,
  DstOut,
  SrcAtop,
  DstAtop,
  Xor,
  Plus
};

// A Porter–Duff factor, named as the paper's Table 1 writes it.
enum class Factor : std::uint8_t { Zero, One, AlphaA, OneMinusAlphaA, AlphaB, OneMinusAlphaB };

struct PorterDuff {
  CompositeOperator op;
  std::string_view name;        // ours (SVG / W3C spelling)
  std::string_view paper_name;  // Porter & Duff 1984, Table 1
  Factor fa, fb;
};

// clang-format off
inline constexpr std::array<PorterDuff, 13> kPorterDuff = {{
    //                                               F_A                     F_B
    {CompositeOperator::Clear,   "clear",    "clear",    Factor::Zero,           Factor::Zero},
    {CompositeOperator::Src,     "src",      "A",        Factor::One,            Factor::Zero},
    {CompositeOperator::Dst,     "dst",      "B",        Factor::Zero,           Factor::One},
    {CompositeOperator::SrcOver, "src-over", "A over B", Factor::One,            Factor::OneMinusAlphaA},
    {CompositeOperator::DstOver, "dst-over", "B over A", Factor::OneMinusAlphaB, Factor::One},
    {CompositeOperator::SrcIn,   "src-in",   "A in B",   Factor::AlphaB,         Factor::Zero},
    {CompositeOperator::DstIn,   "dst-in",   "B in A",   Factor::Zero,           Factor::AlphaA},
    {CompositeOperator::SrcOut,  "src-out",  "A out B",  Factor::OneMinusAlphaB, Factor::Zero},
    {CompositeOperator::DstOut,  "dst-out",  "B out A",  Factor::Zero,           Factor::OneMinusAlphaA},
    {CompositeOperator::SrcAtop, "src-atop", "A atop B", Factor::AlphaB,         Factor::OneMinusAlphaA},
    {CompositeOperator::DstAtop, "dst-atop", "B atop A", Factor::OneMinusAlphaB, Factor::AlphaA},
    {CompositeOperator::Xor,     "xor",      "A xor B",  Factor::OneMinusAlphaB, Factor::OneMinusAlphaA},
    {CompositeOperator::Plus,    "plus",     "A plus B", Factor::One,            Factor::One},
}};
// clang-format on

// The table is indexed by the enum, and has the paper's shape: F_A depends
// on α_B only, F_B on α_A only.
constexpr bool porter_duff_table_well_formed() {
  for (std::size_t i = 0; i < kPorterDuff.size(); ++i) {
    const PorterDuff& p = kPorterDuff[i];
    if (static_cast<std::size_t>(p.op) != i) return false;
    if (p.fa == Factor::AlphaA || p.fa == Factor::OneMinusAlphaA) return false;
    if (p.fb == Factor::AlphaB || p.fb == Factor::OneMinusAlphaB) return false;
  }
  return true;
}
static_assert(porter_duff_table_well_formed());

constexpr const PorterDuff& porter_duff(CompositeOperator op) noexcept {
  return kPorterDuff[static_cast<std::size_t>(op)];
}

// By name (case-insensitive): the names of the table, and "over" for
// src-over. The error lists the names.
Result<CompositeOperator> composite_operator_by_name(std::string_view name);
std::string_view composite_operator_name(CompositeOperator op) noexcept;
// The table's names in its order, then the alias "over".
std::vector<std::string> composite_operator_names();

// --- one pixel, pre-multiplied -----------------------------------------------------

constexpr float factor_value(Factor f, float alpha_a, float alpha_b) noexcept {
  switch (f) {
    case Factor::Zero:
      return 0.0f;
    case Factor::One:
      return 1.0f;
    case Factor::AlphaA:
      return alpha_a;
    case Factor::OneMinusAlphaA:
      return 1.0f - alpha_a;
    case Factor::AlphaB:
      return alpha_b;
    case Factor::OneMinusAlphaB:
      return 1.0f - alpha_b;
  }
  return 0.0f;
}

constexpr std::uint32_t factor_code(Factor f, std::uint8_t alpha_a, std::uint8_t alpha_b) noexcept {
  switch (f) {
    case Factor::Zero:
      return 0;
    case Factor::One:
      return 255;
    case Factor::AlphaA:
      return alpha_a;
    case Factor::OneMinusAlphaA:
      return 255u - alpha_a;
    case Factor::AlphaB:
      return alpha_b;
    case Factor::OneMinusAlphaB:
      return 255u - alpha_b;
  }
  return 0;
}

// A op B in float. composite(SrcOver, {0, .25, .25, .5}, {1, 0, 1, 1}) =
// {.5, .25, .75, 1}.
constexpr RgbaF composite(CompositeOperator op, const RgbaF& a, const RgbaF& b) noexcept {
  const PorterDuff& p = porter_duff(op);
  const float fa = factor_value(p.fa, a.a, b.a), fb = factor_value(p.fb, a.a, b.a);
  const auto mix = [&](float ca, float cb) {
    const float v = ca * fa + cb * fb;
    return op == CompositeOperator::Plus ? std::min(v, 1.0f) : v;
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.a, b.a)};
}

// A op B in 8 bits. composite(SrcOver, {0, 64, 64, 128}, {255, 0, 255, 255})
// = {127, 64, 191, 255}: 0 + round(255·127/255) = 127, 64 + 0, 64 + 127, 128 + 127.
constexpr Rgba8 composite(CompositeOperator op, const Rgba8& a, const Rgba8& b) noexcept {
  const PorterDuff& p = porter_duff(op);
  const std::uint32_t fa = factor_code(p.fa, a.a, b.a), fb = factor_code(p.fb, a.a, b.a);
  const auto mix = [&](std::uint8_t ca, std::uint8_t cb) {
    return static_cast<std::uint8_t>(std::min<std::uint32_t>(divide_255(ca * fa + cb * fb), 255));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.a, b.a)};
}

// --- rows, pre-multiplied, 4 samples a pixel (R, G, B, A) --------------------------
// bg[i] = fg[i] op bg[i] for the pixels of the shorter row.

void composite_row(CompositeOperator op, std::span<const float> fg, std::span<float> bg) noexcept;
void composite_row(CompositeOperator op, std::span<const std::uint8_t> fg,
                   std::span<std::uint8_t> bg) noexcept;

// --- images ------------------------------------------------------------------------

struct CompositeOptions {
  CompositeOperator op = CompositeOperator::SrcOver;
  std::ptrdiff_t x = 0, y = 0;  // where the foreground's top-left pixel lands on bg
  double opacity = 1;           // multiplier of the foreground, 0–1
  Domain domain = Domain::Encoded;
  ConvertOptions convert;  // for a foreground in another space (adaptation); its
                           // threads: the workers rows run on (0 every core),
                           // the same bytes for every count
  bool fast_paths = true;  // false: always the general path
  SimdLevel simd = SimdLevel::Best;
};

struct CompositeReport {
  std::string path;  // "general/u8", "general/float", "src-over-rgba8888/avx2", "none"
  // The rectangle of bg that was composited (width 0: no overlap).
  std::size_t x = 0, y = 0, width = 0, height = 0;
};

// fg op bg, written into bg (above). The views must not overlap in memory.
Result<CompositeReport> composite(ConstImageView fg, ImageView bg,
                                  const CompositeOptions& options = {});

// A composite made once — the overlap found, the path chosen, its plans
// built — for a background of `bg`'s description and size, then run on the
// background's rows strip by strip, as they stream from a file (composite()
// is make() and one run() over the whole background). The foreground's
// pixels must outlive the Compositor; it is immutable and may be run from
// several threads at once on different rows.
class Compositor {
 public:
  static Result<Compositor> make(ConstImageView fg, const ImageDescription& bg,
                                 std::size_t bg_width, std::size_t bg_height,
                                 const CompositeOptions& options = {});
  static Result<Compositor> make(const RgbaF& colour, const ImageDescription& bg,
                                 std::size_t bg_width, std::size_t bg_height,
                                 const CompositeOptions& options = {});

  // Rows first_row … first_row + rows.height() − 1 of the background
  // (rows.row(0) is row first_row), composited in place: the same bytes
  // as composite() gives those rows, however the rows are cut. Fails for
  // rows of another format, space or width, or beyond the background.
  Result<bool> run(const ImageView& rows, std::size_t first_row) const;
  const CompositeReport& report() const noexcept;

 private:
  struct Impl;
  explicit Compositor(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

// A single straight colour (encoded in bg's space, 0–1, alpha 0–1) over, or
// under, in, … every pixel of bg: a foreground of bg's size at (0, 0);
// options.x and .y are not used. Fails for R, G, B or alpha outside 0–1
// (or NaN).
Result<CompositeReport> composite(const RgbaF& colour, ImageView bg,
                                  const CompositeOptions& options = {});

}  // namespace colourconv::fb
