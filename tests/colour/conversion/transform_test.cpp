// Tests for colour/src/conversion/transform.cpp: the compiled pixel path
// against the double-precision Conversion (transform.hpp states the bounds).
#include "colourconv/conversion/transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tolerances.hpp"

namespace colourconv {
namespace {

Transform make(const std::string& from, const std::string& to, const ConversionOptions& o = {}) {
  return Transform::make(colour_space_by_name(from).value(), colour_space_by_name(to).value(), o)
      .value();
}

// round(max·v) clamped, as transform.hpp defines the integer outputs.
long expected_code(double v, double max) {
  if (!(v > 0)) return 0;
  if (v >= 1) return static_cast<long>(max);
  return std::lround(v * max);
}

// Custom spaces for the curves no built-in space encodes with.
const std::string kRec2020PQ = "rgb:0.708,0.292,0.170,0.797,0.131,0.046,D65,pq";
const std::string kRec2020HLG = "rgb:0.708,0.292,0.170,0.797,0.131,0.046,D65,hlg";
const std::string kRec709OETF = "rgb:0.64,0.33,0.30,0.60,0.15,0.06,D65,rec709-oetf";
// Powers at the ends of the range gamma: allows, 10 and 0.1: the second so
// steep at white that some threshold cells hold two codes and always fall
// back (code_thresholds.hpp).
const std::string kGamma10 = "rgb:0.64,0.33,0.30,0.60,0.15,0.06,D65,gamma:10";
const std::string kGammaTenth = "rgb:0.64,0.33,0.30,0.60,0.15,0.06,D65,gamma:0.1";
const std::string kLstar = "rgb:0.64,0.33,0.30,0.60,0.15,0.06,D65,lstar";

// Other pairs on 10⁵ random 8-bit colours: exact too.
TEST(Transform, RandomEightBitColoursAreCorrectlyRounded) {
  std::mt19937 random(1978);
  std::uniform_int_distribution<int> code(0, 255);
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"srgb", "adobe-rgb"},
                                                        {"prophoto", "srgb"},
                                                        {"adobe-rgb", "rec2020"},
                                                        {"srgb-linear", "srgb"},
                                                        {"srgb", "ntsc1953"},
                                                        {"srgb", "rec709"},
                                                        {"srgb", kRec2020PQ},
                                                        {"srgb", kRec2020HLG},
                                                        {"srgb", kRec709OETF},
                                                        {"srgb", kGamma10},
                                                        {kGamma10, "srgb"},
                                                        {"srgb", kGammaTenth}}) {
    const Transform t = make(from, to);
    std::vector<std::uint8_t> in(3 * 100000), out(in.size());
    for (auto& v : in) v = static_cast<std::uint8_t>(code(random));
    t.apply(std::span<const std::uint8_t>(in), std::span<std::uint8_t>(out));
    long worst = 0;
    for (std::size_t p = 0; p < 100000; ++p) {
      const std::vector<double> v{in[3 * p] / 255.0, in[3 * p + 1] / 255.0, in[3 * p + 2] / 255.0};
      const ConvertedColour ref = t.conversion().apply(v);
      for (std::size_t c = 0; c < 3; ++c)
        worst = std::max(worst, std::labs(out[3 * p + c] - expected_code(ref.values[c], 255)));
    }
    std::printf("%s → %s uint8: largest difference %ld code\n", from.c_str(), to.c_str(), worst);
    EXPECT_EQ(worst, 0) << from << " → " << to;
  }
}

