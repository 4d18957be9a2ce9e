// Tests for colour/src/models/luv.cpp: CIELUV, CIE 15:2004 §8.2.2 (formulas
// in luv.hpp; reference values from the colour-science docstrings of
// colour/models/cie_luv.py).
#include "colourconv/models/luv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/tristimulus.hpp"
#include "colourconv/models/lab.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;
using test::kRoundTripDouble;
using test::kTruncated7Decimals;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kKappa = 24389.0 / 27.0;  // (29/3)³, lab.hpp
// L*, u*, v* are of order 100, so relative rounding scales by that.
constexpr double kLuvScale = 100;

// The whites of the colour-science docstrings (constants_issue3.md §8):
// modern D65 = xy (0.3127, 0.3290), older D50 = xy (0.3457, 0.3585), Y = 1.
XYZ D65() {
  return xy_to_XYZ({0.3127, 0.3290});
}
XYZ D50() {
  return xy_to_XYZ({0.3457, 0.3585});
}
// …and, as lab_test.cpp does, illuminant A summed from the CIE tables.
std::vector<XYZ> whites() {
  const Result<Illuminant> a = illuminant_by_name("A");
  return {D65(), D50(), {1, 1, 1}, *illuminant_white_XYZ(a->spd, cie1931_2deg())};
}

// constants_issue3.md §8, colour-science cie_luv.py (modern, D65): the
// example of luv.hpp. Values are printed to 7 decimals and cut ("…").
TEST(Luv, ColourScienceDocstringD65) {
  const Luv luv = XYZ_to_Luv({0.20654008, 0.12197225, 0.05136952}, D65());
  EXPECT_NEAR(luv.L, 41.5278752, kTruncated7Decimals);
  EXPECT_NEAR(luv.u, 96.8362605, kTruncated7Decimals);
  EXPECT_NEAR(luv.v, 17.7521014, kTruncated7Decimals);
}

// constants_issue3.md §8, colour-science@020a284f cie_luv.py (older, D50).
TEST(Luv, ColourScienceDocstringD50) {
  const Luv luv = XYZ_to_Luv({0.07049534, 0.10080000, 0.09558313}, D50());
  EXPECT_NEAR(luv.L, 37.9856291, kTruncated7Decimals);
  EXPECT_NEAR(luv.u, -28.8021959, kTruncated7Decimals);
  EXPECT_NEAR(luv.v, -1.3580070, kTruncated7Decimals);
}

TEST(Luv, LightnessIsCIELABsLightnessExactly) {
  for (const XYZ& w : whites())
    for (double t : {0.0, 1e-4, 0.005, 216.0 / 24389.0, 0.01, 0.18, 0.5, 1.0, 1.3}) {
      const XYZ c{0.3 * w.X, t * w.Y, 0.7 * w.Z};
      EXPECT_EQ(XYZ_to_Luv(c, w).L, XYZ_to_Lab(c, w).L) << t;
    }
}

TEST(Luv, WhiteIs100_0_0Exactly) {
  for (const XYZ& w : whites()) EXPECT_EQ(XYZ_to_Luv(w, w), (Luv{100, 0, 0}));
}

TEST(Luv, NeutralsHaveNoChroma) {
  for (const XYZ& w : whites())
    for (double t : {0.001, 0.01, 0.2, 0.5, 0.9, 2.0}) {
      const Luv luv = XYZ_to_Luv({t * w.X, t * w.Y, t * w.Z}, w);
      EXPECT_NEAR(luv.u, 0, kLuvScale * kDoubleRounding) << t;
      EXPECT_NEAR(luv.v, 0, kLuvScale * kDoubleRounding) << t;
    }
}

// luv.hpp: black has no chromaticity; the result is 0, 0, 0, not NaN.
TEST(Luv, BlackIsZeroWithoutNaN) {
  for (const XYZ& w : whites()) {
    EXPECT_EQ(XYZ_to_Luv({0, 0, 0}, w), (Luv{0, 0, 0}));
    EXPECT_EQ(XYZ_to_Luv({0.2, 0, 0.1}, w), (Luv{0, 0, 0}));  // Y = 0, X, Z ≠ 0
    EXPECT_EQ(Luv_to_XYZ({0, 0, 0}, w), (XYZ{0, 0, 0}));
    EXPECT_EQ(Luv_to_XYZ({0, 40, -60}, w), (XYZ{0, 0, 0}));
  }
}

// An independent route to u*, v*: chromaticity.hpp's u'v' of the colour
// and of the white, u* = 13 L* (u' − u'n).
TEST(Luv, AgreesWithUvPrimeOfChromaticity) {
  const XYZ w = D65();
  const XYZ c{0.20654008, 0.12197225, 0.05136952};
  const uv_prime p = XYZ_to_uv_prime(c, {0.3127, 0.3290});
  const uv_prime n = xy_to_uv_prime({0.3127, 0.3290});
  const Luv luv = XYZ_to_Luv(c, w);
  EXPECT_NEAR(luv.u, 13 * luv.L * (p.u - n.u), kLuvScale * kDoubleRounding);
  EXPECT_NEAR(luv.v, 13 * luv.L * (p.v - n.v), kLuvScale * kDoubleRounding);
}

