#include "colourconv/fb/image_difference.hpp"

#include <gtest/gtest.h>

#include "colourconv/fb/convert.hpp"

namespace colourconv::fb {
namespace {

Image grey_row(std::initializer_list<std::uint8_t> values) {
  Image image = *Image::make(values.size(), 1, formats::RGB888);
  std::size_t x = 0;
  for (std::uint8_t v : values) {
    std::byte* p = image.view().row(0) + 3 * x++;
    p[0] = p[1] = p[2] = std::byte{v};
  }
  return image;
}

// Header example: black and white are ΔE00 100 apart (L* 0 and 100).
TEST(ImageDifference, BlackAgainstWhiteIs100) {
  const Image a = grey_row({0, 255}), b = grey_row({0, 0});
  const DeltaEStatistics s = *delta_E_2000_statistics(a.view(), b.view());
  EXPECT_EQ(s.pixels, 2u);
  EXPECT_NEAR(s.mean, 50, 1e-9);
  EXPECT_NEAR(s.p95, 100, 1e-9);
  EXPECT_NEAR(s.max, 100, 1e-9);
  const DeltaEStatistics same = *delta_E_2000_statistics(a.view(), a.view());
  EXPECT_EQ(same.mean, 0);
  EXPECT_EQ(same.max, 0);
}

// The 95th percentile is the ⌈0.95·20⌉ = 19th smallest of 20 values.
TEST(ImageDifference, ThePercentileIsTheNearestRank) {
  const Image ref = grey_row({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  const Image one = grey_row({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 255});
  const Image two = grey_row({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 255, 255});
  EXPECT_EQ(delta_E_2000_statistics(ref.view(), one.view())->p95, 0);
  EXPECT_NEAR(delta_E_2000_statistics(ref.view(), two.view())->p95, 100, 1e-9);
}

// The test image is taken to the reference's format and space first.
TEST(ImageDifference, AnyFormatIsComparedAsRgb888) {
  const Image a = grey_row({10, 100, 200});
  Image b = *Image::make(3, 1, formats::RGBA8888);
  ASSERT_TRUE(convert(a.view(), b.view()));
  EXPECT_EQ(delta_E_2000_statistics(a.view(), b.view())->max, 0);
  const Image wide = grey_row({1, 2, 3, 4});
  Result<DeltaEStatistics> r = delta_E_2000_statistics(a.view(), wide.view());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message,
            "cannot compare a 3x1 image with a 4x1 one (expected the same size)");
}

}  // namespace
}  // namespace colourconv::fb
