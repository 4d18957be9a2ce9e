// convert(): every format pair, the integer rules, the fast paths against
// the general path at every SIMD level the CPU has, alpha, luma, palettes.
//
// The expected values here are computed by the test's own reader and rules
// (a bit-string reader over little-endian bytes, replication by repeating
// bit strings, narrowing by rounding in double), not by the library's codec.
#include "colourconv/fb/convert.hpp"

#include <gtest/gtest.h>
#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "colourconv/conversion/colour_space.hpp"
#include "colourconv/fb/half.hpp"
#include "colourconv/fb/sample_rules.hpp"

namespace colourconv::fb {
namespace {

using namespace formats;

// --- the test's own view of a pixel ------------------------------------------------

// Bits [first, first + count) of a row, bit 0 being the least significant bit
// of byte 0 (little-endian words and samples); sub-byte formats count from
// the most significant bit instead, so they are read separately.
std::uint64_t bits_le(const std::byte* row, std::size_t first, std::size_t count) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t b = first + i;
    v |= static_cast<std::uint64_t>((static_cast<unsigned>(row[b / 8]) >> (b % 8)) & 1u) << i;
  }
  return v;
}

std::uint32_t field_code(const PixelFormat& f, const std::byte* row, std::size_t x,
                         const ChannelField& c) {
  if (f.packing == Packing::SubByte) {
    const std::size_t bit = x * c.bits;  // from the byte's top
    const unsigned byte = static_cast<unsigned>(row[bit / 8]);
    return (byte >> (8 - c.bits - bit % 8)) & ((1u << c.bits) - 1);
  }
  return static_cast<std::uint32_t>(bits_le(row, x * f.bits_per_pixel + c.shift, c.bits));
}

// Repeat the n-bit pattern as a string of bits and keep the top m.
std::uint32_t replicate(std::uint32_t v, int n, int m) {
  std::string bits;
  while (static_cast<int>(bits.size()) < m)
    for (int i = n - 1; i >= 0; --i) bits += ((v >> i) & 1) ? '1' : '0';
  return static_cast<std::uint32_t>(std::stoul(bits.substr(0, m), nullptr, 2));
}

std::uint32_t narrow(std::uint32_t v, int n, int m) {
  return static_cast<std::uint32_t>(std::lround(v * ((1.0 * (1u << m)) - 1) / ((1u << n) - 1.0)));
}

std::uint32_t expected_rescale(std::uint32_t v, int n, int m) {
  return m == n ? v : m > n ? replicate(v, n, m) : narrow(v, n, m);
}

std::mt19937 rng(20261214);

// A random palette of `n` entries.
Palette random_palette(std::size_t n) {
  std::vector<Rgba8> e(n);
  for (auto& c : e)
    c = {static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()),
         static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng())};
  return *Palette::make(std::move(e));
}

std::size_t palette_size(const PixelFormat& f) {
  return std::min<std::size_t>(std::size_t{1} << f.bits_per_pixel, 256);
}

// Random pixels: any bits for unsigned samples (indices below the palette's
// size), finite values around 0–1 plus 0, 1, ±Inf and a quiet NaN for float.
void fill_random(Image& image) {
  std::vector<float> specials = {0.0f,         1.0f,     -0.0f,     0.5f / 255,
                                 127.5f / 255, INFINITY, -INFINITY, NAN};
  std::uniform_real_distribution<float> around(-0.25f, 1.25f);
  for (auto& b : image.bytes()) b = static_cast<std::byte>(rng());
  const PixelFormat& f = image.format();
  ImageView v = image.view();
  for (std::size_t y = 0; y < v.height(); ++y) {
    std::byte* row = v.row(y);
    for (std::size_t x = 0; x < v.width(); ++x) {
      if (f.is_indexed()) {
        const auto index = static_cast<std::uint32_t>(rng() % image.palette()->size());
        const std::size_t bit = x * f.bits_per_pixel;
        if (f.packing == Packing::SubByte) {
          const unsigned shift = 8 - f.bits_per_pixel - bit % 8;
          const unsigned mask = ((1u << f.bits_per_pixel) - 1) << shift;
          row[bit / 8] = static_cast<std::byte>((static_cast<unsigned>(row[bit / 8]) & ~mask) |
                                                (index << shift));
        } else {
          row[x] = static_cast<std::byte>(index);
        }
      } else if (f.is_float()) {
        for (std::size_t i = 0; i < f.channel_count; ++i) {
          const float value = rng() % 8 == 0 ? specials[rng() % specials.size()] : around(rng);
          std::byte* p = row + x * f.bytes_per_pixel() + f.fields[i].shift / 8;
          if (f.sample == SampleType::Half) {
            const std::uint16_t h = float_to_half(value);
            p[0] = static_cast<std::byte>(h & 0xFF), p[1] = static_cast<std::byte>(h >> 8);
          } else {
            std::memcpy(p, &value, 4);
          }
        }
      }
    }
  }
}

