// Tests for colour/include/colourconv/algebra/pow_free.hpp: the bounds its
// header states, against the C library's long double functions (64-bit
// significands on x86, a reference some 2¹¹ times finer than the bounds),
// over dense geometric samples of the ranges transfer functions use, and
// the special values.
#include "colourconv/algebra/pow_free.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace colourconv {
namespace {

// x from 2^lo to 2^hi, `per_octave` samples an octave, each nudged off the
// powers of two.
std::vector<double> geometric(int lo, int hi, int per_octave) {
  std::vector<double> x;
  for (int e = lo; e < hi; ++e)
    for (int i = 0; i < per_octave; ++i)
      x.push_back(std::ldexp(1.0 + (i + 0.318309886) / per_octave, e));
  return x;
}

double relative(long double got, long double want) {
  return static_cast<double>(std::fabs((got - want) / want));
}

TEST(PowFree, Log2WithinItsBound) {
  double worst = 0;
  for (double x : geometric(-1000, 1000, 4096)) {
    const long double want = std::log2(static_cast<long double>(x));
    const double err = static_cast<double>(std::fabs(fast_log2(x) - want));
    worst = std::max(worst, err / (0x1p-51 + 0x1p-52 * std::fabs(static_cast<double>(want))));
  }
  std::printf("fast_log2: largest error %.3g of the bound\n", worst);
  EXPECT_LE(worst, 1.0);
  EXPECT_EQ(fast_log2(1.0), 0.0);
  EXPECT_EQ(fast_log2(0.5), -1.0);
  EXPECT_EQ(fast_log2(1024.0), 10.0);
}

TEST(PowFree, Exp2WithinItsBound) {
  double worst = 0;
  for (double y = -1021.7; y < 1021.7; y += 0.000713)
    worst = std::max(worst, relative(fast_exp2(y), std::exp2(static_cast<long double>(y))));
  std::printf("fast_exp2: largest relative error %.3g (2^%.1f)\n", worst, std::log2(worst));
  EXPECT_LE(worst, 0x1p-50);
  EXPECT_EQ(fast_exp2(0.0), 1.0);
  EXPECT_EQ(fast_exp2(-3.0), 0.125);
}

// The exponents of the transfer functions (sRGB, BT.1886, Adobe RGB,
// ProPhoto, the camera OETFs, PQ's m1 and m2) and their reciprocals, and
// the ends of the gamma range, over 2⁻⁶⁰ to 2.
TEST(PowFree, PowWithinItsBound) {
  const double m1 = 2610.0 / 16384.0, m2 = 2523.0 / 4096.0 * 128.0;
  double worst = 0;
  for (double y : {2.4, 1 / 2.4, 563.0 / 256, 256.0 / 563, 1.8, 1 / 1.8, 0.45, 1 / 0.45, m1, 1 / m1,
                   m2, 1 / m2, 10.0, 0.1})
    for (double x : geometric(-60, 1, 1 << 14)) {
      if (std::fabs(y * std::log2(x)) > 128) continue;
      worst = std::max(worst, relative(fast_pow(x, y), std::pow(static_cast<long double>(x),
                                                                static_cast<long double>(y))));
    }
  std::printf("fast_pow: largest relative error %.3g (2^%.1f)\n", worst, std::log2(worst));
  EXPECT_LE(worst, 0x1p-44);
}

TEST(PowFree, LnAndExpAsHLGUsesThem) {
  double worst = 0;
  for (double x : geometric(-30, 4, 1 << 14)) {
    worst = std::max(
        worst, static_cast<double>(std::fabs(fast_log(x) - std::log(static_cast<long double>(x)))) /
                   (0x1p-50 + 0x1p-51 * std::fabs(std::log(x))));
  }
  EXPECT_LE(worst, 1.0);
  double worst_exp = 0;
  for (double y = -40; y < 40; y += 0.0001)
    worst_exp = std::max(worst_exp, relative(fast_exp(y), std::exp(static_cast<long double>(y))));
  EXPECT_LE(worst_exp, 0x1p-46);
}

TEST(PowFree, SpecialValuesAreTheLibrarys) {
  const double inf = std::numeric_limits<double>::infinity(),
               nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fast_pow(0.0, 2.4), 0.0);
  EXPECT_EQ(fast_pow(1.0, 2.4), 1.0);
  EXPECT_EQ(fast_pow(inf, 2.4), inf);
  EXPECT_TRUE(std::isnan(fast_pow(nan, 2.4)));
  EXPECT_TRUE(std::isnan(fast_pow(-0.5, 2.4)));
  EXPECT_EQ(fast_pow(5e-324, 0.5), std::pow(5e-324, 0.5));  // subnormal
  EXPECT_EQ(fast_log2(0.0), -inf);
  EXPECT_TRUE(std::isnan(fast_log2(-1.0)));
  EXPECT_EQ(fast_exp2(-inf), 0.0);
  EXPECT_EQ(fast_exp2(inf), inf);
  EXPECT_TRUE(std::isnan(fast_exp2(nan)));
  EXPECT_EQ(fast_exp2(-1100.0), std::exp2(-1100.0));
}

}  // namespace
}  // namespace colourconv
