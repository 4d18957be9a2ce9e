// ImageReader, ImageWriter and convert_stream: files by strips give the
// pixels and the bytes of the whole-image readers, writers and convert(), on
// every thread count.
#include "colourconv/fb/io/image_stream.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "colourconv/fb/convert.hpp"
#include "framebuffer/io/io_test_support.hpp"
#include "framebuffer/io/png_inspect.hpp"

namespace colourconv::fb {
namespace {

using namespace formats;
using test::TempDir;

std::vector<char> file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

Palette palette_of(std::size_t n) {
  std::vector<Rgba8> e;
  for (std::size_t i = 0; i < n; ++i)
    e.push_back({static_cast<std::uint8_t>(37 * i), static_cast<std::uint8_t>(255 - 11 * i),
                 static_cast<std::uint8_t>(91 * i), static_cast<std::uint8_t>(i % 3 ? 255 : 128)});
  return *Palette::make(std::move(e));
}

// test::pattern_image, with a palette of every index for indexed formats.
Image pattern(const PixelFormat& f, std::size_t w, std::size_t h) {
  Image image = test::pattern_image(f, w, h);
  if (f.is_indexed()) image.set_palette(palette_of(std::size_t{1} << f.bits_per_pixel));
  return image;
}

// Reads `reader` in strips of `rows` rows into one image.
Image read_in_strips(ImageReader& reader, std::size_t rows) {
  Result<Image> all = Image::make(reader.width(), reader.height(), reader.description().format);
  EXPECT_TRUE(all);
  for (std::size_t y = 0; y < reader.height(); y += rows) {
    const std::size_t n = std::min(rows, reader.height() - y);
    Result<ImageView> strip = all->view().crop(0, y, reader.width(), n);
    EXPECT_TRUE(strip);
    Result<bool> ok = reader.read_rows(*strip);
    EXPECT_TRUE(ok) << (ok ? "" : ok.error().message);
  }
  return std::move(*all);
}

// Every format a PNG holds, read in strips of 7 rows, gives read_image's pixels.
TEST(ImageReader, PngInStripsGivesTheWholeImagesPixels) {
  TempDir dir;
  for (const PixelFormat& f : {GREY1, GREY2, GREY4, GREY8, GREY16, GREYA88, GREYA1616, RGB888,
                               RGB161616, RGBA8888, RGBA16161616, INDEXED4, INDEXED8}) {
    const Image image = pattern(f, 37, 23);
    const auto path = dir / (std::string(f.name) + ".png");
    ASSERT_TRUE(write_image(path, std::as_const(image).view()));
    Result<ImageFile> whole = read_image(path);
    ASSERT_TRUE(whole);
    Result<ImageReader> reader = ImageReader::open(path);
    ASSERT_TRUE(reader);
    EXPECT_EQ(reader->description().format, whole->image.format()) << f.name;
    const Image strips = read_in_strips(*reader, 7);
    EXPECT_EQ(test::pixel_bytes(strips.view()), test::pixel_bytes(whole->image.view())) << f.name;
  }
}

TEST(ImageReader, AnInterlacedPngInStripsGivesTheWholeImagesPixels) {
  TempDir dir;
  test::png_detail::Chunks chunks;
  chunks.interlaced = true;
  const auto path = dir / "adam7.png";
  ASSERT_TRUE(test::write_png_with_chunks(path, chunks, 29, 19));
  Result<ImageFile> whole = read_image(path);
  ASSERT_TRUE(whole);
  Result<ImageReader> reader = ImageReader::open(path);
  ASSERT_TRUE(reader);
  const Image strips = read_in_strips(*reader, 4);
  EXPECT_EQ(test::pixel_bytes(strips.view()), test::pixel_bytes(whole->image.view()));
}

// A raw dump of every format, streamed into a PNG and into a raw dump of a
// rotating choice of formats, spaces and strides on 1, 2 and 3 threads: the
// files are byte for byte those of convert() and write_image()/write_raw().
// The image is 41 × 1700 pixels, so that the stream has several strips.
TEST(ConvertStream, EqualsConvertingTheWholeImageOnEveryThreadCount) {
  TempDir dir;
  const std::size_t w = 41, h = 1700;
  const Palette palette = palette_of(256), small = palette_of(16);
  const RgbSpace p3 = *rgb_space_by_name("display-p3");
  std::size_t pair = 0;
  for (const PixelFormat& sf : pixel_formats()) {
    const Image src = pattern(sf, w, h);
    const auto raw_in = dir / "in.raw";
    ASSERT_TRUE(write_raw(raw_in, std::as_const(src).view()));
    for (int k = 0; k < 3; ++k, ++pair) {
      const PixelFormat& df = pixel_formats()[(7 * pair + 3) % pixel_formats().size()];
      const RgbSpace& space = pair % 4 == 0 ? p3 : sRGB_space();
      const std::size_t stride = row_bytes(df, w) + (pair % 3);
      // The expected files, from whole images.
      Result<Image> expected = Image::make(w, h, df, stride);
      ASSERT_TRUE(expected);
      expected->set_space(space);
      const Palette& to_palette = df.bits_per_pixel == 8 ? palette : small;
      if (df.is_indexed()) expected->set_palette(to_palette);
      Result<ConvertReport> c = convert(std::as_const(src).view(), expected->view());
      ASSERT_TRUE(c) << sf.name << " -> " << df.name << ": " << c.error().message;
      const auto raw_expected = dir / "expected.raw", png_expected = dir / "expected.png";
      ASSERT_TRUE(write_raw(raw_expected, std::as_const(*expected).view()));
      const bool png = df.packing != Packing::Word;

      for (unsigned threads : {1u, 2u, 3u}) {
        const auto layout = *make_layout(w, h, sf);
        // Raw to raw.
        {
          Result<ImageReader> in = ImageReader::open_raw(raw_in, layout);
          ASSERT_TRUE(in);
          if (sf.is_indexed()) in->set_palette(*src.palette());
          Result<ImageWriter> out = ImageWriter::create_raw(
              dir / "got.raw", *make_layout(w, h, df, stride), space,
              df.is_indexed() ? std::make_shared<const Palette>(to_palette) : nullptr);
          ASSERT_TRUE(out);
          Result<Pipeline> plan = Pipeline::make(in->description(), out->stored());
          ASSERT_TRUE(plan);
          Result<WriteReport> done = convert_stream(*in, *plan, *out, {threads, nullptr});
          ASSERT_TRUE(done) << done.error().message;
          ASSERT_EQ(file_bytes(dir / "got.raw"), file_bytes(raw_expected))
              << sf.name << " -> " << df.name << " raw on " << threads << " threads";
        }
        if (!png) continue;
        // Raw to PNG: the writer's stored format is the file's.
        Result<ImageReader> in = ImageReader::open_raw(raw_in, layout);
        ASSERT_TRUE(in);
        if (sf.is_indexed()) in->set_palette(*src.palette());
        const ImageDescription target{
            df, space, df.is_indexed() ? std::make_shared<const Palette>(to_palette) : nullptr};
        Result<ImageWriter> out = ImageWriter::create(dir / "got.png", w, h, target);
        ASSERT_TRUE(out);
        Result<Pipeline> plan = Pipeline::make(in->description(), out->stored());
        ASSERT_TRUE(plan);
        if (threads == 1) {
          // The whole image converted once to what the file stores, and written.
          Result<Image> stored = Image::make(w, h, out->stored().format);
          ASSERT_TRUE(stored);
          stored->set_space(out->stored().space);
          if (out->stored().palette) stored->set_palette(*out->stored().palette);
          ASSERT_TRUE(convert(std::as_const(src).view(), stored->view()));
          ASSERT_TRUE(write_image(png_expected, std::as_const(*stored).view()));
        }
        Result<WriteReport> done = convert_stream(*in, *plan, *out, {threads, nullptr});
        ASSERT_TRUE(done) << done.error().message;
        ASSERT_EQ(file_bytes(dir / "got.png"), file_bytes(png_expected))
            << sf.name << " -> " << df.name << " png on " << threads << " threads";
      }
    }
  }
}

// A bad index in a late strip is reported with its row in the image, and
// the unfinished writer leaves no file.
TEST(ConvertStream, ABadIndexNamesItsRowInTheImageAndLeavesNoFile) {
  TempDir dir;
  const std::size_t w = 40, h = 2000;
  Result<Image> src = Image::make(w, h, INDEXED8);
  ASSERT_TRUE(src);
  src->view().row(1500)[3] = std::byte{200};
  ASSERT_TRUE(write_raw(dir / "in.raw", std::as_const(*src).view()));
  for (unsigned threads : {1u, 2u}) {
    Result<ImageReader> in = ImageReader::open_raw(dir / "in.raw", *make_layout(w, h, INDEXED8));
    ASSERT_TRUE(in);
    in->set_palette(palette_of(4));
    {
      Result<ImageWriter> out =
          ImageWriter::create(dir / "out.png", w, h, {RGB888, sRGB_space(), nullptr});
      ASSERT_TRUE(out);
      Result<Pipeline> plan = Pipeline::make(in->description(), out->stored());
      ASSERT_TRUE(plan);
      Result<WriteReport> done = convert_stream(*in, *plan, *out, {threads, nullptr});
      ASSERT_FALSE(done);
      EXPECT_EQ(done.error().message,
                "pixel (3, 1500) has index 200, beyond the palette's 4 entries");
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                            std::filesystem::directory_iterator()),
              1);  // in.raw alone: no temporary left
  }
}

// Dithering a PNG by strips writes the file dither() of the whole image and
// write_image() write, for diffusion (raster and serpentine) and ordered
// methods, to grey, levels, a packed format (raw) and a palette; the image
// is tall enough for several strips.
TEST(DitherStream, EqualsDitheringTheWholeImage) {
  TempDir dir;
  const std::size_t w = 64, h = 700;
  const Image src = pattern(RGBA8888, w, h);
  ASSERT_TRUE(write_image(dir / "in.png", std::as_const(src).view()));
  const Palette ega = palette_of(16);
  struct Case {
    DitherMethod method;
    bool serpentine;
    DitherTarget target;
    bool raw;
  };
  const Case cases[] = {
      {DitherMethod::FloydSteinberg, false, DitherTarget::grey(2), false},
      {DitherMethod::FloydSteinberg, true, DitherTarget::to_palette(ega), false},
      {DitherMethod::JarvisJudiceNinke, false, DitherTarget::per_channel(3), false},
      {DitherMethod::Atkinson, false, DitherTarget::pixel_format(RGB565), true},
      {DitherMethod::Bayer8, false, DitherTarget::to_palette(ega), false},
      {DitherMethod::BlueNoise, false, DitherTarget::per_channel(2), false},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(dither_method_info(c.method).name));
    DitherOptions o;
    o.method = c.method;
    o.serpentine = c.serpentine;
    Result<ImageFile> whole = read_image(dir / "in.png");
    ASSERT_TRUE(whole);
    Result<Image> dithered = dither(std::as_const(whole->image).view(), c.target, o);
    ASSERT_TRUE(dithered) << dithered.error().message;
    const auto expected = dir / (c.raw ? "expected.raw" : "expected.png");
    const auto got = dir / (c.raw ? "got.raw" : "got.png");
    if (c.raw)
      ASSERT_TRUE(write_raw(expected, std::as_const(*dithered).view()));
    else
      ASSERT_TRUE(write_image(expected, std::as_const(*dithered).view()));

    Result<ImageReader> in = ImageReader::open(dir / "in.png");
    ASSERT_TRUE(in);
    const ImageDescription out = ImageDescription::of(std::as_const(*dithered).view());
    Result<ImageWriter> writer =
        c.raw ? ImageWriter::create_raw(got, dithered->layout(), out.space, out.palette)
              : ImageWriter::create(got, w, h, out);
    ASSERT_TRUE(writer);
    Result<WriteReport> done = dither_stream(*in, c.target, o, *writer);
    ASSERT_TRUE(done) << done.error().message;
    EXPECT_EQ(file_bytes(got), file_bytes(expected));
  }
}

TEST(ConvertStream, RefusesAPlanOfOtherFormats) {
  TempDir dir;
  const Image src = pattern(RGB888, 8, 8);
  ASSERT_TRUE(write_image(dir / "in.png", std::as_const(src).view()));
  Result<ImageReader> in = ImageReader::open(dir / "in.png");
  ASSERT_TRUE(in);
  Result<ImageWriter> out =
      ImageWriter::create(dir / "out.png", 8, 8, {RGB888, sRGB_space(), nullptr});
  ASSERT_TRUE(out);
  Result<Pipeline> plan = Pipeline::make({BGR888, sRGB_space(), nullptr}, out->stored());
  ASSERT_TRUE(plan);
  EXPECT_FALSE(convert_stream(*in, *plan, *out));
}

}  // namespace
}  // namespace colourconv::fb
