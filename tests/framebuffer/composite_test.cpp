// composite.hpp: each Porter–Duff operator on hand-computed pixel pairs,
// the algebra of over, 8-bit against float, and image compositing — bounded
// to the foreground's rectangle, offsets, opacity, a colour, linear light,
// strides, float NaN/Inf, every background format, and the fast path against
// the general path.
//
// The expected values of the tables are worked out by hand in the comments
// from the factors of Porter & Duff 1984, Table 1 (A = foreground, B =
// background, pre-multiplied): c_o = c_A·F_A + c_B·F_B, the same for α.
#include "colourconv/fb/composite.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "colourconv/fb/sample_rules.hpp"
#include "framebuffer/byte_pairs.hpp"

namespace colourconv::fb {
namespace {

using namespace formats;
using Op = CompositeOperator;

std::string op_name(Op op) {
  return std::string(composite_operator_name(op));
}

// --- the operator tables --------------------------------------------------------

struct FloatCase {
  Op op;
  RgbaF want;
};

// A = (0.25, 0.125, 0, 0.25), B = (0.5, 0.25, 0.75, 0.75): 1 − α_A = 0.75,
// 1 − α_B = 0.25. Binary fractions, so every result is exact in float.
TEST(CompositeOperators, FloatTableOfPartlyCoveredPixels) {
  const RgbaF a{0.25f, 0.125f, 0.0f, 0.25f}, b{0.5f, 0.25f, 0.75f, 0.75f};
  const std::vector<FloatCase> cases = {
      {Op::Clear, {0, 0, 0, 0}},                           // 0, 0
      {Op::Src, {0.25f, 0.125f, 0, 0.25f}},                // 1, 0: A
      {Op::Dst, {0.5f, 0.25f, 0.75f, 0.75f}},              // 0, 1: B
      {Op::SrcOver, {0.625f, 0.3125f, 0.5625f, 0.8125f}},  // A + 0.75 B
      {Op::DstOver, {0.5625f, 0.28125f, 0.75f, 0.8125f}},  // 0.25 A + B
      {Op::SrcIn, {0.1875f, 0.09375f, 0, 0.1875f}},        // 0.75 A
      {Op::DstIn, {0.125f, 0.0625f, 0.1875f, 0.1875f}},    // 0.25 B
      {Op::SrcOut, {0.0625f, 0.03125f, 0, 0.0625f}},       // 0.25 A
      {Op::DstOut, {0.375f, 0.1875f, 0.5625f, 0.5625f}},   // 0.75 B
      {Op::SrcAtop, {0.5625f, 0.28125f, 0.5625f, 0.75f}},  // 0.75 A + 0.75 B; α = α_B
      {Op::DstAtop, {0.1875f, 0.09375f, 0.1875f, 0.25f}},  // 0.25 A + 0.25 B; α = α_A
      {Op::Xor, {0.4375f, 0.21875f, 0.5625f, 0.625f}},     // 0.25 A + 0.75 B
      {Op::Plus, {0.75f, 0.375f, 0.75f, 1.0f}},            // A + B
  };
  ASSERT_EQ(cases.size(), kPorterDuff.size());
  for (const FloatCase& c : cases) EXPECT_EQ(composite(c.op, a, b), c.want) << op_name(c.op);
}

// α 0 and 1: A opaque over a transparent B, then a transparent A over an
// opaque B, then both opaque — each region of the paper's pixel diagram alone.
TEST(CompositeOperators, FloatTableAtAlphaZeroAndOne) {
  const RgbaF zero{0, 0, 0, 0};
  {
    const RgbaF a{1.0f, 0.5f, 0.0f, 1.0f}, b = zero;  // F_A ∈ {1, α_B = 0, 1 − α_B = 1}
    const std::vector<FloatCase> cases = {{Op::Clear, zero},   {Op::Src, a},     {Op::Dst, zero},
                                          {Op::SrcOver, a},    {Op::DstOver, a}, {Op::SrcIn, zero},
                                          {Op::DstIn, zero},   {Op::SrcOut, a},  {Op::DstOut, zero},
                                          {Op::SrcAtop, zero}, {Op::DstAtop, a}, {Op::Xor, a},
                                          {Op::Plus, a}};
    for (const FloatCase& c : cases)
      EXPECT_EQ(composite(c.op, a, b), c.want) << "opaque over clear: " << op_name(c.op);
  }
  {
    const RgbaF a = zero, b{0.25f, 0.5f, 1.0f, 1.0f};  // F_B ∈ {1, α_A = 0, 1 − α_A = 1}
    const std::vector<FloatCase> cases = {{Op::Clear, zero}, {Op::Src, zero},     {Op::Dst, b},
                                          {Op::SrcOver, b},  {Op::DstOver, b},    {Op::SrcIn, zero},
                                          {Op::DstIn, zero}, {Op::SrcOut, zero},  {Op::DstOut, b},
                                          {Op::SrcAtop, b},  {Op::DstAtop, zero}, {Op::Xor, b},
                                          {Op::Plus, b}};
    for (const FloatCase& c : cases)
      EXPECT_EQ(composite(c.op, a, b), c.want) << "clear over opaque: " << op_name(c.op);
  }
  {
    const RgbaF a{1.0f, 0.0f, 0.5f, 1.0f}, b{0.0f, 1.0f, 0.25f, 1.0f};  // 1 − α = 0 both
    const std::vector<FloatCase> cases = {{Op::Clear, zero},
                                          {Op::Src, a},
                                          {Op::Dst, b},
                                          {Op::SrcOver, a},
                                          {Op::DstOver, b},
                                          {Op::SrcIn, a},
                                          {Op::DstIn, b},
                                          {Op::SrcOut, zero},
                                          {Op::DstOut, zero},
                                          {Op::SrcAtop, a},
                                          {Op::DstAtop, b},
                                          {Op::Xor, zero},
                                          // A + B = (1, 1, 0.75, 2): α clamped to 1.
                                          {Op::Plus, {1.0f, 1.0f, 0.75f, 1.0f}}};
    for (const FloatCase& c : cases)
      EXPECT_EQ(composite(c.op, a, b), c.want) << "opaque over opaque: " << op_name(c.op);
  }
}

TEST(CompositeOperators, PlusClampsColourAndAlphaAtOne) {
  // (0.75, 0.5, 0.25, 0.75) + (0.5, 0.5, 0.5, 0.5) = (1.25, 1, 0.75, 1.25) → (1, 1, 0.75, 1).
  EXPECT_EQ(composite(Op::Plus, RgbaF{0.75f, 0.5f, 0.25f, 0.75f}, RgbaF{0.5f, 0.5f, 0.5f, 0.5f}),
            (RgbaF{1.0f, 1.0f, 0.75f, 1.0f}));
  // In 8 bits: (192, 128, 64, 192) + (128, 128, 128, 128) = (320, 256, 192, 320) → 255s.
  EXPECT_EQ(composite(Op::Plus, Rgba8{192, 128, 64, 192}, Rgba8{128, 128, 128, 128}),
            (Rgba8{255, 255, 192, 255}));
}

// The course text's exercise (Module 1 Unit 4, the tutor-marked assignment's last
// question), pre-multiplied:
// (0.0, 0.25, 0.25, 0.5) OVER (1.0, 0.0, 1.0, 1.0) = A + (1 − 0.5)·B
// = (0 + 0.5, 0.25 + 0, 0.25 + 0.5, 0.5 + 0.5).
TEST(CompositeOperators, CourseTextExercise) {
  EXPECT_EQ(composite(Op::SrcOver, RgbaF{0.0f, 0.25f, 0.25f, 0.5f}, RgbaF{1.0f, 0.0f, 1.0f, 1.0f}),
            (RgbaF{0.5f, 0.25f, 0.75f, 1.0f}));
  // The header's 8-bit version: A ≈ (0, 64, 64, 128), F_B = 255 − 128 = 127:
  // (0 + 127, 64 + 0, 64 + 127, 128 + 127).
  EXPECT_EQ(composite(Op::SrcOver, Rgba8{0, 64, 64, 128}, Rgba8{255, 0, 255, 255}),
            (Rgba8{127, 64, 191, 255}));
}

struct ByteCase {
  Op op;
  Rgba8 want;
};

// A = (64, 32, 0, 64), B = (128, 64, 192, 192): α_A = 64, 255 − α_A = 191,
// α_B = 192, 255 − α_B = 63. Each sample round((c_A·F_A + c_B·F_B)/255):
TEST(CompositeOperators, EightBitTableWithRounding) {
  const Rgba8 a{64, 32, 0, 64}, b{128, 64, 192, 192};
  const std::vector<ByteCase> cases = {
      {Op::Clear, {0, 0, 0, 0}},
      {Op::Src, {64, 32, 0, 64}},
      {Op::Dst, {128, 64, 192, 192}},
      // A + B·191/255: 24448/255 = 95.88 → 96, 12224/255 = 47.94 → 48,
      // 36672/255 = 143.81 → 144 (B and α).
      {Op::SrcOver, {160, 80, 144, 208}},
      // A·63/255 + B: 4032/255 = 15.81 → 16, 2016/255 = 7.91 → 8, 0, α 16.
      {Op::DstOver, {144, 72, 192, 208}},
      // A·192/255: 12288/255 = 48.19 → 48, 6144/255 = 24.09 → 24, 0, 48.
      {Op::SrcIn, {48, 24, 0, 48}},
      // B·64/255: 8192/255 = 32.13 → 32, 4096/255 = 16.06 → 16, 12288/255 → 48, 48.
      {Op::DstIn, {32, 16, 48, 48}},
      {Op::SrcOut, {16, 8, 0, 16}},      // A·63/255, as in dst-over
      {Op::DstOut, {96, 48, 144, 144}},  // B·191/255, as in src-over
      // (A·192 + B·191)/255: 36736/255 = 144.06 → 144, 18368/255 = 72.03 → 72,
      // 36672/255 → 144, α 48960/255 = 192 exactly (= α_B).
      {Op::SrcAtop, {144, 72, 144, 192}},
      // (A·63 + B·64)/255: 12224/255 → 48, 6112/255 = 23.97 → 24, 12288/255 → 48,
      // α 16320/255 = 64 exactly (= α_A).
      {Op::DstAtop, {48, 24, 48, 64}},
      // (A·63 + B·191)/255: 28480/255 = 111.69 → 112, 14240/255 = 55.84 → 56,
      // 36672/255 → 144, α 40704/255 = 159.62 → 160.
      {Op::Xor, {112, 56, 144, 160}},
      // A + B = (192, 96, 192, 256 → 255).
      {Op::Plus, {192, 96, 192, 255}},
  };
  ASSERT_EQ(cases.size(), kPorterDuff.size());
  for (const ByteCase& c : cases) EXPECT_EQ(composite(c.op, a, b), c.want) << op_name(c.op);
}

Rgba8 to_bytes(const RgbaF& p) {
  const auto q = [](float v) { return static_cast<std::uint8_t>(float_to_code(v, 8)); };
  return {q(p.r), q(p.g), q(p.b), q(p.a)};
}
RgbaF to_float(const Rgba8& p) {
  return {code_to_float(p.r, 8), code_to_float(p.g, 8), code_to_float(p.b, 8),
          code_to_float(p.a, 8)};
}

// The α 0 and 1 tables in 8 bits are exact: every factor is 0 or 255, so each
// sample is a sum of input codes, the float result on the same codes times 255.
TEST(CompositeOperators, EightBitAtAlphaZeroAndOneIsExact) {
  const std::vector<std::pair<RgbaF, RgbaF>> pairs = {
      {{1.0f, 0.5f, 0.0f, 1.0f}, {0, 0, 0, 0}},
      {{0, 0, 0, 0}, {0.25f, 0.5f, 1.0f, 1.0f}},
      {{1.0f, 0.0f, 0.5f, 1.0f}, {0.0f, 1.0f, 0.25f, 1.0f}}};
  for (const auto& [a, b] : pairs)
    for (const PorterDuff& p : kPorterDuff)
      EXPECT_EQ(composite(p.op, to_bytes(a), to_bytes(b)),
                to_bytes(composite(p.op, to_float(to_bytes(a)), to_float(to_bytes(b)))))
          << p.name;
}

// --- algebra ---------------------------------------------------------------------

std::mt19937 rng(19840723);

Rgba8 random_pre8() {
  const auto a = static_cast<std::uint8_t>(rng());
  const auto c = [&] { return static_cast<std::uint8_t>(a == 0 ? 0 : rng() % (a + 1u)); };
  return {c(), c(), c(), a};
}

RgbaF random_preF() {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float a = u(rng);
  return {u(rng) * a, u(rng) * a, u(rng) * a, a};
}

TEST(CompositeAlgebra, OverTransparentAndOpaqueOverAreIdentities) {
  const RgbaF clear{0, 0, 0, 0};
  for (int i = 0; i < 10000; ++i) {
    const RgbaF a = random_preF(), b = random_preF();
    ASSERT_EQ(composite(Op::SrcOver, a, clear), a);  // A over transparent = A
    ASSERT_EQ(composite(Op::SrcOver, clear, b), b);  // transparent over B = B
    const RgbaF opaque{a.r / std::max(a.a, 1e-3f), 0.5f, 0.25f, 1.0f};
    ASSERT_EQ(composite(Op::SrcOver, opaque, b), opaque);  // opaque A over B = A
  }
  // Every valid 8-bit pre-multiplied sample pair (c ≤ α), exhaustively.
  for (unsigned alpha = 0; alpha < 256; ++alpha)
    for (unsigned c = 0; c <= alpha; ++c) {
      const auto a8 = static_cast<std::uint8_t>(alpha), c8 = static_cast<std::uint8_t>(c);
      const Rgba8 p{c8, c8, static_cast<std::uint8_t>(alpha - c), a8};
      ASSERT_EQ(composite(Op::SrcOver, p, Rgba8{0, 0, 0, 0}), p);
      ASSERT_EQ(composite(Op::SrcOver, Rgba8{0, 0, 0, 0}, p), p);
      const Rgba8 opaque{c8, static_cast<std::uint8_t>(255 - c), 7, 255};
      ASSERT_EQ(composite(Op::SrcOver, opaque, p), opaque);
    }
}

// (A over B) over C = A over (B over C): exact in real arithmetic. In float,
// a few roundings of values ≤ 1: 1e-6. In 8 bits, (A over B) over C is within
// 1½ codes of the exact value (the inner ½, ½·c_C/255 more through the inner
// alpha's rounding, the outer ½) and A over (B over C) within 1 (the inner ½
// scaled by 1 − α_A, the outer ½): they differ by at most 2 codes, which a
// run of 10^7 random triples reaches.
TEST(CompositeAlgebra, OverIsAssociativeWithinRounding) {
  for (int i = 0; i < 100000; ++i) {
    const RgbaF a = random_preF(), b = random_preF(), c = random_preF();
    const RgbaF l = composite(Op::SrcOver, composite(Op::SrcOver, a, b), c);
    const RgbaF r = composite(Op::SrcOver, a, composite(Op::SrcOver, b, c));
    ASSERT_NEAR(l.r, r.r, 1e-6);
    ASSERT_NEAR(l.g, r.g, 1e-6);
    ASSERT_NEAR(l.b, r.b, 1e-6);
    ASSERT_NEAR(l.a, r.a, 1e-6);
  }
  int worst = 0;
  for (int i = 0; i < 100000; ++i) {
    const Rgba8 a = random_pre8(), b = random_pre8(), c = random_pre8();
    const Rgba8 l = composite(Op::SrcOver, composite(Op::SrcOver, a, b), c);
    const Rgba8 r = composite(Op::SrcOver, a, composite(Op::SrcOver, b, c));
    for (const auto& [x, y] : {std::pair{l.r, r.r}, {l.g, r.g}, {l.b, r.b}, {l.a, r.a}})
      worst = std::max(worst, std::abs(int{x} - int{y}));
  }
  EXPECT_LE(worst, 2);
}

// 8-bit results against the float operator on the same inputs (codes/255):
// within 1 code always (one rounding of the exact integer sum: ½ code, and
// the float operator's own error is ~1e-5 code), and equal to the float
// result rounded where the exact value is a whole code.
TEST(CompositeAlgebra, EightBitIsWithinOneCodeOfFloatAndExactWhereTheMathsIs) {
  for (const PorterDuff& p : kPorterDuff) {
    SCOPED_TRACE(std::string(p.name));
    for (int i = 0; i < 50000; ++i) {
      const Rgba8 a = random_pre8(), b = random_pre8();
      const Rgba8 got = composite(p.op, a, b);
      const RgbaF f = composite(p.op, to_float(a), to_float(b));
      const std::uint32_t fa = factor_code(p.fa, a.a, b.a), fb = factor_code(p.fb, a.a, b.a);
      const std::array<std::pair<std::uint8_t, std::uint8_t>, 4> in = {
          {{a.r, b.r}, {a.g, b.g}, {a.b, b.b}, {a.a, b.a}}};
      const std::array<std::uint8_t, 4> out = {got.r, got.g, got.b, got.a};
      const std::array<float, 4> want = {f.r, f.g, f.b, f.a};
      for (int k = 0; k < 4; ++k) {
        ASSERT_LE(std::abs(out[k] - 255.0 * want[k]), 1.0) << k;
        const std::uint32_t sum = in[k].first * fa + in[k].second * fb;
        if (sum % 255 == 0) {
          ASSERT_EQ(out[k], std::min<std::uint32_t>(sum / 255, 255)) << k;
        }
      }
    }
  }
}

TEST(CompositeOperators, NamesAndAliases) {
  EXPECT_EQ(*composite_operator_by_name("over"), Op::SrcOver);
  EXPECT_EQ(*composite_operator_by_name("SrcOver"), Op::SrcOver);  // ImageMagick's spelling
  EXPECT_EQ(*composite_operator_by_name("DST-ATOP"), Op::DstAtop);
  EXPECT_EQ(*composite_operator_by_name("xor"), Op::Xor);
  // ImageMagick's -compose names and the W3C canvas's.
  EXPECT_EQ(*composite_operator_by_name("In"), Op::SrcIn);
  EXPECT_EQ(*composite_operator_by_name("Out"), Op::SrcOut);
  EXPECT_EQ(*composite_operator_by_name("Atop"), Op::SrcAtop);
  EXPECT_EQ(*composite_operator_by_name("Copy"), Op::Src);
  EXPECT_EQ(*composite_operator_by_name("source-over"), Op::SrcOver);
  EXPECT_EQ(*composite_operator_by_name("destination-in"), Op::DstIn);
  EXPECT_EQ(*composite_operator_by_name("destination-atop"), Op::DstAtop);
  for (const PorterDuff& p : kPorterDuff) {
    EXPECT_EQ(*composite_operator_by_name(p.name), p.op);
    EXPECT_EQ(composite_operator_name(p.op), p.name);
  }
  const auto bad = composite_operator_by_name("multiply");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("src-over"), std::string::npos) << bad.error().message;
  EXPECT_EQ(composite_operator_names().size(), 14u);
  EXPECT_EQ(composite_operator_names().back(), "over");
}

// --- images ----------------------------------------------------------------------

Image make_rgba(std::size_t w, std::size_t h, const PixelFormat& f, Rgba8 fill,
                std::size_t pad = 0) {
  Image im = *Image::make(w, h, f, row_bytes(f, w) + pad);
  for (auto& b : im.bytes()) b = std::byte{0xAB};  // padding marker
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      std::byte* p = im.view().row(y) + 4 * x;
      p[0] = std::byte{fill.r}, p[1] = std::byte{fill.g}, p[2] = std::byte{fill.b},
      p[3] = std::byte{fill.a};
    }
  return im;
}

