// Tests for colour/src/models/hlg.cpp: the HLG OOTF and EOTF of ITU-R
// BT.2100-2 and their inverses (formulas in hlg.hpp).
//
// Published values are colour-science's (colour/models/rgb/transfer_functions/
// itur_bt_2100.py docstrings, printed to 7 decimals then "…", and
// tests/test_itur_bt_2100.py, which quotes its double results in full or, for
// the three-component cases, to 8 decimals), method "ITU-R BT.2100-2". Every
// other expectation is an identity: round trips, γ = 1 as a pure scaling,
// achromatic input following the 1-D curve L_W·E^γ, black at L_B.
#include "colourconv/models/hlg.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "colourconv/models/transfer.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

void expect_rgb_near(const RGB& actual, const RGB& expected, double tolerance,
                     const std::string& what = "") {
  EXPECT_NEAR(actual.R, expected.R, tolerance) << what;
  EXPECT_NEAR(actual.G, expected.G, tolerance) << what;
  EXPECT_NEAR(actual.B, expected.B, tolerance) << what;
}

// Relative to the value quoted (colour-science's full double results).
void expect_quoted(double actual, double quoted) {
  EXPECT_NEAR(actual, quoted, test::kQuotedDoubleRelative * std::abs(quoted));
}

RGB grey(double v) {
  return {v, v, v};
}

// The displays the identities run over: the reference, peaks from 100 to
// 10000 cd/m² (γ from 0.78 to 1.62), lifted blacks, and
// given gammas, among them γ = 1 and the γ = 1.4 of colour-science's tests.
std::vector<HLGDisplay> displays() {
  return {{1000, 0, std::nullopt},     {400, 0, std::nullopt},    {2000, 0, std::nullopt},
          {100, 0, std::nullopt},      {10000, 0, std::nullopt},  {1000, 0.01, std::nullopt},
          {2000, 0.001, std::nullopt}, {600, 0.05, std::nullopt}, {1000, 0, 1.0},
          {10000, 0.001, 1.4}};
}

std::string describe(const HLGDisplay& d) {
  return "L_W " + std::to_string(d.L_W) + ", L_B " + std::to_string(d.L_B) + ", gamma " +
         std::to_string(HLG_gamma(d));
}

// A 26³ grid of the unit cube.
std::vector<RGB> unit_grid() {
  std::vector<RGB> out;
  constexpr int n = 25;
  for (int r = 0; r <= n; ++r)
    for (int g = 0; g <= n; ++g)
      for (int b = 0; b <= n; ++b) out.push_back({double(r) / n, double(g) / n, double(b) / n});
  return out;
}

// --- system gamma and black level lift (colour-science) -------------------

TEST(HLGSystemGamma, IsExactly1_2At1000Nits) {
  EXPECT_EQ(HLG_system_gamma(1000), 1.2);
  EXPECT_EQ(HLG_gamma(HLGDisplay{}), 1.2);
}

// test_itur_bt_2100.py TestGamma_function_BT2100_HLG.
TEST(HLGSystemGamma, MatchesColourScienceAtOtherPeaks) {
  expect_quoted(HLG_system_gamma(2000), 1.326432598178872);
  expect_quoted(HLG_system_gamma(4000), 1.452865196357744);
  expect_quoted(HLG_system_gamma(10000), 1.619999999999999);
}

TEST(HLGSystemGamma, AGivenGammaWins) {
  EXPECT_EQ(HLG_gamma(HLGDisplay{2000, 0, 1.4}), 1.4);
}

// black_level_lift_BT2100_HLG docstring.
TEST(HLGBlackLevelLift, MatchesColourScience) {
  EXPECT_EQ(HLG_black_level_lift(HLGDisplay{}), 0.0);
  EXPECT_NEAR(HLG_black_level_lift({1000, 0.01, std::nullopt}), 0.0142964,
              test::kTruncated7Decimals);
  EXPECT_NEAR(HLG_black_level_lift({2000, 0.001, std::nullopt}), 0.0073009,
              test::kTruncated7Decimals);
  EXPECT_NEAR(HLG_black_level_lift({1000, 0.01, 1.4}), 0.0283691, test::kTruncated7Decimals);
}