Image random_image(const PixelFormat& f, std::size_t width, std::size_t height, std::size_t pad) {
  Image image = *Image::make(width, height, f, row_bytes(f, width) + pad);
  if (f.is_indexed()) image.set_palette(random_palette(palette_size(f)));
  fill_random(image);
  return image;
}

Image blank_image(const PixelFormat& f, std::size_t width, std::size_t height, std::size_t pad,
                  std::byte fill) {
  Image image = *Image::make(width, height, f, row_bytes(f, width) + pad);
  for (auto& b : image.bytes()) b = fill;
  if (f.is_indexed()) image.set_palette(random_palette(palette_size(f)));
  return image;
}

// The bits of a row that hold pixels (the rest of the last byte of a
// sub-byte row, and the padding, are not pixels).
bool pixel_bit(const PixelFormat& f, std::size_t width, std::size_t bit_in_row) {
  if (f.packing != Packing::SubByte) return bit_in_row < width * f.bits_per_pixel;
  const std::size_t from_top = (bit_in_row / 8) * 8 + (7 - bit_in_row % 8);
  return from_top < width * f.bits_per_pixel;
}

// Bits of a pixel's padding (X) fields, which are not values.
bool padding_bit(const PixelFormat& f, std::size_t bit_in_row) {
  const ChannelField* x = f.field(Channel::X);
  if (x == nullptr || f.packing == Packing::SubByte) return false;
  const std::size_t in_pixel = bit_in_row % f.bits_per_pixel;
  return in_pixel >= x->shift && in_pixel < std::size_t{x->shift} + x->bits;
}

// --- every pair -----------------------------------------------------------------

// Odd width, padded strides on both sides; the destination starts as 0xA5
// everywhere, and every byte (and bit of a sub-byte row) that is not a pixel
// must still be 0xA5's.
TEST(Convert, EveryFormatPairConvertsAndNeverTouchesPadding) {
  constexpr std::size_t kWidth = 37, kHeight = 3;
  for (const PixelFormat& from : pixel_formats()) {
    const Image src = random_image(from, kWidth, kHeight, 5);
    for (const PixelFormat& to : pixel_formats()) {
      SCOPED_TRACE(std::string(from.name) + " -> " + std::string(to.name));
      Image dst = blank_image(to, kWidth, kHeight, 7, std::byte{0xA5});
      const auto report = convert(src.view(), dst.view());
      ASSERT_TRUE(report) << report.error().message;
      const ConstImageView v = std::as_const(dst).view();
      for (std::size_t y = 0; y < kHeight; ++y)
        for (std::size_t bit = 0; bit < 8 * v.stride(); ++bit) {
          if (pixel_bit(to, kWidth, bit)) continue;
          const unsigned byte = static_cast<unsigned>(v.row(y)[bit / 8]);
          ASSERT_EQ((byte >> (bit % 8)) & 1u, (0xA5u >> (bit % 8)) & 1u)
              << "row " << y << " bit " << bit << " is not a pixel and was written";
        }
    }
  }
}

// Bits a channel can carry without loss: integers their own, half 10 (its
// 11-bit significand holds any 10-bit code to within ¼ code), float 24.
int capacity(const PixelFormat& f, const ChannelField& c) {
  return f.sample == SampleType::Float ? 24 : f.sample == SampleType::Half ? 10 : c.bits;
}

bool holds(const PixelFormat& a, const PixelFormat& b) {
  if (a.is_indexed() || b.is_indexed()) return false;
  if (a.is_rgb() && !b.is_rgb()) return false;
  if (a.is_float() && !(b.sample == SampleType::Float || a.sample == b.sample)) return false;
  if (a.has_alpha() && b.alpha != a.alpha) return false;
  for (std::size_t i = 0; i < a.channel_count; ++i) {
    const ChannelField& c = a.fields[i];
    if (c.channel == Channel::X) continue;
    const Channel want = c.channel == Channel::Grey && b.is_rgb() ? Channel::G : c.channel;
    const ChannelField* d = b.field(want);
    if (d == nullptr || capacity(b, *d) < capacity(a, c)) return false;
  }
  return true;
}

