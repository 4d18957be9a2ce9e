// Tests for colour/src/models/oklab.cpp: OKLab and OKLCh, B. Ottosson, "A
// perceptual color space for image processing" (2020),
// https://bottosson.github.io/posts/oklab/.
#include "colourconv/models/oklab.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "colourconv/algebra/matrix3.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;
using test::kOKLabMatrixDecimals;
using test::kOKLabXYZvsSRGBMatrix;
using test::kOttossonPrintedInverse;
using test::kOttossonTable3Decimals;
using test::kRoundTripDouble;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Ottosson's "Table of example XYZ and Oklab pairs" (constants_issue3.md §2),
// "computed by transforming the XYZ coordinates to Oklab and rounding to
// three decimals": each value is reproduced within half a unit of the third
// decimal. The second row is the example of oklab.hpp.
TEST(OKLab, OttossonsTableOfXYZAndOKLabPairs) {
  struct Row {
    XYZ xyz;
    OKLab lab;
  };
  const Row table[] = {{{0.950, 1.000, 1.089}, {1.000, 0.000, 0.000}},
                       {{1.000, 0.000, 0.000}, {0.450, 1.236, -0.019}},
                       {{0.000, 1.000, 0.000}, {0.922, -0.671, 0.263}},
                       {{0.000, 0.000, 1.000}, {0.153, -1.415, -0.449}}};
  for (const Row& r : table) {
    const OKLab lab = XYZ_to_OKLab(r.xyz);
    EXPECT_NEAR(lab.L, r.lab.L, kOttossonTable3Decimals) << r.xyz.X << " " << r.xyz.Y;
    EXPECT_NEAR(lab.a, r.lab.a, kOttossonTable3Decimals) << r.xyz.X << " " << r.xyz.Y;
    EXPECT_NEAR(lab.b, r.lab.b, kOttossonTable3Decimals) << r.xyz.X << " " << r.xyz.Y;
  }
}

// The D65 white (Y = 1) is L = 1, a = b = 0: through the sRGB matrix to
// the precision of the 10-decimal matrices; through M1 to that of the table.
TEST(OKLab, WhiteIsOne_Zero_Zero) {
  const OKLab rgb_white = linear_sRGB_to_OKLab({1, 1, 1});
  EXPECT_NEAR(rgb_white.L, 1, kOKLabMatrixDecimals);
  EXPECT_NEAR(rgb_white.a, 0, kOKLabMatrixDecimals);
  EXPECT_NEAR(rgb_white.b, 0, kOKLabMatrixDecimals);
  const OKLab xyz_white = XYZ_to_OKLab(xy_to_XYZ({0.3127, 0.3290}));
  EXPECT_NEAR(xyz_white.L, 1, kOttossonTable3Decimals);
  EXPECT_NEAR(xyz_white.a, 0, kOttossonTable3Decimals);
  EXPECT_NEAR(xyz_white.b, 0, kOttossonTable3Decimals);
  const LCh lch = OKLab_to_OKLCh(OKLab{1, 0, 0});
  EXPECT_EQ(lch.C, 0);
  EXPECT_EQ(lch.h, 0);
  EXPECT_EQ(XYZ_to_OKLab({0, 0, 0}), (OKLab{0, 0, 0}));
}

// Ottosson's own inverse (the C++ code on his page, coefficients printed to
// 10 decimals, constants_issue3.md §2) against ours, the double inverse of
// his forward matrices, over the sRGB cube.
TEST(OKLab, AgreesWithOttossonsPrintedInverse) {
  auto ottosson = [](const OKLab& c) {
    const double l_ = c.L + 0.3963377774 * c.a + 0.2158037573 * c.b;
    const double m_ = c.L - 0.1055613458 * c.a - 0.0638541728 * c.b;
    const double s_ = c.L - 0.0894841775 * c.a - 1.2914855480 * c.b;
    const double l = l_ * l_ * l_, m = m_ * m_ * m_, s = s_ * s_ * s_;
    return RGB{+4.0767416621 * l - 3.3077115913 * m + 0.2309699292 * s,
               -1.2684380046 * l + 2.6097574011 * m - 0.3413193965 * s,
               -0.0041960863 * l - 0.7034186147 * m + 1.7076147010 * s};
  };
  for (double r = 0; r <= 1; r += 0.1)
    for (double g = 0; g <= 1; g += 0.1)
      for (double b = 0; b <= 1; b += 0.1) {
        const OKLab lab = linear_sRGB_to_OKLab({r, g, b});
        const RGB ours = OKLab_to_linear_sRGB(lab);
        const RGB his = ottosson(lab);
        EXPECT_NEAR(ours.R, his.R, kOttossonPrintedInverse) << r << " " << g << " " << b;
        EXPECT_NEAR(ours.G, his.G, kOttossonPrintedInverse) << r << " " << g << " " << b;
        EXPECT_NEAR(ours.B, his.B, kOttossonPrintedInverse) << r << " " << g << " " << b;
      }
}

