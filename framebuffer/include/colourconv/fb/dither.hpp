// Dithering: an image reduced to fewer output values — 1 bit, n levels per
// channel, a packed pixel format of fewer bits, or a palette — by ordered
// dithering (a threshold that varies from pixel to pixel) or by error
// diffusion (each pixel's quantisation error pushed onto its unvisited
// neighbours). One front door, dither(); the methods by name for scripts
// (dither_methods()); docs/dithering.md has the pictures and the reasoning.
//
// Methods (DitherMethodInfo::name, the names the command line takes):
//   ordered   threshold (a fixed ½), bayer2, bayer4, bayer8, bayer16,
//             blue-noise (void-and-cluster), halftone (the course text's n×n
//             patterns, DitherOptions::halftone_size), screen (a clustered-dot
//             screen at an angle and frequency, DitherOptions::screen) — the
//             masks and screens of threshold_mask.hpp;
//   diffusion floyd-steinberg, jarvis-judice-ninke, stucki, atkinson, burkes,
//             sierra, sierra-two-row, sierra-lite — the kernels of
//             error_diffusion.hpp.
//
// Targets (DitherTarget) and what dither() returns:
//   grey(n)          the image's grey (convert()'s luma rules: DitherOptions::
//                    luma and luma_domain) at n levels: GREY1 for n = 2 (1 bit;
//                    no alpha), else GREY8 (GREYA88 when the source has alpha);
//   per_channel(n)   n levels in each of R, G, B (each channel thresholded on
//                    its own; n = 2 is "1 bit per channel"): RGB888, RGBA8888
//                    with alpha; a grey source gives GREY8 / GREYA88;
//   code_levels(...) any set of 8-bit codes per channel (a display's DAC
//                    levels): RGB888 / RGBA8888;
//   pixel_format(F)  an unsigned integer format (RGB565, RGBA4444, RGBA5551,
//                    GREY4, …): dithered while packing, F itself;
//   to_palette(P)    any palette of 1–256 entries, the nearest entry by an RGB
//                    distance or perceptually (PaletteMatch):
//                    INDEXED8 with P set on the image.
// The result has the source's width, height and RGB space, a tight stride
// and linear scan order; the source may have any format, stride, scan order.
//
// Levels. The levels of a channel are evenly spaced in ENCODED values, the
// code values a display is sent: per_channel(n) and grey(n) write the 8-bit
// codes round(k·255/(n−1)), k = 0…n−1, whose values code/255 are the levels.
// A pixel format's levels are its own codes k = 0…2^b−1 at the values
// convert() widens them to in 8 bits — rescale_code(k, b, 8)/255, bit
// replication (5-bit 3 → 24/255, not 3/31) — and for fields wider than 8
// bits at k/(2^b−1). So an 8-bit image whose every value is one of the
// target's levels — an RGB565 image widened to RGB888 — comes back
// unchanged, with zero error; dithering to RGB565 equals dithering to
// code_levels with those codes and packing the result; and the levels do
// not depend on the source's format (the same colours dither the same from
// RGB888, RGB161616 or RGB32F). Input values are clamped to 0–1 (NaN → 0)
// before anything else, as convert() does when it writes integers.
//
// Domain (DitherOptions::domain; unset means the method's default):
//   Linear   values are decoded by the image's transfer function (its RGB
//            space) and the error is measured and carried in linear light, so
//            the average light of an area is kept: a flat sRGB 0.5 (linear
//            0.214) dithered to 1 bit turns 21.4 % of the pixels white. The
//            default for error diffusion.
//   Encoded  the code values themselves: the same patch is 50 % white, which
//            is brighter than the original to the eye. ImageMagick's
//            behaviour, and the default for ordered dithering (masks are
//            designed against encoded values, and every tool applies them so).
// The levels are the same in both; only where the values sit between them
// changes. Palette entries are taken to the domain the same way.
//
// Error diffusion. Rows are scanned top to bottom, left to right, or with
// `serpentine` alternately right to left (odd rows, counting from 0) with the
// kernel mirrored. At each pixel the value v = wanted + incoming error is
// clamped to −½…1½ per channel, the level (or palette entry) nearest to v in
// the domain is written, and amount·(v − level) is spread by the kernel's
// weights (error pushed past an image edge is dropped). The clamp bounds the
// error when the levels cannot make a value (one beyond the last of a
// code_levels set otherwise accumulates error without limit and smears); for
// levels that include 0 and full scale —
// every target but a code_levels set without them — it never acts: with
// inputs in 0–1, |error| ≤ half the widest gap ≤ ½ by induction (v lies
// within the levels ± that bound, and the nearest level is no farther), so v
// never leaves −½…1½. Means:
// Σout = Σwanted − (1 − amount·W)·Σerror − amount·Σ(error · weight lost at the
// edges), with W the kernel's weight sum (1, Atkinson ¾): a full-weight
// kernel at amount 1 keeps the mean up to the edge term; below that (or with
// Atkinson's ¾) the mean moves by −(1 − amount·W)·mean(error), at most
// (1 − amount·W)·half the gap — toward the nearer level, since a flat area's
// errors share the sign of its offset from it (except near a balance point:
// a flat 0.502 settles into a checkerboard of mean ½ at any amount).
// tests/framebuffer/error_diffusion_test.cpp derives and checks these.
// Palettes: v (clamped to −½…1½ as for levels) is rounded to the nearest
// 8-bit code in encoded values, so into the colour cube, and the entry is
// chosen for that code by PaletteMatch (the exact nearest to a colour within
// half a code of v). The error carried is v clamped to the box the entries
// span (per channel, in the domain) minus the entry's own value, the box
// widened to −½ or 1½ on a side where an entry reaches 0 or full scale:
// error toward a colour beyond every entry could never be paid back, so it
// is dropped rather than left to smear — the palette's form of the clamp to
// the cube of DHALF.TXT and ImageMagick, which measured better than either
// the cube or no clamp (docs/dithering.md) — while error past black or white
// that a black or white entry pays back is kept, so that the mean light is
// (a black-and-white palette keeps the mean as grey(2) does; tested).
//
// Ordered dithering, by threshold_mask.hpp's convention. With t(x, y) the
// mask's threshold, (rank + ½)/N in (0, 1), a value v between levels k and
// k + 1, a fraction f = (v − level k)/(level k+1 − level k) of the way, is
// written as level k + 1 if f > t, else level k — for evenly spaced levels
// threshold_mask.hpp's q = ⌈v·(n−1) − t⌉, and for 1 bit "on iff v > t". A
// flat level k/N with an N-pixel mask turns up exactly the k pixels of rank
// 0…k−1 of each tile. In the linear domain f is measured in linear light
// (the upper level's share of each tile is the share of light); in the
// encoded domain in code values. To a palette: each channel is moved by
// (½ − t)·spread before the nearest entry is taken (the 8-bit rounding above),
// spread = DitherOptions::palette_spread, or by default the median over the
// entries of the distance (largest channel difference, in the domain) to the
// nearest other entry — the palette's typical step: 1 for black and white,
// where this is the 1-bit rule (on iff v ≥ t, which differs from v > t only
// at v = t, never met by 8-bit values: (2·rank + 1)·255 is odd, 2N·code even)
// when the entry is chosen by distance in the domain (the default:
// PaletteMatch::LinearRGB in linear light, EncodedRGB in code values).
//
// Alpha. Colour is dithered; alpha is kept: written to the target's alpha
// field by the float → integer rule of sample_rules.hpp (nearest code; a
// 1-bit alpha such as RGBA5551's is opaque for α ≥ ½), opaque where the
// source has none, dropped where the target has none (GREY1, palettes).
// Pre-multiplied sources are un-premultiplied first, as convert() does.
//
// Deterministic: the same input and options give the same bytes on every run
// and thread count (no random numbers, no dependence on the CPU's SIMD level).
// 8-bit sources are decoded through tables; every other format through
// convert() to float RGBA, which gives the same values for the same colours
// (tested: RGB888 and its widening to RGB161616 dither identically).
//
// Errors (Result): levels outside 2–256, code sets not ascending or of fewer
// than 2, an empty palette, a float, indexed or pre-multiplied target format,
// amount outside 0–1 or NaN, an unknown method, a bad halftone size, screen,
// blue-noise size or given mask, a negative or NaN palette spread, a
// setting the method does not read set away from its default, rows of more
// than 2^28 pixels.
//
// Example (tested): a row of four pixels of sRGB code 128 dithered to 1 bit
// by floyd-steinberg in encoded values is 1, 0, 1, 0 (0.502 → 1, error
// −0.498, 7/16 of it makes the next 0.284 → 0, …); a 4×4 patch of code 128
// by bayer4 (encoded) turns on the 8 pixels of rank 0–7 (128/255 > (rank + ½)/16).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/error_diffusion.hpp"
#include "colourconv/fb/image.hpp"
#include "colourconv/fb/nearest_colour.hpp"
#include "colourconv/fb/palette.hpp"
#include "colourconv/fb/threshold_mask.hpp"
#include "colourconv/models/cmyk.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

