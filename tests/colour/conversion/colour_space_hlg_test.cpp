// Tests for the colour space rec2100-hlg of colour/src/conversion/colour_space.cpp:
// an HLG signal decoded by the BT.2100 HLG EOTF (models/hlg.hpp) of a reference
// display into display light relative to its peak, on BT.2020 primaries.
//
// Expected values are identities (the named space against the library's own
// HLG_EOTF and rec2020-linear, round trips, greys on the 1-D curve) and one
// published colour: colour-science's eotf_BT2100_HLG_2 of (0.25, 0.50, 0.75)
// (test_itur_bt_2100.py, 8 decimals, in cd/m²).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "colourconv/conversion/colour_space.hpp"
#include "colourconv/conversion/transform.hpp"
#include "colourconv/models/hlg.hpp"
#include "colourconv/models/transfer.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

ColourSpace space(const std::string& name) {
  return colour_space_by_name(name).value();
}

Conversion plan(const std::string& from, const std::string& to) {
  return Conversion::make(space(from), space(to)).value();
}

std::vector<double> convert(const Conversion& c, const std::vector<double>& in) {
  const ConvertedColour out = c.apply(in);
  return {out.values[0], out.values[1], out.values[2]};
}

TEST(Rec2100HLGSpace, IsNamedAndListed) {
  const ColourSpace s = space("Rec2100-HLG");
  EXPECT_EQ(s.kind, SpaceKind::HLG);
  EXPECT_EQ(s.name, "rec2100-hlg");
  EXPECT_EQ(s.channels(), 3u);
  EXPECT_TRUE(s.over_rgb());
  EXPECT_EQ(s.hlg, HLGDisplay{});
  EXPECT_EQ(s.hlg.L_W, 1000);
  EXPECT_EQ(s.hlg.L_B, 0);
  // Its linear RGB is BT.2020's, display-referred.
  const RgbSpace rec2020 = rgb_space_by_name("rec2020-linear").value();
  EXPECT_EQ(s.rgb.red, rec2020.red);
  EXPECT_EQ(s.rgb.white, rec2020.white);
  EXPECT_TRUE(s.rgb.transfer.is_linear());
  const std::vector<std::string> names = colour_space_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "rec2100-hlg"), names.end());
  // Not an RGB space: no per-channel transfer function can carry the OOTF.
  EXPECT_FALSE(rgb_space_by_name("rec2100-hlg").ok());
}

TEST(Rec2100HLGSpace, OtherDisplaysByName) {
  const ColourSpace bright = space("rec2100-hlg:2000");
  EXPECT_EQ(bright.hlg.L_W, 2000);
  EXPECT_EQ(bright.hlg.L_B, 0);
  EXPECT_EQ(bright.name, "rec2100-hlg:2000");
  const ColourSpace lifted = space("rec2100-hlg:1000,0.005");
  EXPECT_EQ(lifted.hlg.L_W, 1000);
  EXPECT_EQ(lifted.hlg.L_B, 0.005);
  for (const char* bad :
       {"rec2100-hlg:", "rec2100-hlg:abc", "rec2100-hlg:0", "rec2100-hlg:-5", "rec2100-hlg:1000,",
        "rec2100-hlg:1000,2000", "rec2100-hlg:1000,0,1", "rec2100-hlg:1"}) {
    const Result<ColourSpace> r = colour_space_by_name(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message.find(bad), std::string::npos) << r.error().message;
  }
  EXPECT_FALSE(colour_space_by_name("rec2100-hlgx").ok());
}

// The space is the library's HLG_EOTF divided by L_W, in BT.2020 linear RGB.
TEST(Rec2100HLGSpace, IsTheEOTFRelativeToThePeak) {
  for (const char* name : {"rec2100-hlg", "rec2100-hlg:2000", "rec2100-hlg:600,0.05"}) {
    const ColourSpace s = space(name);
    const Conversion to_linear = plan(name, "rec2020-linear");
    for (const std::vector<double>& signal :
         {std::vector<double>{0.25, 0.5, 0.75}, std::vector<double>{1, 0, 0},
          std::vector<double>{0.9, 0.9, 0.1}, std::vector<double>{0, 0, 0}}) {
      const RGB F = HLG_EOTF({signal[0], signal[1], signal[2]}, s.hlg);
      const std::vector<double> linear = convert(to_linear, signal);
      EXPECT_NEAR(linear[0], F.R / s.hlg.L_W, kDoubleRounding) << name;
      EXPECT_NEAR(linear[1], F.G / s.hlg.L_W, kDoubleRounding) << name;
      EXPECT_NEAR(linear[2], F.B / s.hlg.L_W, kDoubleRounding) << name;
    }
  }
}

