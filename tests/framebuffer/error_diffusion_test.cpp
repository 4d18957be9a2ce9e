// Error diffusion: the kernel table against its sources, and the contract
// of dither() for the diffusion methods — means kept (or biased as stated),
// the serpentine mirror, the amount, the domains.
//
// The bounds on means come from one identity (dither.hpp): for a flat input
// v over N pixels,
//   Σout = N·v − (1 − amount·W)·Σe − amount·Σ e_j·lost_j,
// where e_j is pixel j's error (v + incoming − output), W the kernel's
// weight sum and lost_j the share of j's weights whose taps fall outside the
// image. With levels 0 and 1, |e_j| ≤ ½ (the induction in dither.hpp), so
//   |mean − v| ≤ (1 − amount·W)·½ + amount·½·Σlost_j / N.
// Σlost_j is computed here from the kernel, pixel by pixel (serpentine rows
// mirrored). For Floyd–Steinberg on 256×256 it is 320 pixels' worth (the
// right column loses 8/16, the left 3/16, the bottom row 9/16): a drift of at
// most 0.0024. On top of that, float arithmetic: each pixel's error is
// rounded a few times at 2⁻²⁴ relative, so N pixels add at most ~1e-7 to the
// mean; kFloatSlack allows 100 times that.
#include "colourconv/fb/error_diffusion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/dither.hpp"
#include "colourconv/models/transfer.hpp"
#include "framebuffer/flat_images.hpp"
#include "framebuffer/photo_like_image.hpp"