// 8-bit sRGB → float Lab, the benchmark's case: all 256³ colours.
TEST(Transform, EightBitSRGBToFloatLabAgreesWithTheDoublePath) {
  const Transform t = make("srgb", "lab");
  std::vector<std::uint8_t> in(3 * 256 * 256);
  std::vector<float> out(in.size());
  double worst = 0, worst_delta_E = 0;
  for (int r = 0; r < 256; ++r) {
    for (std::size_t i = 0; i < 256 * 256; ++i) {
      in[3 * i] = static_cast<std::uint8_t>(r);
      in[3 * i + 1] = static_cast<std::uint8_t>(i / 256);
      in[3 * i + 2] = static_cast<std::uint8_t>(i % 256);
    }
    t.apply(std::span<const std::uint8_t>(in), std::span<float>(out));
    for (std::size_t p = 0; p < 256 * 256; p += 7) {
      const std::vector<double> v{in[3 * p] / 255.0, in[3 * p + 1] / 255.0, in[3 * p + 2] / 255.0};
      const ConvertedColour ref = t.conversion().apply(v);
      double square = 0;
      for (std::size_t c = 0; c < 3; ++c) {
        const double d = out[3 * p + c] - ref.values[c];
        worst = std::max(worst, std::abs(d) / 100);
        square += d * d;
      }
      worst_delta_E = std::max(worst_delta_E, std::sqrt(square));
    }
  }
  std::printf("srgb uint8 → lab float: largest difference %.3g of the 0–100 scale, ΔE76 %.3g\n",
              worst, worst_delta_E);
  EXPECT_LE(worst, test::kFloatPipeline);
  // The float pipelines' promise for CIELAB: ΔE76 within 10⁻⁴ of the double
  // path (float keeps f ≈ 1 to 6·10⁻⁸, and a* = 500 (f₀ − f₁) multiplies it).
  EXPECT_LE(worst_delta_E, 1e-4);
}

// 16-bit RGB → RGB (and XYZ) against round(65535·v) of the double path: a
// dense random sample, every grey, and — counted, so that the test shows it
// has them — the samples whose 65535·v lies within 0.01 of a half code,
// where a float path's error (about 0.007 of a code at white) rounds the
// wrong way.
TEST(Transform, SixteenBitIsCorrectlyRounded) {
  std::mt19937 random(2026);
  std::uniform_int_distribution<int> code(0, 65535);
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"srgb", "adobe-rgb"},
                                                        {"adobe-rgb", "srgb"},
                                                        {"srgb", "display-p3"},
                                                        {"display-p3", "srgb"},
                                                        {"srgb", "rec2020"},
                                                        {"rec2020", "srgb"},
                                                        {"srgb", "xyz"},
                                                        {"srgb", kRec2020PQ},
                                                        {"srgb", kRec2020HLG},
                                                        {"srgb", "prophoto"},
                                                        {"srgb", kLstar},
                                                        {"srgb", kGamma10},
                                                        {"srgb", kGammaTenth}}) {
    const Transform t = make(from, to);
    constexpr std::size_t kRandom = 300000, kGreys = 65536;
    std::vector<std::uint16_t> in(3 * (kRandom + kGreys)), out(in.size());
    for (std::size_t i = 0; i < 3 * kRandom; ++i) in[i] = static_cast<std::uint16_t>(code(random));
    for (std::size_t g = 0; g < kGreys; ++g)
      for (std::size_t c = 0; c < 3; ++c) in[3 * (kRandom + g) + c] = static_cast<std::uint16_t>(g);
    t.apply(std::span<const std::uint16_t>(in), std::span<std::uint16_t>(out));
    long differ = 0, near_half = 0;
    for (std::size_t p = 0; p < kRandom + kGreys; ++p) {
      const std::vector<double> v{in[3 * p] / 65535.0, in[3 * p + 1] / 65535.0,
                                  in[3 * p + 2] / 65535.0};
      const ConvertedColour ref = t.conversion().apply(v);
      for (std::size_t c = 0; c < 3; ++c) {
        const double scaled = 65535 * ref.values[c];
        near_half +=
            scaled > 0 && scaled < 65535 && std::abs(scaled - std::floor(scaled) - 0.5) < 0.01;
        const long want = expected_code(ref.values[c], 65535);
        if (out[3 * p + c] != want && ++differ <= 5)
          ADD_FAILURE() << from << " → " << to << ": (" << in[3 * p] << ", " << in[3 * p + 1]
                        << ", " << in[3 * p + 2] << ") channel " << c << " gave " << out[3 * p + c]
                        << ", want " << want << " (65535·v " << scaled << ")";
      }
    }
    std::printf("%s → %s uint16: %ld samples differ; %ld within 0.01 of a half code\n",
                from.c_str(), to.c_str(), differ, near_half);
    EXPECT_EQ(differ, 0) << from << " → " << to;
    EXPECT_GT(near_half, 5000) << from << " → " << to;
  }
}

