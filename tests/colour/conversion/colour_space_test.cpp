// Tests for colour/src/conversion/colour_space.cpp: any-to-any conversion
// through the XYZ hub.
#include "colourconv/conversion/colour_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "colourconv/models/lab.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

ColourSpace space(const std::string& name) {
  return colour_space_by_name(name).value();
}

Conversion plan(const std::string& from, const std::string& to, const ConversionOptions& o = {}) {
  return Conversion::make(space(from), space(to), o).value();
}

std::string fmt_hex_byte(int v) {
  const char* digits = "0123456789abcdef";
  return {digits[v / 16], digits[v % 16]};
}

std::vector<double> first(const ConvertedColour& c, std::size_t n) {
  return {c.values.begin(), c.values.begin() + static_cast<long>(n)};
}

// Round trips over a dense grid for every invertible pair, ≤ 1e-9
// in double. The grid is 9³ encoded sRGB colours, taken into each space A;
// A → B → A is compared with A in XYZ (so that hue, undefined for greys, does
// not count). hex is left out: it quantises to 8 bits by definition.
TEST(Conversion, EveryPairRoundTripsWithinOneBillionth) {
  const std::vector<std::string> names = {
      "xyz",      "xyy",     "lab",         "luv",        "lch",       "lchuv",  "oklab",
      "oklch",    "srgb",    "srgb-linear", "display-p3", "adobe-rgb", "rec709", "rec2020",
      "prophoto", "cie-rgb", "ntsc1953",    "hsv",        "hls",       "cmy",    "cmyk"};
  double worst = 0;
  std::string worst_pair;
  for (const std::string& a : names) {
    const Conversion into_a = plan("srgb", a);
    const Conversion a_to_xyz = plan(a, "xyz");
    for (const std::string& b : names) {
      const Conversion ab = plan(a, b);
      const Conversion ba = plan(b, a);
      for (int r = 0; r <= 8; ++r)
        for (int g = 0; g <= 8; ++g)
          for (int bl = 0; bl <= 8; ++bl) {
            // Away from black, where xyY and hue have no meaning.
            const std::vector<double> srgb{0.02 + r / 8.5, 0.02 + g / 8.5, 0.02 + bl / 8.5};
            const std::vector<double> in = first(into_a.apply(srgb), space(a).channels());
            const std::vector<double> there = first(ab.apply(in), space(b).channels());
            const std::vector<double> back = first(ba.apply(there), space(a).channels());
            const XYZ x0 = a_to_xyz.to_hub(in), x1 = a_to_xyz.to_hub(back);
            const double e =
                std::max({std::abs(x0.X - x1.X), std::abs(x0.Y - x1.Y), std::abs(x0.Z - x1.Z)});
            if (e > worst) worst = e, worst_pair = a + " -> " + b;
          }
    }
  }
  std::printf("largest round-trip error in XYZ: %.3g (%s)\n", worst, worst_pair.c_str());
  EXPECT_LE(worst, 1e-9) << worst_pair;
}

// sRGB's white is D65 = (0.3127, 0.3290), the conversion's default white:
// white maps to XYZ (x/y, 1, z/y) and Lab (100, 0, 0) with no adaptation.
TEST(Conversion, SRGBWhiteIsTheDefaultWhite) {
  const ConvertedColour lab = plan("srgb", "lab").apply(std::vector<double>{1, 1, 1});
  EXPECT_NEAR(lab.values[0], 100, kDoubleRounding);
  EXPECT_NEAR(lab.values[1], 0, kDoubleRounding);
  EXPECT_NEAR(lab.values[2], 0, kDoubleRounding);
  const ConvertedColour xyz = plan("srgb", "xyz").apply(std::vector<double>{1, 1, 1});
  EXPECT_NEAR(xyz.values[0], 0.3127 / 0.3290, kDoubleRounding);
  EXPECT_NEAR(xyz.values[1], 1, kDoubleRounding);
  EXPECT_NEAR(xyz.values[2], (1 - 0.3127 - 0.3290) / 0.3290, kDoubleRounding);
}

// Relative to another white, the RGB white adapts to it (Bradford): sRGB
// white in Lab relative to D50 is still (100, 0, 0); ProPhoto's D50 white
// lands on sRGB's white.
TEST(Conversion, WhitesAdapt) {
  ConversionOptions d50;
  d50.white = {0.3457, 0.3585};
  const ConvertedColour lab = plan("srgb", "lab", d50).apply(std::vector<double>{1, 1, 1});
  EXPECT_NEAR(lab.values[0], 100, kDoubleRounding);
  EXPECT_NEAR(lab.values[1], 0, kDoubleRounding);
  EXPECT_NEAR(lab.values[2], 0, kDoubleRounding);
  const ConvertedColour srgb = plan("prophoto", "srgb").apply(std::vector<double>{1, 1, 1});
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(srgb.values[static_cast<std::size_t>(i)], 1, kDoubleRounding);
}