// The two front doors agree: linear sRGB through Ottosson's direct matrix,
// and through XYZ with the CSS Color 4 rational sRGB matrix (w3c/csswg-drafts
// css-color-4/conversions.js lin_sRGB_to_XYZ, constants_issue3.md §3) and M1.
TEST(OKLab, SRGBMatrixAgreesWithXYZPath) {
  const Matrix3 srgb_to_xyz{{{{506752.0 / 1228815, 87881.0 / 245763, 12673.0 / 70218},
                              {87098.0 / 409605, 175762.0 / 245763, 12673.0 / 175545},
                              {7918.0 / 409605, 87881.0 / 737289, 1001167.0 / 1053270}}}};
  for (double r = 0; r <= 1; r += 0.125)
    for (double g = 0; g <= 1; g += 0.125)
      for (double b = 0; b <= 1; b += 0.125) {
        const OKLab direct = linear_sRGB_to_OKLab({r, g, b});
        const OKLab via_xyz = XYZ_to_OKLab(to_XYZ(srgb_to_xyz * Vector3{{r, g, b}}));
        EXPECT_NEAR(direct.L, via_xyz.L, kOKLabXYZvsSRGBMatrix) << r << " " << g << " " << b;
        EXPECT_NEAR(direct.a, via_xyz.a, kOKLabXYZvsSRGBMatrix) << r << " " << g << " " << b;
        EXPECT_NEAR(direct.b, via_xyz.b, kOKLabXYZvsSRGBMatrix) << r << " " << g << " " << b;
      }
}

// Out-of-gamut values, negative ones included (the cube root keeps the sign).
std::vector<double> grid() {
  std::vector<double> t;
  for (double v = -0.5; v <= 1.5; v += 0.0625) t.push_back(v);
  return t;
}

TEST(OKLab, XYZRoundTripsOverADenseGrid) {
  for (double x : grid())
    for (double y : grid())
      for (double z : grid()) {
        const XYZ back = OKLab_to_XYZ(XYZ_to_OKLab({x, y, z}));
        ASSERT_NEAR(back.X, x, kRoundTripDouble) << x << " " << y << " " << z;
        ASSERT_NEAR(back.Y, y, kRoundTripDouble) << x << " " << y << " " << z;
        ASSERT_NEAR(back.Z, z, kRoundTripDouble) << x << " " << y << " " << z;
      }
}

TEST(OKLab, LinearSRGBRoundTripsOverADenseGrid) {
  for (double r : grid())
    for (double g : grid())
      for (double b : grid()) {
        const RGB back = OKLab_to_linear_sRGB(linear_sRGB_to_OKLab({r, g, b}));
        ASSERT_NEAR(back.R, r, kRoundTripDouble) << r << " " << g << " " << b;
        ASSERT_NEAR(back.G, g, kRoundTripDouble) << r << " " << g << " " << b;
        ASSERT_NEAR(back.B, b, kRoundTripDouble) << r << " " << g << " " << b;
      }
}

// From OKLab the round trip is taken over the OKLab of the sRGB gamut (a
// dense box, the points whose linear sRGB is within 0–1). Outside it, where a
// cone response l, m or s crosses 0, ∛ has an infinite slope and amplifies
// the rounding of l = l'³ (oklab.hpp); the XYZ and RGB grids above cover the
// out-of-gamut colours in the well-conditioned direction.
TEST(OKLab, OKLabRoundTripsOverTheSRGBGamut) {
  auto in_gamut = [](const RGB& c) {
    return c.R >= 0 && c.R <= 1 && c.G >= 0 && c.G <= 1 && c.B >= 0 && c.B <= 1;
  };
  int tested = 0;
  for (double L = 0; L <= 1; L += 0.02)
    for (double a = -0.4; a <= 0.4; a += 0.01)
      for (double b = -0.4; b <= 0.4; b += 0.01) {
        if (!in_gamut(OKLab_to_linear_sRGB({L, a, b}))) continue;
        ++tested;
        const OKLab via_xyz = XYZ_to_OKLab(OKLab_to_XYZ({L, a, b}));
        ASSERT_NEAR(via_xyz.L, L, kRoundTripDouble) << L << " " << a << " " << b;
        ASSERT_NEAR(via_xyz.a, a, kRoundTripDouble) << L << " " << a << " " << b;
        ASSERT_NEAR(via_xyz.b, b, kRoundTripDouble) << L << " " << a << " " << b;
        const OKLab via_rgb = linear_sRGB_to_OKLab(OKLab_to_linear_sRGB({L, a, b}));
        ASSERT_NEAR(via_rgb.L, L, kRoundTripDouble) << L << " " << a << " " << b;
        ASSERT_NEAR(via_rgb.a, a, kRoundTripDouble) << L << " " << a << " " << b;
        ASSERT_NEAR(via_rgb.b, b, kRoundTripDouble) << L << " " << a << " " << b;
      }
  EXPECT_GT(tested, 10000);
}