Rgba8 pixel(const Image& im, std::size_t x, std::size_t y) {
  const std::byte* p = im.view().row(y) + 4 * x;
  return {static_cast<std::uint8_t>(p[0]), static_cast<std::uint8_t>(p[1]),
          static_cast<std::uint8_t>(p[2]), static_cast<std::uint8_t>(p[3])};
}

bool inside(std::size_t x, std::size_t y, std::size_t x0, std::size_t y0, std::size_t w,
            std::size_t h) {
  return x >= x0 && x < x0 + w && y >= y0 && y < y0 + h;
}

// Every operator acts inside the foreground's rectangle only: clear, src,
// src-in … clear or replace there and nowhere else.
TEST(CompositeImages, OperatorsAreBoundedByTheForeground) {
  const Rgba8 bg_colour{10, 20, 30, 255}, fg_colour{200, 100, 50, 128};
  for (const PorterDuff& p : kPorterDuff) {
    SCOPED_TRACE(std::string(p.name));
    // A pre-multiplied background (opaque, so the same bytes as straight):
    // the 8-bit pixel rule, exactly.
    Image bg = make_rgba(8, 6, RGBA8888_PRE, bg_colour, 3);
    const Image fg = make_rgba(4, 3, RGBA8888, fg_colour);
    CompositeOptions o;
    o.op = p.op, o.x = 2, o.y = 1;
    const auto r = composite(fg.view(), bg.view(), o);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->x, 2u);
    EXPECT_EQ(r->y, 1u);
    EXPECT_EQ(r->width, 4u);
    EXPECT_EQ(r->height, 3u);
    const Rgba8 want = composite(p.op, premultiply(fg_colour), bg_colour);
    for (std::size_t y = 0; y < 6; ++y)
      for (std::size_t x = 0; x < 8; ++x) {
        const Rgba8 got = pixel(bg, x, y);
        if (inside(x, y, 2, 1, 4, 3)) {
          // dst leaves the background as it was (and so does anything whose
          // result equals it); otherwise the pixel rule.
          const bool unchanged = composite(p.op, premultiply(fg_colour), bg_colour) == bg_colour;
          ASSERT_EQ(got, unchanged ? bg_colour : want) << x << "," << y;
        } else {
          ASSERT_EQ(got, bg_colour) << x << "," << y;
        }
      }
    for (std::size_t y = 0; y < 6; ++y)
      for (std::size_t i = 32; i < 35; ++i)
        ASSERT_EQ(bg.view().row(y)[i], std::byte{0xAB}) << "padding of row " << y;
  }
}

