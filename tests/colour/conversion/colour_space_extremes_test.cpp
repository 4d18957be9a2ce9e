// ConvertedColour's rule for NaN, ±Inf and overflow (colour_space.hpp), over
// every pair of spaces colour_space_names() lists: each value of a colour
// NaN, ±Inf, ±1e308, the smallest subnormal or an ordinary number in turn.
// The result is either every value finite, or no colour (every value NaN,
// `undefined` set, the other flags false) — and it is no colour whenever an
// input is not finite. The asan preset runs this under UBSan, which also
// traps a NaN or huge value cast to an integer anywhere on the way.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "colourconv/conversion/colour_space.hpp"

namespace colourconv {
namespace {

TEST(ConversionExtremes, EveryPairGivesAColourOrNone) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> specials = {nan, inf, -inf, 1e308, -1e308, 5e-324, 0.0, 0.4, -0.3};
  std::size_t colours = 0, none = 0;
  for (const std::string& a : colour_space_names()) {
    const ColourSpace from = colour_space_by_name(a).value();
    for (const std::string& b : colour_space_names()) {
      const ColourSpace to = colour_space_by_name(b).value();
      const Conversion plan = Conversion::make(from, to).value();
      const std::size_t n = from.channels(), m = to.channels();
      // Each channel through every special value, the others ordinary.
      for (std::size_t channel = 0; channel < n; ++channel)
        for (const double special : specials) {
          std::vector<double> in(n, 0.5);
          in[channel] = special;
          const ConvertedColour out = plan.apply(in);
          bool finite = true;
          for (std::size_t i = 0; i < m; ++i) finite = finite && std::isfinite(out.values[i]);
          SCOPED_TRACE(a + " -> " + b + ", channel " + std::to_string(channel) + " = " +
                       std::to_string(special));
          if (!std::isfinite(special)) {
            EXPECT_TRUE(out.undefined);
          }
          if (out.undefined) {
            ++none;
            for (std::size_t i = 0; i < m; ++i) EXPECT_TRUE(std::isnan(out.values[i])) << i;
            EXPECT_FALSE(out.out_of_gamut || out.ink_limited || out.colour_changed);
          } else {
            ++colours;
            EXPECT_TRUE(finite);
          }
        }
    }
  }
  std::printf("%zu colours, %zu none\n", colours, none);
  EXPECT_GT(colours, 0u);
  EXPECT_GT(none, 0u);
}

// The cases that gave inf, nan or a wrong hex code: 1e308 in sRGB decodes
// past the largest double.
TEST(ConversionExtremes, AnOverflowIsNoColour) {
  const Conversion to_lab =
      Conversion::make(colour_space_by_name("srgb").value(), colour_space_by_name("lab").value())
          .value();
  EXPECT_TRUE(to_lab.apply(std::vector<double>{1e308, 0, 0}).undefined);
  EXPECT_FALSE(to_lab.apply(std::vector<double>{2, 0, 0}).undefined);  // outside, but a colour
  const Conversion to_hex =
      Conversion::make(colour_space_by_name("srgb").value(), colour_space_by_name("hex").value())
          .value();
  EXPECT_TRUE(to_hex.apply(std::vector<double>{1e308, 0, 0}).undefined);
}

// CIELAB and CIELUV divide by the white's X, Y and Z.
TEST(ConversionExtremes, AWhiteWithoutPositiveXYZIsRefused) {
  const ColourSpace xyz = colour_space_by_name("xyz").value(),
                    lab = colour_space_by_name("lab").value();
  for (const xy w : {xy{0, 1}, xy{0.5, 0.5}, xy{-0.1, 0.3}, xy{0.3, 0},
                     xy{std::numeric_limits<double>::quiet_NaN(), 0.3}}) {
    ConversionOptions o;
    o.white = w;
    const Result<Conversion> plan = Conversion::make(xyz, lab, o);
    ASSERT_FALSE(plan) << w.x << ", " << w.y;
    EXPECT_NE(plan.error().message.find("x > 0, y > 0 and x + y < 1"), std::string::npos);
  }
  ConversionOptions d50;
  d50.white = {0.3457, 0.3585};
  EXPECT_TRUE(Conversion::make(xyz, lab, d50));
}

}  // namespace
}  // namespace colourconv