// The same conversion by the library's own scalar functions: sRGB → Lab is
// decode, NPM, XYZ_to_Lab relative to D65.
TEST(Conversion, AgreesWithTheScalarFunctions) {
  const Matrix3 M = normalised_primary_matrix(sRGB_space());
  const std::vector<double> c{0.8, 0.3, 0.1};
  const Vector3 linear{{sRGB_decode(c[0]), sRGB_decode(c[1]), sRGB_decode(c[2])}};
  const Lab expected = XYZ_to_Lab(to_XYZ(M * linear), xy_to_XYZ({0.3127, 0.3290}));
  const ConvertedColour lab = plan("srgb", "lab").apply(c);
  EXPECT_NEAR(lab.values[0], expected.L, kDoubleRounding);
  EXPECT_NEAR(lab.values[1], expected.a, kDoubleRounding);
  EXPECT_NEAR(lab.values[2], expected.b, kDoubleRounding);
}

TEST(Conversion, OutOfGamutIsConvertedAndFlagged) {
  // Rec.2020's green is outside sRGB.
  const ConvertedColour c = plan("rec2020", "srgb").apply(std::vector<double>{0, 1, 0});
  EXPECT_TRUE(c.out_of_gamut);
  EXPECT_LT(c.values[0], 0);
  const ConvertedColour inside = plan("srgb", "rec2020").apply(std::vector<double>{0, 1, 0});
  EXPECT_FALSE(inside.out_of_gamut);
  // Values above 1 are inputs too: converted, not clipped.
  const ConvertedColour bright = plan("srgb-linear", "xyz").apply(std::vector<double>{2, 2, 2});
  EXPECT_NEAR(bright.values[1], 2, kDoubleRounding);
}

// colour_space.hpp: apply(in) == from_linear_RGB(to_linear_RGB(in)) bit for
// bit, for every target over RGB (the hook gamut mapping goes through).
TEST(Conversion, ApplyIsTheTwoHalvesThroughLinearRGB) {
  ConversionOptions o;
  o.cmyk.ink_limit_percent = 250;
  for (const char* from : {"rec2020", "lab", "hex", "prophoto"})
    for (const char* to : {"srgb", "display-p3", "prophoto", "hsv", "hls", "cmy", "cmyk", "hex"}) {
      const Conversion c = plan(from, to, o);
      for (const std::vector<double>& in :
           {std::vector<double>{0, 1, 0}, std::vector<double>{0.2, 0.4, 0.6},
            std::vector<double>{1, 0.5, 0}}) {
        const ConvertedColour a = c.apply(in);
        const ConvertedColour b = c.from_linear_RGB(c.to_linear_RGB(in));
        EXPECT_EQ(a.values, b.values) << from << " -> " << to;
        EXPECT_EQ(a.out_of_gamut, b.out_of_gamut);
        EXPECT_EQ(a.ink_limited, b.ink_limited);
        EXPECT_EQ(a.colour_changed, b.colour_changed);
      }
    }
}

TEST(Conversion, Hex) {
  EXPECT_EQ(parse_hex("#ff8800")->G, 0x88 / 255.0);
  EXPECT_EQ(parse_hex("FF8800")->R, 1.0);
  EXPECT_EQ(parse_hex("#f80")->G, 0x88 / 255.0);
  for (const char* bad : {"#ff880", "#gg8800", "", "#", "ff88001"})
    EXPECT_FALSE(parse_hex(bad).ok()) << bad;
  EXPECT_EQ(format_hex({1, 0.5, 0}), "#ff8000");
  EXPECT_EQ(format_hex({1.5, -1, NAN}), "#ff0000");
  // Every 8-bit code survives hex → srgb → hex.
  const Conversion to_hex = plan("srgb", "hex");
  for (int v = 0; v < 256; ++v) {
    const ConvertedColour c = to_hex.apply(std::vector<double>{v / 255.0, 0, 1});
    EXPECT_EQ(format_hex({c.values[0], c.values[1], c.values[2]}).substr(1, 2), fmt_hex_byte(v))
        << v;
  }
}

TEST(Conversion, NamesAndErrors) {
  EXPECT_EQ(space("LAB").kind, SpaceKind::Lab);
  EXPECT_EQ(space("Display-P3").kind, SpaceKind::RGB);
  EXPECT_EQ(space("cmyk").channels(), 4u);
  EXPECT_FALSE(colour_space_by_name("labx").ok());
  ConversionOptions bad;
  bad.white = {0.3, 0};
  EXPECT_FALSE(Conversion::make(space("srgb"), space("lab"), bad).ok());
  ConversionOptions ink;
  ink.cmyk.ink_limit_percent = 500;
  EXPECT_FALSE(Conversion::make(space("srgb"), space("cmyk"), ink).ok());
}

}  // namespace
}  // namespace colourconv
