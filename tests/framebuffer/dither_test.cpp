// dither(): the method names, every kind of target and what it may emit,
// ordered dithering's counts, pixel formats (RGB565, RGBA4444, RGBA5551),
// palettes, alpha, the domains, strided and re-ordered inputs, the general
// path against the 8-bit one, CMYK separations, and bad input.
//
// Expected values are computed here from the contract in dither.hpp and
// threshold_mask.hpp (ranks, the rule "on iff v > (rank + ½)/N", levels at
// round(k·255/(n−1))), in integers where they can be, not by the engine.
#include "colourconv/fb/dither.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "colourconv/fb/builtin_palettes.hpp"
#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/sample_rules.hpp"
#include "colourconv/models/transfer.hpp"
#include "framebuffer/flat_images.hpp"
#include "framebuffer/photo_like_image.hpp"

namespace colourconv::fb {
namespace {

// --- helpers -------------------------------------------------------------------------------

// The default 64×64 blue-noise mask, made once for the whole suite (making
// it takes a noticeable fraction of a second; dither() making its own is
// tested in OrderedDither.BlueNoise*).
const std::shared_ptr<const ThresholdMask>& blue_noise() {
  static const auto mask = std::make_shared<const ThresholdMask>(*blue_noise_mask());
  return mask;
}

DitherOptions with(DitherMethod method, std::optional<Domain> domain = std::nullopt) {
  DitherOptions o;
  o.method = method;
  o.domain = domain;
  if (method == DitherMethod::BlueNoise) o.mask = blue_noise();
  return o;
}

constexpr DitherMethod kDiffusionMethods[] = {
    DitherMethod::FloydSteinberg, DitherMethod::JarvisJudiceNinke,
    DitherMethod::Stucki,         DitherMethod::Atkinson,
    DitherMethod::Burkes,         DitherMethod::Sierra,
    DitherMethod::SierraTwoRow,   DitherMethod::SierraLite};
constexpr DitherMethod kOrderedMethods[] = {
    DitherMethod::Threshold, DitherMethod::Bayer2,    DitherMethod::Bayer4,   DitherMethod::Bayer8,
    DitherMethod::Bayer16,   DitherMethod::BlueNoise, DitherMethod::Halftone, DitherMethod::Screen};

std::string name_of(DitherMethod m) {
  return std::string(dither_method_info(m).name);
}

Image flat(const PixelFormat& format, std::size_t w, std::size_t h,
           std::initializer_list<std::uint8_t> bytes) {
  Image image = *Image::make(w, h, format);
  const ImageView v = image.view();
  const std::vector<std::uint8_t> px(bytes);
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x)
      for (std::size_t i = 0; i < px.size(); ++i) v.row(y)[x * px.size() + i] = std::byte{px[i]};
  return image;
}

using test::flat_grey32f;

int bit(const ConstImageView& grey1, std::size_t x, std::size_t y) {
  return (static_cast<unsigned>(grey1.row(y)[x / 8]) >> (7 - x % 8)) & 1;
}
int bit(const Image& grey1, std::size_t x, std::size_t y) {
  return bit(grey1.view(), x, y);
}

std::size_t ones(const Image& grey1) {
  const ConstImageView v = grey1.view();
  std::size_t n = 0;
  for (std::size_t y = 0; y < grey1.height(); ++y)
    for (std::size_t x = 0; x < grey1.width(); ++x) n += static_cast<std::size_t>(bit(v, x, y));
  return n;
}

bool same_pixels(const Image& a, const Image& b) {
  if (a.format() != b.format() || a.width() != b.width() || a.height() != b.height()) return false;
  const std::size_t row = a.layout().row_bytes();
  for (std::size_t y = 0; y < a.height(); ++y)
    if (!std::equal(a.view().row(y), a.view().row(y) + row, b.view().row(y))) return false;
  return true;
}

Image converted(const Image& src, const PixelFormat& format) {
  Image out = *Image::make(src.width(), src.height(), format);
  out.set_space(src.space());
  if (src.palette()) out.set_palette(*src.palette());
  Result<ConvertReport> r = convert(src.view(), out.view());
  EXPECT_TRUE(r) << r.error().message;
  return out;
}

// n levels evenly spaced in encoded values, as 8-bit codes, halves rounded up.
std::set<unsigned> even_codes(int n) {
  std::set<unsigned> codes;
  for (int k = 0; k < n; ++k)
    codes.insert(static_cast<unsigned>(std::floor(k * 255.0 / (n - 1) + 0.5)));
  return codes;
}

std::vector<std::uint8_t> replicated_codes(int bits) {
  std::vector<std::uint8_t> codes;
  for (std::uint32_t k = 0; k <= max_code(bits); ++k)
    codes.push_back(static_cast<std::uint8_t>(rescale_code(k, bits, 8)));
  return codes;
}

// --- names ---------------------------------------------------------------------------------

TEST(DitherMethods, TheNamesScriptsRelyOnInOrder) {
  const std::vector<std::string> expected = {
      "threshold",  "bayer2",   "bayer4", "bayer8",          "bayer16",
      "blue-noise", "halftone", "screen", "floyd-steinberg", "jarvis-judice-ninke",
      "stucki",     "atkinson", "burkes", "sierra",          "sierra-two-row",
      "sierra-lite"};
  ASSERT_EQ(dither_methods().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const DitherMethodInfo& m = dither_methods()[i];
    EXPECT_EQ(m.name, expected[i]);
    EXPECT_EQ(static_cast<std::size_t>(m.method), i);
    EXPECT_FALSE(m.help.empty());
    std::string upper = expected[i];
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    Result<DitherMethod> found = dither_method_by_name(upper);
    ASSERT_TRUE(found) << upper;
    EXPECT_EQ(*found, m.method);
    const bool diffusion = i >= 8;
    EXPECT_EQ(m.family, diffusion ? DitherFamily::ErrorDiffusion : DitherFamily::Ordered);
    EXPECT_EQ(diffusion_kernel_of(m.method).has_value(), diffusion);
    if (diffusion) {
      EXPECT_EQ(diffusion_kernel(*diffusion_kernel_of(m.method)).name, m.name);
    }
  }
}

TEST(DitherMethods, UnknownNamesAreErrorsThatListTheMethods) {
  Result<DitherMethod> bad = dither_method_by_name("floyd");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("unknown dither method 'floyd'"), std::string::npos);
  EXPECT_NE(bad.error().message.find("bayer16"), std::string::npos);
  EXPECT_NE(bad.error().message.find("sierra-lite"), std::string::npos);
  EXPECT_TRUE(domain_by_name("Linear"));
  EXPECT_EQ(*domain_by_name("encoded"), Domain::Encoded);
  EXPECT_FALSE(domain_by_name("gamma"));
}

TEST(DitherMethods, DefaultDomains) {
  for (DitherMethod m : kDiffusionMethods) EXPECT_EQ(dither_domain(with(m)), Domain::Linear);
  for (DitherMethod m : kOrderedMethods) EXPECT_EQ(dither_domain(with(m)), Domain::Encoded);
  EXPECT_EQ(dither_domain(with(DitherMethod::Bayer8, Domain::Linear)), Domain::Linear);
}

// --- the header's examples ------------------------------------------------------------

TEST(Dither, HeaderExampleFloydSteinbergRowOfFour) {
  const Image row = flat(formats::GREY8, 4, 1, {128});
  const Image out = *dither(row.view(), DitherTarget::grey(2),
                            with(DitherMethod::FloydSteinberg, Domain::Encoded));
  EXPECT_EQ(bit(out, 0, 0), 1);
  EXPECT_EQ(bit(out, 1, 0), 0);
  EXPECT_EQ(bit(out, 2, 0), 1);
  EXPECT_EQ(bit(out, 3, 0), 0);
}