TEST(Transform, FloatWithinFloatRounding) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0, 1);
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"srgb", "xyz"}, {"srgb", "display-p3"}, {"rec2020", "srgb-linear"}, {"srgb", "lab"}}) {
    const Transform t = make(from, to);
    std::vector<float> in(3 * 100000), out(in.size());
    for (float& v : in) v = unit(random);
    t.apply(std::span<const float>(in), std::span<float>(out));
    double worst = 0;
    for (std::size_t p = 0; p < 100000; ++p) {
      const std::vector<double> v{in[3 * p], in[3 * p + 1], in[3 * p + 2]};
      const ConvertedColour ref = t.conversion().apply(v);
      // Lab is 0–100: its bound scales with it.
      const double scale = to == "lab" ? 100 : 1;
      for (std::size_t c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(out[3 * p + c] - ref.values[c]) / scale);
    }
    std::printf("%s → %s float: largest difference %.3g\n", from.c_str(), to.c_str(), worst);
    EXPECT_LE(worst, test::kFloatPipeline) << from << " → " << to;
  }
}

// Pairs without a matrix path run the double Conversion per pixel: exactly
// its quantised result.
TEST(Transform, OtherPairsFollowTheDoublePathExactly) {
  const Transform t = make("srgb", "hsv");
  EXPECT_FALSE(t.compiled());
  const std::vector<std::uint8_t> in{255, 128, 0};
  std::vector<std::uint8_t> out(3);
  t.apply(std::span<const std::uint8_t>(in), std::span<std::uint8_t>(out));
  // HSV of (1, 128/255, 0): H = 60·(128/255) = 30.1…° (clamped to 1 → 255),
  // S = 1, V = 1.
  EXPECT_EQ(out[1], 255);
  EXPECT_EQ(out[2], 255);
  const std::vector<float> lab_in{1, 1, 1};
  std::vector<float> lab(3);
  const Transform to_lab = make("srgb", "lab");
  EXPECT_TRUE(to_lab.compiled());  // RGB → Lab in float is compiled
  to_lab.apply(std::span<const float>(lab_in), std::span<float>(lab));
  EXPECT_NEAR(lab[0], 100, 1e-4);
  // Integer Lab outputs run per pixel: L* 100 clamps to 255.
  std::vector<std::uint8_t> lab8(3);
  to_lab.apply(std::span<const std::uint8_t>(in), std::span<std::uint8_t>(lab8));
  EXPECT_EQ(lab8[0], 255);
}

// Out-of-range and NaN inputs: integer outputs clamp, NaN becomes 0.
TEST(Transform, IntegerOutputsClamp) {
  const Transform t = make("rec2020", "srgb");
  const std::vector<std::uint8_t> green{0, 255, 0};
  std::vector<std::uint8_t> out(3);
  t.apply(std::span<const std::uint8_t>(green), std::span<std::uint8_t>(out));
  EXPECT_EQ(out[0], 0);    // negative red, clamped
  EXPECT_EQ(out[1], 255);  // above 1, clamped
  // Float keeps what the double path gives: a NaN spreads through the 3×3
  // product to the whole pixel; −1 is mirrored and 2 stays above 1.
  const Transform f = make("srgb-linear", "srgb");
  const std::vector<float> odd{NAN, 0.5f, 0.5f, -1, 2, 0.5f};
  std::vector<float> encoded(6);
  f.apply(std::span<const float>(odd), std::span<float>(encoded));
  EXPECT_TRUE(std::isnan(encoded[0]) && std::isnan(encoded[1]) && std::isnan(encoded[2]));
  EXPECT_NEAR(encoded[3], -1, 1e-6);
  EXPECT_NEAR(encoded[4], sRGB_encode(2), 1e-6);
}

// --- CMY and CMYK ---------------------------------------------------------------

Transform make_over(const std::string& from, const std::string& to, const RgbSpace& rgb,
                    const ConversionOptions& o = {}) {
  return Transform::make(colour_space_by_name(from, rgb).value(),
                         colour_space_by_name(to, rgb).value(), o)
      .value();
}

ConversionOptions cmyk_options(BlackGeneration g, double fraction = 1, double start = 0) {
  ConversionOptions o;
  o.cmyk.generation = g;
  o.cmyk.black_fraction = fraction;
  o.cmyk.black_start = start;
  return o;
}