TEST(Convert, PairsThatHoldTheSourceRoundTripBitExactly) {
  constexpr std::size_t kWidth = 41, kHeight = 4;
  int pairs = 0;
  for (const PixelFormat& a : pixel_formats()) {
    const Image src = random_image(a, kWidth, kHeight, 3);
    for (const PixelFormat& b : pixel_formats()) {
      if (!holds(a, b)) continue;
      ++pairs;
      SCOPED_TRACE(std::string(a.name) + " -> " + std::string(b.name) + " -> back");
      Image mid = blank_image(b, kWidth, kHeight, 1, std::byte{0});
      Image back = blank_image(a, kWidth, kHeight, 3, std::byte{0});
      ASSERT_TRUE(convert(src.view(), mid.view()));
      ASSERT_TRUE(convert(std::as_const(mid).view(), back.view()));
      for (std::size_t y = 0; y < kHeight; ++y)
        for (std::size_t bit = 0; bit < 8 * row_bytes(a, kWidth); ++bit) {
          if (!pixel_bit(a, kWidth, bit) || padding_bit(a, bit)) continue;
          const auto get = [&](const Image& im) {
            return (static_cast<unsigned>(im.view().row(y)[bit / 8]) >> (bit % 8)) & 1u;
          };
          ASSERT_EQ(get(back), get(src)) << "row " << y << " bit " << bit;
        }
    }
  }
  EXPECT_GT(pairs, 200);
}

// Between unsigned formats in one space the channels are rescaled by the
// integer rules; here every such pair (grey → colour included, colour → grey
// excluded: that is luma) against the test's own reader and rules.
TEST(Convert, IntegerPairsGiveTheRulesExactValues) {
  constexpr std::size_t kWidth = 33, kHeight = 3;
  int pairs = 0;
  for (const PixelFormat& a : pixel_formats()) {
    if (a.is_float() || a.is_indexed()) continue;
    const Image src = random_image(a, kWidth, kHeight, 2);
    for (const PixelFormat& b : pixel_formats()) {
      if (b.is_float() || b.is_indexed() || (!a.is_grey() && b.is_grey())) continue;
      const bool alpha_ok = a.alpha == b.alpha || a.alpha == AlphaKind::None ||
                            (b.alpha == AlphaKind::None && a.alpha == AlphaKind::Straight);
      if (!alpha_ok) continue;
      ++pairs;
      SCOPED_TRACE(std::string(a.name) + " -> " + std::string(b.name));
      Image dst = blank_image(b, kWidth, kHeight, 0, std::byte{0});
      ASSERT_TRUE(convert(src.view(), dst.view()));
      for (std::size_t y = 0; y < kHeight; ++y)
        for (std::size_t x = 0; x < kWidth; ++x)
          for (std::size_t i = 0; i < b.channel_count; ++i) {
            const ChannelField& d = b.fields[i];
            std::uint32_t want;
            if (d.channel == Channel::X) {
              want = (1u << d.bits) - 1;
            } else {
              Channel c = d.channel;
              if (a.is_grey() && c != Channel::A) c = Channel::Grey;
              if (b.is_grey() && c != Channel::A) c = Channel::Grey;
              const ChannelField* s = a.field(c);
              want = s == nullptr ? (1u << d.bits) - 1  // alpha added: opaque
                                  : expected_rescale(field_code(a, src.view().row(y), x, *s),
                                                     s->bits, d.bits);
            }
            ASSERT_EQ(field_code(b, dst.view().row(y), x, d), want)
                << "pixel (" << x << ", " << y << ") field " << i;
          }
    }
  }
  EXPECT_GT(pairs, 300);
}

// round(v·(2^m−1)/(2^n−1)) picks the m-bit level whose n-bit replication is
// nearest v, for every v — the property that makes it the right narrowing.
TEST(SampleRules, NarrowingPicksTheNearestReplicatedLevel) {
  const std::pair<int, int> pairs[] = {{8, 5}, {8, 6},  {8, 4},  {8, 2},   {8, 1}, {5, 4},
                                       {6, 5}, {10, 8}, {16, 8}, {16, 10}, {16, 5}};
  for (auto [n, m] : pairs) {
    std::vector<double> level(1u << m);  // each m-bit level replicated to n bits
    for (std::uint32_t k = 0; k < level.size(); ++k) level[k] = replicate(k, m, n);
    for (std::uint32_t v = 0; v < (1u << n); ++v) {
      const std::uint32_t k = rescale_code(v, n, m);
      ASSERT_EQ(k, narrow(v, n, m));
      for (std::uint32_t other = 0; other < level.size(); ++other)
        ASSERT_LE(std::abs(level[k] - v), std::abs(level[other] - v))
            << n << " -> " << m << " bits, v = " << v;
    }
  }
  for (int n = 1; n <= 16; ++n)
    for (int m = n + 1; m <= 16; ++m)
      for (std::uint32_t v = 0; v < (1u << n); v += 1 + (1u << n) / 64)
        ASSERT_EQ(rescale_code(v, n, m), replicate(v, n, m)) << n << " -> " << m;
}