TEST(CompositeImages, NegativeOffsetsAndNoOverlap) {
  const Rgba8 bg_colour{0, 0, 255, 255}, red{255, 0, 0, 255};
  Image bg = make_rgba(5, 4, RGBA8888, bg_colour);
  const Image fg = make_rgba(3, 3, RGBA8888, red);
  CompositeOptions o;
  o.x = -2, o.y = -1;  // fg's pixel (2, 1) lands on (0, 0): a 1×2 overlap
  const auto r = composite(fg.view(), bg.view(), o);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->width, 1u);
  EXPECT_EQ(r->height, 2u);
  for (std::size_t y = 0; y < 4; ++y)
    for (std::size_t x = 0; x < 5; ++x)
      EXPECT_EQ(pixel(bg, x, y), (x == 0 && y < 2) ? red : bg_colour) << x << "," << y;

  const std::vector<std::byte> before(bg.bytes().begin(), bg.bytes().end());
  for (const auto& [x, y] : std::vector<std::pair<std::ptrdiff_t, std::ptrdiff_t>>{
           {5, 0}, {-3, 0}, {0, 4}, {0, -3}, {100, 100}, {-100, -100}}) {
    o.x = x, o.y = y, o.op = Op::Clear;
    const auto none = composite(fg.view(), bg.view(), o);
    ASSERT_TRUE(none) << "no overlap is not an error";
    EXPECT_EQ(none->width, 0u);
    EXPECT_EQ(none->path, "none");
    EXPECT_TRUE(std::equal(before.begin(), before.end(), bg.bytes().begin()));
  }
}