// Each black generation alone, then fraction and start with each generation
// that has black.
std::vector<ConversionOptions> cmyk_cases() {
  return {cmyk_options(BlackGeneration::normalised), cmyk_options(BlackGeneration::textbook),
          cmyk_options(BlackGeneration::none), cmyk_options(BlackGeneration::normalised, 0.5, 0.25),
          cmyk_options(BlackGeneration::textbook, 0.75, 0.4)};
}

std::string describe(const ConversionOptions& o) {
  char text[96];
  std::snprintf(text, sizeof text, "%s, black %.2f, start %.2f",
                std::string(name_of(o.cmyk.generation)).c_str(), o.cmyk.black_fraction,
                o.cmyk.black_start);
  return text;
}

// transform.hpp's example (models/cmyk.hpp's: CMY (0.75, 0.5, 0.25) is
// normalised CMYK (2/3, 1/3, 0, 0.25)).
TEST(TransformCMYK, HeaderExample) {
  const Transform t = make("srgb", "cmyk");
  ASSERT_TRUE(t.compiled());
  const std::vector<float> in{0.25f, 0.5f, 0.75f};
  std::vector<float> out(4);
  t.apply(std::span<const float>(in), std::span<float>(out));
  const double expected[4] = {2.0 / 3, 1.0 / 3, 0, 0.25};
  for (std::size_t c = 0; c < 4; ++c) EXPECT_NEAR(out[c], expected[c], test::kFloatCMYK) << c;
}

TEST(TransformCMYK, PerPixelFormulasAreCompiledAndTheInkLimitIsNot) {
  const RgbSpace adobe = rgb_space_by_name("adobe-rgb").value();
  for (const ConversionOptions& o : cmyk_cases()) {
    for (const auto& [from, to] :
         std::vector<std::pair<std::string, std::string>>{{"srgb", "cmyk"},
                                                          {"srgb", "cmy"},
                                                          {"display-p3", "cmyk"},
                                                          {"cmyk", "srgb"},
                                                          {"cmy", "srgb"},
                                                          {"cmyk", "rec2020"},
                                                          {"cmy", "cmyk"},
                                                          {"cmyk", "cmy"}})
      EXPECT_TRUE(make(from, to, o).compiled()) << from << " → " << to << ", " << describe(o);
    EXPECT_TRUE(make_over("srgb", "cmyk", adobe, o).compiled()) << describe(o);
  }
  ConversionOptions limited = cmyk_options(BlackGeneration::normalised);
  limited.cmyk.ink_limit_percent = 300;
  EXPECT_FALSE(make("srgb", "cmyk", limited).compiled());
  EXPECT_FALSE(make("cmy", "cmyk", limited).compiled());
  // Decoding CMYK involves no ink limit.
  EXPECT_TRUE(make("cmyk", "srgb", limited).compiled());
  // CMYK to XYZ or Lab, and HSV, stay per pixel.
  EXPECT_FALSE(make("cmyk", "lab").compiled());
  EXPECT_FALSE(make("srgb", "hsv").compiled());
}

// The premise of the compiled same-space path: the double path's
// RGB → XYZ → RGB round trip of sRGB onto the sRGB under CMYK is the
// identity to rounding, whatever the conversion white (the adaptations there
// and back cancel), so that CMYK is CMY_to_CMYK(1 − RGB) (models/cmyk.hpp)
// and the exhaustive tests below may take that as their reference.
TEST(TransformCMYK, SameSpaceDoublePathIsTheModelOnTheSamples) {
  std::mt19937 random(5);
  std::uniform_int_distribution<int> code(0, 255);
  std::vector<ConversionOptions> cases = cmyk_cases();
  ConversionOptions d50 = cases.front();
  d50.white = {0.3457, 0.3585};
  cases.push_back(d50);
  for (const ConversionOptions& o : cases) {
    const Transform t = make("srgb", "cmyk", o);
    EXPECT_TRUE(t.compiled());
    double worst = 0;
    for (int i = 0; i < 20000; ++i) {
      const double v[3] = {code(random) / 255.0, code(random) / 255.0, code(random) / 255.0};
      const ConvertedColour ref = t.conversion().apply(v);
      const CMYK model = CMY_to_CMYK(RGB_to_CMY({v[0], v[1], v[2]}), o.cmyk).value;
      const double m[4] = {model.C, model.M, model.Y, model.K};
      for (std::size_t c = 0; c < 4; ++c) worst = std::max(worst, std::abs(ref.values[c] - m[c]));
    }
    EXPECT_LE(worst, test::kDoubleRounding) << describe(o);
  }
}