TEST(Dither, HeaderExampleBayer4OnCode128) {
  const Image patch = flat(formats::GREY8, 4, 4, {128});
  const Image out = *dither(patch.view(), DitherTarget::grey(2), with(DitherMethod::Bayer4));
  const ThresholdMask mask = *bayer_matrix(4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      EXPECT_EQ(bit(out, static_cast<std::size_t>(x), static_cast<std::size_t>(y)),
                mask.rank_at(x, y) < 8 ? 1 : 0);
  EXPECT_EQ(ones(out), 8u);
}

// --- ordered counts ---------------------------------------------------------------------

// On iff code/255 > (rank + ½)/N, i.e. 255·(2·rank + 1) < 2·N·code: the
// count of ranks that pass, in integers.
std::size_t expected_on(std::uint64_t n_cells, std::uint64_t code) {
  std::size_t on = 0;
  for (std::uint64_t r = 0; r < n_cells; ++r) on += 255 * (2 * r + 1) < 2 * n_cells * code;
  return on;
}

TEST(OrderedDither, AFlatLevelWithABayerMaskTurnsOnTheExpectedCount) {
  const std::pair<DitherMethod, int> bayers[] = {{DitherMethod::Bayer2, 2},
                                                 {DitherMethod::Bayer4, 4},
                                                 {DitherMethod::Bayer8, 8},
                                                 {DitherMethod::Bayer16, 16}};
  for (const auto& [method, n] : bayers)
    for (unsigned code : {0u, 1u, 17u, 64u, 127u, 128u, 200u, 254u, 255u}) {
      SCOPED_TRACE(name_of(method) + " code " + std::to_string(code));
      // Two tiles by three, offset nowhere: each tile holds every rank once.
      const std::size_t side = static_cast<std::size_t>(n);
      const Image image =
          flat(formats::GREY8, 2 * side, 3 * side, {static_cast<std::uint8_t>(code)});
      const Image out = *dither(image.view(), DitherTarget::grey(2), with(method));
      EXPECT_EQ(ones(out), 6 * expected_on(side * side, code));
      // And which: the ranks below the count.
      const ThresholdMask mask = *bayer_matrix(n);
      const std::size_t count = expected_on(side * side, code);
      for (std::size_t y = 0; y < out.height(); ++y)
        for (std::size_t x = 0; x < out.width(); ++x)
          ASSERT_EQ(bit(out, x, y),
                    mask.rank_at(static_cast<int>(x), static_cast<int>(y)) < count ? 1 : 0);
    }
}

// The course text's halftones: level k of an n×n pattern turns on exactly k
// pixels (v = k/n², exact in float for the powers of two, and never within
// a float's rounding of a threshold (rank + ½)/n² for the others).
TEST(OrderedDither, AHalftoneOfLevelKHasExactlyKPixelsOn) {
  for (int n = 2; n <= 8; ++n)
    for (int k = 0; k <= n * n; ++k) {
      const float v = static_cast<float>(k) / static_cast<float>(n * n);
      const Image image = flat_grey32f(static_cast<std::size_t>(n), static_cast<std::size_t>(n), v);
      DitherOptions o = with(DitherMethod::Halftone);
      o.halftone_size = n;
      Result<Image> out = dither(image.view(), DitherTarget::grey(2), o);
      ASSERT_TRUE(out) << out.error().message;
      EXPECT_EQ(ones(*out), static_cast<std::size_t>(k)) << n << "x" << n << " level " << k;
    }
}

TEST(OrderedDither, BlueNoiseTurnsOnKPixelsOfEachTileAndAcceptsACachedMask) {
  const auto mask = std::make_shared<const ThresholdMask>(*blue_noise_mask(16, 7));
  for (int k : {0, 1, 25, 128, 200, 256}) {
    const Image image = flat_grey32f(32, 16, static_cast<float>(k) / 256.0f);
    DitherOptions o;
    o.method = DitherMethod::BlueNoise;
    o.blue_noise_size = 16, o.blue_noise_seed = 7;
    const Image made = *dither(image.view(), DitherTarget::grey(2), o);
    EXPECT_EQ(ones(made), 2u * static_cast<std::size_t>(k));
    o.mask = mask;
    o.blue_noise_size = 64;  // ignored: the mask given is used
    const Image cached = *dither(image.view(), DitherTarget::grey(2), o);
    EXPECT_TRUE(same_pixels(made, cached));
  }
}

// threshold_mask.hpp's example: a 5×5 cell at 0°, v = 1/25 inks the single
// pixel at each dot's centre.
TEST(OrderedDither, ScreenExampleLightestDotIsTheCentrePixel) {
  const Image image = flat_grey32f(20, 15, 1.0f / 25.0f);
  DitherOptions o = with(DitherMethod::Screen);
  o.screen = {0.0, 60.0, 300.0};
  const Image out = *dither(image.view(), DitherTarget::grey(2), o);
  for (std::size_t y = 0; y < 15; ++y)
    for (std::size_t x = 0; x < 20; ++x)
      EXPECT_EQ(bit(out, x, y), x % 5 == 0 && y % 5 == 0) << x << "," << y;
}

// Ordered dithering in linear light puts the threshold on the fraction of
// light between the levels: a flat sRGB 0.5 against bayer8 turns on the
// ranks below 64·decode(0.5) ≈ 13.7 (14 of 64), against 32 in code values.
TEST(OrderedDither, TheDomainsPlaceTheThresholdOnLightOrCodes) {
  const Image image = flat_grey32f(8, 8, 0.5f);
  const Image encoded = *dither(image.view(), DitherTarget::grey(2), with(DitherMethod::Bayer8));
  const Image linear =
      *dither(image.view(), DitherTarget::grey(2), with(DitherMethod::Bayer8, Domain::Linear));
  const double l = sRGB_decode(0.5);
  std::size_t expected = 0;
  for (int r = 0; r < 64; ++r) expected += l > (r + 0.5) / 64;
  EXPECT_EQ(ones(encoded), 32u);
  EXPECT_EQ(ones(linear), expected);
  EXPECT_EQ(expected, 14u);
}

// --- what each target may emit ---------------------------------------------------------

TEST(Dither, ToNLevelsEmitsOnlyTheNLevels) {
  const Image photo = test::photo_like_image(64, 48, 4);
  for (int n : {2, 3, 5, 7, 16, 100, 256})
    for (DitherMethod m : {DitherMethod::FloydSteinberg, DitherMethod::Sierra, DitherMethod::Bayer8,
                           DitherMethod::BlueNoise, DitherMethod::Threshold})
      for (Domain d : {Domain::Linear, Domain::Encoded}) {
        SCOPED_TRACE(name_of(m) + " n " + std::to_string(n));
        const std::set<unsigned> allowed = even_codes(n);
        const Image rgb = *dither(photo.view(), DitherTarget::per_channel(n), with(m, d));
        ASSERT_EQ(rgb.format(), formats::RGB888);
        std::set<unsigned> seen;
        for (std::byte b : rgb.bytes()) seen.insert(static_cast<unsigned>(b));
        EXPECT_TRUE(std::includes(allowed.begin(), allowed.end(), seen.begin(), seen.end()));
        if (n <= 7) {
          EXPECT_GE(seen.size(), 2u);
        }
        const Image grey = *dither(photo.view(), DitherTarget::grey(n), with(m, d));
        if (n == 2) continue;  // GREY1: the bits
        ASSERT_EQ(grey.format(), formats::GREY8);
        for (std::byte b : grey.bytes()) ASSERT_TRUE(allowed.count(static_cast<unsigned>(b)));
      }
}

TEST(Dither, ToAPaletteEmitsOnlyPaletteEntries) {
  const Image photo = test::photo_like_image(80, 60, 6);
  const Palette cga = *builtin_palette("cga");
  const Palette odd = *Palette::make({{10, 200, 30, 255},
                                      {250, 250, 240, 255},
                                      {5, 5, 60, 255},
                                      {200, 40, 40, 255},
                                      {128, 128, 128, 255}});
  for (const Palette* p : {&cga, &odd})
    for (DitherMethod m :
         {DitherMethod::FloydSteinberg, DitherMethod::Atkinson, DitherMethod::JarvisJudiceNinke,
          DitherMethod::Bayer8, DitherMethod::BlueNoise})
      for (Domain d : {Domain::Linear, Domain::Encoded})
        for (PaletteMatch match :
             {PaletteMatch::GammaRGB, PaletteMatch::LinearRGB, PaletteMatch::EncodedRGB,
              PaletteMatch::OKLab, PaletteMatch::CIELAB}) {
          SCOPED_TRACE(name_of(m));
          Result<Image> out = dither(photo.view(), DitherTarget::to_palette(*p, match), with(m, d));
          ASSERT_TRUE(out) << out.error().message;
          ASSERT_EQ(out->format(), formats::INDEXED8);
          ASSERT_NE(out->palette(), nullptr);
          EXPECT_EQ(*out->palette(), *p);
          std::set<unsigned> used;
          for (std::byte b : out->bytes()) used.insert(static_cast<unsigned>(b));
          EXPECT_LT(*used.rbegin(), p->size());
          EXPECT_GE(used.size(), 3u) << "a dither mixes entries";
        }
}

// With nothing diffused, each pixel of an 8-bit image is its own colour's
// entry: by EncodedRGB the least (Δr² + Δg² + Δb²), ties to the lowest
// index, computed here by a loop over every entry — on random colours and
// random palettes of every size class, and on a palette with repeated
// entries (the tie rule).
TEST(Dither, EncodedRGBMatchIsTheNearestEntryByCodeDistance) {
  std::uint64_t state = 77;
  const auto next = [&] { return static_cast<std::uint8_t>(test::splitmix64(state) >> 56); };
  Image image = *Image::make(128, 64, formats::RGB888);
  for (std::byte& b : image.bytes()) b = std::byte{next()};
  for (std::size_t size : {1u, 2u, 5u, 16u, 100u, 256u, 0u}) {
    std::vector<Rgba8> entries;
    if (size == 0) {  // repeats: ties go to the first
      for (int i = 0; i < 40; ++i) entries.push_back({next(), next(), next(), 255});
      for (int i = 0; i < 40; ++i) entries.push_back(entries[static_cast<std::size_t>(i)]);
    } else {
      for (std::size_t i = 0; i < size; ++i) entries.push_back({next(), next(), next(), 255});
    }
    const Palette palette = *Palette::make(entries);
    for (Domain d : {Domain::Linear, Domain::Encoded}) {
      DitherOptions o = with(DitherMethod::FloydSteinberg, d);
      o.amount = 0;
      const Image out =
          *dither(image.view(), DitherTarget::to_palette(palette, PaletteMatch::EncodedRGB), o);
      const ConstImageView in = image.view(), got = out.view();
      for (std::size_t y = 0; y < 64; ++y)
        for (std::size_t x = 0; x < 128; ++x) {
          const std::byte* p = in.row(y) + 3 * x;
          std::size_t best = 0;
          long best_d = -1;
          for (std::size_t i = 0; i < palette.size(); ++i) {
            const long dr = static_cast<long>(p[0]) - palette[i].r,
                       dg = static_cast<long>(p[1]) - palette[i].g,
                       db = static_cast<long>(p[2]) - palette[i].b;
            const long dist = dr * dr + dg * dg + db * db;
            if (best_d < 0 || dist < best_d) best_d = dist, best = i;
          }
          ASSERT_EQ(static_cast<std::size_t>(got.row(y)[x]), best) << x << ", " << y;
        }
    }
  }
  EXPECT_EQ(DitherTarget::to_palette(Palette{}, MatchSpace::CIELAB).match, PaletteMatch::CIELAB);
  EXPECT_EQ(*palette_match_by_name("RGB"), PaletteMatch::EncodedRGB);
  EXPECT_EQ(*palette_match_by_name("Gamma-RGB"), PaletteMatch::GammaRGB);
  EXPECT_EQ(*palette_match_by_name("cielab"), PaletteMatch::CIELAB);
  EXPECT_FALSE(palette_match_by_name("xyz"));
  for (PaletteMatch m : {PaletteMatch::GammaRGB, PaletteMatch::LinearRGB, PaletteMatch::EncodedRGB,
                         PaletteMatch::OKLab, PaletteMatch::CIELAB})
    EXPECT_EQ(*palette_match_by_name(palette_match_name(m)), m);
}

// GammaRGB, with nothing diffused: each pixel's entry is the nearest by
// Euclidean distance between R, G, B as linear light to the power 0.5499
// (libimagequant's internal gamma), computed here in double by a loop over
// every entry. The library measures in integers of 2⁻¹⁴, so the entry it
// picks may lose to the best by the rounding of the coordinates: each is
// within 2⁻¹⁵, so a squared distance moves by at most Σ 2·|Δ|·2⁻¹⁴ + 3·2⁻²⁸
// ≤ 6.1·2⁻¹⁴ with |Δ| ≤ 1 — the tolerance, far below the typical gap
// between two entries' distances. And it is the default of linear light:
// an unset match equals GammaRGB there and EncodedRGB in code values.
TEST(Dither, GammaRGBMatchIsTheNearestEntryInLinearLightToThePower0_5499) {
  std::uint64_t state = 78;
  const auto next = [&] { return static_cast<std::uint8_t>(test::splitmix64(state) >> 56); };
  Image image = *Image::make(128, 64, formats::RGB888);
  for (std::byte& b : image.bytes()) b = std::byte{next()};
  const TransferFunction& srgb = image.space().transfer;
  const auto coordinate = [&](int code) { return std::pow(srgb.decode(code / 255.0), 0.5499); };
  for (std::size_t size : {2u, 16u, 256u}) {
    std::vector<Rgba8> entries;
    for (std::size_t i = 0; i < size; ++i) entries.push_back({next(), next(), next(), 255});
    const Palette palette = *Palette::make(entries);
    DitherOptions o = with(DitherMethod::FloydSteinberg, Domain::Linear);
    o.amount = 0;
    const Image out =
        *dither(image.view(), DitherTarget::to_palette(palette, PaletteMatch::GammaRGB), o);
    const ConstImageView in = image.view(), got = out.view();
    const auto distance = [&](const std::byte* p, std::size_t i) {
      const int e[3] = {palette[i].r, palette[i].g, palette[i].b};
      double d = 0;
      for (int c = 0; c < 3; ++c) {
        const double t = coordinate(static_cast<int>(p[c])) - coordinate(e[c]);
        d += t * t;
      }
      return d;
    };
    int exact = 0;
    for (std::size_t y = 0; y < 64; ++y)
      for (std::size_t x = 0; x < 128; ++x) {
        const std::byte* p = in.row(y) + 3 * x;
        std::size_t best = 0;
        for (std::size_t i = 1; i < palette.size(); ++i)
          if (distance(p, i) < distance(p, best)) best = i;
        const auto chosen = static_cast<std::size_t>(got.row(y)[x]);
        ASSERT_LE(distance(p, chosen), distance(p, best) + 6.1 / 16384) << x << ", " << y;
        exact += chosen == best;
      }
    EXPECT_GE(exact, 128 * 64 * 99 / 100) << "the rounding decides only near-ties";
    // The default of linear light; code values choose by EncodedRGB.
    EXPECT_TRUE(same_pixels(out, *dither(image.view(), DitherTarget::to_palette(palette), o)));
    DitherOptions encoded = with(DitherMethod::FloydSteinberg, Domain::Encoded);
    encoded.amount = 0;
    EXPECT_TRUE(
        same_pixels(*dither(image.view(), DitherTarget::to_palette(palette), encoded),
                    *dither(image.view(),
                            DitherTarget::to_palette(palette, PaletteMatch::EncodedRGB), encoded)));
    EXPECT_EQ(dither_palette_match(DitherTarget::to_palette(palette), o), PaletteMatch::GammaRGB);
    EXPECT_EQ(dither_palette_match(DitherTarget::to_palette(palette), encoded),
              PaletteMatch::EncodedRGB);
  }
}

// Ordered dithering to a black-and-white palette, with each domain's default
// choice of entry, is the 1-bit rule: black and white come back as they are,
// and a flat grey turns on the share of pixels grey(2) turns on (within one
// pixel of a 64×64 patch per code rounding of the shifted value) — in linear
// light 21.4 % for sRGB 128, not the 44 % a choice by GammaRGB's power would
// give.
TEST(Dither, OrderedToBlackAndWhiteIsTheOneBitRuleInEitherDomain) {
  const Palette mono = *Palette::make({{0, 0, 0, 255}, {255, 255, 255, 255}});
  for (DitherMethod m : {DitherMethod::Bayer8, DitherMethod::BlueNoise, DitherMethod::Halftone})
    for (Domain d : {Domain::Linear, Domain::Encoded}) {
      SCOPED_TRACE(name_of(m) + (d == Domain::Linear ? " linear" : " encoded"));
      const DitherOptions o = with(m, d);
      EXPECT_EQ(dither_palette_match(DitherTarget::to_palette(mono), o),
                d == Domain::Linear ? PaletteMatch::LinearRGB : PaletteMatch::EncodedRGB);
      for (const std::uint8_t code : {0, 255, 128, 40, 200}) {
        const Image grey = flat(formats::RGB888, 64, 64, {code, code, code});
        const Image out = *dither(grey.view(), DitherTarget::to_palette(mono), o);
        std::size_t white = 0;
        for (std::byte b : out.bytes()) white += b == std::byte{1};
        if (code == 0 || code == 255) {
          EXPECT_EQ(white, code == 0 ? 0u : 64u * 64) << int(code);
          continue;
        }
        const std::size_t want = ones(*dither(grey.view(), DitherTarget::grey(2), o));
        EXPECT_NEAR(static_cast<double>(white), static_cast<double>(want), 64) << int(code);
      }
    }
}

// Error toward a colour beyond every entry is dropped: black against a
// palette of two greys (64 and 192) is clamped to the nearer grey's own
// value and carries no error, so the rows of black above a row of colour
// leave it exactly as that row dithers on its own.
TEST(Dither, ErrorTowardAColourNoEntryReachesIsDropped) {
  const Palette greys = *Palette::make({{64, 64, 64, 255}, {192, 192, 192, 255}});
  const Image photo = test::photo_like_image(90, 1, 21);
  Image tall = *Image::make(90, 12, formats::RGB888);  // 11 black rows, then the photo's row
  std::memcpy(tall.view().row(11), photo.view().row(0), 90 * 3);
  for (DitherMethod m : {DitherMethod::FloydSteinberg, DitherMethod::JarvisJudiceNinke})
    for (Domain d : {Domain::Linear, Domain::Encoded}) {
      const Image alone = *dither(photo.view(), DitherTarget::to_palette(greys), with(m, d));
      const Image below = *dither(tall.view(), DitherTarget::to_palette(greys), with(m, d));
      for (std::size_t y = 0; y < 11; ++y)
        for (std::size_t x = 0; x < 90; ++x) ASSERT_EQ(below.view().row(y)[x], std::byte{0});
      EXPECT_TRUE(std::equal(alone.view().row(0), alone.view().row(0) + 90, below.view().row(11)))
          << name_of(m);
    }
}

// --- pixel formats ---------------------------------------------------------------------

TEST(Dither, ToRGB565EqualsPackingADitherToItsLevelSet) {
  const Image photo = test::photo_like_image(101, 67, 8);
  const DitherTarget levels =
      DitherTarget::code_levels({replicated_codes(5), replicated_codes(6), replicated_codes(5)});
  for (DitherMethod m : {DitherMethod::FloydSteinberg, DitherMethod::Stucki, DitherMethod::Bayer8,
                         DitherMethod::BlueNoise})
    for (Domain d : {Domain::Linear, Domain::Encoded})
      for (bool serpentine : {false, true}) {
        SCOPED_TRACE(name_of(m));
        const bool diffusion = diffusion_kernel_of(m).has_value();
        if (serpentine && !diffusion) continue;  // ordered methods have no scan order
        DitherOptions o = with(m, d);
        o.serpentine = serpentine;
        const Image direct = *dither(photo.view(), DitherTarget::pixel_format(formats::RGB565), o);
        ASSERT_EQ(direct.format(), formats::RGB565);
        const Image via = converted(*dither(photo.view(), levels, o), formats::RGB565);
        EXPECT_TRUE(same_pixels(direct, via));
      }
}

// Every RGB565 value widened to RGB888 (bit replication, convert()'s rule)
// is one of RGB565's levels: it dithers back to itself, with no error to
// spread, by every method, in both domains.
TEST(Dither, EveryRGB565ValueWidenedToRGB888ComesBackUnchanged) {
  Image words = *Image::make(256, 256, formats::RGB565);
  for (std::size_t y = 0; y < 256; ++y)
    for (std::size_t x = 0; x < 256; ++x) {
      const std::size_t v = y * 256 + x;
      words.view().row(y)[2 * x] = static_cast<std::byte>(v & 0xFF);
      words.view().row(y)[2 * x + 1] = static_cast<std::byte>(v >> 8);
    }
  const Image rgb = converted(words, formats::RGB888);
  for (DitherMethod m : {DitherMethod::FloydSteinberg, DitherMethod::JarvisJudiceNinke,
                         DitherMethod::Atkinson, DitherMethod::Bayer8, DitherMethod::Screen})
    for (Domain d : {Domain::Linear, Domain::Encoded}) {
      SCOPED_TRACE(name_of(m));
      const Image back =
          *dither(rgb.view(), DitherTarget::pixel_format(formats::RGB565), with(m, d));
      EXPECT_TRUE(same_pixels(back, words));
    }
}

TEST(Dither, AFlatColourExactlyRepresentableInThePackedFormatPassesThrough) {
  struct Case {
    PixelFormat format;
    std::uint8_t r, g, b, a;
    std::uint32_t word;  // expected, little-endian 16 bits
  };
  // RGBA4444 (R 15–12, G 11–8, B 7–4, A 3–0): 0x11 = 1 widened from 4 bits, …
  // RGBA5551 (R 15–11, G 10–6, B 5–1, A 0): 5-bit 3 → 24, 31 → 255.
  const Case cases[] = {
      {formats::RGB565, 24, 12, 255, 255, (3u << 11) | (3u << 5) | 31u},
      {formats::RGBA4444, 0x11, 0x88, 0xFF, 0x44, 0x18F4u},
      {formats::RGBA5551, 24, 255, 0, 200, (3u << 11) | (31u << 6) | 1u},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.format.name));
    const Image image = flat(formats::RGBA8888, 40, 30, {c.r, c.g, c.b, c.a});
    for (DitherMethod m :
         {DitherMethod::FloydSteinberg, DitherMethod::Sierra, DitherMethod::Bayer4})
      for (Domain d : {Domain::Linear, Domain::Encoded}) {
        const Image out = *dither(image.view(), DitherTarget::pixel_format(c.format), with(m, d));
        ASSERT_EQ(out.format(), c.format);
        for (std::size_t y = 0; y < 30; ++y)
          for (std::size_t x = 0; x < 40; ++x) {
            const std::byte* p = out.view().row(y) + 2 * x;
            ASSERT_EQ(static_cast<unsigned>(p[0]) | static_cast<unsigned>(p[1]) << 8, c.word)
                << name_of(m) << " at " << x << ", " << y;
          }
      }
  }
}

