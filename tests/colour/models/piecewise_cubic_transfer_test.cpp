// Tests for colour/src/models/piecewise_cubic_transfer.cpp: every curve, both
// directions, against the double-precision TransferFunction it stands for,
// to the 2·10⁻⁷ relative of piecewise_cubic_transfer.hpp. Every float of the
// domain is in exhaustive/piecewise_cubic_transfer_test.cpp (label `slow`);
// here a stride through it that is prime to the segment width, so every
// segment and every low-bit pattern of the position is reached, and the
// values outside it.
#include "colourconv/models/piecewise_cubic_transfer.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "colour/models/piecewise_cubic_transfer_check.hpp"

namespace colourconv {
namespace {

using test::Direction;

class EveryCurve : public testing::TestWithParam<test::CurveCase> {};

TEST_P(EveryCurve, StrideThroughTheDomainIsWithinTheBound) {
  const test::CurveCase& c = GetParam();
  const test::Agreement a = test::check_floats(c, std::bit_cast<std::uint32_t>(0x1p-30f),
                                               std::bit_cast<std::uint32_t>(16.0f), 4099);
  EXPECT_LE(a.worst_relative, test::kPiecewiseCubicBound) << c.name << " at x = " << a.worst_x;
  EXPECT_EQ(a.unmatched_outside, 0u) << c.name << ": marked segments must give float(f(x))";
  // From 2⁻⁸ to 1, where pixel values live, the cubics serve nearly all:
  // only the segments holding a breakpoint are marked. (Below, a power of
  // 10 leaves float's range: 2⁻⁸⁰ at 2⁻⁸.)
  const test::Agreement unit = test::check_floats(c, std::bit_cast<std::uint32_t>(0x1p-8f),
                                                  std::bit_cast<std::uint32_t>(1.0f), 4099);
  EXPECT_LT(unit.marked, unit.checked / 50) << c.name;
  std::printf("%s: %d segments an octave, %.3f %% of 2^-8 to 1 marked\n", c.name.c_str(),
              1 << test::piecewise(c).table()->segments_per_octave_log2,
              100.0 * unit.marked / unit.checked);
}

// Outside the domain, and the special values: the double curve, as float.
TEST_P(EveryCurve, OutsideTheDomainIsTheDoubleCurve) {
  const test::CurveCase& c = GetParam();
  const PiecewiseCubicTransfer p = test::piecewise(c);
  const float inf = std::numeric_limits<float>::infinity();
  for (float x : {0.0f, -0.0f, 0x1p-31f, 1e-12f, 1e-40f, 16.0f, 100.0f, 1e30f, -1e30f, inf, -inf,
                  std::numeric_limits<float>::denorm_min()}) {
    const float want = static_cast<float>(test::reference(c, x));
    const float got = p(x);
    if (std::isnan(want))
      EXPECT_TRUE(std::isnan(got)) << c.name << " at " << x;
    else
      EXPECT_EQ(got, want) << c.name << " at " << x;
  }
  EXPECT_TRUE(std::isnan(p(std::numeric_limits<float>::quiet_NaN())));
}

// f(−x) = −f(x), as the double curves extend (transfer.hpp).
TEST_P(EveryCurve, NegativesAreMirrored) {
  const test::CurveCase& c = GetParam();
  const PiecewiseCubicTransfer p = test::piecewise(c);
  for (float x = 0x1p-29f; x < 16; x *= 1.37f) {
    const float y = p(x);
    if (std::isnan(y))
      EXPECT_TRUE(std::isnan(p(-x))) << c.name << " at " << x;
    else
      EXPECT_EQ(p(-x), -y) << c.name << " at " << x;
  }
}

INSTANTIATE_TEST_SUITE_P(, EveryCurve, testing::ValuesIn(test::every_curve_case()),
                         [](const auto& info) { return info.param.name; });

TEST(PiecewiseCubicTransfer, LinearIsTheIdentity) {
  const auto p = PiecewiseCubicTransfer::encoding(TransferFunction());
  EXPECT_TRUE(p.is_identity());
  for (float x : {-3.5f, 0.0f, 0.25f, 1e30f}) EXPECT_EQ(p(x), x);
}

// sRGB decode(0.5) = ((0.5 + 0.055)/1.055)^2.4 = 0.21404114… (IEC
// 61966-2-1 formula; transfer_test.cpp checks the double function against
// colour-science): the cubic keeps it to float rounding.
TEST(PiecewiseCubicTransfer, SRGBMidCode) {
  const auto p = PiecewiseCubicTransfer::decoding(TransferFunction(TransferKind::sRGB));
  EXPECT_NEAR(p(0.5f), sRGB_decode(0.5), 0.21404114 * test::kPiecewiseCubicBound);
}

}  // namespace
}  // namespace colourconv