// All 256³ 8-bit sRGB colours through sRGB → CMYK, for each black
// generation (and every fifth R slice, R = 0, 5, …, 255, with every G and B,
// for the two cases with a black fraction and start, to keep the test
// cheap), checked two ways:
// 1. Against the model in double on the same samples (the premise above):
//    float → float on the float nearest each code/255 within kFloatCMYK;
//    uint8 → uint8 the nearest code to 255·v, but where 255·v lies within
//    the float error of a tie (½ + 255·kFloatCMYK: stronger than "within one
//    code"; the model has exact ties, e.g. normalised C' = 1/2 at R = 1/255,
//    max = 2/255, where the double path's own rounding picks either side);
//    uint8 → float reads the same float samples, so it equals float → float
//    bit for bit (the one takes the staged path, the other the fused one
//    that transform.cpp keeps for float RGB → CMYK over the same space).
// 2. Back through CMYK → sRGB: via float CMYK within kFloatCMYK of code/255,
//    via 8-bit CMYK within kCMYKRoundTrip8Codes.
TEST(TransformCMYK, EveryEightBitColourAgreesWithTheModelAndComesBack) {
  float unit[256];
  double unit_double[256];
  for (int c = 0; c < 256; ++c)
    unit[c] = static_cast<float>(c) / 255.0f, unit_double[c] = c / 255.0;
  const std::vector<ConversionOptions> cases = cmyk_cases();
  for (const ConversionOptions& o : cases) {
    const bool plain = o.cmyk.black_fraction == 1 && o.cmyk.black_start == 0;
    const Transform there = make("srgb", "cmyk", o), back = make("cmyk", "srgb", o);
    ASSERT_TRUE(there.compiled() && back.compiled());
    constexpr std::size_t kSlice = 256 * 256;
    std::vector<std::uint8_t> in(3 * kSlice), cmyk8(4 * kSlice), rgb8(in.size());
    std::vector<float> in_float(in.size()), cmyk(cmyk8.size()), cmyk_from8(cmyk8.size()),
        rgb(in.size());
    std::vector<double> ref(cmyk8.size());
    double worst8 = 0, worst_float = 0, worst_back = 0;
    long worst_back8 = 0, back8_differ = 0;
    bool from8_equal = true;
    for (int r = 0; r < 256; r += plain ? 1 : 5) {
      for (std::size_t i = 0; i < kSlice; ++i) {
        in[3 * i] = static_cast<std::uint8_t>(r);
        in[3 * i + 1] = static_cast<std::uint8_t>(i / 256);
        in[3 * i + 2] = static_cast<std::uint8_t>(i % 256);
      }
      for (std::size_t i = 0; i < in.size(); ++i) in_float[i] = unit[in[i]];
      there.apply(std::span<const std::uint8_t>(in), std::span<std::uint8_t>(cmyk8));
      there.apply(std::span<const std::uint8_t>(in), std::span<float>(cmyk_from8));
      there.apply(std::span<const float>(in_float), std::span<float>(cmyk));
      back.apply(std::span<const std::uint8_t>(cmyk8), std::span<std::uint8_t>(rgb8));
      back.apply(std::span<const float>(cmyk), std::span<float>(rgb));
      from8_equal = from8_equal &&
                    std::memcmp(cmyk_from8.data(), cmyk.data(), cmyk.size() * sizeof(float)) == 0;
      for (std::size_t p = 0; p < kSlice; ++p) {
        const CMYK k =
            CMY_to_CMYK(RGB_to_CMY({in_float[3 * p], in_float[3 * p + 1], in_float[3 * p + 2]}),
                        o.cmyk)
                .value;
        ref[4 * p] = k.C, ref[4 * p + 1] = k.M, ref[4 * p + 2] = k.Y, ref[4 * p + 3] = k.K;
      }
      // Per slice in locals the compiler keeps in registers.
      double slice8 = 0, slice_float = 0, slice_back = 0;
      long slice_back8 = 0, slice_differ = 0;
      for (std::size_t i = 0; i < ref.size(); ++i) {
        slice8 = std::max(slice8, std::abs(cmyk8[i] - 255 * ref[i]));
        slice_float = std::max(slice_float, std::abs(cmyk[i] - ref[i]));
      }
      for (std::size_t i = 0; i < in.size(); ++i) {
        const long d = std::labs(rgb8[i] - in[i]);
        slice_back8 = std::max(slice_back8, d);
        slice_differ += d != 0;
        slice_back = std::max(slice_back, std::abs(rgb[i] - unit_double[in[i]]));
      }
      worst8 = std::max(worst8, slice8), worst_float = std::max(worst_float, slice_float);
      worst_back = std::max(worst_back, slice_back);
      worst_back8 = std::max(worst_back8, slice_back8), back8_differ += slice_differ;
    }
    std::printf(
        "srgb → cmyk (%s): uint8 at most %.6f code from 255·v, float %.3g; back to srgb: "
        "via float %.3g, via uint8 %ld code (%ld samples differ)\n",
        describe(o).c_str(), worst8, worst_float, worst_back, worst_back8, back8_differ);
    EXPECT_LE(worst8, 0.5 + 255 * test::kFloatCMYK) << describe(o);
    EXPECT_LE(worst_float, test::kFloatCMYK) << describe(o);
    EXPECT_TRUE(from8_equal) << describe(o);
    EXPECT_LE(worst_back, test::kFloatCMYK) << describe(o);
    EXPECT_LE(worst_back8, test::kCMYKRoundTrip8Codes) << describe(o);
  }
}