// Alpha is kept by the float → integer rule: 4 bits round to nearest, the
// one bit of RGBA5551 is set for α ≥ 128 (½ rounds up).
TEST(Dither, AlphaIsKeptOrThresholdedForOneBitAlpha) {
  Image image = *Image::make(256, 2, formats::RGBA8888);
  for (std::size_t y = 0; y < 2; ++y)
    for (std::size_t x = 0; x < 256; ++x) {
      std::byte* p = image.view().row(y) + 4 * x;
      p[0] = std::byte{200}, p[1] = std::byte{100}, p[2] = std::byte{50};
      p[3] = static_cast<std::byte>(x);
    }
  const Image a4 = *dither(image.view(), DitherTarget::pixel_format(formats::RGBA4444), {});
  const Image a1 = *dither(image.view(), DitherTarget::pixel_format(formats::RGBA5551), {});
  const Image a8 = *dither(image.view(), DitherTarget::per_channel(4), {});
  const Image none = *dither(image.view(), DitherTarget::pixel_format(formats::RGB565), {});
  ASSERT_EQ(a8.format(), formats::RGBA8888);
  for (std::size_t x = 0; x < 256; ++x) {
    const unsigned w4 = static_cast<unsigned>(a4.view().row(1)[2 * x]);
    const unsigned w1 = static_cast<unsigned>(a1.view().row(1)[2 * x]);
    EXPECT_EQ(w4 & 0xF, rescale_code(static_cast<std::uint32_t>(x), 8, 4)) << x;
    EXPECT_EQ(w1 & 1, x >= 128 ? 1u : 0u) << x;
    EXPECT_EQ(static_cast<unsigned>(a8.view().row(1)[4 * x + 3]), x);
  }
  EXPECT_EQ(none.format(), formats::RGB565);
  // Opaque where the source has no alpha.
  const Image rgb = flat(formats::RGB888, 5, 5, {1, 2, 3});
  const Image opaque = *dither(rgb.view(), DitherTarget::pixel_format(formats::RGBA5551), {});
  EXPECT_EQ(static_cast<unsigned>(opaque.view().row(2)[4]) & 1, 1u);
}

