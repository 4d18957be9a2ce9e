// Tests for colour/src/models/lch.cpp: LCh(ab) and LCh(uv), the polar forms
// of CIELAB and CIELUV (lch.hpp). Reference values: the colour-science
// docstrings of colour/models/cie_lab.py and cie_luv.py, printed to 7
// decimals and cut.
#include "colourconv/models/lch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;
using test::kRoundTripDouble;
using test::kTruncated7Decimals;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Hue is in degrees (up to 360) and L, C of order 100: rounding scales by that.
constexpr double kAngleScale = 360;

XYZ D65() {
  return xy_to_XYZ({0.3127, 0.3290});
}
XYZ D50() {
  return xy_to_XYZ({0.3457, 0.3585});
}

// The smaller angle between two hues, in degrees.
double hue_distance(double h1, double h2) {
  const double d = std::fabs(std::fmod(h1 - h2, 360.0));
  return std::min(d, 360 - d);
}

// §8, colour-science cie_lab.py (modern, D65); the example of lch.hpp.
TEST(LCh, ColourScienceDocstringLCHab) {
  const LCh lch = Lab_to_LCh({41.52787529, 52.63858304, 26.92317922});
  EXPECT_NEAR(lch.L, 41.5278752, kTruncated7Decimals);
  EXPECT_NEAR(lch.C, 59.1242590, kTruncated7Decimals);
  EXPECT_NEAR(lch.h, 27.0884878, kTruncated7Decimals);
}

// §8, the same docstrings from XYZ: XYZ → Lab (D65) and XYZ → Lab → LCh.
TEST(LCh, ColourScienceDocstringFromXYZ_D65) {
  const Lab lab = XYZ_to_Lab({0.20654008, 0.12197225, 0.05136952}, D65());
  EXPECT_NEAR(lab.L, 41.5278752, kTruncated7Decimals);
  EXPECT_NEAR(lab.a, 52.6385830, kTruncated7Decimals);
  EXPECT_NEAR(lab.b, 26.9231792, kTruncated7Decimals);
  const LCh lch = Lab_to_LCh(lab);
  EXPECT_NEAR(lch.C, 59.1242590, kTruncated7Decimals);
  EXPECT_NEAR(lch.h, 27.0884878, kTruncated7Decimals);
}

// §8, colour-science@020a284f (older, D50): a hue in the third quadrant.
TEST(LCh, ColourScienceDocstringFromXYZ_D50) {
  const XYZ c{0.07049534, 0.10080000, 0.09558313};
  const Lab lab = XYZ_to_Lab(c, D50());
  EXPECT_NEAR(lab.L, 37.9856291, kTruncated7Decimals);
  EXPECT_NEAR(lab.a, -23.6290768, kTruncated7Decimals);
  EXPECT_NEAR(lab.b, -4.4174661, kTruncated7Decimals);
  const LCh ab = Lab_to_LCh(lab);
  EXPECT_NEAR(ab.L, 37.9856291, kTruncated7Decimals);
  EXPECT_NEAR(ab.C, 24.0384542, kTruncated7Decimals);
  EXPECT_NEAR(ab.h, 190.5892337, kTruncated7Decimals);
  const LCh uv = Luv_to_LCh_uv(XYZ_to_Luv(c, D50()));
  EXPECT_NEAR(uv.L, 37.9856291, kTruncated7Decimals);
  EXPECT_NEAR(uv.C, 28.8341927, kTruncated7Decimals);
  EXPECT_NEAR(uv.h, 182.6994640, kTruncated7Decimals);
}

// §8, colour-science cie_luv.py (modern, D65): LCHuv of the docstring Luv.
TEST(LCh, ColourScienceDocstringLCHuv) {
  const LCh lch = Luv_to_LCh_uv({41.52787529, 96.83626054, 17.75210149});
  EXPECT_NEAR(lch.L, 41.5278752, kTruncated7Decimals);
  EXPECT_NEAR(lch.C, 98.4499795, kTruncated7Decimals);
  EXPECT_NEAR(lch.h, 10.3881634, kTruncated7Decimals);
}

// The axes and diagonals, whose angles follow from the geometry.
TEST(LCh, HueOfEachQuadrant) {
  struct Case {
    double a, b, h;
  };
  const double r = std::numbers::sqrt2;
  for (const Case& k : {Case{1, 0, 0}, Case{1, 1, 45}, Case{0, 1, 90}, Case{-1, 1, 135},
                        Case{-1, 0, 180}, Case{-1, -1, 225}, Case{0, -1, 270}, Case{1, -1, 315}}) {
    const LCh lch = Lab_to_LCh({50, 10 * k.a, 10 * k.b});
    EXPECT_NEAR(lch.h, k.h, kAngleScale * kDoubleRounding) << k.a << " " << k.b;
    EXPECT_NEAR(lch.C, (k.a != 0 && k.b != 0) ? 10 * r : 10, kDoubleRounding);
    const LCh uv = Luv_to_LCh_uv({50, 10 * k.a, 10 * k.b});
    EXPECT_EQ(uv, lch);
  }
}