// Opaque red at opacity 0.5 over opaque blue. In 8 bits (a pre-multiplied
// background) the pre-multiplied red (255, 0, 0, 255) becomes
// (round(127.5) = 128, 0, 0, 128); over blue: (128, 0, 0 + round(255·127/255)
// = 127, 128 + 127 = 255). Onto a straight background, in float: (0.5, 0, 0,
// 0.5) over (0, 0, 1, 1) is (0.5, 0, 0.5, 1), codes 128 (halves up).
TEST(CompositeImages, OpacityScalesTheForeground) {
  const Image fg = make_rgba(2, 1, RGBA8888, {255, 0, 0, 255});
  CompositeOptions o;
  o.opacity = 0.5;
  Image pre = make_rgba(2, 1, RGBA8888_PRE, {0, 0, 255, 255});
  ASSERT_TRUE(composite(fg.view(), pre.view(), o));
  EXPECT_EQ(pixel(pre, 0, 0), (Rgba8{128, 0, 127, 255}));
  Image bg = make_rgba(2, 1, RGBA8888, {0, 0, 255, 255});
  ASSERT_TRUE(composite(fg.view(), bg.view(), o));
  EXPECT_EQ(pixel(bg, 0, 0), (Rgba8{128, 0, 128, 255}));
  o.opacity = 0;  // nothing
  Image bg2 = make_rgba(2, 1, RGBA8888, {0, 0, 255, 255});
  ASSERT_TRUE(composite(fg.view(), bg2.view(), o));
  EXPECT_EQ(pixel(bg2, 1, 0), (Rgba8{0, 0, 255, 255}));
  for (const double bad : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    o.opacity = bad;
    EXPECT_FALSE(composite(fg.view(), bg.view(), o)) << bad;
  }
}