// Random samples in float, uint8 and uint16 against the double path, for
// the pairs the exhaustive tests do not cover: CMYK → RGB into the same sRGB
// and into Display P3 (through the matrix), CMY ↔ CMYK, and sRGB → CMYK and
// CMY in 16 bits.
TEST(TransformCMYK, RandomSamplesAgreeWithTheDoublePath) {
  std::mt19937 random(1904);
  std::uniform_real_distribution<float> unit(0, 1);
  std::uniform_int_distribution<int> code8(0, 255), code16(0, 65535);
  constexpr std::size_t kCount = 10000;
  for (const ConversionOptions& o : cmyk_cases()) {
    for (const auto& [from, to] :
         std::vector<std::pair<std::string, std::string>>{{"cmyk", "srgb"},
                                                          {"cmyk", "display-p3"},
                                                          {"cmyk", "cmy"},
                                                          {"cmy", "cmyk"},
                                                          {"srgb", "cmyk"},
                                                          {"srgb", "cmy"}}) {
      const Transform t = make(from, to, o);
      ASSERT_TRUE(t.compiled());
      const std::size_t nin = t.conversion().from().channels(),
                        nout = t.conversion().to().channels();
      std::vector<float> in(nin * kCount), out(nout * kCount);
      std::vector<std::uint8_t> in8(nin * kCount), out8(nout * kCount);
      std::vector<std::uint16_t> in16(nin * kCount), out16(nout * kCount);
      for (float& v : in) v = unit(random);
      for (auto& v : in8) v = static_cast<std::uint8_t>(code8(random));
      for (auto& v : in16) v = static_cast<std::uint16_t>(code16(random));
      t.apply(std::span<const float>(in), std::span<float>(out));
      t.apply(std::span<const std::uint8_t>(in8), std::span<std::uint8_t>(out8));
      t.apply(std::span<const std::uint16_t>(in16), std::span<std::uint16_t>(out16));
      double worst = 0;
      long worst8 = 0, worst16 = 0;
      for (std::size_t p = 0; p < kCount; ++p) {
        double v[4], v8[4], v16[4];
        for (std::size_t c = 0; c < nin; ++c) {
          v[c] = in[nin * p + c];
          v8[c] = in8[nin * p + c] / 255.0;
          v16[c] = in16[nin * p + c] / 65535.0;
        }
        const ConvertedColour ref = t.conversion().apply(std::span<const double>(v, nin)),
                              ref8 = t.conversion().apply(std::span<const double>(v8, nin)),
                              ref16 = t.conversion().apply(std::span<const double>(v16, nin));
        for (std::size_t c = 0; c < nout; ++c) {
          worst = std::max(worst, std::abs(out[nout * p + c] - ref.values[c]));
          worst8 =
              std::max(worst8, std::labs(out8[nout * p + c] - expected_code(ref8.values[c], 255)));
          worst16 = std::max(
              worst16, std::labs(out16[nout * p + c] - expected_code(ref16.values[c], 65535)));
        }
      }
      std::printf("%s → %s (%s): float largest difference %.3g, uint8 %ld code, uint16 %ld code\n",
                  from.c_str(), to.c_str(), describe(o).c_str(), worst, worst8, worst16);
      const double bound = to == "display-p3" ? test::kFloatPipeline : test::kFloatCMYK;
      EXPECT_LE(worst, bound) << from << " → " << to << ", " << describe(o);
      EXPECT_LE(worst8, 1) << from << " → " << to << ", " << describe(o);
      EXPECT_LE(worst16, 1) << from << " → " << to << ", " << describe(o);
    }
  }
}

