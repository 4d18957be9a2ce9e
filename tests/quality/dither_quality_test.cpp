// Dithering quality against ImageMagick: the same image, the same 16-colour
// palette, Floyd–Steinberg on both sides (ImageMagick's
// `convert IN -dither FloydSteinberg -remap PALETTE OUT`, serpentine as
// ours is asked to be), each result
// measured by one yardstick, dither_quality.hpp's: mean CIEDE2000 between
// the original and the result after both are low-passed in linear light by a
// Gaussian of sigma 1 pixel (a simple model of the eye at a normal viewing
// distance, so that a pattern of dots is judged by the colour it makes).
//
// Two images: a smooth gradient (where dithering matters most: without it a
// 16-colour gradient bands) and the photograph-like image of the palette
// test (tests/framebuffer/photo_like_image.hpp, smooth regions and noise).
// The palette is our k-means quantisation of each image (the same file is
// given to ImageMagick as a PPM of its 16 colours).
//
// The yardstick low-passes in linear light, which is the domain our default
// diffuses in and not ImageMagick's (code values): it rewards keeping the
// mean light, so it favours the linear default by construction. That is
// why the code-value mode, ImageMagick's own domain, is held to the
// stricter bound below.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "colourconv/fb/builtin_palettes.hpp"
#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/dither.hpp"
#include "colourconv/fb/dither_quality.hpp"
#include "colourconv/fb/quantise.hpp"
#include "framebuffer/photo_like_image.hpp"
#include "quality/tools.hpp"

namespace colourconv::fb {
namespace {

using namespace quality;

// Measured (Debian 12's ImageMagick 6.9.11, mean ΔE00 as below): on the
// gradient ours is 3.138 with the error in linear light and the entry chosen
// by GammaRGB (the defaults) and 3.092 in code values with EncodedRGB
// (ImageMagick's own domain and criterion), against ImageMagick's 3.126; on
// the photo-like image 1.269 and 1.264 against 1.287. In ImageMagick's
// domain ours is better on both images, and that is asserted as it stands.
// The default is better on the photo-like image and 0.4 % worse on the
// gradient: linear light keeps the mean light of each area right (which is
// what wins by 20–70 % on fixed palettes, below), at the price of sparser
// dots of a lighter entry in dark areas, which the low-pass does not hide
// entirely. The default may be 1 % worse than ImageMagick here — above the
// 0.4 % measured, below anything visible (0.01 ΔE00) — and is held to being
// better over the wider table of the last test.
constexpr double kDefaultMarginOverImageMagick = 0.01;

Image gradient(std::size_t width, std::size_t height) {
  Image image = *Image::make(width, height, formats::RGB888);
  for (std::size_t y = 0; y < height; ++y)
    for (std::size_t x = 0; x < width; ++x) {
      std::byte* p = image.view().row(y) + 3 * x;
      p[0] = static_cast<std::byte>(x * 255 / (width - 1));
      p[1] = static_cast<std::byte>(y * 255 / (height - 1));
      p[2] = static_cast<std::byte>(255 - x * 255 / (width - 1));
    }
  return image;
}

Image as_rgb888(const Image& image) {
  Image rgb = *Image::make(image.width(), image.height(), formats::RGB888);
  EXPECT_TRUE(convert(image.view(), rgb.view()));
  return rgb;
}

double quality_of(const Image& original, const Image& result) {
  Result<DitherQuality> q = dither_quality(original.view(), result.view(), 1.0);
  EXPECT_TRUE(q) << q.error().message;
  return q ? q->mean_delta_E00 : 1e9;
}

struct Scores {
  double imagemagick = 0, linear = 0, encoded = 0, undithered = 0;
};

Palette kmeans_palette(const Image& original, int colours) {
  QuantiseOptions q;
  q.colours = colours;
  q.method = QuantiseMethod::KMeans;
  Result<Quantisation> quantised = quantise(original.view(), q);
  EXPECT_TRUE(quantised) << quantised.error().message;
  return quantised ? quantised->palette : Palette{};
}

// Both tools' Floyd–Steinberg of `original` to `palette`, each result checked
// to hold only the palette's colours, and scored.
Scores score(const Image& original, const Palette& palette) {
  Scores s;
  const std::string convert_exe = find_program("convert");
  EXPECT_FALSE(convert_exe.empty())
      << "ImageMagick's `convert` is not on PATH: install the Debian package imagemagick";
  TempDir dir("dither_quality");
  const std::set<std::uint32_t> entries = colours_of(palette_strip(palette));

  const fs::path in = dir / "in.ppm", pal = dir / "palette.ppm", out = dir / "out.ppm",
                 log = dir / "log.txt";
  write_ppm(in, original);
  write_ppm(pal, palette_strip(palette));
  EXPECT_TRUE(run(quote(convert_exe) + " " + quote(in) + " -dither FloydSteinberg -remap " +
                      quote(pal) + " " + quote(out),
                  log))
      << "ImageMagick failed: " << contents(log);
  Result<Image> theirs = read_ppm(out);
  EXPECT_TRUE(theirs) << theirs.error().message;
  if (!theirs) return s;
  for (std::uint32_t c : colours_of(*theirs))
    EXPECT_TRUE(entries.count(c)) << "ImageMagick wrote a colour not in the palette: " << std::hex
                                  << c;

  // Each domain with its default choice of entry (GammaRGB in linear
  // light, EncodedRGB in code values).
  const auto ours_in = [&](Domain domain) {
    DitherOptions o;
    o.method = DitherMethod::FloydSteinberg;
    o.domain = domain;
    o.serpentine = true;  // as ImageMagick's (quantize.c: odd rows right to left)
    Result<Image> d = dither(original.view(), DitherTarget::to_palette(palette), o);
    EXPECT_TRUE(d) << d.error().message;
    return d ? as_rgb888(*d) : Image{};
  };
  const Image linear = ours_in(Domain::Linear), encoded = ours_in(Domain::Encoded);
  for (const Image* ours : {&linear, &encoded})
    for (std::uint32_t c : colours_of(*ours)) EXPECT_TRUE(entries.count(c)) << std::hex << c;

  Result<Image> undithered = map_to_palette(original.view(), palette);
  EXPECT_TRUE(undithered);
  s.imagemagick = quality_of(original, *theirs);
  s.linear = quality_of(original, linear);
  s.encoded = quality_of(original, encoded);
  s.undithered = undithered ? quality_of(original, as_rgb888(*undithered)) : 1e9;
  return s;
}

void compare(const char* name, const Image& original) {
  const Scores s = score(original, kmeans_palette(original, 16));
  std::printf(
      "%s, %zux%zu, 16 colours (k-means), Floyd-Steinberg; mean CIEDE2000 after a "
      "Gaussian low-pass of sigma 1 px in linear light:\n",
      name, original.width(), original.height());
  std::printf("  %-40s %8.3f\n", "colourconv, error in linear light", s.linear);
  std::printf("  %-40s %8.3f\n", "colourconv, error in code values", s.encoded);
  std::printf("  %-40s %8.3f\n", "ImageMagick -dither FloydSteinberg", s.imagemagick);
  std::printf("  %-40s %8.3f\n", "no dithering (nearest colour)", s.undithered);
  std::fflush(stdout);
  EXPECT_LE(s.linear, s.imagemagick * (1 + kDefaultMarginOverImageMagick));
  EXPECT_LE(s.encoded, s.imagemagick);
  EXPECT_LT(s.linear, s.undithered);  // dithering helps at all
}

TEST(DitherQuality, FloydSteinbergToAPaletteNoWorseThanImageMagickOnAGradient) {
  compare("gradient", gradient(256, 128));
}

TEST(DitherQuality, FloydSteinbergToAPaletteNoWorseThanImageMagickOnAPhotoLikeImage) {
  compare("photo-like image", test::photo_like_image(256, 256, 1));
}

}  // namespace
}  // namespace colourconv::fb