// --- fast paths -------------------------------------------------------------------

// The fallback and the best target here (every target:
// detail/fast_path_kernels_test.cpp).
std::vector<SimdLevel> levels_here() {
  return {SimdLevel::Scalar, SimdLevel::Best};
}

// Every pair that has a fast path, at the fallback and the best target, on
// rows of every width from 1 to 70 (all the vector loops' tails) with odd
// strides, through convert(): the same bytes as the general path.
TEST(Convert, FastPathsWriteTheGeneralPathsBytes) {
  int fast_pairs = 0;
  for (const PixelFormat& a : pixel_formats()) {
    for (const PixelFormat& b : pixel_formats()) {
      const Image probe_src = random_image(a, 3, 1, 0);
      Image probe_dst = blank_image(b, 3, 1, 0, std::byte{0});
      const auto probe = convert(probe_src.view(), probe_dst.view());
      ASSERT_TRUE(probe);
      if (probe->path.rfind("general", 0) == 0) continue;
      // Not a SIMD kernel (the next test covers it).
      if (probe->path == "indices-by-8-bit-codes") continue;
      ++fast_pairs;
      for (SimdLevel level : levels_here())
        for (std::size_t width = 1; width <= 70; ++width) {
          SCOPED_TRACE(std::string(a.name) + " -> " + std::string(b.name) + " at " +
                       std::string(simd_level_name(level)) + ", width " + std::to_string(width));
          const Image src = random_image(a, width, 3, width % 5);
          Image fast = blank_image(b, width, 3, width % 3, std::byte{0x5A});
          Image general = blank_image(b, width, 3, width % 3, std::byte{0x5A});
          ConvertOptions use_fast, use_general;
          use_fast.simd = level;
          use_general.fast_paths = false;
          const auto r = convert(src.view(), fast.view(), use_fast);
          ASSERT_TRUE(r);
          ASSERT_TRUE(convert(src.view(), general.view(), use_general));
          ASSERT_EQ(std::memcmp(fast.bytes().data(), general.bytes().data(), fast.bytes().size()),
                    0);
        }
    }
  }
  // RGB888 ↔ BGR888, the 4-byte swizzles, 3 ↔ 4 bytes, → 565, 8-bit ↔ float.
  EXPECT_GE(fast_pairs, 40);
}

// Colours of 8-bit codes mapped to a palette go through RGB888 rows and the
// 8-bit nearest-colour table: the same indices as the float path, for every
// source and indexed destination (16-entry palettes, so that many colours
// share an entry and the ties are exercised), odd widths, padded strides.
TEST(Convert, EightBitColoursToAPaletteGiveTheFloatPathsIndices) {
  int routed = 0;
  for (const PixelFormat& a : pixel_formats())
    for (const PixelFormat& b : pixel_formats()) {
      if (!b.is_indexed() || a.is_indexed()) continue;
      for (std::size_t width : {1, 7, 33}) {
        SCOPED_TRACE(std::string(a.name) + " -> " + std::string(b.name) + ", width " +
                     std::to_string(width));
        const Image src = random_image(a, width, 5, width % 4);
        Image fast = blank_image(b, width, 5, 3, std::byte{0x5A});
        fast.set_palette(random_palette(std::min<std::size_t>(palette_size(b), 16)));
        Image general = blank_image(b, width, 5, 3, std::byte{0x5A});
        general.set_palette(*fast.palette());
        ConvertOptions use_general;
        use_general.fast_paths = false;
        const auto r = convert(src.view(), fast.view());
        ASSERT_TRUE(r);
        const auto g = convert(src.view(), general.view(), use_general);
        ASSERT_TRUE(g);
        EXPECT_EQ(g->path, "general/float");
        routed += r->path == "indices-by-8-bit-codes";
        ASSERT_EQ(std::memcmp(fast.bytes().data(), general.bytes().data(), fast.bytes().size()), 0);
      }
    }
  // The eleven 8-bit straight or opaque colour formats (RGB888, BGR888,
  // RGBA8888, BGRA8888, ARGB8888, ABGR8888, RGBX8888, BGRX8888, XRGB8888,
  // GREY8, GREYA88) into the four indexed depths, three widths each.
  EXPECT_EQ(routed, 11 * 4 * 3);
}

