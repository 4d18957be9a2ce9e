#include "colourconv/fb/quantise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "colourconv/fb/builtin_palettes.hpp"
#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/image_difference.hpp"
#include "framebuffer/photo_like_image.hpp"

namespace colourconv::fb {
namespace {

constexpr QuantiseMethod kMethods[] = {QuantiseMethod::MedianCut, QuantiseMethod::Octree,
                                       QuantiseMethod::KMeans};
constexpr MatchSpace kSpaces[] = {MatchSpace::OKLab, MatchSpace::CIELAB};

const char* name(QuantiseMethod m) {
  return m == QuantiseMethod::MedianCut ? "median-cut"
         : m == QuantiseMethod::Octree  ? "octree"
                                        : "kmeans";
}

std::uint32_t pack(const Rgba8& c) {
  return static_cast<std::uint32_t>(c.r) << 16 | static_cast<std::uint32_t>(c.g) << 8 | c.b;
}

std::set<std::uint32_t> colours_of(ConstImageView rgb888) {
  std::set<std::uint32_t> out;
  for (std::size_t y = 0; y < rgb888.height(); ++y)
    for (std::size_t x = 0; x < rgb888.width(); ++x) {
      const std::byte* p = rgb888.row(y) + 3 * x;
      out.insert(static_cast<std::uint32_t>(p[0]) << 16 | static_cast<std::uint32_t>(p[1]) << 8 |
                 static_cast<std::uint32_t>(p[2]));
    }
  return out;
}

// An image of the 16 CGA colours in blocks of different sizes.
Image sixteen_colour_image() {
  const Palette cga = *builtin_palette("cga");
  Image image = *Image::make(40, 24, formats::RGB888);
  for (std::size_t y = 0; y < 24; ++y)
    for (std::size_t x = 0; x < 40; ++x) {
      const Rgba8 c = cga[(x * x / 7 + y / 3) % 16];
      std::byte* p = image.view().row(y) + 3 * x;
      p[0] = std::byte{c.r}, p[1] = std::byte{c.g}, p[2] = std::byte{c.b};
    }
  return image;
}

Image back_to_rgb(const Image& indexed) {
  Image out = *Image::make(indexed.width(), indexed.height(), formats::RGB888);
  EXPECT_TRUE(convert(indexed.view(), out.view()));
  return out;
}

bool same_pixels(ConstImageView a, ConstImageView b) {
  for (std::size_t y = 0; y < a.height(); ++y)
    if (!std::equal(a.row(y), a.row(y) + 3 * a.width(), b.row(y))) return false;
  return true;
}

TEST(Quantise, AnImageOfAtMostNColoursComesBackExactly) {
  const Image image = sixteen_colour_image();
  ASSERT_EQ(colours_of(image.view()).size(), 16u);
  for (QuantiseMethod method : kMethods)
    for (MatchSpace space : kSpaces)
      for (std::size_t n : {16u, 17u, 256u}) {
        SCOPED_TRACE(std::string(name(method)) + " N=" + std::to_string(n));
        QuantiseOptions o;
        o.colours = n, o.method = method, o.space = space;
        Result<Quantisation> q = quantise(image.view(), o);
        ASSERT_TRUE(q) << q.error().message;
        EXPECT_EQ(q->palette.size(), 16u);
        std::set<std::uint32_t> palette;
        for (const Rgba8& e : q->palette.entries()) palette.insert(pack(e));
        EXPECT_EQ(palette, colours_of(image.view()));
        Result<Image> mapped = map_to_palette(image.view(), q->palette, space);
        ASSERT_TRUE(mapped);
        EXPECT_TRUE(same_pixels(back_to_rgb(*mapped).view(), image.view()));
        EXPECT_EQ(q->quality.mean_delta_E_2000, 0);
        EXPECT_EQ(q->quality.p95_delta_E_2000, 0);
        EXPECT_EQ(q->quality.distinct_colours, 16u);
      }
}

// Header example.
TEST(Quantise, OneColourIsTheWeightedMeanTwoAreExact) {
  Image image = *Image::make(1010, 1, formats::RGB888);
  for (std::size_t x = 0; x < 1010; ++x) {
    std::byte* p = image.view().row(0) + 3 * x;
    p[0] = std::byte{static_cast<std::uint8_t>(x < 1000 ? 255 : 250)};
    p[1] = p[2] = std::byte{0};
  }
  QuantiseOptions o;
  o.colours = 1, o.method = QuantiseMethod::MedianCut;
  const Quantisation one = *quantise(image.view(), o);
  ASSERT_EQ(one.palette.size(), 1u);
  EXPECT_GE(one.palette[0].r, 254);
  EXPECT_EQ(one.palette[0].g, 0);
  EXPECT_EQ(one.palette[0].b, 0);
  o.colours = 2;
  const Quantisation two = *quantise(image.view(), o);
  ASSERT_EQ(two.palette.size(), 2u);
  EXPECT_EQ(two.palette[0], (Rgba8{250, 0, 0, 255}));  // darker first
  EXPECT_EQ(two.palette[1], (Rgba8{255, 0, 0, 255}));
}

TEST(Quantise, EveryMethodGivesNColoursAndKeepsTheFixedOnes) {
  const Image image = test::photo_like_image(96, 64, 3);
  const std::vector<Rgba8> fixed{{255, 0, 255, 255}, {0, 0, 0, 255}, {255, 255, 255, 255}};
  for (QuantiseMethod method : kMethods)
    for (MatchSpace space : kSpaces)
      for (std::size_t n : {1u, 2u, 16u, 64u, 256u}) {
        SCOPED_TRACE(std::string(name(method)) + " N=" + std::to_string(n));
        QuantiseOptions o;
        o.colours = n, o.method = method, o.space = space;
        Result<Quantisation> q = quantise(image.view(), o);
        ASSERT_TRUE(q) << q.error().message;
        EXPECT_EQ(q->palette.size(), n);
        EXPECT_GT(q->quality.mean_delta_E_2000, 0);
        EXPECT_GE(q->quality.p95_delta_E_2000, q->quality.mean_delta_E_2000 * 0.5);
        EXPECT_GE(q->quality.max_delta_E_2000, q->quality.p95_delta_E_2000);
        if (n < fixed.size()) continue;
        o.fixed = fixed;
        o.fixed.push_back(fixed[1]);  // a repeat counts once
        Result<Quantisation> f = quantise(image.view(), o);
        ASSERT_TRUE(f) << f.error().message;
        EXPECT_LE(f->palette.size(), n);
        for (std::size_t i = 0; i < fixed.size(); ++i) EXPECT_EQ(f->palette[i], fixed[i]);
        for (std::size_t i = fixed.size(); i < f->palette.size(); ++i)
          for (const Rgba8& c : fixed) EXPECT_NE(f->palette[i], c);
      }
}

TEST(Quantise, TheQualityReportIsTheMappedImageAgainstTheOriginal) {
  const Image image = test::photo_like_image(80, 60, 5);
  for (QuantiseMethod method : kMethods) {
    QuantiseOptions o;
    o.colours = 24, o.method = method;
    const Quantisation q = *quantise(image.view(), o);
    const Image mapped = *map_to_palette(image.view(), q.palette);
    EXPECT_EQ(mapped.format(), formats::INDEXED8);
    ASSERT_NE(mapped.palette(), nullptr);
    EXPECT_EQ(*mapped.palette(), q.palette);
    const DeltaEStatistics s = *delta_E_2000_statistics(image.view(), mapped.view());
    EXPECT_NEAR(q.quality.mean_delta_E_2000, s.mean, 1e-9) << name(method);
    EXPECT_DOUBLE_EQ(q.quality.p95_delta_E_2000, s.p95) << name(method);
    EXPECT_DOUBLE_EQ(q.quality.max_delta_E_2000, s.max) << name(method);
    // Each pixel is the nearest entry.
    const NearestColour nc(q.palette);
    for (std::size_t y = 0; y < image.height(); ++y)
      for (std::size_t x = 0; x < image.width(); ++x) {
        const std::byte* p = image.view().row(y) + 3 * x;
        ASSERT_EQ(static_cast<std::uint8_t>(mapped.view().row(y)[x]),
                  nc.nearest8(static_cast<std::uint8_t>(p[0]), static_cast<std::uint8_t>(p[1]),
                              static_cast<std::uint8_t>(p[2])));
      }
  }
}

TEST(Quantise, KMeansRefinesMedianCutAndAllAreDeterministic) {
  const Image image = test::photo_like_image(128, 96, 7);
  for (std::size_t n : {16u, 64u}) {
    QuantiseOptions o;
    o.colours = n, o.method = QuantiseMethod::MedianCut;
    const Quantisation median = *quantise(image.view(), o);
    o.method = QuantiseMethod::KMeans;
    const Quantisation kmeans = *quantise(image.view(), o);
    EXPECT_LT(kmeans.quality.mean_delta_E_2000, median.quality.mean_delta_E_2000) << n;
    EXPECT_GE(kmeans.quality.iterations, 1);
    for (QuantiseMethod method : kMethods) {
      o.method = method;
      EXPECT_EQ(quantise(image.view(), o)->palette, quantise(image.view(), o)->palette)
          << name(method);
    }
  }
}

TEST(Quantise, MappingInBandsOfRowsGivesTheSameImage) {
  const Image image = test::photo_like_image(70, 53, 11);
  const Palette vga = *builtin_palette("vga256");
  const Image one = *map_to_palette(image.view(), vga, MatchSpace::OKLab, 1);
  for (std::size_t threads : {0u, 2u, 3u, 100u}) {
    const Image many = *map_to_palette(image.view(), vga, MatchSpace::OKLab, threads);
    for (std::size_t y = 0; y < image.height(); ++y)
      ASSERT_TRUE(
          std::equal(one.view().row(y), one.view().row(y) + image.width(), many.view().row(y)))
          << threads << " threads, row " << y;
  }
}

// Any pixel format: the image is taken to RGB888 first.
TEST(Quantise, AnyPixelFormatQuantisesAsItsRgb888) {
  const Image rgb = test::photo_like_image(64, 48, 9);
  for (const PixelFormat& f : {formats::BGRA8888, formats::RGB161616, formats::RGB32F}) {
    Image other = *Image::make(rgb.width(), rgb.height(), f);
    ASSERT_TRUE(convert(rgb.view(), other.view()));
    QuantiseOptions o;
    o.colours = 32;
    EXPECT_EQ(quantise(other.view(), o)->palette, quantise(rgb.view(), o)->palette) << f.name;
  }
}

// A photograph's worth of distinct colours (noise σ 12 codes: far more than
// eight 4×4×4 cells a centre), where k-means runs over the merged cells.
TEST(Quantise, ManyColoursGiveTheSameResultOnEveryThreadCount) {
  const Image image = test::photo_like_image(512, 384, 21, 12.0);
  QuantiseOptions o;
  o.colours = 256, o.threads = 1;
  const Quantisation one = *quantise(image.view(), o);
  EXPECT_GT(one.quality.distinct_colours, 100000u);
  EXPECT_EQ(one.palette.size(), 256u);
  for (unsigned threads : {0u, 2u, 3u}) {
    o.threads = threads;
    const Quantisation many = *quantise(image.view(), o);
    EXPECT_EQ(many.palette, one.palette) << threads;
    EXPECT_EQ(many.quality.mean_delta_E_2000, one.quality.mean_delta_E_2000) << threads;
    EXPECT_EQ(many.quality.p95_delta_E_2000, one.quality.p95_delta_E_2000) << threads;
    EXPECT_EQ(many.quality.iterations, one.quality.iterations) << threads;
  }
  // The report is the mapped image against the original, as for few colours.
  const Image mapped = *map_to_palette(image.view(), one.palette);
  const DeltaEStatistics s = *delta_E_2000_statistics(image.view(), mapped.view());
  EXPECT_NEAR(one.quality.mean_delta_E_2000, s.mean, 1e-9);
  EXPECT_EQ(one.quality.p95_delta_E_2000, s.p95);
  EXPECT_EQ(one.quality.max_delta_E_2000, s.max);
}

// Few cells but more colours than N (a gradient 1 code a step, in 38 cells
// of 4×4×4 codes): the colours themselves are clustered, so about N entries
// come out (two centres may round to one 8-bit colour), not one a cell.
TEST(Quantise, FewCellsStillGiveNColours) {
  Image image = *Image::make(300, 1, formats::RGB888);
  for (std::size_t x = 0; x < 300; ++x) {
    std::byte* p = image.view().row(0) + 3 * x;
    p[0] = static_cast<std::byte>(x / 2), p[1] = static_cast<std::byte>(x % 2), p[2] = std::byte{9};
  }
  QuantiseOptions o;
  o.colours = 200;
  const std::size_t entries = quantise(image.view(), o)->palette.size();
  EXPECT_GE(entries, 190u);
  EXPECT_LE(entries, 200u);
}

TEST(Quantise, TheReportCanBeLeftOutAndThePaletteIsTheSame) {
  const Image image = test::photo_like_image(160, 120, 4, 6.0);
  QuantiseOptions o;
  o.colours = 64;
  const Quantisation with = *quantise(image.view(), o);
  o.report_quality = false;
  const Quantisation without = *quantise(image.view(), o);
  EXPECT_EQ(without.palette, with.palette);
  EXPECT_TRUE(std::isnan(without.quality.mean_delta_E_2000));
  EXPECT_TRUE(std::isnan(without.quality.p95_delta_E_2000));
  EXPECT_EQ(without.quality.distinct_colours, with.quality.distinct_colours);
  EXPECT_EQ(without.quality.iterations, with.quality.iterations);
}

// The quantiser's own mapping (from the colours it counted) is
// map_to_palette's (a search of every pixel), with fixed colours and
// without, for many colours and few.
TEST(Quantise, MappingByTheQuantiserIsMapToPalette) {
  for (double noise : {3.0, 12.0}) {
    const Image image = test::photo_like_image(300, 200, 13, noise);
    for (std::size_t fixed : {0u, 3u}) {
      QuantiseOptions o;
      o.colours = 48, o.map_image = true;
      if (fixed) o.fixed = {{0, 0, 0, 255}, {255, 255, 255, 255}, {175, 45, 35, 255}};
      const Quantisation q = *quantise(image.view(), o);
      ASSERT_TRUE(q.mapped);
      EXPECT_EQ(*q.mapped->palette(), q.palette);
      const Image want = *map_to_palette(image.view(), q.palette);
      for (std::size_t y = 0; y < image.height(); ++y)
        ASSERT_TRUE(std::equal(want.view().row(y), want.view().row(y) + image.width(),
                               q.mapped->view().row(y)))
            << "noise " << noise << ", fixed " << fixed << ", row " << y;
      o.map_image = false;
      EXPECT_FALSE(quantise(image.view(), o)->mapped);
    }
  }
}

TEST(Quantise, BadRequestsSayWhatIsExpected) {
  const Image image = sixteen_colour_image();
  QuantiseOptions o;
  o.colours = 0;
  EXPECT_EQ(quantise(image.view(), o).error().message,
            "cannot quantise to 0 colours: expected 1 to 256");
  o.colours = 257;
  EXPECT_FALSE(quantise(image.view(), o));
  o.colours = 2;
  o.fixed = {{1, 1, 1, 255}, {2, 2, 2, 255}, {3, 3, 3, 255}};
  EXPECT_EQ(quantise(image.view(), o).error().message,
            "cannot keep 3 fixed colours in a palette of 2 (expected at most as many fixed "
            "colours as colours)");
  EXPECT_EQ(*quantise_method_by_name("Median-Cut"), QuantiseMethod::MedianCut);
  EXPECT_EQ(*quantise_method_by_name("k-means"), QuantiseMethod::KMeans);
  EXPECT_EQ(*quantise_method_by_name("octree"), QuantiseMethod::Octree);
  EXPECT_EQ(quantise_method_by_name("wu").error().message,
            "unknown quantisation method 'wu': expected median-cut, octree or kmeans");
  EXPECT_FALSE(map_to_palette(image.view(), Palette{}));
}

}  // namespace
}  // namespace colourconv::fb
