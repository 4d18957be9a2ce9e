// Tests for colour/src/chromaticity.cpp: XYZ ↔ xyY, CIE 1960 uv and CIE 1976
// u'v'. Reference formulas: CIE 15:2018 §7.3 (x = X/(X+Y+Z)), §8.1
// (u' = 4X/(X+15Y+3Z), v' = 9Y/(X+15Y+3Z)) and §9.1 (u = u', v = 2/3 v'), as
// quoted in chromaticity.hpp.
#include "colourconv/colorimetry/chromaticity.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "colour/printers.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

std::vector<XYZ> xyz_grid() {
  std::vector<XYZ> grid;
  for (double X : {0.01, 0.2, 0.5, 0.95, 1.3})
    for (double Y : {0.01, 0.2, 0.5, 1.0, 1.3})
      for (double Z : {0.0, 0.05, 0.4, 1.09, 1.5}) grid.push_back({X, Y, Z});
  return grid;
}

// Chromaticities inside the diagram (and a few outside: the formulas do not
// care).
std::vector<xy> xy_grid() {
  std::vector<xy> grid;
  for (double x = 0.05; x < 0.75; x += 0.05)
    for (double y = 0.05; y < 0.85; y += 0.05) grid.push_back({x, y});
  return grid;
}

TEST(Chromaticity, XyYOfXYZIsTheCieDefinition) {
  for (const XYZ& c : xyz_grid()) {
    const xyY v = XYZ_to_xyY(c, {});
    const double sum = c.X + c.Y + c.Z;
    EXPECT_NEAR(v.x, c.X / sum, kDoubleRounding);
    EXPECT_NEAR(v.y, c.Y / sum, kDoubleRounding);
    EXPECT_EQ(v.Y, c.Y);
  }
}

TEST(Chromaticity, XYZToXyYRoundTrips) {
  for (const XYZ& c : xyz_grid()) {
    const XYZ back = xyY_to_XYZ(XYZ_to_xyY(c, {}));
    EXPECT_NEAR(back.X, c.X, kDoubleRounding);
    EXPECT_NEAR(back.Y, c.Y, kDoubleRounding);
    EXPECT_NEAR(back.Z, c.Z, kDoubleRounding);
  }
}

// chromaticity.hpp: for black the chromaticity is undefined and `if_black`
// is returned with Y = 0.
TEST(Chromaticity, BlackTakesTheGivenChromaticity) {
  const xy white{0.3127, 0.3290};
  EXPECT_EQ(XYZ_to_xyY({0, 0, 0}, white), (xyY{0.3127, 0.3290, 0}));
  EXPECT_EQ(XYZ_to_xy({0, 0, 0}, white), white);
  EXPECT_EQ(XYZ_to_uv_prime({0, 0, 0}, white), xy_to_uv_prime(white));
}

// chromaticity.hpp: y = 0 is unphysical and gives XYZ (0, 0, 0).
TEST(Chromaticity, ZeroYChromaticityGivesBlack) {
  EXPECT_EQ(xyY_to_XYZ({0.3, 0, 0.5}), (XYZ{0, 0, 0}));
  EXPECT_EQ(xy_to_XYZ({0.3, 0}), (XYZ{0, 0, 0}));
}

TEST(Chromaticity, XyToXYZScalesByY) {
  const XYZ one = xy_to_XYZ({0.3127, 0.3290});
  EXPECT_EQ(one.Y, 1);
  EXPECT_NEAR(one.X, 0.3127 / 0.3290, kDoubleRounding);
  EXPECT_NEAR(one.Z, (1 - 0.3127 - 0.3290) / 0.3290, kDoubleRounding);
  const XYZ half = xy_to_XYZ({0.3127, 0.3290}, 0.5);
  EXPECT_NEAR(half.X, 0.5 * one.X, kDoubleRounding);
  EXPECT_EQ(half.Y, 0.5);
  EXPECT_NEAR(half.Z, 0.5 * one.Z, kDoubleRounding);
}