// colour-science eotf_BT2100_HLG_2((0.25, 0.50, 0.75)) in cd/m², through the
// named space: 1000 × its rec2020-linear values.
TEST(Rec2100HLGSpace, MatchesColourSciencesEOTFOfAColour) {
  const std::vector<double> linear =
      convert(plan("rec2100-hlg", "rec2020-linear"), std::vector<double>{0.25, 0.50, 0.75});
  EXPECT_NEAR(1000 * linear[0], 12.49759413, test::kQuoted8Decimals);
  EXPECT_NEAR(1000 * linear[1], 49.99037650, test::kQuoted8Decimals);
  EXPECT_NEAR(1000 * linear[2], 158.94693786, test::kQuoted8Decimals);
}

// Greys sit on the D65 white with Y = OETF⁻¹(E′)^γ (the OOTF of a grey is
// the 1-D curve; hlg.hpp), and the signal of scene peak white is Y = 1.
TEST(Rec2100HLGSpace, GreysAreD65OnTheOneDimensionalCurve) {
  const Conversion to_xyy = plan("rec2100-hlg", "xyy");
  for (int i = 1; i <= 100; ++i) {
    const double v = i / 100.0;
    const std::vector<double> c = convert(to_xyy, std::vector<double>{v, v, v});
    EXPECT_NEAR(c[0], 0.3127, kDoubleRounding) << v;
    EXPECT_NEAR(c[1], 0.3290, kDoubleRounding) << v;
    EXPECT_NEAR(c[2], std::pow(HLG_OETF_inverse(v), 1.2), kDoubleRounding) << v;
  }
  const double peak = HLG_OETF(1.0);
  EXPECT_NEAR(convert(to_xyy, std::vector<double>{peak, peak, peak})[2], 1, kDoubleRounding);
  const ConvertedColour black = plan("rec2100-hlg", "xyz").apply(std::vector<double>{0, 0, 0});
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(black.values[k], 0.0);
}

// With L_B > 0 the black signal shows L_B: Y = L_B / L_W.
TEST(Rec2100HLGSpace, ALiftedBlackShowsLB) {
  const ConvertedColour black =
      plan("rec2100-hlg:1000,0.005", "xyz").apply(std::vector<double>{0, 0, 0});
  EXPECT_NEAR(black.values[1], 0.005 / 1000, kDoubleRounding);
}

// kRoundTripDouble's bound: round trips over a dense signal grid, for the reference
// display and two others, through XYZ, Lab, another RGB space and another HLG
// display, measured in XYZ as for every other pair (colour_space_test.cpp).
// In the signal itself the bound holds where every component is ≥ 1/16:
// toward 0 the OETF's √(3E) has an unbounded slope, so a rounding of 1e-17
// in a zero component's light (from the 3×3 products) is ~1e-8 of signal.
TEST(Rec2100HLGSpace, RoundTripsWithinOneBillionth) {
  double worst_xyz = 0, worst_signal = 0;
  std::string worst_case;
  for (const char* name : {"rec2100-hlg", "rec2100-hlg:2000", "rec2100-hlg:400,0.01"}) {
    const Conversion to_xyz = plan(name, "xyz");
    for (const char* other : {"xyz", "lab", "display-p3-linear", "rec2100-hlg:4000"}) {
      const Conversion there = plan(name, other), back = plan(other, name);
      constexpr int n = 16;
      for (int r = 0; r <= n; ++r)
        for (int g = 0; g <= n; ++g)
          for (int b = 0; b <= n; ++b) {
            const std::vector<double> in{double(r) / n, double(g) / n, double(b) / n};
            const std::vector<double> out = convert(back, convert(there, in));
            const XYZ x0 = to_xyz.to_hub(in), x1 = to_xyz.to_hub(out);
            const double e =
                std::max({std::abs(x0.X - x1.X), std::abs(x0.Y - x1.Y), std::abs(x0.Z - x1.Z)});
            if (e > worst_xyz) worst_xyz = e, worst_case = std::string(name) + " <-> " + other;
            if (std::min({r, g, b}) >= 1)
              for (std::size_t k = 0; k < 3; ++k)
                worst_signal = std::max(worst_signal, std::abs(out[k] - in[k]));
          }
    }
  }
  std::printf("rec2100-hlg: largest round-trip error in XYZ %.3g (%s), in the signal %.3g\n",
              worst_xyz, worst_case.c_str(), worst_signal);
  EXPECT_LE(worst_xyz, test::kRoundTripDouble) << worst_case;
  EXPECT_LE(worst_signal, test::kRoundTripDouble);
}