TEST(Dither, GreyFormatsAndGreyOfColour) {
  // A flat colour's grey in linear light is its luminance Y = Σ w·decode(c):
  // dithered to GREY4 the light is kept.
  const Image image = flat(formats::RGB888, 256, 256, {200, 60, 90});
  const Image out = *dither(image.view(), DitherTarget::pixel_format(formats::GREY4), {});
  ASSERT_EQ(out.format(), formats::GREY4);
  const std::array<double, 3> w = luma_weights(sRGB_space(), LumaWeights::Space);
  const double Y = w[0] * sRGB_decode(200 / 255.0) + w[1] * sRGB_decode(60 / 255.0) +
                   w[2] * sRGB_decode(90 / 255.0);
  double light = 0;
  for (std::size_t y = 0; y < 256; ++y)
    for (std::size_t x = 0; x < 256; ++x) {
      const unsigned code =
          (static_cast<unsigned>(out.view().row(y)[x / 2]) >> (x % 2 ? 0 : 4)) & 15;
      light += sRGB_decode(code / 15.0);
    }
  // Half the widest linear gap of 16 levels (between 14/15 and 1) bounds |e|;
  // FS loses 320 pixels' worth of weight at the edges of 256×256.
  const double half_gap = 0.5 * (1 - sRGB_decode(14 / 15.0));
  EXPECT_NEAR(light / 65536, Y, half_gap * 320 / 65536 + 1e-5);
}