// lch.hpp: achromatic colours have C = 0 and h = +0, whatever the zeros' signs.
TEST(LCh, AchromaticHueIsZero) {
  for (double a : {0.0, -0.0})
    for (double b : {0.0, -0.0}) {
      const LCh lch = Lab_to_LCh({50, a, b});
      EXPECT_EQ(lch.C, 0);
      EXPECT_EQ(lch.h, 0);
      EXPECT_FALSE(std::signbit(lch.h)) << a << " " << b;
      EXPECT_EQ(Luv_to_LCh_uv({50, a, b}).h, 0);
    }
}

// lch.hpp: h is in [0, 360), including just below the positive a axis, where
// h + 360 rounds to 360, and on it with b = −0.
TEST(LCh, HueIsInHalfOpenRange) {
  for (double b : {-0.0, -1e-300, -1e-17, -1e-12, -1e-6}) {
    const LCh lch = Lab_to_LCh({50, 1, b});
    EXPECT_GE(lch.h, 0) << b;
    EXPECT_LT(lch.h, 360) << b;
    EXPECT_FALSE(std::signbit(lch.h)) << b;
  }
  for (double t = -200; t <= 200; t += 0.37) {
    const double angle = t * std::numbers::pi / 180;
    const LCh lch = Lab_to_LCh({50, std::cos(angle), std::sin(angle)});
    EXPECT_GE(lch.h, 0) << t;
    EXPECT_LT(lch.h, 360) << t;
  }
}

TEST(LCh, LabRoundTripsOverADenseGrid) {
  for (double L = 0; L <= 100; L += 5)
    for (double a = -150; a <= 150; a += 2.5)
      for (double b = -150; b <= 150; b += 2.5) {
        const Lab back = LCh_to_Lab(Lab_to_LCh({L, a, b}));
        ASSERT_NEAR(back.L, L, kRoundTripDouble);
        ASSERT_NEAR(back.a, a, kRoundTripDouble) << L << " " << a << " " << b;
        ASSERT_NEAR(back.b, b, kRoundTripDouble) << L << " " << a << " " << b;
        const Luv uv = LCh_uv_to_Luv(Luv_to_LCh_uv({L, a, b}));
        ASSERT_NEAR(uv.u, a, kRoundTripDouble) << L << " " << a << " " << b;
        ASSERT_NEAR(uv.v, b, kRoundTripDouble) << L << " " << a << " " << b;
      }
}

TEST(LCh, LChRoundTripsOverADenseGrid) {
  for (double L = 0; L <= 100; L += 10)
    for (double C = 0.5; C <= 150; C += 2.5)
      for (double h = 0; h < 360; h += 1.25) {
        const LCh back = Lab_to_LCh(LCh_to_Lab({L, C, h}));
        ASSERT_EQ(back.L, L);
        ASSERT_NEAR(back.C, C, kRoundTripDouble) << L << " " << C << " " << h;
        ASSERT_NEAR(hue_distance(back.h, h), 0, kRoundTripDouble) << L << " " << C << " " << h;
      }
}

// lch.hpp: any h is accepted (periodic); a negative C is the opposite hue.
TEST(LCh, InverseAcceptsAnyHueAndNegativeChroma) {
  const Lab base = LCh_to_Lab({50, 20, 30});
  for (double h : {390.0, -330.0, 750.0}) {
    const Lab lab = LCh_to_Lab({50, 20, h});
    EXPECT_NEAR(lab.a, base.a, kAngleScale * kDoubleRounding) << h;
    EXPECT_NEAR(lab.b, base.b, kAngleScale * kDoubleRounding) << h;
  }
  const Lab opposite = LCh_to_Lab({50, -20, 210});
  EXPECT_NEAR(opposite.a, base.a, kAngleScale * kDoubleRounding);
  EXPECT_NEAR(opposite.b, base.b, kAngleScale * kDoubleRounding);
}

// lch.hpp: IEEE 754 behaviour for non-finite input, nothing clamped.
TEST(LCh, NonFiniteInput) {
  const LCh nan_a = Lab_to_LCh({50, kNaN, 1});
  EXPECT_TRUE(std::isnan(nan_a.C));
  EXPECT_TRUE(std::isnan(nan_a.h));
  EXPECT_TRUE(std::isnan(Lab_to_LCh({kNaN, 1, 1}).L));
  const LCh inf_a = Lab_to_LCh({50, kInf, 1});
  EXPECT_EQ(inf_a.C, kInf);
  EXPECT_EQ(inf_a.h, 0);
  const LCh minus_inf_a = Lab_to_LCh({50, -kInf, 1});
  EXPECT_EQ(minus_inf_a.C, kInf);
  EXPECT_NEAR(minus_inf_a.h, 180, kAngleScale * kDoubleRounding);
  const LCh inf_nan = Lab_to_LCh({50, kInf, kNaN});
  EXPECT_EQ(inf_nan.C, kInf);  // hypot(±Inf, NaN) = +Inf
  EXPECT_TRUE(std::isnan(inf_nan.h));
  for (double h : {kNaN, kInf, -kInf}) {
    const Lab lab = LCh_to_Lab({50, 10, h});
    EXPECT_TRUE(std::isnan(lab.a)) << h;
    EXPECT_TRUE(std::isnan(lab.b)) << h;
  }
}

}  // namespace
}  // namespace colourconv