// --- OOTF: published values -----------------------------------------------

// ootf_BT2100_HLG docstring: ootf_BT2100_HLG(0.1) = 63.0957344… (a scalar is
// taken as a grey).
TEST(HLGOOTF, GreyMatchesTheColourScienceDocstring) {
  const RGB F = HLG_OOTF(grey(0.1));
  expect_rgb_near(F, grey(63.0957344), test::kTruncated7Decimals);
  expect_quoted(F.G, 63.095734448019336);  // test_itur_bt_2100.py, in full
}

// test_itur_bt_2100.py TestOotf_BT2100_HLG_2: colours with negative and zero
// components, and γ = 1.4 at 10000 cd/m².
TEST(HLGOOTF, MatchesColourScienceTests) {
  const RGB a = HLG_OOTF({0.1, 0.0, -0.1});
  expect_quoted(a.R, 45.884942278760597);
  EXPECT_EQ(a.G, 0.0);
  expect_quoted(a.B, -45.884942278760597);
  const RGB b = HLG_OOTF({0.1, -0.1, 0.1});
  expect_quoted(b.R, 51.320396090100672);
  expect_quoted(b.G, -51.320396090100672);
  expect_quoted(b.B, 51.320396090100672);
  const RGB c = HLG_OOTF(grey(-0.1));
  for (double v : {c.R, c.G, c.B}) expect_quoted(v, -63.095734448019336);
  expect_quoted(HLG_OOTF(grey(0.1), {10000, 0, 1.4}).R, 398.107170553497380);
  expect_quoted(HLG_OOTF(grey(1.0)).R, 1000.0);
  // The three-component case, quoted to 8 decimals.
  expect_rgb_near(HLG_OOTF({0.25, 0.50, 0.75}), {213.01897444, 426.03794887, 639.05692331},
                  test::kQuoted8Decimals);
}

// TestOotf_inverse_BT2100_HLG_2.
TEST(HLGOOTFInverse, MatchesColourScienceTests) {
  expect_rgb_near(HLG_OOTF_inverse(grey(63.095734448019336)), grey(0.1), test::kDoubleRounding);
  expect_rgb_near(HLG_OOTF_inverse({45.884942278760597, 0, -45.884942278760597}), {0.1, 0.0, -0.1},
                  test::kDoubleRounding);
  expect_rgb_near(HLG_OOTF_inverse({51.320396090100672, -51.320396090100672, 51.320396090100672}),
                  {0.1, -0.1, 0.1}, test::kDoubleRounding);
  expect_rgb_near(HLG_OOTF_inverse(grey(398.107170553497380), {10000, 0, 1.4}), grey(0.1),
                  test::kDoubleRounding);
  expect_rgb_near(HLG_OOTF_inverse(grey(1000.0)), grey(1.0), test::kDoubleRounding);
  EXPECT_EQ(HLG_OOTF_inverse(grey(0.0)), grey(0.0));
}

// --- EOTF: published values -----------------------------------------------

// eotf_BT2100_HLG docstring and TestEotf_BT2100_HLG_2.
TEST(HLGEOTF, MatchesColourScience) {
  expect_quoted(HLG_EOTF(grey(0.212132034355964)).R, 6.476039825649814);
  EXPECT_NEAR(HLG_EOTF(grey(0.212132034355964), {1000, 0.01, std::nullopt}).R, 7.3321975,
              test::kTruncated7Decimals);
  expect_quoted(HLG_EOTF(grey(1.0)).R, 1000.000032321769100);
  expect_quoted(HLG_EOTF(grey(0.212132034355964), {10000, 0.001, 1.4}).R, 29.581261576946076);
  EXPECT_EQ(HLG_EOTF(grey(0.0)), grey(0.0));
  expect_rgb_near(HLG_EOTF({0.25, 0.50, 0.75}), {12.49759413, 49.99037650, 158.94693786},
                  test::kQuoted8Decimals);
}