// --- inputs: layout, paths -------------------------------------------------------------

// The same pixels given with padding between rows, as BGR888, interleaved in
// memory, as RGB161616 (the general path through convert()) and as an
// indexed image dither to the same bytes.
TEST(Dither, StridedReorderedAndWidenedInputsGiveTheSameResult) {
  const Image photo = test::photo_like_image(53, 37, 12);
  Image padded = *Image::make(53, 37, formats::RGB888, 53 * 3 + 13);
  Image interleaved = *Image::make(53, 37, formats::RGB888, 0, ScanOrder::interleaved(4));
  for (std::size_t y = 0; y < 37; ++y) {
    std::memcpy(padded.view().row(y), photo.view().row(y), 53 * 3);
    std::memcpy(interleaved.view().row(y), photo.view().row(y), 53 * 3);
  }
  const Image bgr = converted(photo, formats::BGR888);
  const Image wide = converted(photo, formats::RGB161616);
  const Image wide_alpha = converted(photo, formats::RGBA16161616);
  const Image floats = converted(photo, formats::RGB32F);
  const Palette cga = *builtin_palette("cga");
  const std::vector<DitherTarget> targets = {DitherTarget::grey(2),
                                             DitherTarget::grey(9),
                                             DitherTarget::per_channel(4),
                                             DitherTarget::pixel_format(formats::RGB565),
                                             DitherTarget::pixel_format(formats::GREY2),
                                             DitherTarget::to_palette(cga)};
  for (const DitherTarget& t : targets)
    for (DitherMethod m :
         {DitherMethod::FloydSteinberg, DitherMethod::Burkes, DitherMethod::Bayer4})
      for (Domain d : {Domain::Linear, Domain::Encoded})
        for (Domain luma : {Domain::Linear, Domain::Encoded}) {
          SCOPED_TRACE(name_of(m) + " target kind " + std::to_string(static_cast<int>(t.kind)));
          DitherOptions o = with(m, d);
          o.serpentine = diffusion_kernel_of(m).has_value();  // ordered: no scan order
          o.luma_domain = luma;
          const Image reference = *dither(photo.view(), t, o);
          for (const Image* other :
               std::initializer_list<const Image*>{&padded, &interleaved, &bgr, &wide, &floats}) {
            Result<Image> out = dither(other->view(), t, o);
            ASSERT_TRUE(out) << out.error().message;
            EXPECT_TRUE(same_pixels(*out, reference)) << other->format().name;
          }
          if (t.kind != DitherTarget::Kind::Levels) {
            Result<Image> out = dither(wide_alpha.view(), t, o);  // opaque alpha
            ASSERT_TRUE(out);
            if (out->format() == reference.format()) {
              EXPECT_TRUE(same_pixels(*out, reference));
            }
          }
        }
}

// Sources of codes of up to 8 bits are read through the format's codec and
// tables of their codes; every other source through convert() to float.
// Both must give the same working values, so every built-in format dithers
// exactly as its own pixels converted to float do — with alpha, grey,
// indexed (4 and 8 bits), packed and sub-byte sources, to levels, a packed
// format with alpha, grey, and a palette, by error diffusion and ordered.
TEST(Dither, EverySourceFormatDithersAsItsFloatForm) {
  const Image photo = test::photo_like_image(45, 13, 3);
  const Palette ega = *builtin_palette("ega");
  const std::vector<DitherTarget> targets = {DitherTarget::per_channel(3), DitherTarget::grey(4),
                                             DitherTarget::pixel_format(formats::RGBA4444),
                                             DitherTarget::to_palette(*builtin_palette("cga"))};
  for (const PixelFormat& f : pixel_formats()) {
    SCOPED_TRACE(std::string(f.name));
    Image source = *Image::make(45, 13, f);
    if (f.is_indexed()) {
      const std::size_t entries =
          std::min<std::size_t>(ega.size(), std::size_t{1} << f.bits_per_pixel);
      source.set_palette(*Palette::make(std::vector<Rgba8>(
          ega.entries().begin(), ega.entries().begin() + static_cast<std::ptrdiff_t>(entries))));
      for (std::size_t y = 0; y < 13; ++y)
        for (std::size_t x = 0; x < 45; ++x) {
          const std::uint8_t index = static_cast<std::uint8_t>((x * 5 + y * 3) % entries);
          const std::size_t bit = x * f.bits_per_pixel;
          std::byte& b = source.view().row(y)[bit / 8];
          b |= static_cast<std::byte>(index << (8 - f.bits_per_pixel - bit % 8));
        }
    } else {
      source = converted(photo, f);
      // Some translucency where the format keeps alpha.
      if (f.has_alpha() && f.alpha != AlphaKind::Premultiplied) {
        Image floats = converted(source, formats::RGBA32F);
        for (std::size_t y = 0; y < 13; ++y)
          for (std::size_t x = 0; x < 45; ++x)
            reinterpret_cast<float*>(floats.view().row(y))[4 * x + 3] =
                static_cast<float>((x + y) % 7) / 6.0f;
        source = converted(floats, f);
      }
    }
    // The float form keeps what decides the output's format: grey or colour,
    // alpha or none. No built-in float format is grey with alpha: there the
    // general path is GREYA1616's (16-bit codes are read through convert()
    // too, and c·257/65535 is c/255).
    const bool alpha = f.has_alpha() || (source.palette() && source.palette()->has_alpha());
    const PixelFormat& general = f.is_grey() ? (alpha ? formats::GREYA1616 : formats::GREY32F)
                                             : (alpha ? formats::RGBA32F : formats::RGB32F);
    const Image floats = converted(source, general);
    for (const DitherTarget& t : targets)
      for (DitherMethod m : {DitherMethod::FloydSteinberg, DitherMethod::Bayer4})
        for (Domain d : {Domain::Linear, Domain::Encoded}) {
          const DitherOptions o = with(m, d);
          Result<Image> a = dither(source.view(), t, o);
          Result<Image> b = dither(floats.view(), t, o);
          ASSERT_TRUE(a) << a.error().message;
          ASSERT_TRUE(b) << b.error().message;
          EXPECT_TRUE(same_pixels(*a, *b)) << name_of(m) << " kind " << static_cast<int>(t.kind);
        }
  }
}