// A colour outside BT.2020 is converted and flagged, and the gamut-mapping
// hook (apply == from_linear_RGB ∘ to_linear_RGB) holds bit for bit.
TEST(Rec2100HLGSpace, OutOfGamutAndTheLinearRGBHalves) {
  const Conversion c = plan("xyz", "rec2100-hlg");
  const ConvertedColour outside = c.apply(std::vector<double>{0.1, 0.5, 1.5});
  EXPECT_TRUE(outside.out_of_gamut);
  const ConvertedColour inside = plan("srgb", "rec2100-hlg").apply(std::vector<double>{1, 0, 0});
  EXPECT_FALSE(inside.out_of_gamut);
  // BT.2020 red at full drive is inside the display's linear cube but needs
  // scene light 0.2627^((1 − γ)/γ) > 1 (the inverse OOTF of Y_D = 0.2627):
  // a signal above 1, flagged.
  const ConvertedColour red =
      plan("rec2020-linear", "rec2100-hlg").apply(std::vector<double>{1, 0, 0});
  EXPECT_TRUE(red.out_of_gamut);
  EXPECT_NEAR(red.values[0], HLG_OETF(std::pow(0.2627, (1 - 1.2) / 1.2)), 1e-12);
  EXPECT_GT(red.values[0], 1);
  for (const std::vector<double>& in :
       {std::vector<double>{0.1, 0.5, 1.5}, std::vector<double>{0.2, 0.3, 0.4}}) {
    const ConvertedColour a = c.apply(in);
    const ConvertedColour b = c.from_linear_RGB(c.to_linear_RGB(in));
    EXPECT_EQ(a.values, b.values);
    EXPECT_EQ(a.out_of_gamut, b.out_of_gamut);
  }
}

// Never implicit: rec2020 and a custom space with the "hlg" transfer decode
// per channel (the OETF⁻¹ alone); only rec2100-hlg applies the OOTF.
TEST(Rec2100HLGSpace, TheOOTFIsAppliedOnlyByName) {
  const std::vector<double> signal{0.75, 0.25, 0.1};
  const std::vector<double> per_channel =
      convert(plan("rgb:0.708,0.292,0.170,0.797,0.131,0.046,D65,hlg", "rec2020-linear"), signal);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(per_channel[k], HLG_OETF_inverse(signal[k]), kDoubleRounding);
  const std::vector<double> display = convert(plan("rec2100-hlg", "rec2020-linear"), signal);
  EXPECT_GT(std::abs(display[0] - per_channel[0]), 1e-3);
}

// Transform::make falls back to the per-pixel double Conversion for the
// space, in both directions, for every sample type.
TEST(Rec2100HLGSpace, TransformRunsThePerPixelDoublePath) {
  for (const auto& [from, to] : {std::pair{"rec2100-hlg", "srgb"}, std::pair{"srgb", "rec2100-hlg"},
                                 std::pair{"rec2100-hlg", "xyz"}, std::pair{"rec2100-hlg", "lab"},
                                 std::pair{"rec2020", "rec2100-hlg"}}) {
    const Result<Transform> t = Transform::make(space(from), space(to));
    ASSERT_TRUE(t.ok()) << from << " -> " << to;
    EXPECT_FALSE(t->compiled()) << from << " -> " << to;
    const Conversion c = plan(from, to);
    const std::vector<float> in{0.25f, 0.5f, 0.75f, 1, 0, 0, 0.1f, 0.9f, 0.4f};
    std::vector<float> out(in.size());
    t->apply(std::span<const float>(in), std::span<float>(out));
    for (std::size_t p = 0; p < 3; ++p) {
      const ConvertedColour r =
          c.apply(std::vector<double>{in[3 * p], in[3 * p + 1], in[3 * p + 2]});
      for (std::size_t k = 0; k < 3; ++k)
        EXPECT_EQ(out[3 * p + k], static_cast<float>(r.values[k])) << from << " -> " << to;
    }
    const std::vector<std::uint8_t> in8{64, 128, 191, 255, 0, 0};
    std::vector<std::uint8_t> out8(in8.size());
    t->apply(std::span<const std::uint8_t>(in8), std::span<std::uint8_t>(out8));
    for (std::size_t p = 0; p < 2; ++p) {
      const ConvertedColour r = c.apply(
          std::vector<double>{in8[3 * p] / 255.0, in8[3 * p + 1] / 255.0, in8[3 * p + 2] / 255.0});
      for (std::size_t k = 0; k < 3; ++k) {
        const double v = std::clamp(r.values[k], 0.0, 1.0);
        EXPECT_EQ(out8[3 * p + k], static_cast<std::uint8_t>(std::lround(v * 255)))
            << from << " -> " << to;
      }
    }
  }
}

}  // namespace
}  // namespace colourconv
