// Tests for colour/src/difference/delta_e.cpp: ΔE*ab, ΔE94, CIEDE2000 and
// ΔEOK (delta_e.hpp). Reference values with their sources:
// - CIEDE2000: G. Sharma, W. Wu and E. N. Dalal, "The CIEDE2000
//   color-difference formula: implementation notes, supplementary test data,
//   and mathematical observations", Color Res. Appl. 30(1) 21–30 (2005),
//   Table 1, the 34 pairs, as transcribed in colour-science
//   colour/difference/tests/test_delta_e.py (test_delta_E_CIE2000_Sharma2004).
// - ΔE94 and ΔE00 of three larger differences: colour-science
//   test_delta_e.py @0177be6a (constants_issue3.md §5).
#include "colourconv/difference/delta_e.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "colourconv/models/lch.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;
using test::kQuoted8Decimals;
using test::kSharmaTable4Decimals;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// ΔE values here are up to ~100, so relative rounding scales by that.
constexpr double kDeltaEScale = 100;

struct SharmaPair {
  int pair;
  Lab first, second;
  double dE00;
};
// Sharma, Wu & Dalal 2005, Table 1 (kL = kC = kH = 1), via constants_issue3.md §1.
const SharmaPair kSharma[] = {
    {1, {50.0000, 2.6772, -79.7751}, {50.0000, 0.0000, -82.7485}, 2.0425},
    {2, {50.0000, 3.1571, -77.2803}, {50.0000, 0.0000, -82.7485}, 2.8615},
    {3, {50.0000, 2.8361, -74.0200}, {50.0000, 0.0000, -82.7485}, 3.4412},
    {4, {50.0000, -1.3802, -84.2814}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {5, {50.0000, -1.1848, -84.8006}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {6, {50.0000, -0.9009, -85.5211}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {7, {50.0000, 0.0000, 0.0000}, {50.0000, -1.0000, 2.0000}, 2.3669},
    {8, {50.0000, -1.0000, 2.0000}, {50.0000, 0.0000, 0.0000}, 2.3669},
    {9, {50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0009}, 7.1792},
    {10, {50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0010}, 7.1792},
    {11, {50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0011}, 7.2195},
    {12, {50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0012}, 7.2195},
    {13, {50.0000, -0.0010, 2.4900}, {50.0000, 0.0009, -2.4900}, 4.8045},
    {14, {50.0000, -0.0010, 2.4900}, {50.0000, 0.0010, -2.4900}, 4.8045},
    {15, {50.0000, -0.0010, 2.4900}, {50.0000, 0.0011, -2.4900}, 4.7461},
    {16, {50.0000, 2.5000, 0.0000}, {50.0000, 0.0000, -2.5000}, 4.3065},
    {17, {50.0000, 2.5000, 0.0000}, {73.0000, 25.0000, -18.0000}, 27.1492},
    {18, {50.0000, 2.5000, 0.0000}, {61.0000, -5.0000, 29.0000}, 22.8977},
    {19, {50.0000, 2.5000, 0.0000}, {56.0000, -27.0000, -3.0000}, 31.9030},
    {20, {50.0000, 2.5000, 0.0000}, {58.0000, 24.0000, 15.0000}, 19.4535},
    {21, {50.0000, 2.5000, 0.0000}, {50.0000, 3.1736, 0.5854}, 1.0000},
    {22, {50.0000, 2.5000, 0.0000}, {50.0000, 3.2972, 0.0000}, 1.0000},
    {23, {50.0000, 2.5000, 0.0000}, {50.0000, 1.8634, 0.5757}, 1.0000},
    {24, {50.0000, 2.5000, 0.0000}, {50.0000, 3.2592, 0.3350}, 1.0000},
    {25, {60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {26, {63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
    {27, {61.2901, 3.7196, -5.3901}, {61.4292, 2.2480, -4.9620}, 1.8731},
    {28, {35.0831, -44.1164, 3.7933}, {35.0232, -40.0716, 1.5901}, 1.8645},
    {29, {22.7233, 20.0904, -46.6940}, {23.0331, 14.9730, -42.5619}, 2.0373},
    {30, {36.4612, 47.8580, 18.3852}, {36.2715, 50.5065, 21.2231}, 1.4146},
    {31, {90.8027, -2.0831, 1.4410}, {91.1528, -1.6435, 0.0447}, 1.4441},
    {32, {90.9257, -0.5406, -0.9208}, {88.6381, -0.8985, -0.7239}, 1.5381},
    {33, {6.7747, -0.2908, -2.4247}, {5.8714, -0.0985, -2.2286}, 0.6377},
    {34, {2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
};

// Pair 1 is the example of delta_e.hpp.
TEST(DeltaE2000, SharmaWuDalalTable1) {
  double worst = 0;
  for (const SharmaPair& p : kSharma) {
    const double dE = delta_E_2000(p.first, p.second);
    EXPECT_NEAR(dE, p.dE00, kSharmaTable4Decimals) << "pair " << p.pair;
    worst = std::max(worst, std::fabs(dE - p.dE00));
  }
  std::printf("largest |ΔE00 − Sharma Table 1| = %.3g\n", worst);
}

TEST(DeltaE2000, IsSymmetric) {
  for (const SharmaPair& p : kSharma)
    EXPECT_NEAR(delta_E_2000(p.second, p.first), delta_E_2000(p.first, p.second), kDoubleRounding)
        << "pair " << p.pair;
  for (double h1 = 0; h1 < 360; h1 += 15)
    for (double h2 = 0; h2 < 360; h2 += 15) {
      const Lab a = LCh_to_Lab({40, 30, h1}), b = LCh_to_Lab({60, 10, h2});
      ASSERT_NEAR(delta_E_2000(a, b), delta_E_2000(b, a), kDoubleRounding) << h1 << " " << h2;
    }
}

// Sharma et al.'s mean-hue convention: pairs 9–15 straddle the hue
// discontinuity at 0/360 on purpose; pair 7 has one achromatic colour.
TEST(DeltaE2000, MeanHueConventionPairs) {
  for (int n : {7, 8, 9, 10, 11, 12, 13, 14, 15, 16}) {
    const SharmaPair& p = kSharma[n - 1];
    ASSERT_EQ(p.pair, n);
    EXPECT_NEAR(delta_E_2000(p.first, p.second), p.dE00, kSharmaTable4Decimals) << "pair " << n;
  }
}

// colour-science test_delta_e.py (constants_issue3.md §5): Lab_1 against
// far colours, kL = 1; and with Lab_2's L = 50 and kL = 2 (textiles).
TEST(DeltaE2000, ColourScienceValues) {
  const Lab reference{100, 21.57210357, 272.22819350};
  struct Row {
    Lab sample;
    double dE00, dE00_textiles_L50;
  };
  const Row rows[] = {{{100, 426.67945353, 72.39590835}, 94.03564903, 95.79205352},
                      {{100, 74.05216981, 276.45318193}, 14.87906419, 23.55420943}};
  for (const Row& r : rows) {
    EXPECT_NEAR(delta_E_2000(reference, r.sample), r.dE00, kQuoted8Decimals);
    const Lab at_50{50, r.sample.a, r.sample.b};
    EXPECT_NEAR(delta_E_2000(reference, at_50, 2), r.dE00_textiles_L50, kQuoted8Decimals);
  }
}

// The third colour-science row, sample (100, 8.32281957, −73.58297716), does
// not follow Sharma et al.'s mean-hue rule: h'1 ≈ 85.47° and h'2 ≈ 276.45°
// are more than 180° apart and sum to ≥ 360°, so Sharma take
// h̄' = (h'1 + h'2 − 360)/2 ≈ 0.96°; the quoted 68.23094879 (and 70.63198003
// for textiles) is what h̄' = (h'1 + h'2 + 360)/2 ≈ 360.96° gives (the older
// rule without the "< 360" test; checked by recomputation). T is
// 360°-periodic, but Δθ = 30 exp(−((h̄' − 275)/25)²) is not: 2.2e-4° instead
// of 1e-51°, which moves ΔE00 by 1.6e-4. We follow Sharma; the test pins both
// the agreement to that size and the disagreement.
TEST(DeltaE2000, ColourScienceThirdRowUsesAnotherMeanHueRule) {
  const Lab reference{100, 21.57210357, 272.22819350};
  const Lab sample{100, 8.32281957, -73.58297716};
  const Lab sample_50{50, 8.32281957, -73.58297716};
  const double dE = delta_E_2000(reference, sample);
  const double dE_textiles = delta_E_2000(reference, sample_50, 2);
  EXPECT_NEAR(dE, 68.23094879, test::kCIEDE2000MeanHue360);
  EXPECT_NEAR(dE_textiles, 70.63198003, test::kCIEDE2000MeanHue360);
  EXPECT_GT(std::fabs(dE - 68.23094879), 1e3 * kQuoted8Decimals);
}

// kL, kC, kH divide ΔL', ΔC', ΔH': with only a lightness difference, kL = 2 halves ΔE00.
TEST(DeltaE2000, ParametricFactorsScaleTheirTerm) {
  const Lab a{40, 10, 10}, b{45, 10, 10};
  EXPECT_NEAR(delta_E_2000(a, b, 2), delta_E_2000(a, b) / 2, kDoubleRounding);
  EXPECT_NEAR(delta_E_2000(a, b, 1, 2, 2), delta_E_2000(a, b), kDoubleRounding);
}

// constants_issue3.md §5, colour-science test_delta_e.py (Lab_1 is the reference).
TEST(DeltaE1994, ColourScienceValuesBothApplications) {
  const Lab reference{100, 21.57210357, 272.22819350};
  struct Row {
    Lab sample;
    double graphic_arts, textiles;
  };
  const Row rows[] = {{{100, 426.67945353, 72.39590835}, 83.779225500887094, 88.335553057506502},
                      {{100, 74.05216981, 276.45318193}, 10.053931954553839, 10.612657890048272},
                      {{100, 8.32281957, -73.58297716}, 57.535453706667425, 60.368687261063329}};
  for (const Row& r : rows) {
    EXPECT_NEAR(delta_E_1994(reference, r.sample), r.graphic_arts, kDeltaEScale * kDoubleRounding);
    EXPECT_NEAR(delta_E_1994(reference, r.sample, DeltaE94Application::graphic_arts),
                r.graphic_arts, kDeltaEScale * kDoubleRounding);
    EXPECT_NEAR(delta_E_1994(reference, r.sample, DeltaE94Application::textiles), r.textiles,
                kDeltaEScale * kDoubleRounding);
  }
}

// delta_e.hpp: ΔE94 weights by the reference's chroma, so swapping the
// arguments changes the value; a lightness-only difference is the exception.
TEST(DeltaE1994, IsNotSymmetricTheFirstArgumentIsTheReference) {
  const Lab reference{50, 10, 0}, sample{50, 40, 0};
  const double forward = delta_E_1994(reference, sample);
  const double backward = delta_E_1994(sample, reference);
  EXPECT_NE(forward, backward);
  // A pure chroma difference, ΔC = 30: ΔE94 = 30 / (1 + 0.045 C*ref).
  EXPECT_NEAR(forward, 30 / (1 + 0.045 * 10), kDoubleRounding);
  EXPECT_NEAR(backward, 30 / (1 + 0.045 * 40), kDoubleRounding);
  // Lightness only: S_L = 1, so ΔE94 = |ΔL| / kL, kL = 2 for textiles.
  EXPECT_NEAR(delta_E_1994({40, 5, 5}, {50, 5, 5}), 10, kDoubleRounding);
  EXPECT_NEAR(delta_E_1994({40, 5, 5}, {50, 5, 5}, DeltaE94Application::textiles), 5,
              kDoubleRounding);
}

// The Euclidean distance, checked on a 3-4-5 triangle computed by hand.
TEST(DeltaE1976, IsEuclideanAndSymmetric) {
  EXPECT_EQ(delta_E_1976({50, 3, 4}, {50, 0, 0}), 5);
  EXPECT_EQ(delta_E_1976({0, 0, 0}, {100, 0, 0}), 100);
  for (const SharmaPair& p : kSharma) {
    const double d = delta_E_1976(p.first, p.second);
    EXPECT_EQ(d, delta_E_1976(p.second, p.first)) << "pair " << p.pair;
    const double dL = p.first.L - p.second.L, da = p.first.a - p.second.a,
                 db = p.first.b - p.second.b;
    EXPECT_NEAR(d, std::sqrt(dL * dL + da * da + db * db), kDoubleRounding);
  }
}

TEST(DeltaEOK, IsEuclideanAndSymmetric) {
  EXPECT_NEAR(delta_E_OK({0.5, 0.03, 0.04}, {0.5, 0, 0}), 0.05, kDoubleRounding);
  EXPECT_EQ(delta_E_OK({0.2, 0.1, -0.1}, {0.7, -0.05, 0.02}),
            delta_E_OK({0.7, -0.05, 0.02}, {0.2, 0.1, -0.1}));
  // Through the colour space: black to the sRGB white is ΔEOK ≈ 1 (L 0 → 1).
  EXPECT_NEAR(delta_E_OK(linear_sRGB_to_OKLab({0, 0, 0}), linear_sRGB_to_OKLab({1, 1, 1})), 1,
              test::kOKLabMatrixDecimals);
}

TEST(DeltaE, IdenticalColoursHaveNoDifference) {
  for (const SharmaPair& p : kSharma) {
    EXPECT_EQ(delta_E_1976(p.first, p.first), 0);
    EXPECT_EQ(delta_E_1994(p.first, p.first), 0);
    EXPECT_EQ(delta_E_1994(p.first, p.first, DeltaE94Application::textiles), 0);
    EXPECT_EQ(delta_E_2000(p.first, p.first), 0);
  }
  EXPECT_EQ(delta_E_OK({0.5, 0.1, 0.1}, {0.5, 0.1, 0.1}), 0);
}

// delta_e.hpp: NaN in gives NaN; ±Inf gives a non-finite result.
TEST(DeltaE, NonFiniteInput) {
  const Lab good{50, 10, -10};
  for (const Lab& bad : {Lab{kNaN, 0, 0}, Lab{50, kNaN, 0}, Lab{50, 0, kNaN}}) {
    EXPECT_TRUE(std::isnan(delta_E_1976(good, bad)));
    EXPECT_TRUE(std::isnan(delta_E_1994(good, bad)));
    EXPECT_TRUE(std::isnan(delta_E_1994(bad, good)));
    EXPECT_TRUE(std::isnan(delta_E_2000(good, bad)));
    EXPECT_TRUE(std::isnan(delta_E_2000(bad, good)));
  }
  EXPECT_TRUE(std::isnan(delta_E_OK({0.5, kNaN, 0}, {0.5, 0, 0})));
  for (const Lab& bad : {Lab{kInf, 0, 0}, Lab{50, -kInf, 0}, Lab{50, 0, kInf}}) {
    EXPECT_FALSE(std::isfinite(delta_E_1976(good, bad)));
    EXPECT_FALSE(std::isfinite(delta_E_1994(good, bad)));
    EXPECT_FALSE(std::isfinite(delta_E_1994(bad, good)));
    EXPECT_FALSE(std::isfinite(delta_E_2000(good, bad)));
    EXPECT_FALSE(std::isfinite(delta_E_2000(bad, good)));
  }
  EXPECT_EQ(delta_E_OK({kInf, 0, 0}, {0.5, 0, 0}), kInf);
}

// delta_e.hpp: negative L* and large a*, b* go through the formulas.
TEST(DeltaE, NegativeAndLargeValuesAreComputed) {
  const Lab a{-5, 150, -200}, b{3, -120, 90};
  for (double d : {delta_E_1976(a, b), delta_E_1994(a, b), delta_E_2000(a, b)}) {
    EXPECT_TRUE(std::isfinite(d));
    EXPECT_GT(d, 0);
  }
  EXPECT_NEAR(delta_E_2000(a, b), delta_E_2000(b, a), kDoubleRounding);
}

TEST(DeltaEMethod, ByName) {
  struct Case {
    const char* name;
    DeltaEMethod method;
  };
  for (const Case& c :
       {Case{"76", DeltaEMethod::cie1976}, Case{"cie76", DeltaEMethod::cie1976},
        Case{"CIE1976", DeltaEMethod::cie1976}, Case{"94", DeltaEMethod::cie1994},
        Case{"cie94", DeltaEMethod::cie1994}, Case{"cie1994", DeltaEMethod::cie1994},
        Case{"2000", DeltaEMethod::ciede2000}, Case{"ciede2000", DeltaEMethod::ciede2000},
        Case{"CIEDE2000", DeltaEMethod::ciede2000}, Case{"de2000", DeltaEMethod::ciede2000},
        Case{"ok", DeltaEMethod::ok}, Case{"OK", DeltaEMethod::ok}}) {
    const Result<DeltaEMethod> m = delta_e_method_by_name(c.name);
    ASSERT_TRUE(m.ok()) << c.name;
    EXPECT_EQ(*m, c.method) << c.name;
  }
}

TEST(DeltaEMethod, UnknownNameIsAnErrorThatNamesIt) {
  for (const char* name : {"", "95", "cmc", "2000 ", "de76x"}) {
    const Result<DeltaEMethod> m = delta_e_method_by_name(name);
    ASSERT_FALSE(m.ok()) << name;
    EXPECT_NE(m.error().message.find(std::string("'") + name + "'"), std::string::npos)
        << m.error().message;
  }
}

TEST(DeltaEMethod, NamesRoundTrip) {
  const std::vector<std::string> names = delta_e_method_names();
  EXPECT_EQ(names, (std::vector<std::string>{"76", "94", "2000", "ok"}));
  for (const std::string& n : names) {
    const Result<DeltaEMethod> m = delta_e_method_by_name(n);
    ASSERT_TRUE(m.ok()) << n;
    EXPECT_EQ(name_of(*m), n);
  }
}

}  // namespace
}  // namespace colourconv