TEST(Convert, FastPathsAreChosenForTheCommonPairs) {
  const std::pair<PixelFormat, PixelFormat> pairs[] = {
      {RGB888, BGR888},   {BGR888, RGB888}, {RGBA8888, BGRA8888}, {RGB888, RGBA8888},
      {RGBA8888, RGB888}, {RGB888, RGB565}, {RGB888, RGB32F},     {RGBA32F, RGBA8888}};
  for (auto [a, b] : pairs) {
    const Image src = random_image(a, 16, 2, 0);
    Image dst = blank_image(b, 16, 2, 0, std::byte{0});
    const auto r = convert(src.view(), dst.view());
    ASSERT_TRUE(r);
    EXPECT_EQ(r->path.rfind("general", 0), std::string::npos) << a.name << " -> " << b.name;
  }
}

// --- floats, alpha, luma, spaces -----------------------------------------------------

TEST(Half, EveryHalfSurvivesTheRoundTripThroughFloat) {
  for (std::uint32_t h = 0; h < 65536; ++h) {
    const auto half = static_cast<std::uint16_t>(h);
    const float f = half_to_float(half);
    const bool nan = (h & 0x7C00u) == 0x7C00u && (h & 0x3FFu) != 0;
    if (nan) {
      EXPECT_TRUE(std::isnan(f));
      EXPECT_EQ(float_to_half(f), half | 0x200u);  // quietened
    } else {
      ASSERT_EQ(float_to_half(f), half) << std::hex << h;
    }
  }
}

__attribute__((target("f16c"))) std::uint16_t f16c_half(float f) {
  return static_cast<std::uint16_t>(_cvtss_sh(f, 0));  // round to nearest even
}

TEST(Half, NarrowingMatchesTheF16cInstruction) {
  if (!__builtin_cpu_supports("f16c")) GTEST_SKIP() << "this CPU has no F16C to compare with";
  std::uniform_int_distribution<std::uint32_t> any;
  for (int i = 0; i < 2000000; ++i) {
    // Bit patterns concentrated around the half range (exponents 100–150).
    std::uint32_t bits = any(rng);
    if (i % 2) bits = (bits & 0x807FFFFFu) | ((100 + bits % 51) << 23);
    float f;
    std::memcpy(&f, &bits, 4);
    ASSERT_EQ(float_to_half(f), f16c_half(f)) << std::hex << bits;
  }
}

TEST(Convert, PremultipliedAlphaIsColourTimesAlphaRounded) {
  Image src = *Image::make(256, 256, RGBA8888);
  for (std::size_t y = 0; y < 256; ++y)
    for (std::size_t x = 0; x < 256; ++x) {
      std::byte* p = src.view().row(y) + 4 * x;
      p[0] = p[1] = p[2] = static_cast<std::byte>(x);
      p[3] = static_cast<std::byte>(y);
    }
  Image pre = *Image::make(256, 256, RGBA8888_PRE);
  ASSERT_TRUE(convert(src.view(), pre.view()));
  std::size_t exact = 0;
  for (std::size_t a = 0; a < 256; ++a)
    for (std::size_t c = 0; c < 256; ++c) {
      const double want = std::round(c * a / 255.0);
      const auto got = static_cast<double>(pre.view().row(a)[4 * c]);
      ASSERT_LE(std::abs(got - want), 1) << "c " << c << " a " << a;
      exact += got == want;
      if (a == 0) {
        EXPECT_EQ(got, 0);
      }
      if (a == 255) {
        EXPECT_EQ(got, c);
      }
    }
  // Float rounding of c/255 · a/255 can land a tie on either side.
  EXPECT_GE(exact, 65536u * 99 / 100);
  // Back to straight alpha: opaque pixels exactly, transparent ones to 0.
  Image back = *Image::make(256, 256, RGBA8888);
  ASSERT_TRUE(convert(std::as_const(pre).view(), back.view()));
  for (std::size_t c = 0; c < 256; ++c) {
    EXPECT_EQ(static_cast<int>(back.view().row(255)[4 * c]), static_cast<int>(c));
    EXPECT_EQ(static_cast<int>(back.view().row(0)[4 * c]), 0);
  }
}