TEST(Dither, AnIndexedSourceDithersAsItsColours) {
  const Palette vga = *builtin_palette("vga256");
  Image indexed = *Image::make(70, 50, formats::INDEXED8);
  for (std::size_t y = 0; y < 50; ++y)
    for (std::size_t x = 0; x < 70; ++x)
      indexed.view().row(y)[x] = static_cast<std::byte>((x * 7 + y * 3) % 256);
  indexed.set_palette(vga);
  const Image rgb = converted(indexed, formats::RGB888);
  for (const DitherTarget& t : {DitherTarget::per_channel(2), DitherTarget::grey(4),
                                DitherTarget::to_palette(*builtin_palette("ega"))}) {
    const Image a = *dither(indexed.view(), t, {});
    const Image b = *dither(rgb.view(), t, {});
    EXPECT_TRUE(same_pixels(a, b));
  }
}

TEST(Dither, PremultipliedSourcesAreUnpremultipliedFirst) {
  Image pre = *Image::make(30, 20, formats::RGBA8888_PRE);
  for (std::size_t y = 0; y < 20; ++y)
    for (std::size_t x = 0; x < 30; ++x) {
      std::byte* p = pre.view().row(y) + 4 * x;
      p[0] = std::byte{60}, p[1] = std::byte{100}, p[2] = std::byte{20}, p[3] = std::byte{128};
    }
  const Image straight = converted(pre, formats::RGBA32F);
  for (const DitherTarget& t :
       {DitherTarget::per_channel(3), DitherTarget::pixel_format(formats::RGBA4444)}) {
    const Image a = *dither(pre.view(), t, {});
    const Image b = *dither(straight.view(), t, {});
    EXPECT_TRUE(same_pixels(a, b));
  }
}

TEST(Dither, GreyOneBitOutputHandlesRowsThatEndInsideAByte) {
  const Image photo = test::photo_like_image(13, 9, 2);
  const Image out = *dither(photo.view(), DitherTarget::grey(2), {});
  ASSERT_EQ(out.format(), formats::GREY1);
  EXPECT_EQ(out.layout().row_bytes(), 2u);
  for (std::size_t y = 0; y < 9; ++y)
    EXPECT_EQ(static_cast<unsigned>(out.view().row(y)[1]) & 0x7, 0u) << "the 3 bits after pixel 12";
}

TEST(Dither, KeepsTheSpaceAndIsDeterministic) {
  Image photo = test::photo_like_image(64, 64, 3);
  photo.set_space(*rgb_space_by_name("display-p3"));
  const Palette cga = *builtin_palette("cga");
  for (DitherMethod m : {DitherMethod::FloydSteinberg, DitherMethod::BlueNoise,
                         DitherMethod::Halftone, DitherMethod::Screen}) {
    const Image a = *dither(photo.view(), DitherTarget::to_palette(cga), with(m));
    const Image b = *dither(photo.view(), DitherTarget::to_palette(cga), with(m));
    EXPECT_TRUE(same_pixels(a, b)) << name_of(m);
    EXPECT_EQ(a.space().name, "display-p3");
  }
}

TEST(Dither, OutputFormats) {
  const auto format = [](const PixelFormat& src, bool alpha, const DitherTarget& t) {
    Result<PixelFormat> f = dither_output_format(src, alpha, t);
    return f ? std::string(f->name) : "error: " + f.error().message;
  };
  EXPECT_EQ(format(formats::RGB888, false, DitherTarget::grey(2)), "GREY1");
  EXPECT_EQ(format(formats::RGBA8888, true, DitherTarget::grey(2)), "GREY1");
  EXPECT_EQ(format(formats::RGB888, false, DitherTarget::grey(3)), "GREY8");
  EXPECT_EQ(format(formats::RGBA8888, true, DitherTarget::grey(3)), "GREYA88");
  EXPECT_EQ(format(formats::RGB888, false, DitherTarget::per_channel(2)), "RGB888");
  EXPECT_EQ(format(formats::RGBA8888, true, DitherTarget::per_channel(2)), "RGBA8888");
  EXPECT_EQ(format(formats::GREY16, false, DitherTarget::per_channel(5)), "GREY8");
  EXPECT_EQ(format(formats::RGB888, false, DitherTarget::pixel_format(formats::RGBA5551)),
            "RGBA5551");
  EXPECT_EQ(format(formats::RGB888, false, DitherTarget::to_palette(*builtin_palette("cga"))),
            "INDEXED8");
}

// --- CMYK -------------------------------------------------------------------------------

// A screen repeats over the lattice of its supercell, which holds each of
// its L = levels() ranks once (threshold_mask.hpp). Two pixels share a
// threshold exactly when they differ by a lattice vector, so the smallest
// horizontal period is the least d with threshold(d, 0) = threshold(0, 0);
// it divides L ((L, 0) is in the lattice: P·(P, Q) + Q·(Q, −P) for the cell
// vector (P, Q)), and a d × d square, d² a multiple of L, holds every rank
// d²/L times.
int period(const ClusteredDotScreen& screen) {
  const int L = static_cast<int>(screen.levels());
  for (int d = 1; d < L; ++d)
    if (L % d == 0 && screen.threshold(d, 0) == screen.threshold(0, 0)) return d;
  return L;
}

