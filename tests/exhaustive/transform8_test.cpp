// Every 8-bit colour (2²⁴) through the 8-bit RGB → RGB path, for sRGB's
// piecewise curve into and out of Adobe RGB's 563/256 power, Display P3's
// sRGB curve and Rec.2020's pure 2.4 power, whose infinite slope at black is
// the hardest case for a float path: Transform::apply must give exactly
// round(255·v) of the double-precision Conversion (transform.hpp), and the
// Highway kernel on every SIMD target this machine runs, Highway's fallback
// included, must write the same bytes for RGB888 and for RGBA8888 with its
// alpha passed through. Label `slow`: about a minute in a release build.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "colourconv/conversion/transform.hpp"
#include "detail/transform_kernels.hpp"

namespace colourconv::fb::detail {
namespace {

// round(255·v) clamped, as transform.hpp defines the integer outputs.
int expected_code(double v) {
  if (!(v > 0)) return 0;
  if (v >= 1) return 255;
  return static_cast<int>(std::lround(v * 255));
}

class EveryEightBitColour : public testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(EveryEightBitColour, IsCorrectlyRoundedOnEveryTarget) {
  const auto& [from, to] = GetParam();
  const Transform t =
      Transform::make(colour_space_by_name(from).value(), colour_space_by_name(to).value()).value();
  ASSERT_NE(t.eight_bit_plan().thresholds, nullptr);
  const std::size_t n = std::size_t{1} << 24;
  std::vector<std::uint8_t> rgb(3 * n), rgba(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t c[3] = {static_cast<std::uint8_t>(i >> 16),
                               static_cast<std::uint8_t>(i >> 8), static_cast<std::uint8_t>(i)};
    for (int k = 0; k < 3; ++k) rgb[3 * i + k] = rgba[4 * i + k] = c[k];
    rgba[4 * i + 3] = static_cast<std::uint8_t>(i * 37 + 11);  // visits every alpha
  }

  // Transform::apply against the double path.
  std::vector<std::uint8_t> want(3 * n);
  t.apply(std::span<const std::uint8_t>(rgb), std::span<std::uint8_t>(want));
  std::size_t differ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v[3] = {rgb[3 * i] / 255.0, rgb[3 * i + 1] / 255.0, rgb[3 * i + 2] / 255.0};
    const ConvertedColour ref = t.conversion().apply(std::span<const double>(v, 3));
    for (std::size_t c = 0; c < 3; ++c) {
      const int code = expected_code(ref.values[c]);
      if (want[3 * i + c] != code && ++differ <= 5)
        ADD_FAILURE() << "(" << int(rgb[3 * i]) << ", " << int(rgb[3 * i + 1]) << ", "
                      << int(rgb[3 * i + 2]) << ") channel " << c << " gave "
                      << int(want[3 * i + c]) << ", want " << code << " (255·v "
                      << 255 * ref.values[c] << ")";
    }
  }
  // How many colours the float path leaves to the double one, by the plan's
  // own arithmetic (Transform::EightBitPlan): the speed depends on it staying
  // rare. 6.0·10⁻⁴ is the most of these pairs (Rec.2020 → sRGB).
  const Transform::EightBitPlan plan = t.eight_bit_plan();
  std::size_t fallbacks = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float x[3] = {plan.decode[rgb[3 * i]], plan.decode[rgb[3 * i + 1]],
                        plan.decode[rgb[3 * i + 2]]};
    bool near = false;
    for (std::size_t c = 0; c < 3; ++c) {
      const float* m = plan.matrix + 3 * c;
      const float* e = plan.noise + 3 * c;
      const float v = (m[0] * x[0] + m[1] * x[1]) + m[2] * x[2];
      const float noise = (e[0] * x[0] + e[1] * x[1]) + e[2] * x[2];
      near = plan.thresholds->decide(std::clamp(v, 0.0f, 1.0f), noise).near || near;
    }
    fallbacks += near;
  }
  std::printf(
      "%s → %s: %zu of %zu samples differ from round(255·v); %zu threshold cells; "
      "%zu colours (%.2g) by the double path\n",
      from.c_str(), to.c_str(), differ, 3 * n, plan.thresholds->cell_count(), fallbacks,
      static_cast<double>(fallbacks) / static_cast<double>(n));
  EXPECT_EQ(differ, 0u);
  EXPECT_LT(fallbacks, n / 1000);

  // The kernel on every target.
  std::vector<std::uint8_t> got3(3 * n), got4(4 * n);
  for (const SimdTarget& target : available_simd_targets()) {
    SCOPED_TRACE(target.name);
    const auto rgb888 = find_transform8_path(formats::RGB888, formats::RGB888, t, target);
    const auto rgba8888 = find_transform8_path(formats::RGBA8888, formats::RGBA8888, t, target);
    ASSERT_TRUE(rgb888 && rgba8888);
    rgb888->kernel(t, reinterpret_cast<const std::byte*>(rgb.data()),
                   reinterpret_cast<std::byte*>(got3.data()), n, rgb888->params);
    rgba8888->kernel(t, reinterpret_cast<const std::byte*>(rgba.data()),
                     reinterpret_cast<std::byte*>(got4.data()), n, rgba8888->params);
    std::size_t differ3 = 0, differ4 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) {
        differ3 += got3[3 * i + c] != want[3 * i + c];
        differ4 += got4[4 * i + c] != want[3 * i + c];
      }
      differ4 += got4[4 * i + 3] != rgba[4 * i + 3];
    }
    EXPECT_EQ(differ3, 0u);
    EXPECT_EQ(differ4, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Pairs, EveryEightBitColour,
    testing::Values(std::pair<std::string, std::string>{"srgb", "adobe-rgb"},
                    std::pair<std::string, std::string>{"adobe-rgb", "srgb"},
                    std::pair<std::string, std::string>{"srgb", "display-p3"},
                    std::pair<std::string, std::string>{"display-p3", "srgb"},
                    std::pair<std::string, std::string>{"srgb", "rec2020"},
                    std::pair<std::string, std::string>{"rec2020", "srgb"}),
    [](const testing::TestParamInfo<std::pair<std::string, std::string>>& info) {
      std::string name = info.param.first + "_to_" + info.param.second;
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

}  // namespace
}  // namespace colourconv::fb::detail