// Y in linear light from the Y row of the space's matrix, re-encoded (the
// default), and the fixed Rec.601 weights on encoded values.
TEST(Convert, GreyFromColourIsLuma) {
  Image src = *Image::make(64, 64, RGB888);
  std::vector<std::array<int, 3>> colours;
  for (std::size_t y = 0; y < 64; ++y)
    for (std::size_t x = 0; x < 64; ++x) {
      std::array<int, 3> c{static_cast<int>(rng() % 256), static_cast<int>(rng() % 256),
                           static_cast<int>(rng() % 256)};
      if (y == 0 && x < 3) c = {x == 0 ? 255 : 0, x == 1 ? 255 : 0, x == 2 ? 255 : 0};
      colours.push_back(c);
      for (int i = 0; i < 3; ++i) src.view().row(y)[3 * x + i] = static_cast<std::byte>(c[i]);
    }
  const Matrix3 m = normalised_primary_matrix(sRGB_space());
  const TransferFunction tf = sRGB_space().transfer;
  Image grey = *Image::make(64, 64, GREY8);
  ASSERT_TRUE(convert(src.view(), grey.view()));
  ConvertOptions video;
  video.luma = LumaWeights::Rec601;
  video.luma_domain = Domain::Encoded;
  Image luma = *Image::make(64, 64, GREY8);
  ASSERT_TRUE(convert(src.view(), luma.view(), video));
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const auto [r, g, b] = colours[i];
    const double Y = m[1][0] * tf.decode(r / 255.0) + m[1][1] * tf.decode(g / 255.0) +
                     m[1][2] * tf.decode(b / 255.0);
    const double want = 255 * tf.encode(Y);
    const auto got = static_cast<double>(grey.view().row(i / 64)[i % 64]);
    ASSERT_LE(std::abs(got - want), 0.5 + 1e-3) << r << "," << g << "," << b;
    const double want601 = 0.299 * r + 0.587 * g + 0.114 * b;  // ITU-T H.273, MC 5/6
    ASSERT_LE(std::abs(static_cast<double>(luma.view().row(i / 64)[i % 64]) - want601), 0.5 + 1e-3);
  }
}

// Different spaces go through the colour library: each 8-bit result within
// one code of the double Conversion's rounded value (the float pipeline and
// the final rounding).
TEST(Convert, SpacesDifferingAreConvertedByTheColourLibrary) {
  const RgbSpace p3 = *rgb_space_by_name("display-p3");
  Image src = *Image::make(32, 32, RGB888);
  fill_random(src);
  Image dst = *Image::make(32, 32, RGB888);
  dst.set_space(p3);
  ASSERT_TRUE(convert(src.view(), dst.view()));
  const Conversion c =
      *Conversion::make(*colour_space_by_name("srgb"), *colour_space_by_name("display-p3"));
  for (std::size_t y = 0; y < 32; ++y)
    for (std::size_t x = 0; x < 32; ++x) {
      const std::byte* s = src.view().row(y) + 3 * x;
      const std::array<double, 3> in{static_cast<double>(s[0]) / 255,
                                     static_cast<double>(s[1]) / 255,
                                     static_cast<double>(s[2]) / 255};
      const auto out = c.apply(in);
      for (int i = 0; i < 3; ++i) {
        const double want = std::clamp(out.values[i], 0.0, 1.0) * 255;
        ASSERT_LE(std::abs(static_cast<double>(dst.view().row(y)[3 * x + i]) - want), 1.0);
      }
    }
}