namespace colourconv::fb {
namespace {

constexpr double kFloatSlack = 1e-5;
constexpr std::size_t kPatch = 256;

// --- the table ---------------------------------------------------------------------------

// The kernels as DHALF.TXT (Crocker, Boulay and Morra 1991) draws them, the
// current pixel as '*', the rows below centred on it, and as Wikipedia's
// "Atkinson dithering" draws Atkinson's (see error_diffusion.hpp). Transcribed
// from those texts, not from the header.
struct Drawn {
  const char* name;
  int divisor;
  std::vector<std::string> rows;  // columns dx = −2…2, '.' for no tap
};

const std::vector<Drawn>& drawn_kernels() {
  static const std::vector<Drawn> k = {
      {"floyd-steinberg", 16, {". . * 7 .", ". 3 5 1 ."}},
      {"jarvis-judice-ninke", 48, {". . * 7 5", "3 5 7 5 3", "1 3 5 3 1"}},
      {"stucki", 42, {". . * 8 4", "2 4 8 4 2", "1 2 4 2 1"}},
      {"atkinson", 8, {". . * 1 1", ". 1 1 1 .", ". . 1 . ."}},
      {"burkes", 32, {". . * 8 4", "2 4 8 4 2"}},
      {"sierra", 32, {". . * 5 3", "2 4 5 4 2", ". 2 3 2 ."}},
      {"sierra-two-row", 16, {". . * 4 3", "1 2 3 2 1"}},
      {"sierra-lite", 4, {". . * 2 .", ". 1 1 . ."}},
  };
  return k;
}

std::map<std::pair<int, int>, int> taps_of(const Drawn& d) {
  std::map<std::pair<int, int>, int> taps;
  for (std::size_t dy = 0; dy < d.rows.size(); ++dy) {
    std::istringstream in(d.rows[dy]);
    std::string cell;
    for (int dx = -2; in >> cell; ++dx)
      if (cell != "." && cell != "*") taps[{dx, static_cast<int>(dy)}] = std::stoi(cell);
  }
  return taps;
}

TEST(DiffusionKernels, MatchTheirPublishedDrawings) {
  ASSERT_EQ(diffusion_kernels().size(), drawn_kernels().size());
  for (std::size_t i = 0; i < drawn_kernels().size(); ++i) {
    const Drawn& d = drawn_kernels()[i];
    const DiffusionKernel& k = diffusion_kernels()[i];
    SCOPED_TRACE(d.name);
    EXPECT_EQ(k.name, d.name);
    EXPECT_EQ(k.divisor, d.divisor);
    std::map<std::pair<int, int>, int> ours;
    for (const DiffusionTap& t : k.tap_span()) ours[{t.dx, t.dy}] = t.weight;
    EXPECT_EQ(ours, taps_of(d));
  }
}

TEST(DiffusionKernels, WeightsSumToOneExceptAtkinsonsThreeQuarters) {
  for (const DiffusionKernel& k : diffusion_kernels()) {
    SCOPED_TRACE(std::string(k.name));
    const double sum = static_cast<double>(k.weight_sum()) / k.divisor;
    EXPECT_EQ(sum, k.name == "atkinson" ? 0.75 : 1.0);
  }
}

// Header example.
TEST(DiffusionKernels, FloydSteinbergByIdHasItsFourTaps) {
  const DiffusionKernel& k = diffusion_kernel(DiffusionKernelId::FloydSteinberg);
  EXPECT_EQ(k.divisor, 16);
  ASSERT_EQ(k.tap_count, 4);
  const std::vector<std::array<int, 3>> expected = {{1, 0, 7}, {-1, 1, 3}, {0, 1, 5}, {1, 1, 1}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(k.taps[i].dx, expected[i][0]);
    EXPECT_EQ(k.taps[i].dy, expected[i][1]);
    EXPECT_EQ(k.taps[i].weight, expected[i][2]);
  }
  EXPECT_EQ(k.weight_sum(), 16);
  EXPECT_EQ(k.rows_below(), 1);
  EXPECT_EQ(k.reach_left(), 1);
  EXPECT_EQ(k.reach_right(), 1);
}

TEST(DiffusionKernels, ByNameCaseInsensitiveAndUnknownNamesListed) {
  for (std::size_t i = 0; i < diffusion_kernels().size(); ++i) {
    std::string upper(diffusion_kernels()[i].name);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    Result<DiffusionKernelId> id = diffusion_kernel_by_name(upper);
    ASSERT_TRUE(id) << upper;
    EXPECT_EQ(static_cast<std::size_t>(*id), i);
  }
  Result<DiffusionKernelId> bad = diffusion_kernel_by_name("floyd");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("'floyd'"), std::string::npos);
  EXPECT_NE(bad.error().message.find("sierra-lite"), std::string::npos);
}

// --- images and measurements ------------------------------------------------------------

using test::flat_grey32f;
using test::flat_grey8;

double white_fraction(const Image& grey1) {
  EXPECT_EQ(grey1.format(), formats::GREY1);
  const ConstImageView v = grey1.view();
  std::size_t on = 0;
  for (std::size_t y = 0; y < grey1.height(); ++y)
    for (std::size_t x = 0; x < grey1.width(); ++x)
      on += (static_cast<unsigned>(v.row(y)[x / 8]) >> (7 - x % 8)) & 1;
  return static_cast<double>(on) / static_cast<double>(grey1.width() * grey1.height());
}

// Σ over the pixels of the share of their weights that falls outside a
// w × h image, rows right to left mirrored when serpentine.
double lost_weight(const DiffusionKernel& k, std::size_t w, std::size_t h, bool serpentine) {
  double lost = 0;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x)
      for (const DiffusionTap& t : k.tap_span()) {
        const long dx = serpentine && (y % 2) ? -t.dx : t.dx;
        const long tx = static_cast<long>(x) + dx, ty = static_cast<long>(y) + t.dy;
        if (tx < 0 || tx >= static_cast<long>(w) || ty >= static_cast<long>(h))
          lost += static_cast<double>(t.weight) / k.divisor;
      }
  return lost;
}

DitherOptions diffusion(DitherMethod method, Domain domain, bool serpentine = false,
                        double amount = 1.0) {
  DitherOptions o;
  o.method = method;
  o.domain = domain;
  o.serpentine = serpentine;
  o.amount = amount;
  return o;
}

DitherMethod method_of(std::size_t kernel) {
  return static_cast<DitherMethod>(static_cast<std::size_t>(DitherMethod::FloydSteinberg) + kernel);
}

// The wanted value in the domain: the code as an encoded value, or decoded
// by the library's sRGB transfer function.
double in_domain(double encoded, Domain domain) {
  return domain == Domain::Encoded ? encoded : sRGB_decode(encoded);
}

constexpr std::uint8_t kCodes[] = {16, 64, 100, 128, 160, 200, 240};