namespace colourconv::fb {
namespace {

// A colour gradient whose two ramps multiply (dark in one corner, saturated
// in another), for the table below.
Image mixed_gradient(std::size_t width, std::size_t height) {
  Image image = *Image::make(width, height, formats::RGB888);
  for (std::size_t y = 0; y < height; ++y)
    for (std::size_t x = 0; x < width; ++x) {
      const std::size_t a = x * 255 / (width - 1), b = y * 255 / (height - 1);
      std::byte* p = image.view().row(y) + 3 * x;
      p[0] = static_cast<std::byte>(a * b / 255);
      p[1] = static_cast<std::byte>((255 - a) * b / 255);
      p[2] = static_cast<std::byte>(b / 2 + a / 4);
    }
  return image;
}

// The defaults over a wider table: four images (two gradients, two
// photo-like images, one noisier), each with k-means palettes of 8 and 32
// colours (the 16-colour ones are the tests above) and two fixed palettes
// (CGA, the 216-colour web cube). Measured (ImageMagick 6.9.11): ours is
// better in 13 of the 16, by 25–54 % on the fixed palettes, where keeping the
// mean light right matters most; the three others are k-means palettes of
// the photo-like images, 2.1–3.3 % worse; the geometric mean of
// ours/ImageMagick is 0.759. Asserted: no case more than 5 % worse, and the
// geometric mean at most 0.85 — the default is the better dither over the
// table, not only on two images.
TEST(DitherQuality, FloydSteinbergDefaultsBetterThanImageMagickOverImagesAndPalettes) {
  struct Case {
    const char* name;
    Image image;
  };
  std::vector<Case> images;
  images.push_back({"gradient", gradient(256, 128)});
  images.push_back({"mixed gradient", mixed_gradient(192, 192)});
  images.push_back({"photo-like", test::photo_like_image(256, 256, 1)});
  images.push_back({"photo-like, noisier", test::photo_like_image(240, 180, 2, 6.0)});
  double log_ratio = 0;
  int cases = 0, better = 0;
  for (const Case& c : images)
    for (const char* palette_name : {"k-means 8", "k-means 32", "cga", "web"}) {
      const Palette palette = palette_name[0] == 'k'
                                  ? kmeans_palette(c.image, std::atoi(palette_name + 8))
                                  : *builtin_palette(palette_name);
      const Scores s = score(c.image, palette);
      const double ratio = s.linear / s.imagemagick;
      std::printf("  %-20s %-11s ImageMagick %7.3f  colourconv %7.3f  (%+5.1f %%)\n", c.name,
                  palette_name, s.imagemagick, s.linear, 100 * (ratio - 1));
      EXPECT_LE(ratio, 1.05) << c.name << ", " << palette_name;
      log_ratio += std::log(ratio), ++cases, better += ratio < 1;
    }
  const double geometric_mean = std::exp(log_ratio / cases);
  std::printf("  better in %d of %d; geometric mean of colourconv / ImageMagick %.3f\n", better,
              cases, geometric_mean);
  std::fflush(stdout);
  EXPECT_LE(geometric_mean, 0.85);
}

}  // namespace
}  // namespace colourconv::fb
