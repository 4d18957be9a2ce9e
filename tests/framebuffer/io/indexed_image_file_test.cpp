// Indexed images as real palette files: PNG (PLTE + tRNS) and BMP, checked
// with libpng and OpenImageIO directly, not only through our own reader.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "colourconv/fb/io/image_file.hpp"
#include "framebuffer/io/io_test_support.hpp"
#include "framebuffer/io/png_inspect.hpp"

namespace colourconv::fb {
namespace {

using namespace formats;
using test::TempDir;

// n distinct entries; every third translucent when `alpha`.
Palette make_palette(std::size_t n, bool alpha) {
  std::vector<Rgba8> e(n);
  for (std::size_t i = 0; i < n; ++i)
    e[i] = {static_cast<std::uint8_t>(i * 37 % 256), static_cast<std::uint8_t>(255 - i),
            static_cast<std::uint8_t>(i * 101 % 256),
            static_cast<std::uint8_t>(alpha && i % 3 == 1 ? i % 200 : 255)};
  return *Palette::make(e);
}

// An INDEXED8 image using every entry, in a pattern.
Image indexed_image(const Palette& palette, std::size_t w = 19, std::size_t h = 7) {
  Image image = *Image::make(w, h, INDEXED8);
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x)
      image.view().row(y)[x] = static_cast<std::byte>((x + w * y) * 7 % palette.size());
  image.set_palette(palette);
  return image;
}

unsigned index_at(const ConstImageView& v, std::size_t x, std::size_t y) {
  const unsigned bits = v.format().bits_per_pixel;
  const std::size_t bit = x * bits;
  return (static_cast<unsigned>(v.row(y)[bit / 8]) >> (8 - bits - bit % 8)) & ((1u << bits) - 1);
}

unsigned png_index(const test::PngFacts& f, std::size_t x, std::size_t y) {
  const auto bits = static_cast<unsigned>(f.bit_depth);
  const std::size_t bit = x * bits;
  return (f.rows[y][bit / 8] >> (8 - bits - bit % 8)) & ((1u << bits) - 1);
}

TEST(IndexedImageFile, PngHoldsThePaletteAtTheSmallestDepthWithTrns) {
  struct Case {
    std::size_t entries;
    int bits;
  };
  for (const Case c : {Case{1, 1}, {2, 1}, {3, 2}, {4, 2}, {5, 4}, {16, 4}, {17, 8}, {256, 8}})
    for (const bool alpha : {false, true}) {
      SCOPED_TRACE(std::to_string(c.entries) + (alpha ? " entries with alpha" : " entries"));
      TempDir dir;
      const Palette palette = make_palette(c.entries, alpha);
      const Image image = indexed_image(palette);
      const auto path = dir / "p.png";
      Result<WriteReport> w = write_image(path, image.view());
      ASSERT_TRUE(w) << w.error().message;
      EXPECT_EQ(w->format.bits_per_pixel, c.bits);

      // libpng: a palette image of that depth with the same PLTE and tRNS.
      const test::PngFacts facts = test::inspect_png(path);
      ASSERT_TRUE(facts.ok);
      EXPECT_EQ(facts.colour_type, PNG_COLOR_TYPE_PALETTE);
      EXPECT_EQ(facts.bit_depth, c.bits);
      ASSERT_EQ(facts.plte.size(), c.entries);
      for (std::size_t i = 0; i < c.entries; ++i) {
        EXPECT_EQ(facts.plte[i].red, palette[i].r);
        EXPECT_EQ(facts.plte[i].green, palette[i].g);
        EXPECT_EQ(facts.plte[i].blue, palette[i].b);
      }
      EXPECT_EQ(!facts.trns.empty(), palette.has_alpha());
      for (std::size_t i = 0; i < c.entries; ++i)
        EXPECT_EQ(i < facts.trns.size() ? facts.trns[i] : 255, palette[i].a) << i;
      for (std::size_t y = 0; y < image.height(); ++y)
        for (std::size_t x = 0; x < image.width(); ++x)
          ASSERT_EQ(png_index(facts, x, y), index_at(image.view(), x, y)) << x << "," << y;

      // Our reader: the same indices and palette, at the file's depth.
      Result<ImageFile> file = read_image(path);
      ASSERT_TRUE(file) << file.error().message;
      EXPECT_TRUE(file->image.format().is_indexed());
      EXPECT_EQ(file->image.format().bits_per_pixel, c.bits);
      ASSERT_NE(file->image.palette(), nullptr);
      EXPECT_EQ(*file->image.palette(), palette);
      const ConstImageView v = std::as_const(file->image).view();
      for (std::size_t y = 0; y < image.height(); ++y)
        for (std::size_t x = 0; x < image.width(); ++x)
          ASSERT_EQ(index_at(v, x, y), index_at(image.view(), x, y));

      // OpenImageIO expands palettes: each pixel is its entry's colour.
      OIIO::ImageSpec config;
      config.attribute("oiio:UnassociatedAlpha", 1);
      auto in = OIIO::ImageInput::open(path.string(), &config);
      ASSERT_TRUE(in) << OIIO::geterror();
      const int channels = in->spec().nchannels;
      EXPECT_EQ(channels, palette.has_alpha() ? 4 : 3);
      std::vector<unsigned char> px(image.width() * image.height() * channels);
      ASSERT_TRUE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, px.data()));
      for (std::size_t y = 0; y < image.height(); ++y)
        for (std::size_t x = 0; x < image.width(); ++x) {
          const Rgba8 e = palette[index_at(image.view(), x, y)];
          const unsigned char* p = &px[(y * image.width() + x) * channels];
          ASSERT_EQ(p[0], e.r);
          ASSERT_EQ(p[1], e.g);
          ASSERT_EQ(p[2], e.b);
          if (channels == 4) {
            ASSERT_EQ(p[3], e.a);
          }
        }
    }
}