enum class DitherMethod : std::uint8_t {
  Threshold,
  Bayer2,
  Bayer4,
  Bayer8,
  Bayer16,
  BlueNoise,
  Halftone,
  Screen,
  FloydSteinberg,
  JarvisJudiceNinke,
  Stucki,
  Atkinson,
  Burkes,
  Sierra,
  SierraTwoRow,
  SierraLite,
};

enum class DitherFamily : std::uint8_t { Ordered, ErrorDiffusion };

// The DitherOptions that only some methods read. Which method reads which
// is data on the method table: dither() refuses options set away from their
// defaults for a method that would not read them, and `colourconv image`
// refuses its flags given for one, naming the methods that would.
enum class DitherSetting : std::uint8_t {
  Serpentine,     // serpentine
  Amount,         // amount
  HalftoneSize,   // halftone_size
  Screen,         // screen
  BlueNoise,      // blue_noise_size, blue_noise_seed
  Mask,           // mask
  PaletteSpread,  // palette_spread
};

struct DitherMethodInfo {
  DitherMethod method;
  std::string_view name;  // "floyd-steinberg": what scripts pass
  DitherFamily family;
  std::string_view help;  // one line, for `colourconv list` and --help
  std::uint8_t settings;  // bit 1 << DitherSetting for each setting it reads
};

