// The low-pass CIEDE2000 quality figure (dither_quality.hpp).
#include "colourconv/fb/dither_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include "colourconv/fb/convert.hpp"
#include "colourconv/models/transfer.hpp"

namespace colourconv::fb {
namespace {

Image flat_rgb888(std::size_t w, std::size_t h, std::uint8_t v) {
  Image image = *Image::make(w, h, formats::RGB888);
  for (std::size_t y = 0; y < h; ++y) std::memset(image.view().row(y), v, 3 * w);
  return image;
}

// A flat grey as RGB32F, `value` in every channel.
Image flat_float(std::size_t w, std::size_t h, float value, const RgbSpace& space) {
  Image image = *Image::make(w, h, formats::RGB32F);
  image.set_space(space);
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t i = 0; i < 3 * w; ++i)
      std::memcpy(image.view().row(y) + sizeof(float) * i, &value, sizeof(float));
  return image;
}

// Black and white pixels alternating in both directions, (0, 0) black.
Image checkerboard(std::size_t w, std::size_t h) {
  Image image = *Image::make(w, h, formats::RGB888);
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x)
      std::memset(image.view().row(y) + 3 * x, (x + y) % 2 ? 255 : 0, 3);
  return image;
}

double quality(const Image& a, const Image& b, double sigma) {
  const Result<DitherQuality> q = dither_quality(a.view(), b.view(), sigma);
  EXPECT_TRUE(q) << (q ? "" : q.error().message);
  if (!q) return std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(q->sigma_pixels, sigma);
  return q->mean_delta_E00;
}

// Header example: flat white against flat black is ΔE00 100 at any sigma
// (L* 100 against L* 0; a flat image is unchanged by the blur).
TEST(DitherQuality, HeaderExampleWhiteAgainstBlackIs100) {
  const Image white = flat_rgb888(4, 4, 255), black = flat_rgb888(4, 4, 0);
  for (double sigma : {0.3, 1.0, 3.0, 20.0}) EXPECT_NEAR(quality(white, black, sigma), 100, 1e-6);
}

TEST(DitherQuality, IdenticalImagesScoreZero) {
  Image gradient = *Image::make(37, 23, formats::RGB888);
  for (std::size_t y = 0; y < 23; ++y)
    for (std::size_t x = 0; x < 37; ++x) {
      std::byte* p = gradient.view().row(y) + 3 * x;
      p[0] = std::byte(7 * x), p[1] = std::byte(11 * y), p[2] = std::byte(x * y);
    }
  const Result<DitherQuality> q = dither_quality(gradient.view(), gradient.view());
  ASSERT_TRUE(q);
  EXPECT_EQ(q->mean_delta_E00, 0);
  EXPECT_EQ(q->sigma_pixels, 1.0);  // the default
}

// A grey result of a colour original is measured against the original's
// grey, taken with the luma the caller says: a saturated red's exact grey
// scores 0, the grey of other weights does not, and the same grey stored
// as colour is compared as colour (the red's chroma, ΔE00 above 10).
TEST(DitherQuality, AGreyResultIsJudgedAgainstTheOriginalsGrey) {
  Image red = *Image::make(8, 8, formats::RGB32F);
  for (std::size_t y = 0; y < 8; ++y)
    for (std::size_t x = 0; x < 8; ++x) {
      const float rgb[3] = {0.9f, 0.1f, 0.15f};
      std::memcpy(red.view().row(y) + 12 * x, rgb, sizeof rgb);
    }
  for (const LumaWeights luma : {LumaWeights::Space, LumaWeights::Rec601}) {
    ConvertOptions grey;
    grey.luma = luma;
    Image result = *Image::make(8, 8, formats::GREY32F);
    ASSERT_TRUE(convert(std::as_const(red).view(), result.view(), grey));
    const Result<DitherQuality> same = dither_quality(red.view(), result.view(), 1.0, grey);
    ASSERT_TRUE(same);
    EXPECT_LT(same->mean_delta_E00, 1e-4);
    ConvertOptions other;
    other.luma = luma == LumaWeights::Space ? LumaWeights::Rec601 : LumaWeights::Space;
    const Result<DitherQuality> differs = dither_quality(red.view(), result.view(), 1.0, other);
    ASSERT_TRUE(differs);
    EXPECT_GT(differs->mean_delta_E00, 1.0);
  }
  // The same grey as colour pixels is compared as colour: the red's chroma.
  Image grey = *Image::make(8, 8, formats::GREY32F);
  ASSERT_TRUE(convert(std::as_const(red).view(), grey.view()));
  Image grey_as_rgb = *Image::make(8, 8, formats::RGB32F);
  ASSERT_TRUE(convert(std::as_const(grey).view(), grey_as_rgb.view()));
  const Result<DitherQuality> colour = dither_quality(red.view(), grey_as_rgb.view());
  ASSERT_TRUE(colour);
  EXPECT_GT(colour->mean_delta_E00, 10);
}