// RGB of another space than the one under CMY/CMYK: the folded matrix and
// both transfer functions, then the formulas; 2·10⁴ random colours in each
// sample type against the double path.
TEST(TransformCMYK, OtherRGBSpacesGoThroughTheMatrix) {
  const RgbSpace srgb = sRGB_space(), adobe = rgb_space_by_name("adobe-rgb").value();
  struct Case {
    std::string from, to;
    const RgbSpace* under;
  };
  const std::vector<Case> cases{{"display-p3", "cmyk", &srgb},
                                {"srgb", "cmyk", &adobe},
                                {"rec2020", "cmy", &srgb},
                                {"prophoto", "cmyk", &srgb}};
  std::mt19937 random(77);
  std::uniform_int_distribution<int> code8(0, 255), code16(0, 65535);
  std::uniform_real_distribution<float> unit(0, 1);
  constexpr std::size_t kCount = 20000;
  for (const ConversionOptions& o : cmyk_cases()) {
    for (const Case& k : cases) {
      const Transform t = make_over(k.from, k.to, *k.under, o);
      ASSERT_TRUE(t.compiled());
      const std::size_t nout = t.conversion().to().channels();
      std::vector<std::uint8_t> in8(3 * kCount), out8(nout * kCount);
      std::vector<std::uint16_t> in16(3 * kCount), out16(nout * kCount);
      std::vector<float> in_float(3 * kCount), out_float(nout * kCount);
      for (auto& v : in8) v = static_cast<std::uint8_t>(code8(random));
      for (auto& v : in16) v = static_cast<std::uint16_t>(code16(random));
      for (float& v : in_float) v = unit(random);
      t.apply(std::span<const std::uint8_t>(in8), std::span<std::uint8_t>(out8));
      t.apply(std::span<const std::uint16_t>(in16), std::span<std::uint16_t>(out16));
      t.apply(std::span<const float>(in_float), std::span<float>(out_float));
      long worst8 = 0, worst16 = 0;
      double worst_float = 0;
      for (std::size_t p = 0; p < kCount; ++p) {
        const double v8[3] = {in8[3 * p] / 255.0, in8[3 * p + 1] / 255.0, in8[3 * p + 2] / 255.0};
        const double v16[3] = {in16[3 * p] / 65535.0, in16[3 * p + 1] / 65535.0,
                               in16[3 * p + 2] / 65535.0};
        const double vf[3] = {in_float[3 * p], in_float[3 * p + 1], in_float[3 * p + 2]};
        const ConvertedColour r8 = t.conversion().apply(v8), r16 = t.conversion().apply(v16),
                              rf = t.conversion().apply(vf);
        for (std::size_t c = 0; c < nout; ++c) {
          worst8 =
              std::max(worst8, std::labs(out8[nout * p + c] - expected_code(r8.values[c], 255)));
          worst16 = std::max(worst16,
                             std::labs(out16[nout * p + c] - expected_code(r16.values[c], 65535)));
          worst_float = std::max(worst_float, std::abs(out_float[nout * p + c] - rf.values[c]));
        }
      }
      std::printf("%s → %s over %s (%s): uint8 %ld code, uint16 %ld code, float %.3g\n",
                  k.from.c_str(), k.to.c_str(), k.under->name.c_str(), describe(o).c_str(), worst8,
                  worst16, worst_float);
      EXPECT_LE(worst8, 1) << k.from << " → " << k.to << ", " << describe(o);
      EXPECT_LE(worst16, 1) << k.from << " → " << k.to << ", " << describe(o);
      EXPECT_LE(worst_float, test::kFloatPipeline)
          << k.from << " → " << k.to << ", " << describe(o);
    }
  }
}