// Every method, in DitherMethod order.
std::span<const DitherMethodInfo> dither_methods() noexcept;
const DitherMethodInfo& dither_method_info(DitherMethod method) noexcept;
// A method by name, case-insensitive; the error lists every name.
Result<DitherMethod> dither_method_by_name(std::string_view name);
// Whether `method` reads `setting`; the names of the methods that do.
bool dither_method_reads(DitherMethod method, DitherSetting setting) noexcept;
std::vector<std::string_view> dither_methods_reading(DitherSetting setting);
// The kernel of an error-diffusion method; nothing for an ordered one.
std::optional<DiffusionKernelId> diffusion_kernel_of(DitherMethod method) noexcept;

// How a pixel's palette entry is chosen (the colour that is looked up being
// the dithered value rounded to 8-bit codes, see above):
//   GammaRGB    least Euclidean distance between R, G, B as linear light to
//               the power 0.5499 — libimagequant's (pngquant's) "internal
//               gamma" (pam.h), a gamma of about 1.82, between linear light
//               and sRGB's code values (about linear^(1/2.2)) — ties to the
//               lowest index. The default when the error is diffused in
//               linear light (docs/dithering.md has the measurements): the
//               choice then sits near the middle, in light, between two
//               entries, which keeps the error that is carried small and
//               even, while hue and dark colours are still judged roughly
//               as the eye judges them.
//   LinearRGB   least Euclidean distance in linear light, ties to the lowest
//               index. The default of ordered dithering in linear light: its
//               shift of (½ − t)·spread turns into the right share of each
//               entry only if the boundary between two entries is their
//               midpoint in the domain the shift is made in (with GammaRGB a
//               black-and-white palette would turn 22 % of black white).
//   EncodedRGB  least (Δr² + Δg² + Δb²) between encoded 8-bit codes, ties to
//               the lowest index — ImageMagick's criterion, and the default
//               in the encoded domain (ordered dithering's default) for the
//               same reason.
//   OKLab, CIELAB  NearestColour in that space (nearest_colour.hpp), the
//               undithered mapping of map_to_palette() and convert(). A
//               perceptual choice picks entries that look close but leave
//               large errors in the values being diffused; with a small fixed
//               palette (CGA) that costs much (mean ΔE00 9.0 against 4.6 on the
//               photo-like image).
// DitherTarget::match unset means the default (dither_palette_match()).
enum class PaletteMatch : std::uint8_t { GammaRGB, LinearRGB, EncodedRGB, OKLab, CIELAB };
// "gamma-rgb", "linear-rgb", "rgb", "oklab", "lab" (or "cielab").
Result<PaletteMatch> palette_match_by_name(std::string_view name);
std::string_view palette_match_name(PaletteMatch match) noexcept;  // "gamma-rgb", …, "lab"

struct DitherTarget {
  enum class Kind : std::uint8_t { Grey, Levels, CodeLevels, Format, Palette };
  Kind kind = Kind::Grey;
  int levels = 2;                                    // Grey, Levels: 2–256
  std::array<std::vector<std::uint8_t>, 3> codes{};  // CodeLevels: R, G, B, each ascending
  PixelFormat format = formats::GREY1;               // Format
  Palette palette;                                   // Palette
  std::optional<PaletteMatch> match;                 // Palette; unset: the domain's

  static DitherTarget grey(int levels = 2);
  static DitherTarget per_channel(int levels);
  static DitherTarget code_levels(std::array<std::vector<std::uint8_t>, 3> codes);
  static DitherTarget pixel_format(const PixelFormat& format);
  static DitherTarget to_palette(Palette palette);  // the domain's choice of entry
  static DitherTarget to_palette(Palette palette, PaletteMatch match);
  // The perceptual choice in NearestColour's space (PaletteMatch::OKLab or
  // CIELAB), for callers that hold a MatchSpace.
  static DitherTarget to_palette(Palette palette, MatchSpace match);
};