// Each plate of a flat patch inks the fraction of pixels its coverage asks
// for. Over a whole number of periods the count is the rule's: round(c·L) of
// the thresholds (r + ½)/L lie below c, so the inked fraction is within ½/L
// of c — exactly, up to the float rounding of c (1e-7). Each plate is counted
// over d × d pixels of its own period d (5 at 0°, 78 at 45°, 1237 at 15° and
// 75°: the fitted cells of threshold_mask.hpp at 60 lpi and 300 dpi).
TEST(ScreenCMYK, EachPlaneInksItsCoverageOnFlatPatches) {
  CMYKScreenOptions o;
  std::array<int, 4> side{};
  std::array<double, 4> bound{};
  for (std::size_t p = 0; p < 4; ++p) {
    const ClusteredDotScreen screen =
        *ClusteredDotScreen::make({o.angles_degrees[p], o.lines_per_inch, o.dots_per_inch});
    side[p] = period(screen);
    bound[p] = 0.5 / screen.levels() + 1e-6;
  }
  EXPECT_EQ(side[2], 5);  // yellow at 0°: the plain 5×5 cell
  const std::size_t n = static_cast<std::size_t>(*std::max_element(side.begin(), side.end()));
  const std::array<std::array<std::uint8_t, 3>, 5> colours = {
      {{200, 120, 40}, {30, 160, 220}, {128, 128, 128}, {250, 250, 10}, {90, 20, 60}}};
  for (const auto& c : colours) {
    SCOPED_TRACE(std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]));
    const Image image = flat(formats::RGB888, n, n, {c[0], c[1], c[2]});
    for (const PixelFormat& pf : {formats::GREY1, formats::GREY8}) {
      if (pf == formats::GREY8 && c[0] != 200) continue;  // one colour is enough for the format
      o.plane_format = pf;
      Result<CMYKPlanes> planes = screen_CMYK(image.view(), o);
      ASSERT_TRUE(planes) << planes.error().message;
      const CMYK want =
          CMY_to_CMYK(RGB_to_CMY({c[0] / 255.0, c[1] / 255.0, c[2] / 255.0}), o.separation).value;
      const double coverage[4] = {want.C, want.M, want.Y, want.K};
      for (std::size_t p = 0; p < 4; ++p) {
        const Image& image_of_plane = planes->planes[p];
        ASSERT_EQ(image_of_plane.format(), pf);
        const ConstImageView plane = image_of_plane.view();
        const std::size_t d = static_cast<std::size_t>(side[p]);
        std::size_t ink = 0;
        for (std::size_t y = 0; y < d; ++y)
          for (std::size_t x = 0; x < d; ++x)
            ink += pf == formats::GREY1 ? bit(plane, x, y) == 0 : plane.row(y)[x] == std::byte{0};
        if (pf == formats::GREY8) {
          for (std::byte b : image_of_plane.bytes()) {
            ASSERT_TRUE(b == std::byte{0} || b == std::byte{255});
          }
        }
        EXPECT_NEAR(static_cast<double>(ink) / static_cast<double>(d * d), coverage[p], bound[p])
            << "plate " << p << " over " << d << "x" << d;
      }
    }
  }
}

TEST(ScreenCMYK, AnglesAreSelectableAndBadOptionsAreErrors) {
  const Image image = flat(formats::RGB888, 64, 64, {100, 150, 200});
  CMYKScreenOptions o;
  const CMYKPlanes a = *screen_CMYK(image.view(), o);
  o.angles_degrees = {45, 45, 45, 45};
  const CMYKPlanes b = *screen_CMYK(image.view(), o);
  EXPECT_FALSE(same_pixels(a.planes[0], b.planes[0]));  // cyan moved from 15° to 45°
  EXPECT_TRUE(same_pixels(a.planes[3], b.planes[3]));   // black was at 45° already
  o.angles_degrees = {15, 75, 0, std::numeric_limits<double>::quiet_NaN()};
  Result<CMYKPlanes> nan = screen_CMYK(image.view(), o);
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().message.find("black"), std::string::npos);
  o = {};
  o.plane_format = formats::RGB888;
  EXPECT_FALSE(screen_CMYK(image.view(), o));
  o = {};
  o.separation.black_fraction = 2;
  EXPECT_FALSE(screen_CMYK(image.view(), o));
}

// --- bad input -----------------------------------------------------------------------------

void expect_error(const Result<Image>& r, const std::string& fragment) {
  ASSERT_FALSE(r) << "expected an error mentioning '" << fragment << "'";
  EXPECT_NE(r.error().message.find(fragment), std::string::npos) << r.error().message;
}

TEST(Dither, BadInputGivesAClearError) {
  const Image image = test::photo_like_image(8, 8, 1);
  const ConstImageView v = image.view();
  expect_error(dither(v, DitherTarget::grey(1), {}), "2 to 256 levels per channel, not 1");
  expect_error(dither(v, DitherTarget::per_channel(257), {}), "not 257");
  expect_error(dither(v, DitherTarget::per_channel(0), {}), "not 0");
  expect_error(dither(v, DitherTarget::code_levels({{{0, 255}, {0}, {0, 255}}}), {}),
               "green channel needs at least 2");
  expect_error(dither(v, DitherTarget::code_levels({{{0, 255}, {0, 255}, {9, 9}}}), {}),
               "strictly ascending");
  expect_error(dither(v, DitherTarget::to_palette(Palette{}), {}), "at least one colour");
  expect_error(dither(v, DitherTarget::pixel_format(formats::INDEXED4), {}), "palette");
  expect_error(dither(v, DitherTarget::pixel_format(formats::RGB32F), {}), "floats");
  expect_error(dither(v, DitherTarget::pixel_format(formats::RGBA8888_PRE), {}), "straight");
  for (double amount : {-0.01, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    DitherOptions o;
    o.amount = amount;
    expect_error(dither(v, DitherTarget::grey(2), o), "amount must be from 0 to 1");
  }
  DitherOptions o;
  o.method = static_cast<DitherMethod>(99);
  expect_error(dither(v, DitherTarget::grey(2), o), "unknown dither method");
  o = with(DitherMethod::Halftone);
  o.halftone_size = 1;
  EXPECT_FALSE(dither(v, DitherTarget::grey(2), o));
  o = with(DitherMethod::Screen);
  o.screen.lines_per_inch = 0;
  EXPECT_FALSE(dither(v, DitherTarget::grey(2), o));
  o = {};
  o.method = DitherMethod::BlueNoise;
  o.blue_noise_size = 2;
  EXPECT_FALSE(dither(v, DitherTarget::grey(2), o));
  o = with(DitherMethod::Bayer8);
  o.mask = std::make_shared<const ThresholdMask>();
  expect_error(dither(v, DitherTarget::grey(2), o), "mask");
  o = with(DitherMethod::Bayer8);
  o.palette_spread = -1;
  expect_error(dither(v, DitherTarget::to_palette(*builtin_palette("cga")), o), "spread");
  Image indexed = *Image::make(4, 4, formats::INDEXED8);
  expect_error(dither(indexed.view(), DitherTarget::grey(2), {}), "no palette");
}

// Ordered dithering runs strips of rows on the workers: every ordered
// method, to grey, levels, a packed format and a palette, gives the bytes of
// one thread on 2, 3 and 8. The image is 300 rows, so there are several
// strips of 64 rows and a shorter last one.
TEST(Dither, OrderedGivesTheSameBytesOnEveryThreadCount) {
  const Image photo = test::photo_like_image(97, 300, 9);
  const DitherTarget targets[] = {DitherTarget::grey(2), DitherTarget::per_channel(3),
                                  DitherTarget::pixel_format(formats::RGB565),
                                  DitherTarget::to_palette(*builtin_palette("ega"))};
  for (const DitherMethodInfo& m : dither_methods()) {
    if (m.family != DitherFamily::Ordered) continue;
    for (const DitherTarget& target : targets) {
      DitherOptions o = with(m.method, Domain::Encoded);
      o.threads = 1;
      const Result<Image> one = dither(photo.view(), target, o);
      ASSERT_TRUE(one) << m.name;
      for (unsigned threads : {2u, 3u, 8u}) {
        o.threads = threads;
        const Result<Image> many = dither(photo.view(), target, o);
        ASSERT_TRUE(many);
        EXPECT_TRUE(std::equal(one->bytes().begin(), one->bytes().end(), many->bytes().begin()))
            << m.name << " on " << threads << " threads";
      }
    }
  }
}

// Error diffusion in raster order runs its rows as a wavefront: every
// kernel, to grey, levels, a packed format and a palette, in both domains,
// from a source with alpha too, gives the bytes of one pass on 2, 3 and 5
// workers (more than this machine's cores: workers that are not scheduled
// at once), at widths about the wavefront's block of 64 pixels and its lead,
// and heights from one row. Serpentine order, which runs in one pass, too.
TEST(Dither, ErrorDiffusionGivesTheSameBytesOnEveryThreadCount) {
  const DitherTarget targets[] = {DitherTarget::grey(2), DitherTarget::per_channel(3),
                                  DitherTarget::pixel_format(formats::RGBA4444),
                                  DitherTarget::to_palette(*builtin_palette("ega"))};
  for (const std::size_t w : {1, 5, 64, 69, 70, 131})
    for (const std::size_t h : {1, 2, 9, 37}) {
      const Image photo = test::photo_like_image(w, h, static_cast<std::uint32_t>(w + h));
      Image translucent = converted(photo, formats::RGBA8888);
      for (std::size_t y = 0; y < h; ++y)
        for (std::size_t x = 0; x < w; ++x)
          translucent.view().row(y)[4 * x + 3] = static_cast<std::byte>((x * 37 + y * 11) % 256);
      for (const DitherMethodInfo& m : dither_methods()) {
        if (m.family != DitherFamily::ErrorDiffusion) continue;
        for (const DitherTarget& target : targets)
          for (const Image* source : {&photo, static_cast<const Image*>(&translucent)})
            for (const Domain d : {Domain::Linear, Domain::Encoded})
              for (const bool serpentine : {false, true}) {
                DitherOptions o = with(m.method, d);
                o.serpentine = serpentine;
                o.threads = 1;
                const Result<Image> one = dither(source->view(), target, o);
                ASSERT_TRUE(one) << m.name;
                for (const unsigned threads : {2u, 3u, 5u}) {
                  o.threads = threads;
                  const Result<Image> many = dither(source->view(), target, o);
                  ASSERT_TRUE(many);
                  EXPECT_TRUE(same_pixels(*one, *many))
                      << m.name << " " << w << "x" << h << " on " << threads << " threads";
                }
              }
      }
    }
}

// A row that cannot be read stops the wavefront with the error one pass
// gives: the first bad row's, on every thread count.
TEST(Dither, ErrorDiffusionReportsTheFirstBadRowOnEveryThreadCount) {
  Image indexed = *Image::make(90, 40, formats::INDEXED8);
  const Palette ega = *builtin_palette("ega");  // 64 entries
  indexed.set_palette(ega);
  for (std::size_t y = 0; y < 40; ++y)
    for (std::size_t x = 0; x < 90; ++x)
      indexed.view().row(y)[x] = static_cast<std::byte>((x + y) % ega.size());
  indexed.view().row(23)[70] = std::byte{200};
  indexed.view().row(31)[5] = std::byte{65};
  for (const unsigned threads : {1u, 2u, 3u, 5u}) {
    DitherOptions o = with(DitherMethod::Stucki);
    o.threads = threads;
    const Result<Image> r = dither(indexed.view(), DitherTarget::per_channel(2), o);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message, "pixel (70, 23) has index 200, beyond the palette's 64 entries")
        << threads << " threads";
  }
}