TEST(IndexedImageFile, BmpHoldsOpaquePalettesAtOneFourOrEightBits) {
  for (const auto& [entries, bits] : {std::pair{2, 1}, {3, 4}, {16, 4}, {17, 8}, {256, 8}}) {
    SCOPED_TRACE(std::to_string(entries) + " entries");
    TempDir dir;
    const Palette palette = make_palette(static_cast<std::size_t>(entries), false);
    const Image image = indexed_image(palette, 21, 5);
    const auto path = dir / "p.bmp";
    Result<WriteReport> w = write_image(path, image.view());
    ASSERT_TRUE(w) << w.error().message;
    EXPECT_EQ(w->format.bits_per_pixel, bits);
    Result<ImageFile> file = read_image(path);
    ASSERT_TRUE(file) << file.error().message;
    EXPECT_EQ(file->image.format().bits_per_pixel, bits);
    ASSERT_NE(file->image.palette(), nullptr);
    EXPECT_EQ(*file->image.palette(), palette);
    const ConstImageView v = std::as_const(file->image).view();
    for (std::size_t y = 0; y < image.height(); ++y)
      for (std::size_t x = 0; x < image.width(); ++x)
        ASSERT_EQ(index_at(v, x, y), index_at(image.view(), x, y));

    // OpenImageIO reads the file we wrote to the palette's colours.
    OIIO::ImageSpec config;
    config.attribute("bmp:monochrome_detect", 0);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    ASSERT_TRUE(in) << OIIO::geterror();
    ASSERT_EQ(in->spec().nchannels, 3);
    std::vector<unsigned char> px(image.width() * image.height() * 3);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
    for (std::size_t y = 0; y < image.height(); ++y)
      for (std::size_t x = 0; x < image.width(); ++x) {
        const Rgba8 e = palette[index_at(image.view(), x, y)];
        const unsigned char* p = &px[(y * image.width() + x) * 3];
        ASSERT_EQ(p[0], e.r) << x << "," << y;
        ASSERT_EQ(p[1], e.g);
        ASSERT_EQ(p[2], e.b);
      }
  }
}

TEST(IndexedImageFile, PaletteErrorsLeaveNothingBehind) {
  TempDir dir;
  // An index beyond the palette.
  Image image = indexed_image(make_palette(4, false));
  image.view().row(2)[5] = std::byte{9};
  for (const char* name : {"bad.png", "bad.bmp"}) {
    Result<WriteReport> r = write_image(dir / name, std::as_const(image).view());
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("pixel (5, 2) has index 9"), std::string::npos)
        << r.error().message;
  }
  // Translucent entries cannot go into a BMP.
  const Image translucent = indexed_image(make_palette(8, true));
  Result<WriteReport> bmp = write_image(dir / "alpha.bmp", translucent.view());
  ASSERT_FALSE(bmp);
  EXPECT_NE(bmp.error().message.find("BMP palettes hold no alpha"), std::string::npos);
  // No palette at all.
  const Image bare = *Image::make(4, 4, INDEXED8);
  EXPECT_FALSE(write_image(dir / "bare.png", bare.view()));
  EXPECT_TRUE(dir.entries().empty());
}

TEST(IndexedImageFile, IndexedImagesExpandWhereTheTypeHasNoPalettes) {
  TempDir dir;
  const Palette palette = make_palette(6, false);
  const Image image = indexed_image(palette);
  Result<WriteReport> w = write_image(dir / "p.tif", image.view());
  ASSERT_TRUE(w) << w.error().message;
  EXPECT_EQ(w->format, RGB888);
  Result<ImageFile> file = read_image(dir / "p.tif");
  ASSERT_TRUE(file);
  const ConstImageView v = std::as_const(file->image).view();
  for (std::size_t x = 0; x < image.width(); ++x) {
    const Rgba8 e = palette[index_at(image.view(), x, 3)];
    EXPECT_EQ(static_cast<std::uint8_t>(v.row(3)[3 * x]), e.r);
    EXPECT_EQ(static_cast<std::uint8_t>(v.row(3)[3 * x + 1]), e.g);
    EXPECT_EQ(static_cast<std::uint8_t>(v.row(3)[3 * x + 2]), e.b);
  }
  const Image translucent = indexed_image(make_palette(6, true));
  Result<WriteReport> tga = write_image(dir / "p.tga", translucent.view());
  ASSERT_TRUE(tga) << tga.error().message;
  EXPECT_EQ(tga->format, RGBA8888);
}

}  // namespace
}  // namespace colourconv::fb