// --- means ----------------------------------------------------------------------------

TEST(ErrorDiffusion, AFlatGreyKeepsItsMeanInTheDomainItDiffusesIn) {
  for (std::size_t k = 0; k < diffusion_kernels().size(); ++k) {
    const DiffusionKernel& kernel = diffusion_kernels()[k];
    if (kernel.weight_sum() != kernel.divisor) continue;  // Atkinson: below
    for (Domain domain : {Domain::Encoded, Domain::Linear})
      for (bool serpentine : {false, true}) {
        const double bound =
            0.5 * lost_weight(kernel, kPatch, kPatch, serpentine) / (kPatch * kPatch) + kFloatSlack;
        for (std::uint8_t code : kCodes) {
          SCOPED_TRACE(std::string(kernel.name) + (serpentine ? " serpentine" : "") +
                       (domain == Domain::Linear ? " linear" : " encoded") + " code " +
                       std::to_string(code));
          const Image image = flat_grey8(kPatch, kPatch, code);
          Result<Image> out = dither(image.view(), DitherTarget::grey(2),
                                     diffusion(method_of(k), domain, serpentine));
          ASSERT_TRUE(out) << out.error().message;
          const double v = in_domain(code / 255.0, domain);
          EXPECT_NEAR(white_fraction(*out), v, bound);
        }
      }
  }
}

// Where the engine puts the error: one impulse in a black image, against
// levels that are fine (codes 0…100) below the impulse's value and have a
// gap above (100 → 255), so that the impulse of 0.69 leaves a large error
// e = 0.69 − 100/255 and each pixel it reaches shows its share as a code,
// round(255·e·weight/divisor) — the kernel's footprint, read off the image.
// Those pixels then carry errors of under ½/255, which move nothing by a
// whole code (allowed: 1). On an odd row with serpentine on, the footprint
// is mirrored (the scan runs right to left). Every kernel, both directions.
TEST(ErrorDiffusion, TheEngineSpreadsEachKernelsFootprint) {
  std::vector<std::uint8_t> codes;
  for (int c = 0; c <= 100; ++c) codes.push_back(static_cast<std::uint8_t>(c));
  codes.push_back(255);
  const DitherTarget target = DitherTarget::code_levels({codes, codes, codes});
  constexpr std::size_t kW = 24, kH = 8, kX = 11;
  const double e = 0.69 - 100.0 / 255.0;
  for (std::size_t k = 0; k < diffusion_kernels().size(); ++k) {
    const DiffusionKernel& kernel = diffusion_kernels()[k];
    for (const bool serpentine : {false, true}) {
      const std::size_t y0 = serpentine ? 3 : 2;  // an odd row scans right to left
      SCOPED_TRACE(std::string(kernel.name) + (serpentine ? ", serpentine" : ""));
      Image image = flat_grey32f(kW, kH, 0.0f);
      const float impulse = 0.69f;
      std::memcpy(image.view().row(y0) + 4 * kX, &impulse, 4);
      Result<Image> out =
          dither(image.view(), target, diffusion(method_of(k), Domain::Encoded, serpentine));
      ASSERT_TRUE(out) << out.error().message;
      ASSERT_EQ(out->format(), formats::RGB888);
      std::map<std::pair<long, long>, double> want;  // (x, y) → expected code
      for (const DiffusionTap& t : kernel.tap_span()) {
        const long dx = serpentine ? -t.dx : t.dx;
        want[{static_cast<long>(kX) + dx, static_cast<long>(y0) + t.dy}] =
            255 * e * t.weight / kernel.divisor;
      }
      for (std::size_t y = 0; y < kH; ++y)
        for (std::size_t x = 0; x < kW; ++x) {
          if (x == kX && y == y0) continue;  // the impulse itself: code 100
          const double got = static_cast<double>(out->view().row(y)[3 * x]);
          const auto it = want.find({static_cast<long>(x), static_cast<long>(y)});
          EXPECT_NEAR(got, it == want.end() ? 0.0 : it->second, 1.0) << x << ", " << y;
        }
      EXPECT_EQ(static_cast<unsigned>(out->view().row(y0)[3 * kX]), 100u);
    }
  }
}