// A 50 % checkerboard of black and white is, blurred in linear light, the
// grey of half the light: sRGB-encoded 0.7353…, not the encoded 0.5 that
// averaging code values would give. The discrete kernel passes a fraction
// Σw_k(−1)^k of the checkerboard's frequency along each axis — about 0.014
// at sigma 1, so the blurred board is 0.5 ± 0.0001 in linear light, a few
// thousandths of ΔE00 (L* changes by about 61 per unit of Y at Y = 0.5;
// measured 0.0044), and 0.05 leaves room for float rounding. At sigma 0.3
// the kernel barely blurs (its side taps weigh 0.4 %), so the board stays
// nearly black and white against the grey: measured 37, far above 10.
TEST(DitherQuality, CheckerboardMatchesHalfTheLightOnceBlurred) {
  const Image board = checkerboard(16, 12);
  const Image grey = flat_float(16, 12, static_cast<float>(sRGB_encode(0.5)), sRGB_space());
  EXPECT_LT(quality(grey, board, 1.0), 0.05);
  EXPECT_LT(quality(board, grey, 1.0), 0.05);
  EXPECT_GT(quality(grey, board, 0.3), 10);
  // Encoded 0.5 is only 21 % of the light: clearly different once blurred
  // (measured 18.7).
  const Image code_average = flat_float(16, 12, 0.5f, sRGB_space());
  EXPECT_GT(quality(code_average, board, 1.0), 10);
}

// Each image is read through its own space: the same grey as linear-light
// floats in srgb-linear scores as the sRGB-encoded one did; an indexed image
// is read through its palette.
TEST(DitherQuality, EachImageIsReadInItsOwnSpaceAndFormat) {
  const Image board = checkerboard(16, 12);
  const Image encoded = flat_float(16, 12, static_cast<float>(sRGB_encode(0.5)), sRGB_space());
  const Image linear = flat_float(16, 12, 0.5f, *rgb_space_by_name("srgb-linear"));
  EXPECT_NEAR(quality(linear, board, 1.0), quality(encoded, board, 1.0), 1e-3);
  EXPECT_NEAR(quality(linear, encoded, 1.0), 0, 1e-3);

  Image indexed = *Image::make(16, 12, formats::INDEXED8);
  indexed.set_palette(*Palette::make({{0, 0, 0, 255}, {255, 255, 255, 255}}));
  for (std::size_t y = 0; y < 12; ++y)
    for (std::size_t x = 0; x < 16; ++x) indexed.view().row(y)[x] = std::byte((x + y) % 2);
  EXPECT_EQ(quality(encoded, indexed, 1.0), quality(encoded, board, 1.0));
  EXPECT_EQ(quality(board, indexed, 1.0), 0);
}

TEST(DitherQuality, Errors) {
  const Image a = flat_rgb888(4, 4, 10), b = flat_rgb888(5, 4, 10);
  const Result<DitherQuality> sizes = dither_quality(a.view(), b.view());
  ASSERT_FALSE(sizes);
  EXPECT_EQ(sizes.error().message,
            "dither quality: cannot compare a 4x4 image with a 5x4 one (expected the same size)");
  for (double sigma : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity(), 1000.5}) {
    const Result<DitherQuality> q = dither_quality(a.view(), a.view(), sigma);
    ASSERT_FALSE(q) << sigma;
    EXPECT_NE(q.error().message.find("expected 0 < sigma <= 1000 pixels"), std::string::npos)
        << q.error().message;
  }
  EXPECT_TRUE(dither_quality(a.view(), a.view(), 1000.0));
  Image bad = *Image::make(4, 4, formats::INDEXED8);  // no palette
  const Result<DitherQuality> unreadable = dither_quality(a.view(), bad.view());
  EXPECT_FALSE(unreadable);
}

}  // namespace
}  // namespace colourconv::fb