// NaN, ±Inf, negative and above-1 inputs on the compiled same-space path.
TEST(TransformCMYK, OddInputs) {
  const Transform t = make("srgb", "cmyk");
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> in{NAN,   0.5f, 0.5f,   // NaN: the whole pixel NaN, as CMY_to_CMYK
                              -0.5f, 1.5f, 0.25f,  // clamped to (0, 1, 0.25)
                              inf,   -inf, 0.5f,   // clamped to (1, 0, 0.5)
                              0,     0,    0};     // black: K = 1, no chromatic ink
  std::vector<float> out(16);
  t.apply(std::span<const float>(in), std::span<float>(out));
  for (std::size_t c = 0; c < 4; ++c) EXPECT_TRUE(std::isnan(out[c])) << c;
  const CMYK clamped = CMY_to_CMYK(RGB_to_CMY({-0.5, 1.5, 0.25})).value;
  EXPECT_EQ(clamped, CMY_to_CMYK(RGB_to_CMY({0, 1, 0.25})).value);
  const CMYK infinite = CMY_to_CMYK(RGB_to_CMY({1, 0, 0.5})).value;
  const double expected[2][4] = {{clamped.C, clamped.M, clamped.Y, clamped.K},
                                 {infinite.C, infinite.M, infinite.Y, infinite.K}};
  for (std::size_t p = 0; p < 2; ++p)
    for (std::size_t c = 0; c < 4; ++c)
      EXPECT_NEAR(out[4 * (p + 1) + c], expected[p][c], test::kFloatCMYK) << p << " " << c;
  // The double path clamps the finite out-of-range pixel the same way.
  const double odd[3] = {-0.5, 1.5, 0.25};
  const ConvertedColour ref = t.conversion().apply(odd);
  for (std::size_t c = 0; c < 4; ++c) EXPECT_NEAR(out[4 + c], ref.values[c], test::kFloatCMYK);
  const float black[4] = {0, 0, 0, 1};
  for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(out[12 + c], black[c]) << c;
  // CMYK → RGB: NaN stays in its component, as CMYK_to_CMY; 8-bit black
  // decodes to 0.
  const Transform back = make("cmyk", "srgb");
  const std::vector<float> sep{NAN, 0, 0, 0};
  std::vector<float> rgb(3);
  back.apply(std::span<const float>(sep), std::span<float>(rgb));
  EXPECT_TRUE(std::isnan(rgb[0]));
  EXPECT_EQ(rgb[1], 1);
  EXPECT_EQ(rgb[2], 1);
}

// With an ink limit the pair runs the double Conversion per pixel: exactly
// its quantised result. CMY (1, 0.75, 0.75), normalised, black 0.5, limit
// 250 %: (1, 0.5, 0.5, 0.5) (models/cmyk.hpp's example).
TEST(TransformCMYK, InkLimitFollowsTheDoublePathExactly) {
  ConversionOptions o = cmyk_options(BlackGeneration::normalised, 0.5);
  o.cmyk.ink_limit_percent = 250;
  const Transform t = make("srgb", "cmyk", o);
  EXPECT_FALSE(t.compiled());
  const std::vector<float> in{0, 0.25f, 0.25f};
  std::vector<float> out(4);
  t.apply(std::span<const float>(in), std::span<float>(out));
  const double v[3] = {0, 0.25, 0.25};
  const ConvertedColour ref = t.conversion().apply(v);
  for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(out[c], static_cast<float>(ref.values[c]));
  EXPECT_NEAR(out[1], 0.5, 1e-6);
  EXPECT_NEAR(out[3], 0.5, 1e-6);
}

}  // namespace
}  // namespace colourconv