// Half-covered red over white, in RGB888: the colour's codes (255, 0, 0, 128),
// pre-multiplied (128, 0, 0, 128); over (255, 255, 255, 255):
// (128 + 127, 0 + 127, 0 + 127) — 127 = round(255·127/255).
TEST(CompositeImages, ColourOverAnImage) {
  Image bg = *Image::make(3, 2, RGB888);
  for (auto& b : bg.bytes()) b = std::byte{255};
  ASSERT_TRUE(composite(RgbaF{1.0f, 0.0f, 0.0f, 0.5f}, bg.view()));
  for (std::size_t i = 0; i < 18; i += 3) {
    EXPECT_EQ(bg.bytes()[i], std::byte{255});
    EXPECT_EQ(bg.bytes()[i + 1], std::byte{127});
    EXPECT_EQ(bg.bytes()[i + 2], std::byte{127});
  }
  EXPECT_FALSE(composite(RgbaF{NAN, 0, 0, 1}, bg.view()));
  EXPECT_FALSE(composite(RgbaF{0, 0, 0, 1.5f}, bg.view()));
  EXPECT_FALSE(composite(RgbaF{2, 0, 0, 0.5f}, bg.view())) << "colour outside 0-1";
  EXPECT_FALSE(composite(RgbaF{0, -0.1f, 0, 1}, bg.view()));
  // Other operators on the whole image: dst-out with an opaque colour clears it.
  Image rgba = make_rgba(2, 2, RGBA8888, {9, 9, 9, 200});
  CompositeOptions o;
  o.op = Op::DstOut;
  ASSERT_TRUE(composite(RgbaF{0.2f, 0.4f, 0.6f, 1.0f}, rgba.view(), o));
  EXPECT_EQ(pixel(rgba, 1, 1), (Rgba8{0, 0, 0, 0}));
}

// White at α = 128/255 over black, in sRGB. Encoded: the codes mix,
// 128 + round(0·127/255) = 128. Linear: white decodes to 1, black to 0, the
// mix is α = 128/255 in linear light, and its sRGB encoding (IEC 61966-2-1:
// 1.055·L^(1/2.4) − 0.055, computed here) is 0.7372…, code 188.
TEST(CompositeImages, LinearLightDiffersFromEncodedValues) {
  const Image fg = make_rgba(1, 1, RGBA8888, {255, 255, 255, 128});
  Image encoded = make_rgba(1, 1, RGBA8888, {0, 0, 0, 255});
  Image linear = make_rgba(1, 1, RGBA8888, {0, 0, 0, 255});
  ASSERT_TRUE(composite(fg.view(), encoded.view()));
  CompositeOptions o;
  o.domain = Domain::Linear;
  const auto r = composite(fg.view(), linear.view(), o);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->path, "general/float");
  EXPECT_EQ(pixel(encoded, 0, 0), (Rgba8{128, 128, 128, 255}));
  const double L = 128.0 / 255;
  const double want = (1.055 * std::pow(L, 1 / 2.4) - 0.055) * 255;
  EXPECT_NEAR(want, 188.0, 0.5);
  EXPECT_EQ(pixel(linear, 0, 0).r, static_cast<std::uint8_t>(std::lround(want)));
  EXPECT_EQ(pixel(linear, 0, 0).a, 255);
  // A linear background space makes the two the same.
  Image lin_bg = make_rgba(1, 1, RGBA8888, {0, 0, 0, 255});
  const RgbSpace srgb_linear = *rgb_space_by_name("srgb-linear");
  ImageView v = lin_bg.view().with_space(srgb_linear);
  ASSERT_TRUE(composite(fg.view().with_space(srgb_linear), v, o));
  EXPECT_EQ(pixel(lin_bg, 0, 0), (Rgba8{128, 128, 128, 255}));
}

// A straight-alpha background pixel that the operator leaves alone keeps its
// bytes, colour included at α = 0 — no round trip through pre-multiplication.
TEST(CompositeImages, UntouchedStraightPixelsKeepTheirBytes) {
  Image bg = make_rgba(4, 1, RGBA8888, {200, 100, 50, 3});
  bg.view().row(0)[4 * 3 + 3] = std::byte{0};  // pixel 3: α = 0 with a colour
  const Image fg = make_rgba(4, 1, RGBA8888, {1, 2, 3, 0});
  ASSERT_TRUE(composite(fg.view(), bg.view()));
  EXPECT_EQ(pixel(bg, 0, 0), (Rgba8{200, 100, 50, 3}));  // 200·3/255 → 2 → 170 otherwise
  EXPECT_EQ(pixel(bg, 3, 0), (Rgba8{200, 100, 50, 0}));
  CompositeOptions o;
  o.op = Op::Dst;
  o.fast_paths = false;
  ASSERT_TRUE(composite(fg.view(), bg.view(), o));
  EXPECT_EQ(pixel(bg, 0, 0), (Rgba8{200, 100, 50, 3}));
}

// Float inputs: NaN colour → 0, NaN alpha → 0 (transparent), alpha above 1
// → 1, +Inf colour → FLT_MAX.
TEST(CompositeImages, NaNAndInfInFloatInputsAreCleaned) {
  const float nan = std::numeric_limits<float>::quiet_NaN(),
              inf = std::numeric_limits<float>::infinity();
  const std::vector<float> fg_pixels = {nan,  0.5f, 0.5f, 1.0f,   // colour NaN
                                        0.5f, 0.5f, 0.5f, nan,    // alpha NaN: transparent
                                        inf,  0.5f, 0.5f, 1.0f,   // colour +Inf
                                        0.5f, 0.5f, 0.5f, 2.0f};  // alpha 2 → 1
  Image fg = *Image::make(4, 1, RGBA32F);
  std::memcpy(fg.bytes().data(), fg_pixels.data(), 64);
  Image bg = *Image::make(4, 1, RGBA32F);
  const std::vector<float> grey = {0.25f, 0.25f, 0.25f, 1.0f};
  for (int i = 0; i < 4; ++i) std::memcpy(bg.bytes().data() + 16 * i, grey.data(), 16);
  ASSERT_TRUE(composite(std::as_const(fg).view(), bg.view()));
  std::vector<float> out(16);
  std::memcpy(out.data(), bg.bytes().data(), 64);
  EXPECT_EQ(out, (std::vector<float>{0.0f, 0.5f, 0.5f, 1.0f, 0.25f, 0.25f, 0.25f, 1.0f, FLT_MAX,
                                     0.5f, 0.5f, 1.0f, 0.5f, 0.5f, 0.5f, 1.0f}));
  // Into 8 bits the same cleaned values encode without NaN: FLT_MAX → 255.
  Image bg8 = make_rgba(4, 1, RGBA8888, {64, 64, 64, 255});
  ASSERT_TRUE(composite(std::as_const(fg).view(), bg8.view()));
  EXPECT_EQ(pixel(bg8, 0, 0), (Rgba8{0, 128, 128, 255}));
  EXPECT_EQ(pixel(bg8, 1, 0), (Rgba8{64, 64, 64, 255}));
  EXPECT_EQ(pixel(bg8, 2, 0), (Rgba8{255, 128, 128, 255}));
  EXPECT_EQ(pixel(bg8, 3, 0), (Rgba8{128, 128, 128, 255}));
}