// A palette of black and white is a 1-bit target too, and keeps the mean in
// the domain it diffuses in, by each domain's default choice of entry. The
// choice is not at the midpoint in linear light (GammaRGB puts the boundary
// at linear 0.2835), so errors run from −0.7165 to 0.2835 rather than ±½:
// the edge term's bound scales with the larger, 0.7165 (≤ 0.72), and the
// value never leaves −½…1½ — error past black is carried, not dropped (which
// made a flat sRGB 50 42 % too light).
TEST(ErrorDiffusion, ABlackAndWhitePaletteKeepsTheMeanToo) {
  const Palette mono = *Palette::make({{0, 0, 0, 255}, {255, 255, 255, 255}});
  const DiffusionKernel& fs = diffusion_kernels()[0];
  const double bound =
      0.72 * lost_weight(fs, kPatch, kPatch, true) / (kPatch * kPatch) + kFloatSlack;
  for (Domain domain : {Domain::Encoded, Domain::Linear})
    for (std::uint8_t code : {8, 50, 100, 128, 200, 250}) {
      SCOPED_TRACE((domain == Domain::Linear ? "linear, code " : "encoded, code ") +
                   std::to_string(code));
      const Image image = flat_grey8(kPatch, kPatch, code);
      Result<Image> out = dither(image.view(), DitherTarget::to_palette(mono),
                                 diffusion(DitherMethod::FloydSteinberg, domain, true));
      ASSERT_TRUE(out) << out.error().message;
      std::size_t white = 0;
      for (std::byte b : out->bytes()) white += b == std::byte{1};
      EXPECT_NEAR(static_cast<double>(white) / (kPatch * kPatch), in_domain(code / 255.0, domain),
                  bound);
    }
}

// Atkinson diffuses ¾ of each error and drops ¼: by the identity the mean
// moves by −¼·mean(e). Below ½ most pixels are black with positive errors
// (the area is owed light it never gets), above ½ the reverse: the bias
// pulls toward the nearer of black and white — darker shadows and brighter
// highlights, the design's added contrast — by at most ¼·½ = 0.125.
TEST(ErrorDiffusion, AtkinsonLosesAQuarterOfTheErrorTowardTheNearerLevel) {
  const DiffusionKernel& kernel = diffusion_kernel(DiffusionKernelId::Atkinson);
  for (Domain domain : {Domain::Encoded, Domain::Linear})
    for (std::uint8_t code : kCodes) {
      const double v = in_domain(code / 255.0, domain);
      SCOPED_TRACE(std::to_string(code) + " → " + std::to_string(v));
      const Image image = flat_grey8(kPatch, kPatch, code);
      Result<Image> out =
          dither(image.view(), DitherTarget::grey(2), diffusion(DitherMethod::Atkinson, domain));
      ASSERT_TRUE(out);
      const double mean = white_fraction(*out);
      const double edge =
          0.75 * 0.5 * lost_weight(kernel, kPatch, kPatch, false) / (kPatch * kPatch);
      EXPECT_LE(std::fabs(mean - v), 0.25 * 0.5 + edge + kFloatSlack);
      if (v < 0.45) {
        EXPECT_LT(mean, v) << "darker below one half";
      }
      if (v > 0.55) {
        EXPECT_GT(mean, v) << "brighter above one half";
      }
    }
}

TEST(ErrorDiffusion, AmountBelowOneBiasesTowardTheNearerLevelWithinTheStatedBound) {
  const DiffusionKernel& kernel = diffusion_kernel(DiffusionKernelId::FloydSteinberg);
  const double edge = 0.5 * lost_weight(kernel, kPatch, kPatch, false) / (kPatch * kPatch);
  for (double amount : {0.0, 0.25, 0.5, 0.75, 0.9})
    for (std::uint8_t code : kCodes) {
      const double v = code / 255.0;
      SCOPED_TRACE("amount " + std::to_string(amount) + " code " + std::to_string(code));
      const Image image = flat_grey8(kPatch, kPatch, code);
      Result<Image> out =
          dither(image.view(), DitherTarget::grey(2),
                 diffusion(DitherMethod::FloydSteinberg, Domain::Encoded, false, amount));
      ASSERT_TRUE(out);
      const double mean = white_fraction(*out);
      EXPECT_LE(std::fabs(mean - v), (1 - amount) * 0.5 + amount * edge + kFloatSlack);
      // Toward the nearer level, away from the balance at ½ (where code 128,
      // 0.502, settles into a checkerboard of mean 0.5 at every amount).
      if (v < 0.45) {
        EXPECT_LE(mean, v + amount * edge + kFloatSlack);
      }
      if (v > 0.55) {
        EXPECT_GE(mean, v - amount * edge - kFloatSlack);
      }
    }
}