// ImageMagick's -dither names and other spellings of ours: case and
// separators aside, a name is one name (NameTable).
TEST(DitherNames, ImageMagicksSpellingsAreOurs) {
  EXPECT_EQ(*dither_method_by_name("FloydSteinberg"), DitherMethod::FloydSteinberg);
  EXPECT_EQ(*dither_method_by_name("floyd_steinberg"), DitherMethod::FloydSteinberg);
  EXPECT_EQ(*dither_method_by_name("JarvisJudiceNinke"), DitherMethod::JarvisJudiceNinke);
  EXPECT_EQ(*palette_match_by_name("Gamma_RGB"), PaletteMatch::GammaRGB);
  EXPECT_EQ(*palette_match_by_name("CIELAB"), PaletteMatch::CIELAB);
  EXPECT_EQ(palette_match_name(PaletteMatch::CIELAB), "lab");
  EXPECT_EQ(palette_match_by_name("xyz").error().message,
            "unknown palette match 'xyz': expected gamma-rgb, linear-rgb, rgb, oklab or lab");
}

// Which options a method reads is data on the method table: error diffusion
// reads the scan and the amount, and each ordered method with a parameter
// reads its own.
TEST(DitherNames, TheMethodTableSaysWhichOptionsEachMethodReads) {
  for (const DitherMethodInfo& m : dither_methods()) {
    const bool diffusion = m.family == DitherFamily::ErrorDiffusion;
    EXPECT_EQ(dither_method_reads(m.method, DitherSetting::Serpentine), diffusion) << m.name;
    EXPECT_EQ(dither_method_reads(m.method, DitherSetting::Amount), diffusion) << m.name;
    EXPECT_EQ(dither_method_reads(m.method, DitherSetting::HalftoneSize),
              m.method == DitherMethod::Halftone)
        << m.name;
    EXPECT_EQ(dither_method_reads(m.method, DitherSetting::Screen),
              m.method == DitherMethod::Screen)
        << m.name;
    EXPECT_EQ(dither_method_reads(m.method, DitherSetting::BlueNoise),
              m.method == DitherMethod::BlueNoise)
        << m.name;
  }
  for (const DitherMethodInfo& m : dither_methods()) {
    const bool ordered = m.family == DitherFamily::Ordered;
    const bool own_thresholds =
        m.method == DitherMethod::Threshold || m.method == DitherMethod::Screen;
    EXPECT_EQ(dither_method_reads(m.method, DitherSetting::Mask), ordered && !own_thresholds)
        << m.name;
    EXPECT_EQ(dither_method_reads(m.method, DitherSetting::PaletteSpread), ordered) << m.name;
  }
  EXPECT_EQ(dither_methods_reading(DitherSetting::HalftoneSize),
            (std::vector<std::string_view>{"halftone"}));
  EXPECT_EQ(dither_methods_reading(DitherSetting::Serpentine).size(), 8u);
}

// dither() refuses an option set away from its default for a method that
// does not read it, naming the methods that do; the defaults pass with
// every method, and each option passes with a method that reads it.
TEST(DitherNames, OptionsAMethodDoesNotReadAreRefused) {
  const Image photo = test::photo_like_image(16, 8, 5);
  const DitherTarget target = DitherTarget::per_channel(2);
  for (const DitherMethodInfo& m : dither_methods())
    EXPECT_TRUE(dither(photo.view(), target, with(m.method))) << m.name;
  const auto refusal = [&](DitherOptions o) {
    Result<Image> r = dither(photo.view(), target, o);
    return r ? std::string() : r.error().message;
  };
  DitherOptions serpentine = with(DitherMethod::Bayer4);
  serpentine.serpentine = true;
  EXPECT_EQ(refusal(serpentine),
            "the dither option serpentine is read by floyd-steinberg, jarvis-judice-ninke, stucki, "
            "atkinson, burkes, sierra, sierra-two-row or sierra-lite, not by bayer4");
  DitherOptions amount = with(DitherMethod::Halftone);
  amount.amount = 0.5;
  EXPECT_NE(refusal(amount).find("amount is read by floyd-steinberg"), std::string::npos);
  DitherOptions size = with(DitherMethod::Bayer8);
  size.halftone_size = 6;
  EXPECT_EQ(refusal(size), "the dither option halftone_size is read by halftone, not by bayer8");
  DitherOptions screen = with(DitherMethod::FloydSteinberg);
  screen.screen.lines_per_inch = 85;
  EXPECT_EQ(refusal(screen), "the dither option screen is read by screen, not by floyd-steinberg");
  DitherOptions seed = with(DitherMethod::Bayer2);
  seed.blue_noise_seed = 7;
  EXPECT_NE(refusal(seed).find("blue_noise_size and blue_noise_seed is read by blue-noise"),
            std::string::npos);
  DitherOptions mask = with(DitherMethod::Atkinson);
  mask.mask = std::make_shared<const ThresholdMask>(*bayer_matrix(4));
  EXPECT_EQ(refusal(mask),
            "the dither option mask is read by bayer2, bayer4, bayer8, bayer16, blue-noise or "
            "halftone, not by atkinson");
  DitherOptions spread = with(DitherMethod::Stucki);
  spread.palette_spread = 0.1;
  EXPECT_NE(refusal(spread).find("palette_spread is read by threshold, bayer2"), std::string::npos);
  // Read where they are read.
  serpentine.method = DitherMethod::Stucki;
  amount.method = DitherMethod::Burkes;
  size.method = DitherMethod::Halftone;
  mask.method = DitherMethod::Bayer16;
  spread.method = DitherMethod::Screen;
  for (const DitherOptions& o : {serpentine, amount, size, mask, spread})
    EXPECT_EQ(refusal(o), "") << name_of(o.method);
}

}  // namespace
}  // namespace colourconv::fb
