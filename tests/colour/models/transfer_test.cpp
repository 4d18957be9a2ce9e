// Tests for colour/src/models/transfer.cpp. First the sRGB transfer function, IEC
// 61966-2-1:1999 (formulas in transfer.hpp:
// V = 12.92 L for L ≤ 0.0031308, else 1.055 L^(1/2.4) − 0.055; L = V/12.92
// for V ≤ 0.04045, else ((V + 0.055)/1.055)^2.4; negatives mirrored).
#include "colourconv/models/transfer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>

#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

constexpr double kLinearBreak = 0.0031308;
constexpr double kEncodedBreak = 0.04045;

// colour-science eotf_inverse_sRGB(0.18) = 0.4613561... (constants.md §6).
TEST(SRGBTransfer, EncodesMidGreyAsColourScienceDoes) {
  EXPECT_NEAR(sRGB_encode(0.18), 0.4613561, test::kTruncated7Decimals);
}

TEST(SRGBTransfer, BlackIsExact) {
  EXPECT_EQ(sRGB_encode(0.0), 0.0);
  EXPECT_EQ(sRGB_decode(0.0), 0.0);
}

// L(1) = ((1 + 0.055)/1.055)^2.4 = 1 and V(1) = 1.055 − 0.055 = 1: white is
// exact both ways (so a perfect reflector is exactly sRGB (1, 1, 1)).
TEST(SRGBTransfer, WhiteIsExact) {
  EXPECT_EQ(sRGB_decode(1.0), 1.0);
  EXPECT_EQ(sRGB_encode(1.0), 1.0)
      << "sRGB_encode(1) = " << std::setprecision(17) << sRGB_encode(1.0);
}

TEST(SRGBTransfer, LinearSegmentIsSlope12_92) {
  for (double L : {1e-6, 1e-4, 0.001, 0.003})
    EXPECT_NEAR(sRGB_encode(L), 12.92 * L, kDoubleRounding);
  for (double V : {1e-5, 0.01, 0.02, 0.04}) EXPECT_NEAR(sRGB_decode(V), V / 12.92, kDoubleRounding);
}

// Away from the break points the two functions are inverses to rounding.
TEST(SRGBTransfer, DecodeOfEncodeRoundTrips) {
  for (int i = 0; i <= 2000; ++i) {
    const double L = i / 2000.0;
    if (std::abs(L - kLinearBreak) < 1e-4) continue;  // see the break-point test
    EXPECT_NEAR(sRGB_decode(sRGB_encode(L)), L, kDoubleRounding) << L;
  }
}

// Every 8-bit code value.
TEST(SRGBTransfer, EncodeOfDecodeRoundTripsForAll256Codes) {
  for (int code = 0; code <= 255; ++code) {
    const double V = code / 255.0;
    EXPECT_NEAR(sRGB_encode(sRGB_decode(V)), V, kDoubleRounding) << code;
  }
}

// The rounded IEC constants make the branches miss each other by a few 1e-8
// at the break points; nowhere more.
TEST(SRGBTransfer, IsContinuousAtTheBreakPointsToTheIECRounding) {
  const double below_L = kLinearBreak, above_L = std::nextafter(kLinearBreak, 1.0);
  EXPECT_NEAR(sRGB_encode(below_L), sRGB_encode(above_L), test::kSRGBBranchMismatch);
  const double below_V = kEncodedBreak, above_V = std::nextafter(kEncodedBreak, 1.0);
  EXPECT_NEAR(sRGB_decode(below_V), sRGB_decode(above_V), test::kSRGBBranchMismatch);
  // Round trips across the linear break point stay within that mismatch.
  for (double L = kLinearBreak - 1e-4; L <= kLinearBreak + 1e-4; L += 1e-7)
    EXPECT_NEAR(sRGB_decode(sRGB_encode(L)), L, test::kSRGBBranchMismatch) << L;
}

// transfer.hpp: V(−L) = −V(L), and likewise for decoding.
TEST(SRGBTransfer, NegativesAreMirrored) {
  for (double x : {1e-5, 0.002, 0.0031308, 0.04045, 0.18, 0.5, 1.0, 1.5}) {
    EXPECT_EQ(sRGB_encode(-x), -sRGB_encode(x)) << x;
    EXPECT_EQ(sRGB_decode(-x), -sRGB_decode(x)) << x;
  }
}

TEST(SRGBTransfer, IsIncreasingAwayFromTheBreakPoint) {
  double previous = sRGB_encode(0);
  for (int i = 1; i <= 1000; ++i) {
    const double L = i / 1000.0;
    const double V = sRGB_encode(L);
    EXPECT_GT(V, previous) << L;
    previous = V;
  }
}

// The other transfer functions (transfer.hpp). Worked examples from the
// colour-science docstrings of colour/models/rgb/transfer_functions,
// which print 7 decimals and stop ("…").
TEST(TransferFunctions, ColourScienceExamples) {
  EXPECT_NEAR(rec709_OETF(0.18), 0.4090077, test::kTruncated7Decimals);
  EXPECT_NEAR(BT1886_decode(0.409007728864150), 0.1169918, test::kTruncated7Decimals);
  // oetf_inverse_BT2020(0.705515089922121) = 0.4999999… is computed with
  // colour-science's default 10-bit constants α = 1.099, β = 0.018 — BT.709's
  // — so it is checked on rec709_OETF_inverse; our rec2020 uses the precise
  // α, β and differs from it by about 1e-4 there.
  EXPECT_NEAR(rec709_OETF_inverse(0.705515089922121), 0.4999999, test::kTruncated7Decimals);
  EXPECT_NEAR(rec2020_OETF_inverse(0.705515089922121), 0.5, 2e-4);
  EXPECT_NEAR(ProPhoto_encode(0.18), 0.3857114, test::kTruncated7Decimals);
  // eotf_inverse_ST2084(100 cd/m²) = 0.5080784…; here 1.0 = 10000 cd/m².
  EXPECT_NEAR(PQ_encode(100.0 / 10000.0), 0.5080784, test::kTruncated7Decimals);
  // eotf_ST2084(0.508078421517399) = 100.0000000… cd/m².
  EXPECT_NEAR(PQ_decode(0.508078421517399) * 10000, 100.0, 1e-6);
  // oetf_HLG_BT2100(0.18/12) = 0.2121320…, and its inverse 0.0149999….
  EXPECT_NEAR(HLG_OETF(0.18 / 12), 0.2121320, test::kTruncated7Decimals);
  EXPECT_NEAR(HLG_OETF_inverse(0.212132034355964), 0.0149999, test::kTruncated7Decimals);
}