TEST(OKLab, OKLChRoundTripsOverADenseGrid) {
  for (double L = 0; L <= 1; L += 0.05)
    for (double a = -0.4; a <= 0.4; a += 0.01)
      for (double b = -0.4; b <= 0.4; b += 0.01) {
        const OKLab via_lch = OKLCh_to_OKLab(OKLab_to_OKLCh({L, a, b}));
        ASSERT_EQ(via_lch.L, L);
        ASSERT_NEAR(via_lch.a, a, kRoundTripDouble) << L << " " << a << " " << b;
        ASSERT_NEAR(via_lch.b, b, kRoundTripDouble) << L << " " << a << " " << b;
      }
}

// OKLCh is lch.hpp's polar form of OKLab: same numbers as Lab_to_LCh.
TEST(OKLab, OKLChIsThePolarForm) {
  for (const OKLab& c : {OKLab{0.5, 0.1, 0.1}, OKLab{0.7, -0.1, 0.05}, OKLab{0.3, 0, -0.2}}) {
    const LCh lch = OKLab_to_OKLCh(c);
    EXPECT_EQ(lch, Lab_to_LCh({c.L, c.a, c.b}));
    EXPECT_NEAR(lch.C, std::hypot(c.a, c.b), kDoubleRounding);
  }
  EXPECT_NEAR(OKLab_to_OKLCh({0.5, 0.1, 0.1}).h, 45, 360 * kDoubleRounding);
  EXPECT_EQ(OKLab_to_OKLCh({0.5, 0, -0.0}).h, 0);  // achromatic
}

// oklab.hpp: the sign-keeping cube root makes the map odd, c → −c.
TEST(OKLab, NegativeInputIsTheMirrorImage) {
  for (const XYZ& c : {XYZ{0.2, 0.3, 0.4}, XYZ{1, 0, 0}, XYZ{0.5, 1, -0.2}}) {
    const OKLab p = XYZ_to_OKLab(c), n = XYZ_to_OKLab({-c.X, -c.Y, -c.Z});
    EXPECT_NEAR(n.L, -p.L, kDoubleRounding);
    EXPECT_NEAR(n.a, -p.a, kDoubleRounding);
    EXPECT_NEAR(n.b, -p.b, kDoubleRounding);
  }
}

// oklab.hpp: NaN in any component gives NaN in all three; ±Inf gives
// non-finite components.
TEST(OKLab, NonFiniteInput) {
  auto all_nan = [](const OKLab& c) {
    return std::isnan(c.L) && std::isnan(c.a) && std::isnan(c.b);
  };
  EXPECT_TRUE(all_nan(XYZ_to_OKLab({kNaN, 0.5, 0.5})));
  EXPECT_TRUE(all_nan(XYZ_to_OKLab({0.5, 0.5, kNaN})));
  EXPECT_TRUE(all_nan(linear_sRGB_to_OKLab({0.5, kNaN, 0.5})));
  const XYZ back = OKLab_to_XYZ({kNaN, 0, 0});
  EXPECT_TRUE(std::isnan(back.X) && std::isnan(back.Y) && std::isnan(back.Z));
  const RGB rgb = OKLab_to_linear_sRGB({0.5, kNaN, 0});
  EXPECT_TRUE(std::isnan(rgb.R) && std::isnan(rgb.G) && std::isnan(rgb.B));
  for (const XYZ& c : {XYZ{kInf, 0, 0}, XYZ{0, -kInf, 0}, XYZ{kInf, kInf, kInf}}) {
    const OKLab lab = XYZ_to_OKLab(c);
    EXPECT_FALSE(std::isfinite(lab.L) && std::isfinite(lab.a) && std::isfinite(lab.b));
  }
}

}  // namespace
}  // namespace colourconv