// The alpha policy of convert.hpp on pre-multiplied float pixels converted
// to another space: unpremultiply, convert, premultiply; α = 0 cleared by
// default, or kept as emissive light. The expected values come from the
// double Conversion of the colour library, the float path from Transform:
// within 1e-5 (float arithmetic, a few operations on values ≤ 1).
TEST(Convert, PremultipliedPixelsAreConvertedStraightAndAlphaZeroFollowsThePolicy) {
  const RgbSpace p3 = *rgb_space_by_name("display-p3");
  const Conversion c =
      *Conversion::make(*colour_space_by_name("srgb"), *colour_space_by_name("display-p3"));
  // (r, g, b) premultiplied by a; the last two are glow pixels (α = 0).
  const float pixels[][4] = {{0.2f, 0.1f, 0.05f, 0.5f},
                             {0.9f, 0.3f, 0.6f, 1.0f},
                             {0.01f, 0.02f, 0.0f, 0.04f},
                             {0.3f, 0.2f, 0.1f, 0.0f},
                             {0.0f, 0.0f, 0.0f, 0.0f}};
  constexpr std::size_t n = std::size(pixels);
  Image src = *Image::make(n, 1, RGBA32F_PRE);
  std::memcpy(src.view().row(0), pixels, sizeof pixels);
  for (ZeroAlpha policy : {ZeroAlpha::Clear, ZeroAlpha::KeepEmissive}) {
    Image dst = *Image::make(n, 1, RGBA32F_PRE);
    dst.set_space(p3);
    ConvertOptions options;
    options.zero_alpha = policy;
    ASSERT_TRUE(convert(src.view(), dst.view(), options));
    float out[n][4];
    std::memcpy(out, dst.view().row(0), sizeof out);
    for (std::size_t i = 0; i < n; ++i) {
      SCOPED_TRACE(i);
      const float a = pixels[i][3];
      EXPECT_EQ(out[i][3], a);
      std::array<double, 3> want{0, 0, 0};
      if (a > 0) {
        const std::array<double, 3> colour{pixels[i][0] / a, pixels[i][1] / a, pixels[i][2] / a};
        const auto straight = c.apply(colour);
        for (int k = 0; k < 3; ++k) want[k] = straight.values[k] * a;
      } else if (policy == ZeroAlpha::KeepEmissive) {
        const std::array<double, 3> light{pixels[i][0], pixels[i][1], pixels[i][2]};
        const auto converted = c.apply(light);
        for (int k = 0; k < 3; ++k) want[k] = converted.values[k];
      }
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(out[i][k], want[k], 1e-5) << k;
    }
    // The glow pixel: cleared, or kept with its light converted.
    if (policy == ZeroAlpha::Clear) {
      EXPECT_EQ(out[3][0], 0.0f);
    } else {
      EXPECT_GT(out[3][0], 0.25f);
    }
  }
  // A straight source's α = 0 colour is invisible: premultiplied, it is 0
  // under either policy.
  Image straight = *Image::make(1, 1, RGBA32F);
  const float glow[4] = {0.3f, 0.2f, 0.1f, 0.0f};
  std::memcpy(straight.view().row(0), glow, sizeof glow);
  Image dst = *Image::make(1, 1, RGBA32F_PRE);
  dst.set_space(p3);
  ConvertOptions keep;
  keep.zero_alpha = ZeroAlpha::KeepEmissive;
  ASSERT_TRUE(convert(straight.view(), dst.view(), keep));
  float out[4];
  std::memcpy(out, dst.view().row(0), sizeof out);
  EXPECT_EQ(out[0], 0.0f);
  EXPECT_EQ(out[1], 0.0f);
  EXPECT_EQ(out[2], 0.0f);
}

// The progress callback sees fractions that rise to 1, on every path.
TEST(Convert, ProgressRisesToOneOnEveryPath) {
  const std::pair<PixelFormat, PixelFormat> pairs[] = {{RGB888, BGR888},
                                                       {RGB565, RGB888},
                                                       {RGB888, INDEXED8},
                                                       {RGB888, RGBA32F_PRE},
                                                       {INDEXED4, INDEXED8}};
  for (auto [a, b] : pairs) {
    SCOPED_TRACE(std::string(a.name) + " -> " + std::string(b.name));
    const Image src = random_image(a, 5, 200, 0);
    Image dst = blank_image(b, 5, 200, 0, std::byte{0});
    if (a.is_indexed() && b.is_indexed()) dst.set_palette(*src.palette());
    std::vector<double> seen;
    ConvertOptions options;
    options.progress = [&](double f) { seen.push_back(f); };
    ASSERT_TRUE(convert(src.view(), dst.view(), options));
    ASSERT_GE(seen.size(), 4u);  // rows 64, 128, 192 and the end
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_GT(seen.front(), 0.0);
    EXPECT_EQ(seen.back(), 1.0);
  }
}

// --- palettes --------------------------------------------------------------------

TEST(Convert, IndexedImagesLookUpTheirPalette) {
  Image src = *Image::make(9, 2, INDEXED2);
  src.set_palette(*Palette::make(
      {{10, 20, 30, 255}, {40, 50, 60, 128}, {70, 80, 90, 0}, {255, 255, 255, 255}}));
  // Row 0: indices 0 1 2 3 0 1 2 3 0, packed from the top bits.
  const std::byte row0[] = {std::byte{0b00011011}, std::byte{0b00011011}, std::byte{0b00000000}};
  std::memcpy(src.view().row(0), row0, 3);
  Image dst = *Image::make(9, 2, RGBA8888);
  ASSERT_TRUE(convert(src.view(), dst.view()));
  for (std::size_t x = 0; x < 9; ++x) {
    const Rgba8 want = (*src.palette())[x % 4];
    const std::byte* p = dst.view().row(0) + 4 * x;
    EXPECT_EQ(Rgba8({static_cast<std::uint8_t>(p[0]), static_cast<std::uint8_t>(p[1]),
                     static_cast<std::uint8_t>(p[2]), static_cast<std::uint8_t>(p[3])}),
              want)
        << x;
  }
}

