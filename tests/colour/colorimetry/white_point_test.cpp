// Tests for colour/src/colorimetry/white_point.cpp: whites by name for an
// observer, and the same by the built-in observer's field size. Reference
// values: data/whitepoints.csv (CIE 15:2004 Table T.3, 5 decimals) and the
// RGB standards' D65 and D50 (white_point.hpp).
#include "colourconv/colorimetry/white_point.hpp"

#include <gtest/gtest.h>

#include "tolerances.hpp"

namespace colourconv {
namespace {

void expect_same(const Result<xy>& a, const Result<xy>& b, const char* name) {
  ASSERT_EQ(a.ok(), b.ok()) << name;
  if (!a.ok()) {
    EXPECT_EQ(a.error().message, b.error().message) << name;
    return;
  }
  EXPECT_EQ(a->x, b->x) << name;
  EXPECT_EQ(a->y, b->y) << name;
}

TEST(WhitePointByName, TheRgbStandardsD65AndD50WithThe1931Observer) {
  const Result<xy> d65 = white_point_by_name("D65", 2);
  ASSERT_TRUE(d65.ok());
  EXPECT_EQ(d65->x, kD65_RGB.x);
  EXPECT_EQ(d65->y, kD65_RGB.y);
  const Result<xy> d50 = white_point_by_name("d50", 2);
  ASSERT_TRUE(d50.ok());
  EXPECT_EQ(d50->x, kD50_RGB.x);
  EXPECT_EQ(d50->y, kD50_RGB.y);
}

// The header's example: CIE 15:2004 Table T.3 gives D65 10° as 0.31381, 0.33098.
TEST(WhitePointByName, TheTabulatedWhiteWithThe1964Observer) {
  const Result<xy> w = white_point_by_name("D65", 10);
  ASSERT_TRUE(w.ok());
  EXPECT_NEAR(w->x, 0.31381, test::kTable5Decimals);
  EXPECT_NEAR(w->y, 0.33098, test::kTable5Decimals);
}

// By field size or by the observer itself, every kind of name gives the same
// white or the same error: x,y, tabulated whites, whites integrated from an
// illuminant's spectrum (F1, daylight, Planckian), bad names and bad x,y.
TEST(WhitePointByName, ByFieldSizeIsTheSameAsByObserver) {
  for (const char* name :
       {"0.3127,0.3290", "D65", "d50", "A", "C", "D55", "D75", "E", "F2", "F1", "F12",
        "daylight:5000", "planck:3000", "2856K", "nonsense", "0.5,0.6", "1,x"}) {
    expect_same(white_point_by_name(name, 2), white_point_by_name(name, cie1931_2deg()), name);
    expect_same(white_point_by_name(name, 10), white_point_by_name(name, cie1964_10deg()), name);
  }
}

TEST(WhitePointByName, AFieldSizeWithNoBuiltInObserverIsAnError) {
  for (int degrees : {0, 1, 4, 11}) {
    const Result<xy> w = white_point_by_name("D65", degrees);
    ASSERT_FALSE(w.ok()) << degrees;
    EXPECT_NE(w.error().message.find("expected 2 or 10"), std::string::npos) << w.error().message;
  }
}

}  // namespace
}  // namespace colourconv