// eotf_inverse_BT2100_HLG docstring and TestEotf_inverse_BT2100_HLG_2.
TEST(HLGEOTFInverse, MatchesColourScience) {
  expect_rgb_near(HLG_EOTF_inverse(grey(6.476039825649814)), grey(0.212132034355964),
                  test::kDoubleRounding);
  EXPECT_NEAR(HLG_EOTF_inverse(grey(7.332197528353875), {1000, 0.01, std::nullopt}).G, 0.2121320,
              test::kTruncated7Decimals);
  expect_rgb_near(HLG_EOTF_inverse(grey(1000.000032321769100)), grey(1.0), test::kDoubleRounding);
  expect_rgb_near(HLG_EOTF_inverse(grey(29.581261576946076), {10000, 0.001, 1.4}),
                  grey(0.212132034355964), test::kDoubleRounding);
  expect_rgb_near(HLG_EOTF_inverse({12.49759413, 49.99037650, 158.94693786}), {0.25, 0.50, 0.75},
                  test::kQuoted8Decimals);
}

// --- identities -------------------------------------------------------------

// kRoundTripDouble's bound: round trips over a dense grid, for every display.
TEST(HLGOOTF, RoundTripsOverADenseGrid) {
  for (const HLGDisplay& d : displays()) {
    double worst = 0;
    for (const RGB& E : unit_grid()) {
      const RGB back = HLG_OOTF_inverse(HLG_OOTF(E, d), d);
      worst =
          std::max({worst, std::abs(back.R - E.R), std::abs(back.G - E.G), std::abs(back.B - E.B)});
      // Display light (0–L_W) back to itself, relative to the peak.
      const RGB F{E.R * d.L_W, E.G * d.L_W, E.B * d.L_W};
      const RGB again = HLG_OOTF(HLG_OOTF_inverse(F, d), d);
      worst = std::max({worst, std::abs(again.R - F.R) / d.L_W, std::abs(again.G - F.G) / d.L_W,
                        std::abs(again.B - F.B) / d.L_W});
    }
    EXPECT_LE(worst, test::kRoundTripDouble) << describe(d);
  }
}

TEST(HLGEOTF, RoundTripsOverADenseGrid) {
  for (const HLGDisplay& d : displays()) {
    double worst = 0;
    for (const RGB& signal : unit_grid()) {
      const RGB back = HLG_EOTF_inverse(HLG_EOTF(signal, d), d);
      worst = std::max({worst, std::abs(back.R - signal.R), std::abs(back.G - signal.G),
                        std::abs(back.B - signal.B)});
    }
    EXPECT_LE(worst, test::kRoundTripDouble) << describe(d);
  }
}

// Out-of-gamut values (negative and above 1) keep their sign and invert.
TEST(HLGEOTF, OutOfRangeSignalsRoundTrip) {
  for (const HLGDisplay& d : displays())
    for (const RGB& signal : std::vector<RGB>{
             {-0.2, 0.5, 0.9}, {1.2, 0.3, 0.1}, {0.7, -0.05, 1.1}, {-0.3, -0.3, -0.3}}) {
      const RGB back = HLG_EOTF_inverse(HLG_EOTF(signal, d), d);
      expect_rgb_near(back, signal, test::kRoundTripDouble, describe(d));
    }
}