// Values the formulas give exactly by construction.
TEST(TransferFunctions, EndPoints) {
  for (const char* name :
       {"srgb", "bt1886", "adobe-rgb", "prophoto", "lstar", "linear", "gamma:2.2"}) {
    const TransferFunction t = TransferFunction::by_name(name).value();
    EXPECT_EQ(t.encode(0), 0) << name;
    EXPECT_NEAR(t.encode(1), 1, kDoubleRounding) << name;
    EXPECT_NEAR(t.decode(1), 1, kDoubleRounding) << name;
  }
  // Rec.709/2020 OETFs: α·1^0.45 − (α − 1) = 1.
  EXPECT_NEAR(rec709_OETF(1), 1, kDoubleRounding);
  EXPECT_NEAR(rec2020_OETF(1), 1, kDoubleRounding);
  // PQ: 1.0 (10000 cd/m²) encodes to 1; 0 to c1^m2 ≈ 7.3e-7, the code of black.
  EXPECT_NEAR(PQ_encode(1), 1, kDoubleRounding);
  EXPECT_NEAR(PQ_decode(PQ_encode(0)), 0, kDoubleRounding);
  // HLG: E = 1/12 is the segment joint at E' = 0.5, and E = 1 encodes to 1
  // (a ln(12 − b) + c = 1 by the choice of b and c).
  EXPECT_NEAR(HLG_OETF(1.0 / 12), 0.5, kDoubleRounding);
  EXPECT_NEAR(HLG_OETF(1), 1, 1e-8);  // a is given to 8 decimals
}

// decode(encode(x)) = x over a dense grid, negatives included (mirrored).
TEST(TransferFunctions, DecodeInvertsEncode) {
  for (const std::string& name : TransferFunction::names()) {
    const TransferFunction t =
        TransferFunction::by_name(name == "gamma:G" ? "gamma:2.6" : name).value();
    double worst = 0;
    for (int i = -1000; i <= 1000; ++i) {
      const double x = i / 1000.0;
      worst = std::max(worst, std::abs(t.decode(t.encode(x)) - x));
    }
    EXPECT_LE(worst, kDoubleRounding) << name;
  }
}

// The segments of each piecewise function meet (continuity at the break).
TEST(TransferFunctions, PiecewiseSegmentsMeet) {
  constexpr double h = 1e-12;
  EXPECT_NEAR(ProPhoto_encode(1.0 / 512 - h), ProPhoto_encode(1.0 / 512), 1e-9);
  // BT.2020's precise α, β make its segments meet to double precision;
  // BT.709's rounded 1.099, 0.018 leave a gap of 2.4e-4 (documented).
  EXPECT_NEAR(rec2020_OETF(0.018053968510807 - h), rec2020_OETF(0.018053968510807), 1e-9);
  EXPECT_GT(rec709_OETF(0.018) - 4.5 * 0.018, 0);
  EXPECT_LT(rec709_OETF(0.018) - 4.5 * 0.018, 3e-4);
  EXPECT_NEAR(HLG_OETF(1.0 / 12 - h), HLG_OETF(1.0 / 12), 1e-9);
  EXPECT_NEAR(Lstar_encode(216.0 / 24389 - h), Lstar_encode(216.0 / 24389), 1e-9);
}

// L* as a transfer function is CIELAB's lightness over 100.
TEST(TransferFunctions, LstarIsCielabLightness) {
  // Y = 0.18: L* = 116·0.18^(1/3) − 16.
  EXPECT_NEAR(Lstar_encode(0.18), (116 * std::cbrt(0.18) - 16) / 100, kDoubleRounding);
  // Below the break the linear segment κY/100 (κ = 24389/27).
  EXPECT_NEAR(Lstar_encode(0.001), 24389.0 / 27 * 0.001 / 100, kDoubleRounding);
}

TEST(TransferFunctions, ByName) {
  EXPECT_EQ(TransferFunction::by_name("sRGB")->kind(), TransferKind::sRGB);
  EXPECT_EQ(TransferFunction::by_name("gamma:2.2")->gamma(), 2.2);
  EXPECT_EQ(TransferFunction::by_name("1.8")->gamma(), 1.8);
  EXPECT_EQ(TransferFunction::by_name("PQ")->name(), "pq");
  for (const char* bad : {"gamma:0", "gamma:-2", "gamma:abc", "srgbx", "", "gamma:nan", "50"}) {
    EXPECT_FALSE(TransferFunction::by_name(bad).ok()) << bad;
  }
  // Every listed name is accepted and names itself back.
  for (const std::string& name : TransferFunction::names()) {
    if (name == "gamma:G") continue;
    EXPECT_EQ(TransferFunction::by_name(name)->name(), name);
  }
}

}  // namespace
}  // namespace colourconv