// Random bytes (palette indices in range), as the convert tests make them.
Image random_image(const PixelFormat& f, std::size_t w, std::size_t h, std::size_t pad) {
  Image im = *Image::make(w, h, f, row_bytes(f, w) + pad);
  for (auto& b : im.bytes()) b = static_cast<std::byte>(rng());
  if (f.is_indexed()) {
    std::vector<Rgba8> entries(std::size_t{1} << std::min<int>(f.bits_per_pixel, 8));
    for (auto& e : entries)
      e = {static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()),
           static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng())};
    im.set_palette(*Palette::make(std::move(entries)));
  }
  if (f.is_float()) {  // finite values around 0–1
    const std::size_t bytes = f.sample == SampleType::Half ? 2 : 4;
    for (std::size_t y = 0; y < h; ++y)
      for (std::size_t i = 0; i < row_bytes(f, w); i += bytes) {
        const float v = static_cast<float>(rng() % 1000) / 999.0f;
        if (bytes == 4) {
          std::memcpy(im.view().row(y) + i, &v, 4);
        } else {
          // Half floats from 0.5 to just under 1 (exponent −1, any significand).
          const auto h16 = static_cast<std::uint16_t>(0x3800 + rng() % 0x400);
          std::memcpy(im.view().row(y) + i, &h16, 2);
        }
      }
  }
  return im;
}

// Every background format: the composite succeeds, pixels outside the
// rectangle and the padding keep their bytes, and a pixel under an opaque
// foreground is what convert() makes of the foreground's colour.
TEST(CompositeImages, EveryBackgroundFormat) {
  constexpr std::size_t kW = 13, kH = 4, kPad = 3;
  const Rgba8 colour{40, 160, 220, 255};
  const Image fg = make_rgba(5, 2, RGBA8888, colour);
  for (const PixelFormat& f : pixel_formats()) {
    SCOPED_TRACE(std::string(f.name));
    Image bg = random_image(f, kW, kH, kPad);
    const std::vector<std::byte> before(bg.bytes().begin(), bg.bytes().end());
    CompositeOptions o;
    o.x = 3, o.y = 1;
    const auto r = composite(fg.view(), bg.view(), o);
    ASSERT_TRUE(r) << r.error().message;
    // What convert() makes of the colour in this format.
    Image expected = *Image::make(1, 1, f);
    if (bg.palette()) expected.set_palette(*bg.palette());
    ASSERT_TRUE(convert(make_rgba(1, 1, RGBA8888, colour).view(), expected.view()));
    const std::size_t bits = f.bits_per_pixel;
    // The bits of pixel x as a string (pixels of up to 128 bits).
    const auto bits_of = [&](const std::byte* row, std::size_t x) {
      std::string v;
      for (std::size_t i = 0; i < bits; ++i) {
        const std::size_t b = x * bits + i;
        // Sub-byte formats count from the top bit; whole bytes from the bottom.
        const unsigned shift = f.packing == Packing::SubByte ? 7 - b % 8 : b % 8;
        v += ((static_cast<unsigned>(row[b / 8]) >> shift) & 1u) ? '1' : '0';
      }
      return v;
    };
    const ConstImageView after = std::as_const(bg).view();
    for (std::size_t y = 0; y < kH; ++y) {
      const std::byte* old_row = before.data() + y * after.stride();
      for (std::size_t x = 0; x < kW; ++x) {
        const std::string got = bits_of(after.row(y), x);
        if (inside(x, y, 3, 1, 5, 2))
          ASSERT_EQ(got, bits_of(std::as_const(expected).view().row(0), 0)) << x << "," << y;
        else
          ASSERT_EQ(got, bits_of(old_row, x)) << x << "," << y;
      }
      for (std::size_t i = row_bytes(f, kW); i < after.stride(); ++i)
        ASSERT_EQ(after.row(y)[i], old_row[i]) << "padding";
    }
  }
}