// Y = 0 alone loses X and Z (black), so the grid starts above 0; it spans
// both branches of f and goes above the white.
TEST(Luv, XYZRoundTripsOverADenseGrid) {
  const std::vector<double> t{0.0, 0.001, 0.005, 0.0088, 0.00886, 0.01, 0.05, 0.1,
                              0.2, 0.35,  0.5,   0.75,   0.9,     1.0,  1.2};
  for (const XYZ& w : whites())
    for (double x : t)
      for (double y : t)
        for (double z : t) {
          if (y == 0) continue;
          const XYZ c{x * w.X, y * w.Y, z * w.Z};
          const XYZ back = Luv_to_XYZ(XYZ_to_Luv(c, w), w);
          ASSERT_NEAR(back.X, c.X, kRoundTripDouble) << x << " " << y << " " << z;
          ASSERT_NEAR(back.Y, c.Y, kRoundTripDouble) << x << " " << y << " " << z;
          ASSERT_NEAR(back.Z, c.Z, kRoundTripDouble) << x << " " << y << " " << z;
        }
}

TEST(Luv, LuvRoundTripsOverADenseGrid) {
  for (const XYZ& w : whites())
    for (double L = 2.5; L <= 100; L += 2.5)
      for (double u = -150; u <= 150; u += 10)
        for (double v = -150; v <= 150; v += 10) {
          const Luv back = XYZ_to_Luv(Luv_to_XYZ({L, u, v}, w), w);
          ASSERT_NEAR(back.L, L, kRoundTripDouble) << L << " " << u << " " << v;
          ASSERT_NEAR(back.u, u, kRoundTripDouble) << L << " " << u << " " << v;
          ASSERT_NEAR(back.v, v, kRoundTripDouble) << L << " " << u << " " << v;
        }
}

// luv.hpp: negative Y follows the linear branch of f, and round trips.
TEST(Luv, NegativeLuminanceFollowsTheLinearBranch) {
  const XYZ w = D65();
  const XYZ c{-0.001, -0.001, 0.002};
  const Luv luv = XYZ_to_Luv(c, w);
  EXPECT_NEAR(luv.L, -0.001 * kKappa, kDoubleRounding);
  const XYZ back = Luv_to_XYZ(luv, w);
  EXPECT_NEAR(back.X, c.X, kRoundTripDouble);
  EXPECT_NEAR(back.Y, c.Y, kRoundTripDouble);
  EXPECT_NEAR(back.Z, c.Z, kRoundTripDouble);
}

// luv.hpp: NaN reaches L* only from Y, u* and v* from any component.
TEST(Luv, NaNPropagates) {
  const XYZ w = D65();
  const Luv x_nan = XYZ_to_Luv({kNaN, 0.5, 0.5}, w);
  EXPECT_EQ(x_nan.L, XYZ_to_Lab({0, 0.5, 0}, w).L);
  EXPECT_TRUE(std::isnan(x_nan.u));
  EXPECT_TRUE(std::isnan(x_nan.v));
  const Luv y_nan = XYZ_to_Luv({0.5, kNaN, 0.5}, w);
  EXPECT_TRUE(std::isnan(y_nan.L) && std::isnan(y_nan.u) && std::isnan(y_nan.v));
  const Luv black_nan = XYZ_to_Luv({kNaN, 0, 0}, w);  // Y = 0 does not hide a NaN
  EXPECT_TRUE(std::isnan(black_nan.u) && std::isnan(black_nan.v));
  const XYZ back = Luv_to_XYZ({50, kNaN, 0}, w);
  EXPECT_TRUE(std::isnan(back.X) && std::isnan(back.Z));
  EXPECT_TRUE(std::isnan(Luv_to_XYZ({kNaN, 0, 0}, w).Y));
}

// luv.hpp: ±Inf in X or Y is ∞/∞ in u' or v'; ±Inf in Z alone is the limit u' = v' = 0.
TEST(Luv, InfinityInput) {
  const XYZ w = D65();
  for (const XYZ& c : {XYZ{kInf, 0.5, 0.5}, XYZ{-kInf, 0.5, 0.5}, XYZ{0.5, kInf, 0.5}}) {
    const Luv luv = XYZ_to_Luv(c, w);
    EXPECT_FALSE(std::isfinite(luv.u) && std::isfinite(luv.v)) << c.X << " " << c.Y;
  }
  EXPECT_EQ(XYZ_to_Luv({0.5, kInf, 0.5}, w).L, kInf);
  const uv_prime n = xy_to_uv_prime({0.3127, 0.3290});
  for (double z : {kInf, -kInf}) {
    const Luv luv = XYZ_to_Luv({0.5, 0.5, z}, w);
    EXPECT_NEAR(luv.u, -13 * luv.L * n.u, kLuvScale * kDoubleRounding) << z;
    EXPECT_NEAR(luv.v, -13 * luv.L * n.v, kLuvScale * kDoubleRounding) << z;
  }
}

// luv.hpp: v' = 0 with L* ≠ 0 is the image of no XYZ. The white (3, 1, 0)
// has v'n = 9/18 = 1/2 exactly, and L* = 1, v* = −6.5 make v' exactly 0.
TEST(Luv, ZeroVPrimeHasNoXYZ) {
  const XYZ w{3, 1, 0};
  const XYZ c = Luv_to_XYZ({1, 0, -6.5}, w);
  EXPECT_FALSE(std::isfinite(c.X));
  EXPECT_FALSE(std::isfinite(c.Z));
}

}  // namespace
}  // namespace colourconv