// Weights summing to 1 make Y_S = E for a grey: the OOTF is the 1-D curve
// L_W·E^γ, and the EOTF L_W·(OETF⁻¹((1 − β)E′ + β))^γ.
TEST(HLGOOTF, AchromaticInputFollowsTheOneDimensionalCurve) {
  for (const HLGDisplay& d : displays()) {
    const double gamma = HLG_gamma(d), beta = HLG_black_level_lift(d);
    for (int i = 0; i <= 1000; ++i) {
      const double v = i / 1000.0;
      const double curve = d.L_W * std::pow(v, gamma);
      const RGB F = HLG_OOTF(grey(v), d);
      expect_rgb_near(F, grey(curve), test::kDoubleRounding * d.L_W, describe(d));
      const double eotf = d.L_W * std::pow(HLG_OETF_inverse((1 - beta) * v + beta), gamma);
      expect_rgb_near(HLG_EOTF(grey(v), d), grey(eotf), test::kDoubleRounding * d.L_W, describe(d));
    }
  }
}

// γ = 1: the OOTF is the scaling F_D = L_W·E, whatever the colour.
TEST(HLGOOTF, GammaOneIsAPureScaling) {
  const HLGDisplay d{1000, 0, 1.0};
  for (const RGB& E : std::vector<RGB>{
           {0.1, 0.0, -0.1}, {0.25, 0.5, 0.75}, {1, 0, 0}, {0, 0, 1}, {0.3, -0.2, 0.05}}) {
    expect_rgb_near(HLG_OOTF(E, d), {1000 * E.R, 1000 * E.G, 1000 * E.B},
                    test::kDoubleRounding * 1000);
    expect_rgb_near(HLG_OOTF_inverse({1000 * E.R, 1000 * E.G, 1000 * E.B}, d), E,
                    test::kDoubleRounding);
  }
}

// Chromaticity is kept: every component is scaled by the same factor.
TEST(HLGOOTF, ScalesAllComponentsByOneFactor) {
  for (const HLGDisplay& d : displays())
    for (const RGB& E : std::vector<RGB>{{0.25, 0.5, 0.75}, {0.9, 0.1, 0.3}, {0.02, 0.6, 0.01}}) {
      const RGB F = HLG_OOTF(E, d);
      EXPECT_NEAR(F.G / F.R, E.G / E.R, test::kDoubleRounding) << describe(d);
      EXPECT_NEAR(F.B / F.R, E.B / E.R, test::kDoubleRounding) << describe(d);
    }
}

// The black signal gives L_B, and the signal of scene peak white, HLG_OETF(1),
// gives L_W (β = 0; with a lift the peak signal moves, see the EOTF formula).
TEST(HLGEOTF, BlackIsLBAndPeakIsLW) {
  for (const HLGDisplay& d : displays()) {
    expect_rgb_near(HLG_EOTF(grey(0), d), grey(d.L_B), test::kDoubleRounding * d.L_W, describe(d));
    expect_rgb_near(HLG_EOTF_inverse(grey(d.L_B), d), grey(0), test::kRoundTripDouble, describe(d));
    if (d.L_B == 0)
      expect_rgb_near(HLG_EOTF(grey(HLG_OETF(1.0)), d), grey(d.L_W), test::kDoubleRounding * d.L_W,
                      describe(d));
  }
}

// Lw variants: the same scene grey is brighter, relative to its peak, on a
// dimmer display (γ < 1.2 lifts mid-tones) and darker on a brighter one.
TEST(HLGOOTF, RelativeMidGreyFallsAsThePeakRises) {
  double previous = 1;
  for (double L_W : {100.0, 400.0, 1000.0, 2000.0, 4000.0, 10000.0}) {
    const double relative = HLG_OOTF(grey(0.1), {L_W, 0, std::nullopt}).G / L_W;
    EXPECT_LT(relative, previous) << L_W;
    previous = relative;
  }
}

TEST(HLGOOTF, NegativesAreMirrored) {
  for (const HLGDisplay& d : displays())
    for (const RGB& E : std::vector<RGB>{{0.25, 0.5, 0.75}, {0.1, 0.0, -0.1}, {0.9, 0.2, 0.01}}) {
      const RGB F = HLG_OOTF(E, d), G = HLG_OOTF({-E.R, -E.G, -E.B}, d);
      EXPECT_EQ(G, (RGB{-F.R, -F.G, -F.B})) << describe(d);
    }
}