// The fast path (its best target and Highway's portable fallback; every
// target: detail/src_over_kernels_test.cpp) writes the bytes of the general
// path, for straight and pre-multiplied foregrounds onto pre-multiplied
// backgrounds (a straight background composites in float) and opaque
// three-byte ones, both channel orders, every width 1–41 (every vector
// tail) and widths about 256, offsets, and every (colour, α) pair of bytes.
TEST(CompositeImages, FastPathEqualsGeneralPath) {
  const std::vector<std::pair<PixelFormat, PixelFormat>> pairs = {
      {RGBA8888_PRE, RGBA8888_PRE}, {RGBA8888, RGBA8888_PRE}, {BGRA8888_PRE, BGRA8888_PRE},
      {BGRA8888, BGRA8888_PRE},     {RGBA8888, RGB888},       {RGBA8888_PRE, RGB888},
      {BGRA8888, BGR888},           {BGRA8888_PRE, BGR888},   {RGBA8888, RGBA8888},
      {RGBA8888_PRE, RGBA8888},     {BGRA8888, BGRA8888},     {BGRA8888_PRE, BGRA8888}};
  const std::vector<SimdLevel> levels = {SimdLevel::Scalar, SimdLevel::Best};
  for (const auto& [ff, bf] : pairs) {
    SCOPED_TRACE(std::string(ff.name) + " over " + std::string(bf.name));
    // Random bytes: pre-multiplied inputs include invalid colours above α.
    // Backgrounds with random alpha, opaque,
    // and opaque but for one pixel in 9.
    const bool bg_alpha = bf.alpha != AlphaKind::None;
    // Every width to 41, and about the opaque kernel's blocks of 256.
    std::vector<std::size_t> widths(41);
    std::iota(widths.begin(), widths.end(), std::size_t{1});
    widths.insert(widths.end(), {255, 256, 257, 600});
    for (const std::size_t w : widths)
      for (int alpha = 0; alpha < (bg_alpha ? 3 : 1); ++alpha) {
        const Image fg = random_image(ff, w, 3, 4);
        Image bg = random_image(bf, w + 5, 4, 2);
        if (alpha > 0)
          for (std::size_t y = 0; y < 4; ++y)
            for (std::size_t x = 0; x < w + 5; ++x)
              if (alpha == 1 || (x + y) % 9 != 0) bg.view().row(y)[4 * x + 3] = std::byte{255};
        CompositeOptions general;
        general.fast_paths = false;
        general.x = 2, general.y = 1;
        Image want = bg;
        ASSERT_TRUE(composite(fg.view(), want.view(), general));
        for (const SimdLevel level : levels) {
          Image got = bg;
          CompositeOptions fast = general;
          fast.fast_paths = true, fast.simd = level;
          const auto r = composite(fg.view(), got.view(), fast);
          ASSERT_TRUE(r);
          EXPECT_EQ(r->path.substr(0, 9), "src-over-");
          ASSERT_TRUE(std::equal(got.bytes().begin(), got.bytes().end(), want.bytes().begin()))
              << r->path << " width " << w << " background alpha case " << alpha;
        }
      }
    // Every byte pair, the background a random image of the same size.
    const Image fg = test::every_colour_alpha_pair(ff);
    for (const bool opaque : {false, true}) {
      if (opaque && !bg_alpha) continue;
      Image bg = random_image(bf, 256, 256, 0);
      if (opaque)
        for (std::size_t i = 3; i < bg.bytes().size(); i += 4) bg.bytes()[i] = std::byte{255};
      CompositeOptions general;
      general.fast_paths = false;
      Image want = bg;
      ASSERT_TRUE(composite(std::as_const(fg).view(), want.view(), general));
      for (const SimdLevel level : levels) {
        Image got = bg;
        CompositeOptions fast;
        fast.simd = level;
        ASSERT_TRUE(composite(std::as_const(fg).view(), got.view(), fast));
        ASSERT_TRUE(std::equal(got.bytes().begin(), got.bytes().end(), want.bytes().begin()))
            << (opaque ? "opaque background" : "random background");
      }
    }
  }
}

// Onto a pre-multiplied background the 8-bit general path is the pixel
// rule: straight foregrounds pre-multiplied exactly, composited in 8 bits.
TEST(CompositeImages, GeneralPathOntoPremultipliedIsTheEightBitPixelRule) {
  const Image fg = random_image(RGBA8888, 32, 8, 0);
  const Image bg0 = random_image(RGBA8888_PRE, 32, 8, 0);
  for (const PorterDuff& p : kPorterDuff) {
    SCOPED_TRACE(std::string(p.name));
    Image bg = bg0;
    CompositeOptions o;
    o.op = p.op;
    o.fast_paths = false;
    const auto r = composite(fg.view(), bg.view(), o);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->path, "general/u8");
    for (std::size_t y = 0; y < 8; ++y)
      for (std::size_t x = 0; x < 32; ++x)
        ASSERT_EQ(pixel(bg, x, y), composite(p.op, premultiply(pixel(fg, x, y)), pixel(bg0, x, y)))
            << x << "," << y;
  }
}

double factor(Factor f, double alpha_a, double alpha_b) {
  switch (f) {
    case Factor::Zero:
      return 0;
    case Factor::One:
      return 1;
    case Factor::AlphaA:
      return alpha_a;
    case Factor::OneMinusAlphaA:
      return 1 - alpha_a;
    case Factor::AlphaB:
      return alpha_b;
    case Factor::OneMinusAlphaB:
      break;
  }
  return 1 - alpha_b;
}

// Onto a straight-alpha background every operator is the exact result
// rounded: in double, α = α_A·F_A + α_B·F_B and colour = (c_A·α_A·F_A +
// c_B·α_B·F_B) / α (plus: the pre-multiplied sums clamped at 1 first), each
// to the nearest code. The float working form is within ½ code of that but
// for a hair at the ties (the tolerance, 10⁻³ code, is float rounding); the
// colour of a transparent result is not defined and not checked. An 8-bit
// pre-multiplied working form would fail this by up to 127.5/α codes.
TEST(CompositeImages, StraightBackgroundsGetTheExactResultRounded) {
  const Image fg = random_image(RGBA8888, 64, 32, 0);
  const Image bg0 = random_image(RGBA8888, 64, 32, 0);
  for (const PorterDuff& p : kPorterDuff) {
    SCOPED_TRACE(std::string(p.name));
    for (const bool fast : {false, true}) {
      Image bg = bg0;
      CompositeOptions o;
      o.op = p.op;
      o.fast_paths = fast;
      const auto r = composite(fg.view(), bg.view(), o);
      ASSERT_TRUE(r);  // src-over with fast paths: the float-lane kernel
      for (std::size_t y = 0; y < 32; ++y)
        for (std::size_t x = 0; x < 64; ++x) {
          const Rgba8 a = pixel(fg, x, y), b = pixel(bg0, x, y), got = pixel(bg, x, y);
          const double aa = a.a / 255.0, ab = b.a / 255.0;
          const double fa = factor(p.fa, aa, ab), fb = factor(p.fb, aa, ab);
          const bool plus = p.op == Op::Plus;
          const double alpha = plus ? std::min(1.0, aa + ab) : aa * fa + ab * fb;
          EXPECT_NEAR(got.a, alpha * 255, 0.5 + 1e-3) << x << "," << y;
          if (got.a == 0) continue;
          const std::uint8_t ca[3] = {a.r, a.g, a.b}, cb[3] = {b.r, b.g, b.b},
                             cg[3] = {got.r, got.g, got.b};
          for (int c = 0; c < 3; ++c) {
            const double pa = ca[c] / 255.0 * aa, pb = cb[c] / 255.0 * ab;
            const double premultiplied = plus ? std::min(1.0, pa + pb) : pa * fa + pb * fb;
            EXPECT_NEAR(cg[c], std::min(1.0, premultiplied / alpha) * 255, 0.5 + 1e-3)
                << x << "," << y << " channel " << c;
          }
        }
    }
  }
}

