// Tests for colour/src/lab.cpp: CIELAB, CIE 15:2018 §8.2.1 / ISO/CIE 11664-4
// (formulas in lab.hpp: f(t) = t^(1/3) above
// (6/29)³, (841/108) t + 4/29 below, L* = 116 f(Y/Yn) − 16,
// a* = 500 [f(X/Xn) − f(Y/Yn)], b* = 200 [f(Y/Yn) − f(Z/Zn)]).
#include "colourconv/models/lab.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "colour/printers.hpp"
#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/tristimulus.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

// (6/29)³ and κ = (29/3)³, the "intent of the CIE standard" values
// (constants.md §7, Lindbloom).
constexpr double kEpsilon = 216.0 / 24389.0;
constexpr double kKappa = 24389.0 / 27.0;
// L*, a*, b* are of order 100, so relative rounding scales by that.
constexpr double kLabScale = 100;

std::vector<XYZ> whites() {
  std::vector<XYZ> w{xy_to_XYZ({0.3127, 0.3290}), {1, 1, 1}};
  for (const char* name : {"D65", "D50", "A"}) {
    const Result<Illuminant> i = illuminant_by_name(name);
    const Result<XYZ> white = illuminant_white_XYZ(i->spd, cie1931_2deg());
    w.push_back(*white);
  }
  return w;
}

TEST(Lab, WhiteIs100_0_0Exactly) {
  for (const XYZ& w : whites()) EXPECT_EQ(XYZ_to_Lab(w, w), (Lab{100, 0, 0}));
}

TEST(Lab, BlackIsZero) {
  const Lab black = XYZ_to_Lab({0, 0, 0}, whites().front());
  EXPECT_NEAR(black.L, 0, kDoubleRounding);
  EXPECT_NEAR(black.a, 0, kDoubleRounding);
  EXPECT_NEAR(black.b, 0, kDoubleRounding);
}

// Exact cubes: X/Xn = 0.6³, Y/Yn = 0.5³, Z/Zn = 0.4³ give f = 0.6, 0.5, 0.4,
// so L* = 116·0.5 − 16 = 42, a* = 500·0.1 = 50, b* = 200·0.1 = 20.
TEST(Lab, CubeRootBranchOnExactCubes) {
  for (const XYZ& w : whites()) {
    const Lab lab = XYZ_to_Lab({0.216 * w.X, 0.125 * w.Y, 0.064 * w.Z}, w);
    EXPECT_NEAR(lab.L, 42, kDoubleRounding);
    EXPECT_NEAR(lab.a, 50, kDoubleRounding);
    EXPECT_NEAR(lab.b, 20, kDoubleRounding);
  }
}

// Below the break point L* = 116 ((κ t + 16)/116) − 16 = κ t.
TEST(Lab, LinearBranchIsKappaTimesY) {
  const XYZ w = whites().front();
  for (double t : {0.0, 0.001, 0.005, 0.008}) {
    const Lab lab = XYZ_to_Lab({t * w.X, t * w.Y, t * w.Z}, w);
    EXPECT_NEAR(lab.L, kKappa * t, kDoubleRounding) << t;
    EXPECT_NEAR(lab.a, 0, kDoubleRounding);
    EXPECT_NEAR(lab.b, 0, kDoubleRounding);
  }
}

// lab.hpp: the branches meet exactly. At t = (6/29)³ both give f = 6/29,
// so L* = 116·6/29 − 16 = 8; and both slopes are 841/108 there
// ((1/3) t^(−2/3) = (1/3)(29/6)²).
TEST(Lab, FIsContinuousWithContinuousSlopeAtTheBreakPoint) {
  const XYZ w{1, 1, 1};
  auto L = [&](double t) { return XYZ_to_Lab({t, t, t}, w).L; };
  EXPECT_NEAR(L(kEpsilon), 8, kDoubleRounding);
  const double below = std::nextafter(kEpsilon, 0.0);
  const double above = std::nextafter(kEpsilon, 1.0);
  EXPECT_NEAR(L(below), 8, kDoubleRounding);
  EXPECT_NEAR(L(above), 8, kDoubleRounding);
  const double h = 1e-7;
  const double slope_below = (L(kEpsilon) - L(kEpsilon - h)) / h;
  const double slope_above = (L(kEpsilon + h) - L(kEpsilon)) / h;
  // L* = 116 f, so dL*/dt = 116 · 841/108 = κ on both sides.
  EXPECT_NEAR(slope_below, kKappa, test::kOneSidedDifference * kKappa);
  EXPECT_NEAR(slope_above, kKappa, test::kOneSidedDifference * kKappa);
}

TEST(Lab, XYZRoundTripsOverAGrid) {
  const std::vector<double> t{0.0, 0.001, 0.005, 0.0088, 0.00886, 0.01, 0.05,
                              0.1, 0.2,   0.5,   0.9,    1.0,     1.2};
  for (const XYZ& w : whites())
    for (double x : t)
      for (double y : t)
        for (double z : t) {
          const XYZ c{x * w.X, y * w.Y, z * w.Z};
          const XYZ back = Lab_to_XYZ(XYZ_to_Lab(c, w), w);
          ASSERT_NEAR(back.X, c.X, kDoubleRounding) << x << " " << y << " " << z;
          ASSERT_NEAR(back.Y, c.Y, kDoubleRounding) << x << " " << y << " " << z;
          ASSERT_NEAR(back.Z, c.Z, kDoubleRounding) << x << " " << y << " " << z;
        }
}

// Lab → XYZ → Lab over a grid that includes colours outside the real gamut
// (negative XYZ components follow the linear branch both ways).
TEST(Lab, LabRoundTripsOverAGrid) {
  const XYZ w = whites().front();
  for (double L = 0; L <= 100; L += 12.5)
    for (double a = -100; a <= 100; a += 25)
      for (double b = -100; b <= 100; b += 25) {
        const Lab back = XYZ_to_Lab(Lab_to_XYZ({L, a, b}, w), w);
        ASSERT_NEAR(back.L, L, kLabScale * kDoubleRounding) << L << " " << a << " " << b;
        ASSERT_NEAR(back.a, a, kLabScale * kDoubleRounding) << L << " " << a << " " << b;
        ASSERT_NEAR(back.b, b, kLabScale * kDoubleRounding) << L << " " << a << " " << b;
      }
}

TEST(Lab, NegativeLuminanceFollowsTheLinearBranch) {
  const Lab lab = XYZ_to_Lab({-0.001, -0.001, -0.001}, {1, 1, 1});
  EXPECT_NEAR(lab.L, -0.001 * kKappa, kDoubleRounding);
}

}  // namespace
}  // namespace colourconv