// hlg.hpp: at Y_S = 0 the factor is its limit for γ ≥ 1 and 0 for γ < 1.
TEST(HLGOOTF, ZeroLuminanceIsDefinedForEveryGamma) {
  // Components of mixed sign whose luminance is exactly 0: 0.6780 G = −0.2627 R.
  const RGB mixed{0.6780, -0.2627, 0.0};
  ASSERT_EQ(0.2627 * mixed.R + 0.6780 * mixed.G + 0.0593 * mixed.B, 0.0);
  EXPECT_EQ(HLG_OOTF(mixed, HLGDisplay{}), grey(0.0));                  // γ = 1.2: the limit 0
  EXPECT_EQ(HLG_OOTF(mixed, {100, 0, std::nullopt}), grey(0.0));        // γ = 0.78: taken as 0
  expect_rgb_near(HLG_OOTF(mixed, {1000, 0, 1.0}), {678.0, -262.7, 0},  // γ = 1: scaling
                  test::kDoubleRounding * 1000);
  for (const HLGDisplay& d : displays()) {
    EXPECT_EQ(HLG_OOTF(grey(0), d), grey(0)) << describe(d);
    EXPECT_EQ(HLG_OOTF_inverse(grey(0), d), grey(0)) << describe(d);
  }
}

TEST(HLGOOTF, NaNInAnyComponentIsNaNInAll) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const RGB& E : std::vector<RGB>{{nan, 0.5, 0.5}, {0.5, nan, 0.5}, {0.5, 0.5, nan}}) {
    for (const RGB& F : {HLG_OOTF(E), HLG_OOTF_inverse(E), HLG_EOTF(E), HLG_EOTF_inverse(E)}) {
      EXPECT_TRUE(std::isnan(F.R));
      EXPECT_TRUE(std::isnan(F.G));
      EXPECT_TRUE(std::isnan(F.B));
    }
  }
}

// The OETF is unchanged and stays per channel: "hlg" as a transfer function
// is HLG_OETF / HLG_OETF_inverse, never the OOTF.
TEST(HLGEOTF, TheHlgTransferFunctionIsTheOETFAlone) {
  const TransferFunction hlg = TransferFunction::by_name("hlg").value();
  for (double v : {0.0, 0.1, 0.5, 0.75, 1.0}) {
    EXPECT_EQ(hlg.decode(v), HLG_OETF_inverse(v));
    EXPECT_EQ(hlg.encode(v), HLG_OETF(v));
  }
  // The EOTF of a saturated colour is not the per-channel curve.
  const RGB F = HLG_EOTF({0.75, 0.25, 0.1});
  EXPECT_GT(std::abs(F.R / 1000 - std::pow(HLG_OETF_inverse(0.75), 1.2)), 1e-3);
}

// --- validation -------------------------------------------------------------

TEST(HLGDisplayCheck, AcceptsValidDisplays) {
  for (const HLGDisplay& d : displays()) EXPECT_TRUE(check_HLG_display(d).ok()) << describe(d);
}

TEST(HLGDisplayCheck, RejectsInvalidDisplays) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const HLGDisplay& d : std::vector<HLGDisplay>{{0, 0, std::nullopt},
                                                     {-100, 0, std::nullopt},
                                                     {inf, 0, std::nullopt},
                                                     {nan, 0, std::nullopt},
                                                     {1000, -1, std::nullopt},
                                                     {1000, 1000, std::nullopt},
                                                     {1000, nan, std::nullopt},
                                                     {1000, 0, 0.0},
                                                     {1000, 0, -1.2},
                                                     {1000, 0, nan},
                                                     {1.0, 0, std::nullopt}}) {
    const Result<HLGDisplay> r = check_HLG_display(d);
    ASSERT_FALSE(r.ok()) << d.L_W << " " << d.L_B;
    EXPECT_NE(r.error().message.find("HLG"), std::string::npos) << r.error().message;
  }
}

}  // namespace
}  // namespace colourconv