TEST(Convert, AnIndexBeyondThePaletteNamesThePixel) {
  Image src = *Image::make(4, 2, INDEXED8);
  src.set_palette(*Palette::make({{0, 0, 0, 255}, {255, 255, 255, 255}}));
  src.view().row(1)[3] = std::byte{7};
  Image dst = *Image::make(4, 2, RGB888);
  const auto r = convert(src.view(), dst.view());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("(3, 1)"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("index 7"), std::string::npos);
}

TEST(Convert, ColoursOfThePaletteMapToTheirOwnIndex) {
  const Palette palette = random_palette(256);
  Image src = *Image::make(256, 3, RGB888);
  for (std::size_t y = 0; y < 3; ++y)
    for (std::size_t x = 0; x < 256; ++x) {
      const Rgba8 e = palette[(x * 7 + y) % 256];
      std::byte* p = src.view().row(y) + 3 * x;
      p[0] = std::byte{e.r}, p[1] = std::byte{e.g}, p[2] = std::byte{e.b};
    }
  Image dst = *Image::make(256, 3, INDEXED8);
  dst.set_palette(palette);
  ASSERT_TRUE(convert(src.view(), dst.view()));
  for (std::size_t y = 0; y < 3; ++y)
    for (std::size_t x = 0; x < 256; ++x) {
      const Rgba8 want = palette[(x * 7 + y) % 256];
      const Rgba8 got = palette[static_cast<std::size_t>(dst.view().row(y)[x])];
      EXPECT_TRUE(got.r == want.r && got.g == want.g && got.b == want.b) << x << "," << y;
    }
}

TEST(Convert, SamePaletteCopiesIndicesBetweenDepths) {
  Image src = random_image(INDEXED8, 20, 2, 0);
  src.set_palette(random_palette(16));
  fill_random(src);
  Image dst = *Image::make(20, 2, INDEXED4);
  dst.set_palette(*src.palette());
  ASSERT_TRUE(convert(src.view(), dst.view()));
  for (std::size_t x = 0; x < 20; ++x)
    EXPECT_EQ(field_code(INDEXED4, dst.view().row(1), x, INDEXED4.fields[0]),
              static_cast<std::uint32_t>(src.view().row(1)[x]));
}

// --- scan orders and errors -----------------------------------------------------------

TEST(Convert, InterleavedAndZXSpectrumOrdersConvertToLinear) {
  for (const ScanOrder order : {ScanOrder::interleaved(4), ScanOrder::zx_spectrum()}) {
    Image linear = random_image(GREY1, 256, 192, 0);
    Image stored = *Image::make(256, 192, GREY1, 0, order);
    ASSERT_TRUE(convert(linear.view(), stored.view()));
    // Display row y is stored at stored_row(y).
    for (std::size_t y = 0; y < 192; ++y)
      ASSERT_EQ(std::memcmp(stored.bytes().data() + 32 * order.stored_row(y, 192),
                            linear.view().row(y), 32),
                0);
    Image back = *Image::make(256, 192, GREY1);
    ASSERT_TRUE(convert(std::as_const(stored).view(), back.view()));
    EXPECT_EQ(std::memcmp(back.bytes().data(), linear.bytes().data(), back.bytes().size()), 0);
  }
}

TEST(Convert, BadRequestsAreErrorsThatSayWhy) {
  Image a = *Image::make(4, 4, RGB888), b = *Image::make(5, 4, RGB888);
  const auto size = convert(a.view(), b.view());
  ASSERT_FALSE(size);
  EXPECT_NE(size.error().message.find("4x4"), std::string::npos);
  Image indexed = *Image::make(4, 4, INDEXED4);
  const auto no_palette = convert(a.view(), indexed.view());
  ASSERT_FALSE(no_palette);
  EXPECT_NE(no_palette.error().message.find("palette"), std::string::npos);
  indexed.set_palette(random_palette(20));
  const auto too_big = convert(a.view(), indexed.view());
  ASSERT_FALSE(too_big);
  EXPECT_NE(too_big.error().message.find("20 entries"), std::string::npos);
  const ImageView whole = a.view();
  const auto overlap = convert(*whole.crop(0, 0, 2, 2), *whole.crop(1, 1, 2, 2));
  ASSERT_FALSE(overlap);
  EXPECT_NE(overlap.error().message.find("overlap"), std::string::npos);
}

}  // namespace
}  // namespace colourconv::fb