// Amount 0 diffuses nothing: each pixel is its nearest level, the threshold
// method's result, in either domain.
TEST(ErrorDiffusion, AmountZeroIsTheThreshold) {
  const Image image = test::photo_like_image(97, 61, 5);
  for (Domain domain : {Domain::Encoded, Domain::Linear}) {
    DitherOptions threshold;
    threshold.method = DitherMethod::Threshold;
    threshold.domain = domain;
    const Image expected = *dither(image.view(), DitherTarget::per_channel(2), threshold);
    for (std::size_t k = 0; k < diffusion_kernels().size(); ++k) {
      const Image got = *dither(image.view(), DitherTarget::per_channel(2),
                                diffusion(method_of(k), domain, k % 2 == 1, 0.0));
      EXPECT_TRUE(std::equal(got.bytes().begin(), got.bytes().end(), expected.bytes().begin()))
          << diffusion_kernels()[k].name;
    }
  }
}

// --- serpentine ---------------------------------------------------------------------------

Image mirrored(const Image& image) {
  Image out = *Image::make(image.width(), image.height(), image.format());
  const std::size_t bpp = image.format().bytes_per_pixel(), w = image.width();
  const ImageView to = out.view();
  const ConstImageView from = image.view();
  for (std::size_t y = 0; y < image.height(); ++y)
    for (std::size_t x = 0; x < w; ++x)
      std::memcpy(to.row(y) + x * bpp, from.row(y) + (w - 1 - x) * bpp, bpp);
  return out;
}

// A black row diffuses no error at all (0 is a level: every error is 0), so
// an image with a black row on top is dithered as if its first row were row
// 1: right to left. Serpentine on the mirrored image scans each row in the
// opposite direction over the mirrored pixels with the kernel mirrored back,
// so it must give the mirror image of that, row for row — every tap, in every
// row, for every kernel.
TEST(ErrorDiffusion, SerpentineRowsUseTheMirroredKernel) {
  const Image photo = test::photo_like_image(83, 40, 11);
  Image grey = *Image::make(83, 40, formats::GREY8);
  ASSERT_TRUE(convert(photo.view(), grey.view()));
  Image padded = *Image::make(83, 41, formats::GREY8);  // row 0 black
  for (std::size_t y = 0; y < 40; ++y)
    std::memcpy(padded.view().row(y + 1), grey.view().row(y), 83);
  for (std::size_t k = 0; k < diffusion_kernels().size(); ++k)
    for (Domain domain : {Domain::Encoded, Domain::Linear}) {
      SCOPED_TRACE(std::string(diffusion_kernels()[k].name));
      const DitherOptions o = diffusion(method_of(k), domain, true);
      const Image a = *dither(mirrored(grey).view(), DitherTarget::grey(16), o);
      const Image b = *dither(padded.view(), DitherTarget::grey(16), o);
      for (std::size_t y = 0; y < 40; ++y)
        for (std::size_t x = 0; x < 83; ++x)
          ASSERT_EQ(a.view().row(y)[x], b.view().row(y + 1)[82 - x]) << x << ", " << y;
    }
}