// (c, α) over transparent is (c, α) for every pair of bytes — the identity
// that an 8-bit pre-multiplied working form breaks for small α.
TEST(CompositeImages, StraightOverTransparentIsItselfForEveryByte) {
  Image fg = *Image::make(256, 256, RGBA8888);
  for (std::size_t y = 0; y < 256; ++y)
    for (std::size_t x = 0; x < 256; ++x) {
      std::byte* q = fg.view().row(y) + 4 * x;
      q[0] = std::byte(x), q[1] = std::byte(255 - x), q[2] = std::byte(x ^ y), q[3] = std::byte(y);
    }
  Image bg = make_rgba(256, 256, RGBA8888, {0, 0, 0, 0});
  ASSERT_TRUE(composite(std::as_const(fg).view(), bg.view()));
  for (std::size_t y = 1; y < 256; ++y)
    for (std::size_t x = 0; x < 256; ++x)
      ASSERT_EQ(pixel(bg, x, y), pixel(fg, x, y)) << x << "," << y;
}

// Offsets near the ends of ptrdiff_t miss without overflowing.
TEST(CompositeImages, HugeOffsetsMiss) {
  const Rgba8 blue{0, 0, 255, 255};
  Image bg = make_rgba(4, 4, RGBA8888, blue);
  const Image fg = make_rgba(3, 3, RGBA8888, {255, 0, 0, 255});
  for (const std::ptrdiff_t v :
       {std::numeric_limits<std::ptrdiff_t>::max(), std::numeric_limits<std::ptrdiff_t>::min(),
        std::numeric_limits<std::ptrdiff_t>::max() - 2}) {
    CompositeOptions o;
    o.x = v;
    const auto r = composite(fg.view(), bg.view(), o);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->width, 0u);
    o.x = 0, o.y = v;
    ASSERT_TRUE(composite(fg.view(), bg.view(), o));
  }
  for (std::size_t y = 0; y < 4; ++y)
    for (std::size_t x = 0; x < 4; ++x) EXPECT_EQ(pixel(bg, x, y), blue);
}

// Another row order: the display rows are composited, wherever they are stored.
TEST(CompositeImages, InterleavedBackgroundMatchesLinear) {
  const Image fg = random_image(RGBA8888, 6, 5, 0);
  const Image linear0 = random_image(RGBA8888, 9, 8, 0);
  Image woven = *Image::make(9, 8, RGBA8888, 0, ScanOrder::interleaved(3));
  ASSERT_TRUE(convert(linear0.view(), woven.view()));
  Image linear = linear0;
  CompositeOptions o;
  o.x = 2, o.y = 2, o.op = Op::Xor;
  ASSERT_TRUE(composite(fg.view(), linear.view(), o));
  ASSERT_TRUE(composite(fg.view(), woven.view(), o));
  Image back = *Image::make(9, 8, RGBA8888);
  ASSERT_TRUE(convert(std::as_const(woven).view(), back.view()));
  EXPECT_TRUE(std::equal(back.bytes().begin(), back.bytes().end(), linear.bytes().begin()));
}

// A Compositor run on the background strip by strip — strips of 1, 5 and 64
// rows, in reverse order, the colour form too — writes the bytes that one
// composite() of the whole background writes, for the fast path, the 8-bit
// and the float general paths, a foreground in another space and offsets
// that cut it; rows that are not the background's are refused.
TEST(CompositeImages, CompositorByStripsIsCompositeOfTheWhole) {
  const RgbSpace p3 = *rgb_space_by_name("display-p3");
  struct Case {
    const PixelFormat& fg;
    const PixelFormat& bg;
    bool fg_in_p3;
    Domain domain;
    std::ptrdiff_t x, y;
  };
  const Case cases[] = {{RGBA8888, RGBA8888_PRE, false, Domain::Encoded, 0, 0},
                        {RGBA8888, RGB888, false, Domain::Encoded, 3, -2},
                        {RGBA8888, RGBA8888, false, Domain::Encoded, -4, 5},
                        {RGBA8888, RGB888, true, Domain::Encoded, 2, 7},
                        {RGBA16161616, RGB565, false, Domain::Linear, 1, 1}};
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.fg.name) + " over " + std::string(c.bg.name));
    Image fg = random_image(c.fg, 37, 70, 0);
    if (c.fg_in_p3) fg.set_space(p3);
    const Image bg = random_image(c.bg, 41, 90, 5);
    CompositeOptions o;
    o.x = c.x, o.y = c.y, o.domain = c.domain;
    Image whole = bg;
    const CompositeReport want = *composite(std::as_const(fg).view(), whole.view(), o);
    for (std::size_t rows : {1u, 5u, 64u}) {
      Image strips = bg;
      const Compositor comp = *Compositor::make(std::as_const(fg).view(),
                                                ImageDescription::of(std::as_const(bg).view()),
                                                bg.width(), bg.height(), o);
      EXPECT_EQ(comp.report().path, want.path);
      for (std::size_t k = (bg.height() + rows - 1) / rows; k-- > 0;) {
        const std::size_t y0 = k * rows, n = std::min(rows, bg.height() - y0);
        const ImageView strip = *strips.view().crop(0, y0, bg.width(), n);
        ASSERT_TRUE(comp.run(strip, y0)) << rows << " rows, strip " << k;
      }
      EXPECT_TRUE(std::equal(whole.bytes().begin(), whole.bytes().end(), strips.bytes().begin()))
          << rows << " rows a strip";
    }
  }
  // A colour over strips.
  const Image bg = random_image(RGBA8888_PRE, 19, 30, 0);
  Image whole = bg, strips = bg;
  const RgbaF colour{0.25f, 0.5f, 0.75f, 0.5f};
  ASSERT_TRUE(composite(colour, whole.view()));
  const Compositor comp =
      *Compositor::make(colour, ImageDescription::of(std::as_const(bg).view()), 19, 30);
  for (std::size_t y0 = 0; y0 < 30; y0 += 7)
    ASSERT_TRUE(comp.run(*strips.view().crop(0, y0, 19, std::min<std::size_t>(7, 30 - y0)), y0));
  EXPECT_TRUE(std::equal(whole.bytes().begin(), whole.bytes().end(), strips.bytes().begin()));
  // Rows beyond the background, or of another width, are refused.
  EXPECT_FALSE(comp.run(*strips.view().crop(0, 0, 19, 7), 25));
  Image narrow = random_image(RGBA8888_PRE, 18, 3, 0);
  EXPECT_EQ(comp.run(narrow.view(), 0).error().message,
            "rows 0 to 3 of a 18-pixel RGBA8888_PRE image do not belong to the 19×30 "
            "RGBA8888_PRE background this composite was made for");
}

TEST(CompositeImages, OverlappingViewsAreRefused) {
  Image im = make_rgba(4, 4, RGBA8888, {1, 2, 3, 4});
  const auto r = composite(std::as_const(im).view(), im.view());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("overlap"), std::string::npos);
}

}  // namespace
}  // namespace colourconv::fb