TEST(Chromaticity, XyDoesNotDependOnLuminance) {
  for (const XYZ& c : xyz_grid()) {
    const xy a = XYZ_to_xy(c, {});
    const xy b = XYZ_to_xy({7 * c.X, 7 * c.Y, 7 * c.Z}, {});
    EXPECT_NEAR(a.x, b.x, kDoubleRounding);
    EXPECT_NEAR(a.y, b.y, kDoubleRounding);
  }
}

// The equi-energy white x = y = 1/3: −2x + 12y + 3 = 19/3, so u = u' = 4/19,
// v = 6/19 and v' = 9/19.
TEST(Chromaticity, EquiEnergyWhiteHasTheExactUcsCoordinates) {
  const xy e{1.0 / 3, 1.0 / 3};
  EXPECT_NEAR(xy_to_uv(e).u, 4.0 / 19, kDoubleRounding);
  EXPECT_NEAR(xy_to_uv(e).v, 6.0 / 19, kDoubleRounding);
  EXPECT_NEAR(xy_to_uv_prime(e).u, 4.0 / 19, kDoubleRounding);
  EXPECT_NEAR(xy_to_uv_prime(e).v, 9.0 / 19, kDoubleRounding);
}

// CIE 15:2018 §8.1 in its XYZ form, against the library's xy form.
TEST(Chromaticity, UvPrimeIsTheCieDefinitionInXYZ) {
  for (const XYZ& c : xyz_grid()) {
    const double d = c.X + 15 * c.Y + 3 * c.Z;
    const uv_prime from_XYZ = XYZ_to_uv_prime(c, {});
    EXPECT_NEAR(from_XYZ.u, 4 * c.X / d, kDoubleRounding);
    EXPECT_NEAR(from_XYZ.v, 9 * c.Y / d, kDoubleRounding);
    const uv_prime from_xy = xy_to_uv_prime(XYZ_to_xy(c, {}));
    EXPECT_NEAR(from_xy.u, from_XYZ.u, kDoubleRounding);
    EXPECT_NEAR(from_xy.v, from_XYZ.v, kDoubleRounding);
  }
}

// CIE 15:2018 §9.1: the 1960 UCS has u = u', v = 2/3 v'.
TEST(Chromaticity, Cie1960UvIsUPrimeAndTwoThirdsVPrime) {
  for (const xy& c : xy_grid()) {
    const uv a = xy_to_uv(c);
    const uv_prime b = xy_to_uv_prime(c);
    EXPECT_NEAR(a.u, b.u, kDoubleRounding);
    EXPECT_NEAR(a.v, b.v * 2 / 3, kDoubleRounding);
    EXPECT_NEAR(uv_to_uv_prime(a).v, b.v, kDoubleRounding);
    EXPECT_NEAR(uv_prime_to_uv(b).v, a.v, kDoubleRounding);
    EXPECT_EQ(uv_to_uv_prime(a).u, a.u);
  }
}

TEST(Chromaticity, XyToUvRoundTrips) {
  for (const xy& c : xy_grid()) {
    const xy back = uv_to_xy(xy_to_uv(c));
    EXPECT_NEAR(back.x, c.x, kDoubleRounding);
    EXPECT_NEAR(back.y, c.y, kDoubleRounding);
  }
}

TEST(Chromaticity, XyToUvPrimeRoundTrips) {
  for (const xy& c : xy_grid()) {
    const xy back = uv_prime_to_xy(xy_to_uv_prime(c));
    EXPECT_NEAR(back.x, c.x, kDoubleRounding);
    EXPECT_NEAR(back.y, c.y, kDoubleRounding);
  }
}

TEST(Chromaticity, UvToUvPrimeRoundTrips) {
  for (const xy& c : xy_grid()) {
    const uv a = xy_to_uv(c);
    const uv back = uv_prime_to_uv(uv_to_uv_prime(a));
    EXPECT_NEAR(back.u, a.u, kDoubleRounding);
    EXPECT_NEAR(back.v, a.v, kDoubleRounding);
  }
}

}  // namespace
}  // namespace colourconv