TEST(ErrorDiffusion, SerpentineAndRasterBothKeepTheMeanButDiffer) {
  const DiffusionKernel& kernel = diffusion_kernel(DiffusionKernelId::FloydSteinberg);
  const Image image = flat_grey8(kPatch, kPatch, 90);
  const Image raster = *dither(image.view(), DitherTarget::grey(2),
                               diffusion(DitherMethod::FloydSteinberg, Domain::Linear));
  const Image serpentine = *dither(image.view(), DitherTarget::grey(2),
                                   diffusion(DitherMethod::FloydSteinberg, Domain::Linear, true));
  const double v = sRGB_decode(90 / 255.0);
  for (bool s : {false, true})
    EXPECT_NEAR(white_fraction(s ? serpentine : raster), v,
                0.5 * lost_weight(kernel, kPatch, kPatch, s) / (kPatch * kPatch) + kFloatSlack);
  EXPECT_FALSE(
      std::equal(raster.bytes().begin(), raster.bytes().end(), serpentine.bytes().begin()));
}

// --- domains ------------------------------------------------------------------------------

// A flat sRGB-encoded 0.5: diffusing code values makes half the pixels
// white; diffusing linear light makes sRGB_decode(0.5) ≈ 21.4 % white, the
// same light as the original.
TEST(ErrorDiffusion, TheDomainsDifferInTheExpectedDirection) {
  const Image image = flat_grey32f(kPatch, kPatch, 0.5f);
  const DiffusionKernel& kernel = diffusion_kernel(DiffusionKernelId::FloydSteinberg);
  const double bound =
      0.5 * lost_weight(kernel, kPatch, kPatch, false) / (kPatch * kPatch) + kFloatSlack;
  const Image encoded = *dither(image.view(), DitherTarget::grey(2),
                                diffusion(DitherMethod::FloydSteinberg, Domain::Encoded));
  const Image linear = *dither(image.view(), DitherTarget::grey(2),
                               diffusion(DitherMethod::FloydSteinberg, Domain::Linear));
  EXPECT_NEAR(white_fraction(encoded), 0.5, bound);
  EXPECT_NEAR(white_fraction(linear), sRGB_decode(0.5), bound);
  EXPECT_NEAR(sRGB_decode(0.5), 0.214, 5e-4);  // the figure in dither.hpp
  // And linear is the default for error diffusion.
  DitherOptions by_default;
  by_default.method = DitherMethod::FloydSteinberg;
  const Image d = *dither(image.view(), DitherTarget::grey(2), by_default);
  EXPECT_TRUE(std::equal(d.bytes().begin(), d.bytes().end(), linear.bytes().begin()));
}

// Levels beyond two: n levels evenly spaced in encoded values, the mean kept
// in linear light (levels decoded) — 5 levels of a flat sRGB 0.3.
TEST(ErrorDiffusion, AFlatValueBetweenLevelsKeepsItsLinearMean) {
  const Image image = flat_grey32f(kPatch, kPatch, 0.3f);
  const DiffusionKernel& kernel = diffusion_kernel(DiffusionKernelId::Stucki);
  const Image out =
      *dither(image.view(), DitherTarget::grey(5), diffusion(DitherMethod::Stucki, Domain::Linear));
  ASSERT_EQ(out.format(), formats::GREY8);
  double light = 0;
  for (std::size_t y = 0; y < kPatch; ++y)
    for (std::size_t x = 0; x < kPatch; ++x)
      light += sRGB_decode(static_cast<unsigned>(out.view().row(y)[x]) / 255.0);
  // The levels 0.25 and 0.5 (codes 64, 128) bracket 0.3; the widest gap in
  // linear light is between the top two levels, half of it bounds |e|.
  const double half_gap = 0.5 * (1.0 - sRGB_decode(191 / 255.0));
  EXPECT_NEAR(
      light / (kPatch * kPatch), sRGB_decode(0.3),
      half_gap * lost_weight(kernel, kPatch, kPatch, false) / (kPatch * kPatch) + kFloatSlack);
}

TEST(ErrorDiffusion, IsDeterministic) {
  const Image image = test::photo_like_image(120, 80, 9);
  for (std::size_t k = 0; k < diffusion_kernels().size(); ++k) {
    const DitherOptions o = diffusion(method_of(k), Domain::Linear, true, 0.8);
    const Image a = *dither(image.view(), DitherTarget::per_channel(3), o);
    const Image b = *dither(image.view(), DitherTarget::per_channel(3), o);
    EXPECT_TRUE(std::equal(a.bytes().begin(), a.bytes().end(), b.bytes().begin()));
  }
}

}  // namespace
}  // namespace colourconv::fb