// The settings only some methods read (DitherSetting) stay at their
// defaults for the others: dither() refuses one set for a method that would
// ignore it, and names the methods that read it.
struct DitherOptions {
  DitherMethod method = DitherMethod::FloydSteinberg;
  std::optional<Domain> domain;  // unset: Linear for diffusion, Encoded for ordered

  // Error diffusion.
  bool serpentine = false;
  double amount = 1.0;  // the fraction of each error diffused, 0–1

  // Ordered dithering.
  int halftone_size = 4;  // Halftone: n×n, n² + 1 levels
  ScreenSpec screen{};    // Screen: angle, lines per inch, device dots per inch
  int blue_noise_size = 64;
  std::uint64_t blue_noise_seed = 1;
  // A mask of the caller's, used instead of the method's own (any ordered
  // method but threshold, a constant ½, and screen): a blue-noise mask made once for many images,
  // or a custom one.
  std::shared_ptr<const ThresholdMask> mask;
  // To a palette: the reach of the threshold, in the domain's units (0–1).
  std::optional<double> palette_spread;

  // Colour → grey for grey targets, as convert() (ConvertOptions) does it.
  LumaWeights luma = LumaWeights::Space;
  Domain luma_domain = Domain::Linear;

  // Workers (pipeline.hpp's RunOptions::threads; 0 every core); the bytes
  // are the same for every count. Ordered dithering runs strips of rows on
  // them. Error diffusion in raster order runs its rows as a wavefront, each
  // row a block of 64 pixels (and the kernel's reach) behind the one above,
  // so that every error is added in the order one pass adds it; in
  // serpentine order a row needs all of the row above, and it runs on the
  // calling thread.
  unsigned threads = 0;

  // Ordered dithering to two levels a channel from RGB888 to RGB888, or
  // GREY8 to GREY8, under a mask (not a screen) runs a SIMD byte kernel on
  // the engine's own decisions tabulated for every code and mask cell — the
  // same bytes, tested on every target. `fast_paths` false takes the float
  // engine; `simd` caps the target (Scalar: Highway's portable fallback).
  bool fast_paths = true;
  SimdLevel simd = SimdLevel::Best;
};

// The domain a method works in under these options.
Domain dither_domain(const DitherOptions& options) noexcept;
// How a palette target's entries are chosen under these options: the
// target's match, or the default: EncodedRGB in code values; in linear light
// GammaRGB for error diffusion and LinearRGB for ordered dithering.
PaletteMatch dither_palette_match(const DitherTarget& target,
                                  const DitherOptions& options) noexcept;

// The pixel format dither() returns for a source of `source` format (with or
// without alpha) and a target; an error for a target it refuses.
Result<PixelFormat> dither_output_format(const PixelFormat& source, bool source_has_alpha,
                                         const DitherTarget& target);

// The front door. `image` of any format, stride and scan order (an indexed
// image needs its palette).
Result<Image> dither(ConstImageView image, const DitherTarget& target,
                     const DitherOptions& options = {});

// CMYK separations screened for print: the image's encoded RGB (of its own
// space) → CMY = 1 − RGB → CMYK by models/cmyk.hpp's CMY_to_CMYK with
// `separation` (black generation, black fraction and start, ink limit), each
// ink screened by its own clustered-dot screen (ClusteredDotScreen at the
// plate's angle, `lines_per_inch`, `dots_per_inch`): ink where c > t for
// coverage c and threshold t (threshold_mask.hpp's rule, the dot grown from
// its centre). Each plane is the plate as it prints in
// its ink: 0 (black) where ink goes down, full scale (white) where paper
// shows; GREY1 or GREY8 (0/255) by `plane_format`. A flat patch of coverage
// c inks a fraction c of its pixels to within the screen's quantisation:
// within ½/L over any whole period of a screen of L = levels() thresholds
// (tested for every plate). Alpha is ignored (the straight colour is
// separated; an indexed image's palette colours).
struct CMYKScreenOptions {
  CMYKOptions separation{};
  std::array<double, 4> angles_degrees = kDefaultCMYKScreenAngles;  // C, M, Y, K
  double lines_per_inch = 60;
  double dots_per_inch = 300;
  PixelFormat plane_format = formats::GREY1;
};

struct CMYKPlanes {
  std::array<Image, 4> planes;  // C, M, Y, K
};

Result<CMYKPlanes> screen_CMYK(ConstImageView image, const CMYKScreenOptions& options = {});

}  // namespace colourconv::fb
