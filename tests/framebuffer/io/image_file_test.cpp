#include "colourconv/fb/io/image_file.hpp"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <fstream>

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/half.hpp"
#include "colourconv/models/rgb_space.hpp"
#include "framebuffer/io/io_test_support.hpp"
#include "framebuffer/io/png_inspect.hpp"

namespace colourconv::fb {
namespace {

using namespace formats;
using test::pixel_bytes;
using test::TempDir;

RgbSpace space(const char* name) {
  Result<RgbSpace> s = rgb_space_by_name(name);
  EXPECT_TRUE(s) << name;
  return *s;
}

std::set<std::string> only(const std::string& name) {
  return {name};
}

// Written in a format the type holds, read back: the same format, the same
// bytes, the same space, and nothing else left in the folder.
void expect_exact_round_trip(const std::string& ext, const PixelFormat& f,
                             const char* space_name = "srgb") {
  SCOPED_TRACE(ext + " " + std::string(f.name));
  TempDir dir;
  Image image = test::pattern_image(f);
  image.set_space(space(space_name));
  const auto path = dir / ("image" + ext);
  Result<WriteReport> report = write_image(path, std::as_const(image).view());
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_EQ(report->format, f);
  EXPECT_FALSE(report->converted);
  Result<ImageFile> file = read_image(path);
  ASSERT_TRUE(file) << file.error().message;
  EXPECT_EQ(file->image.format().name, f.name);
  EXPECT_EQ(file->image.width(), image.width());
  EXPECT_EQ(file->image.height(), image.height());
  EXPECT_EQ(pixel_bytes(std::as_const(file->image).view()),
            pixel_bytes(std::as_const(image).view()));
  EXPECT_EQ(file->image.space().name, space_name);
  EXPECT_EQ(dir.entries(), only("image" + ext));
}

TEST(ImageFile, PngRoundTripsEveryNativeFormat) {
  for (const PixelFormat& f : {GREY1, GREY2, GREY4, GREY8, GREY16, GREYA88, GREYA1616, RGB888,
                               RGB161616, RGBA8888, RGBA16161616})
    expect_exact_round_trip(".png", f);
}

TEST(ImageFile, TiffRoundTripsIntegersHalfFloatAndAssociatedAlpha) {
  for (const PixelFormat& f :
       {GREY8, GREY16, GREY32F, GREYA88, GREYA1616, RGB888, RGB161616, RGB16F, RGB32F, RGBA8888,
        RGBA16161616, RGBA16F, RGBA32F, RGBA8888_PRE, RGBA16161616_PRE, RGBA16F_PRE, RGBA32F_PRE})
    expect_exact_round_trip(".tif", f);
}

TEST(ImageFile, OpenExrRoundTripsHalfAndFloatLinear) {
  for (const PixelFormat& f : {RGB16F, RGB32F, RGBA16F_PRE, RGBA32F_PRE, GREY32F})
    expect_exact_round_trip(".exr", f, "srgb-linear");
  expect_exact_round_trip(".exr", RGB16F, "display-p3-linear");
}

TEST(ImageFile, BmpAndTgaRoundTrip) {
  for (const PixelFormat& f : {GREY1, GREY4, GREY8, RGB888, RGBA8888})
    expect_exact_round_trip(".bmp", f);
  for (const PixelFormat& f : {GREY8, GREYA88, RGB888, RGBA8888})
    expect_exact_round_trip(".tga", f);
}

// Rows are written in display order whatever the view's stride and scan
// order; the file holds the pixels, not the padding.
TEST(ImageFile, StridesAndScanOrdersAreWrittenInDisplayOrder) {
  TempDir dir;
  Image stored = *Image::make(*make_layout(31, 12, RGB888, 100, ScanOrder::interleaved(3)));
  for (std::size_t i = 0; i < stored.bytes().size(); ++i)
    stored.bytes()[i] = static_cast<std::byte>(i * 7 + 3);
  Image linear = *Image::make(31, 12, RGB888);
  ASSERT_TRUE(convert(stored.view(), linear.view()));
  for (const char* name : {"s.png", "s.tif", "s.bmp", "s.tga"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(write_image(dir / name, std::as_const(stored).view()));
    Result<ImageFile> file = read_image(dir / name);
    ASSERT_TRUE(file) << file.error().message;
    EXPECT_EQ(pixel_bytes(std::as_const(file->image).view()),
              pixel_bytes(std::as_const(linear).view()));
  }
}

// Smooth waves, different in each channel: what the JPEG tolerance is for.
Image smooth_image(const PixelFormat& f, std::size_t w, std::size_t h) {
  Image image = *Image::make(w, h, f);
  const std::size_t n = f.channel_count;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x)
      for (std::size_t c = 0; c < n; ++c) {
        const double t = 2 * 3.141592653589793 *
                         (static_cast<double>(x) / static_cast<double>(w) * (0.5 + 0.3 * c) +
                          static_cast<double>(y) / static_cast<double>(h) * (0.7 - 0.2 * c));
        image.view().row(y)[n * x + c] =
            static_cast<std::byte>(std::lround(255 * (0.5 + 0.35 * std::sin(t))));
      }
  return image;
}

// JPEG is lossy: the tolerance (io_test_support.hpp) is for smooth images.
TEST(ImageFile, JpegRoundTripsWithinTheStatedTolerance) {
  for (const PixelFormat& f : {RGB888, GREY8}) {
    SCOPED_TRACE(std::string(f.name));
    TempDir dir;
    const Image image = smooth_image(f, 64, 48);
    const auto path = dir / "image.jpg";
    Result<WriteReport> report = write_image(path, image.view());
    ASSERT_TRUE(report) << report.error().message;
    Result<ImageFile> file = read_image(path);
    ASSERT_TRUE(file) << file.error().message;
    ASSERT_EQ(file->image.format(), f);
    const auto a = pixel_bytes(image.view()), b = pixel_bytes(std::as_const(file->image).view());
    ASSERT_EQ(a.size(), b.size());
    double sum = 0;
    int worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const int d = std::abs(int{a[i]} - int{b[i]});
      sum += d;
      worst = std::max(worst, d);
    }
    EXPECT_LE(sum / static_cast<double>(a.size()), test::kJpegMeanCodes);
    EXPECT_LE(worst, test::kJpegMaxCodes);
    EXPECT_EQ(file->image.space().name, "srgb");
  }
}

// A format the type cannot hold is written in the nearest one it can, by
// fb::convert: reading the file gives exactly what convert gives.
TEST(ImageFile, OtherFormatsAreWrittenInTheNearestFormatByConvert) {
  struct Case {
    PixelFormat from;
    const char* ext;
    PixelFormat stored;
    const char* stored_space;
  };
  const Case cases[] = {
      {BGR888, ".png", RGB888, "srgb"},
      {BGRA8888, ".png", RGBA8888, "srgb"},
      {ARGB8888, ".tif", RGBA8888, "srgb"},
      {RGBX8888, ".png", RGB888, "srgb"},
      {XRGB8888, ".bmp", RGB888, "srgb"},
      {RGBA8888_PRE, ".png", RGBA8888, "srgb"},
      {RGB32F, ".png", RGB161616, "srgb"},
      {GREY2, ".tif", GREY8, "srgb"},
      {GREY2, ".bmp", GREY4, "srgb"},
      {GREY16, ".bmp", GREY8, "srgb"},
      {GREYA88, ".bmp", RGBA8888, "srgb"},
      {BGR888, ".exr", RGB16F, "srgb-linear"},
      {RGBA16161616, ".exr", RGBA32F_PRE, "srgb-linear"},
      {GREY32F, ".tga", GREY8, "srgb"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.from.name) + " " + c.ext);
    TempDir dir;
    const Image image = test::pattern_image(c.from);
    const auto path = dir / (std::string("image") + c.ext);
    Result<WriteReport> report = write_image(path, image.view());
    ASSERT_TRUE(report) << report.error().message;
    EXPECT_EQ(report->format, c.stored);
    EXPECT_TRUE(report->converted);
    Image expected = *Image::make(image.width(), image.height(), c.stored);
    expected.set_space(space(c.stored_space));
    ASSERT_TRUE(convert(image.view(), expected.view()));
    Result<ImageFile> file = read_image(path);
    ASSERT_TRUE(file) << file.error().message;
    EXPECT_EQ(file->image.format(), c.stored);
    EXPECT_EQ(pixel_bytes(std::as_const(file->image).view()),
              pixel_bytes(std::as_const(expected).view()));
    EXPECT_EQ(file->image.space().name, c.stored_space);
  }
}

TEST(ImageFile, PackedFormatsAreRefusedWithAdvice) {
  for (const PixelFormat& f : {RGB565, RGBA4444, RGBA1010102}) {
    TempDir dir;
    const Image image = test::pattern_image(f);
    Result<WriteReport> r = write_image(dir / "x.png", image.view());
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find(std::string(f.name) + " is a raw frame-buffer format"),
              std::string::npos)
        << r.error().message;
    EXPECT_NE(r.error().message.find("--raw"), std::string::npos);
    EXPECT_TRUE(dir.entries().empty());
  }
}

TEST(ImageFile, WhatATypeCannotHoldIsAnErrorAndNothingIsWritten) {
  TempDir dir;
  const Image rgba = test::pattern_image(RGBA8888);
  Result<WriteReport> jpeg = write_image(dir / "a.jpg", rgba.view());
  ASSERT_FALSE(jpeg);
  EXPECT_NE(jpeg.error().message.find("JPEG holds no alpha"), std::string::npos)
      << jpeg.error().message;

  Image p3 = test::pattern_image(RGB888);
  p3.set_space(space("display-p3"));
  Result<WriteReport> bmp = write_image(dir / "p3.bmp", std::as_const(p3).view());
  ASSERT_FALSE(bmp);
  EXPECT_NE(bmp.error().message.find("cannot record a colour space"), std::string::npos)
      << bmp.error().message;

  Result<WriteReport> unknown = write_image(dir / "x.xyz", rgba.view());
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().message.rfind(
                (dir / "x.xyz").string() + ": unknown image file type '.xyz'", 0),
            0u)
      << unknown.error().message;
  EXPECT_TRUE(dir.entries().empty());

  // Linear sRGB is re-encoded for BMP (same primaries: nothing is lost).
  Image linear = test::pattern_image(RGB32F);
  linear.set_space(space("srgb-linear"));
  Result<WriteReport> ok = write_image(dir / "linear.bmp", std::as_const(linear).view());
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_EQ(ok->format, RGB888);
}

// libpng refuses an image wider than its default user limit (10^6 pixels):
// the failure comes after the temporary file was made, and it is removed.
TEST(ImageFile, AFailedWriteLeavesNoFileAndNoTemporary) {
  TempDir dir;
  const Image wide = *Image::make(1'000'001, 1, GREY1);
  Result<WriteReport> r = write_image(dir / "wide.png", wide.view());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("libpng"), std::string::npos) << r.error().message;
  EXPECT_TRUE(dir.entries().empty());

  // An existing file is replaced whole, or not at all.
  const auto path = dir / "kept.png";
  ASSERT_TRUE(write_image(path, test::pattern_image(RGB888).view()));
  const auto before = std::filesystem::file_size(path);
  ASSERT_FALSE(write_image(path, test::pattern_image(RGB565).view()));
  EXPECT_EQ(std::filesystem::file_size(path), before);
  EXPECT_EQ(dir.entries(), only("kept.png"));
}

// --- colour spaces --------------------------------------------------------------------

void expect_space_round_trip(const std::string& ext, const PixelFormat& f, const char* name,
                             SpaceSource source, const char* tag) {
  SCOPED_TRACE(ext + " " + name);
  TempDir dir;
  Image image = test::pattern_image(f);
  const RgbSpace s = space(name);
  image.set_space(s);
  const auto path = dir / ("image" + ext);
  Result<WriteReport> report = write_image(path, std::as_const(image).view());
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_EQ(report->space_tag, tag);
  Result<ImageFile> file = read_image(path);
  ASSERT_TRUE(file) << file.error().message;
  EXPECT_EQ(file->space_source, source) << file->space_detail;
  const RgbSpace& got = file->image.space();
  EXPECT_EQ(got.name, s.name);
  for (auto [a, b] : {std::pair{got.red, s.red},
                      {got.green, s.green},
                      {got.blue, s.blue},
                      {got.white, s.white}}) {
    EXPECT_NEAR(a.x, b.x, test::kIccChromaticity);
    EXPECT_NEAR(a.y, b.y, test::kIccChromaticity);
  }
  EXPECT_EQ(got.transfer, s.transfer);
  EXPECT_TRUE(file->notes.empty()) << file->notes.front();
}

TEST(ImageFile, ColourSpacesTravelWithTheFile) {
  expect_space_round_trip(".png", RGB888, "display-p3", SpaceSource::IccProfile, "iCCP");
  expect_space_round_trip(".tif", RGB161616, "display-p3", SpaceSource::IccProfile, "ICC profile");
  expect_space_round_trip(".jpg", RGB888, "display-p3", SpaceSource::IccProfile, "ICC profile");
  expect_space_round_trip(".png", RGBA8888, "adobe-rgb", SpaceSource::IccProfile,
                          "iCCP + cHRM + gAMA");
  expect_space_round_trip(".tif", RGB16F, "rec2020", SpaceSource::IccProfile, "ICC profile");
  expect_space_round_trip(".tif", RGB888, "prophoto", SpaceSource::IccProfile, "ICC profile");
  // Grey pixels carry a grey profile (curve and white): sRGB's primaries
  // come back, which for grey is the same colorimetry.
  expect_space_round_trip(".png", GREY16, "rec709", SpaceSource::IccProfile, "iCCP + gAMA");
  expect_space_round_trip(".tif", GREY8, "srgb-linear", SpaceSource::IccProfile, "ICC profile");
  expect_space_round_trip(".png", RGB888, "srgb", SpaceSource::PngSrgb, "sRGB chunk");
  expect_space_round_trip(".exr", RGB32F, "display-p3-linear", SpaceSource::ExrChromaticities,
                          "chromaticities");
}

TEST(ImageFile, ACustomSpaceComesBackWithItsPrimariesAndGamma) {
  TempDir dir;
  // Display P3's primaries with gamma 2.2: the primaries are the built-in's
  // exactly, the transfer the gamma.
  Image image = test::pattern_image(RGB888);
  image.set_space(space("rgb:0.68,0.32,0.265,0.69,0.15,0.06,D65,gamma:2.2"));
  ASSERT_TRUE(write_image(dir / "a.png", std::as_const(image).view()));
  Result<ImageFile> a = read_image(dir / "a.png");
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_EQ(a->image.space().transfer, TransferFunction::pure_gamma(2.2));
  EXPECT_EQ(a->image.space().red, (xy{0.68, 0.32}));
  EXPECT_EQ(a->image.space().name, "rgb:0.68,0.32,0.265,0.69,0.15,0.06,D65,gamma:2.2");

  // Far from every built-in: within the profile's precision, and the name
  // parses back to that space.
  image.set_space(space("rgb:0.7,0.29,0.18,0.74,0.13,0.05,0.31,0.33,gamma:1.9"));
  ASSERT_TRUE(write_image(dir / "b.tif", std::as_const(image).view()));
  Result<ImageFile> b = read_image(dir / "b.tif");
  ASSERT_TRUE(b) << b.error().message;
  const RgbSpace& s = b->image.space();
  EXPECT_NEAR(s.red.x, 0.7, test::kIccChromaticity);
  EXPECT_NEAR(s.green.y, 0.74, test::kIccChromaticity);
  EXPECT_NEAR(s.blue.x, 0.13, test::kIccChromaticity);
  EXPECT_NEAR(s.white.x, 0.31, test::kIccChromaticity);
  EXPECT_NEAR(s.white.y, 0.33, test::kIccChromaticity);
  EXPECT_EQ(s.transfer, TransferFunction::pure_gamma(1.9));
  Result<RgbSpace> reparsed = rgb_space_by_name(s.name);
  ASSERT_TRUE(reparsed) << reparsed.error().message;
  EXPECT_EQ(reparsed->red, s.red);
}

TEST(ImageFile, PngColourChunksWithoutAProfile) {
  TempDir dir;
  using test::png_detail::Chunks;
  using Chromaticities = std::optional<std::array<double, 8>>;  // wx, wy, rx, ry, gx, gy, bx, by
  auto chunks = [](bool srgb, Chromaticities chrm, std::optional<double> file_gamma) {
    Chunks c;
    c.srgb = srgb, c.chrm = chrm, c.file_gamma = file_gamma;
    return c;
  };
  struct Case {
    Chunks chunks;
    SpaceSource source;
    const char* name;
  };
  const Case cases[] = {
      {chunks(false, {}, {}), SpaceSource::Untagged, "srgb"},
      {chunks(true, {}, {}), SpaceSource::PngSrgb, "srgb"},
      // ITU-R BT.2020 primaries, gamma 2.4: the built-in rec2020 (BT.1886).
      {chunks(false, std::array{0.3127, 0.329, 0.708, 0.292, 0.17, 0.797, 0.131, 0.046}, 1 / 2.4),
       SpaceSource::PngChromaticities, "rec2020"},
      {chunks(false, std::array{0.3127, 0.329, 0.68, 0.32, 0.265, 0.69, 0.15, 0.06}, 1.0),
       SpaceSource::PngChromaticities, "display-p3-linear"},
      // gAMA alone: sRGB's primaries with that gamma (0.45455 → 2.2).
      {chunks(false, {}, 0.45455), SpaceSource::PngChromaticities,
       "rgb:0.64,0.33,0.3,0.6,0.15,0.06,D65,gamma:2.2"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const auto path = dir / "chunks.png";
    ASSERT_TRUE(test::write_png_with_chunks(path, c.chunks));
    Result<ImageFile> file = read_image(path);
    ASSERT_TRUE(file) << file.error().message;
    EXPECT_EQ(file->space_source, c.source) << file->space_detail;
    EXPECT_EQ(file->image.space().name, c.name);
    EXPECT_EQ(file->image.format(), RGB888);
  }
}

TEST(ImageFile, InterlacedPngsAndColourKeysAreRead) {
  TempDir dir;
  using test::png_detail::Chunks;
  Chunks chunks;
  chunks.interlaced = true;
  chunks.key = std::array<png_uint_16, 3>{40, 60, 128};  // pixel (1, 1)
  const auto path = dir / "adam7-key.png";
  ASSERT_TRUE(test::write_png_with_chunks(path, chunks, 5, 4));
  Result<ImageFile> file = read_image(path);
  ASSERT_TRUE(file) << file.error().message;
  ASSERT_EQ(file->image.format(), RGBA8888);
  const ConstImageView v = std::as_const(file->image).view();
  for (std::size_t y = 0; y < 4; ++y)
    for (std::size_t x = 0; x < 5; ++x) {
      const auto* p = reinterpret_cast<const std::uint8_t*>(v.row(y)) + 4 * x;
      EXPECT_EQ(p[0], 40 * x);
      EXPECT_EQ(p[1], 60 * y);
      EXPECT_EQ(p[2], 128);
      EXPECT_EQ(p[3], x == 1 && y == 1 ? 0 : 255) << x << "," << y;
    }
}

TEST(ImageFile, UntaggedFilesAreSrgbAndOpenExrIsLinearRec709) {
  TempDir dir;
  const Image image = test::pattern_image(RGB888);
  WriteOptions untagged;
  untagged.tag_space = false;
  for (const char* name : {"u.png", "u.tif", "u.jpg", "u.tga", "u.bmp"}) {
    SCOPED_TRACE(name);
    Result<WriteReport> w = write_image(dir / name, image.view(), untagged);
    ASSERT_TRUE(w) << w.error().message;
    EXPECT_EQ(w->space_tag, "none");
    Result<ImageFile> file = read_image(dir / name);
    ASSERT_TRUE(file) << file.error().message;
    EXPECT_EQ(file->image.space().name, "srgb");
    EXPECT_TRUE(file->space_source == SpaceSource::Untagged ||
                file->space_source == SpaceSource::OiioColourSpace)
        << file->space_detail;
  }
  const auto png = test::inspect_png(dir / "u.png");
  EXPECT_FALSE(png.srgb || png.iccp || png.chrm || png.gama);

  Image linear = test::pattern_image(RGB16F);
  linear.set_space(space("display-p3-linear"));
  ASSERT_TRUE(write_image(dir / "u.exr", std::as_const(linear).view(), untagged));
  Result<ImageFile> exr = read_image(dir / "u.exr");
  ASSERT_TRUE(exr) << exr.error().message;
  EXPECT_EQ(exr->space_source, SpaceSource::ExrDefault);
  EXPECT_EQ(exr->image.space().name, "rec709-linear");
}

TEST(ImageFile, AnSrgbImageWrittenToOpenExrIsLinearised) {
  TempDir dir;
  Image image = *Image::make(256, 1, GREY8);
  for (std::size_t x = 0; x < 256; ++x) image.view().row(0)[x] = static_cast<std::byte>(x);
  Result<WriteReport> w = write_image(dir / "ramp.exr", std::as_const(image).view());
  ASSERT_TRUE(w) << w.error().message;
  EXPECT_EQ(w->format, GREY32F);
  Result<ImageFile> file = read_image(dir / "ramp.exr");
  ASSERT_TRUE(file) << file.error().message;
  EXPECT_EQ(file->image.space().name, "srgb-linear");
  const auto* v = reinterpret_cast<const float*>(std::as_const(file->image).view().row(0));
  for (int code = 0; code < 256; ++code)
    EXPECT_NEAR(v[code], sRGB_decode(code / 255.0), 1e-6) << code;
}

// --- reading errors --------------------------------------------------------------------

TEST(ImageFile, ReadErrorsNameTheFileAndWhatWasExpected) {
  TempDir dir;
  auto starts_with_path = [](const Error& e, const std::filesystem::path& p) {
    return e.message.rfind(p.string() + ": ", 0) == 0;
  };
  const auto missing = dir / "missing.png";
  Result<ImageFile> a = read_image(missing);
  ASSERT_FALSE(a);
  EXPECT_TRUE(starts_with_path(a.error(), missing)) << a.error().message;
  EXPECT_NE(a.error().message.find("cannot open"), std::string::npos);

  Result<ImageFile> folder = read_image(dir.path());
  ASSERT_FALSE(folder);
  EXPECT_NE(folder.error().message.find("is a folder"), std::string::npos);

  const auto empty = dir / "empty.png";
  std::ofstream(empty).close();
  Result<ImageFile> e = read_image(empty);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("empty file"), std::string::npos) << e.error().message;

  const auto text = dir / "text.png";
  std::ofstream(text) << "not an image at all\n";
  Result<ImageFile> t = read_image(text);
  ASSERT_FALSE(t);
  EXPECT_TRUE(starts_with_path(t.error(), text)) << t.error().message;
  EXPECT_NE(t.error().message.find("expected"), std::string::npos);

  // Truncated files: a palette PNG (libpng), an RGB PNG and a TIFF
  // (OpenImageIO) and a palette BMP (ours).
  auto truncate_half = [](const std::filesystem::path& p) {
    std::filesystem::resize_file(p, std::filesystem::file_size(p) / 2);
  };
  Image indexed = *Image::make(64, 64, INDEXED8);
  for (std::size_t y = 0; y < 64; ++y)
    for (std::size_t x = 0; x < 64; ++x)
      indexed.view().row(y)[x] = static_cast<std::byte>((x * 13 + y * 7) % 200);
  std::vector<Rgba8> entries(200);
  for (std::size_t i = 0; i < entries.size(); ++i)
    entries[i] = {static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(255 - i), 7, 255};
  indexed.set_palette(*Palette::make(entries));
  for (const std::string name : {"cut.png", "cut.bmp"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(write_image(dir / name, std::as_const(indexed).view()));
    truncate_half(dir / name);
    Result<ImageFile> cut = read_image(dir / name);
    ASSERT_FALSE(cut);
    EXPECT_TRUE(starts_with_path(cut.error(), dir / name)) << cut.error().message;
  }
  const Image noisy = test::pattern_image(RGB161616, 200, 200);
  // Every type, JPEG included: libjpeg decodes a cut JPEG as far as it goes
  // and fills the rest with grey, which is not the file's image.
  for (const std::string name : {"cut-rgb.png", "cut.tif", "cut.exr", "cut.tga", "cut.jpg"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(write_image(dir / name, noisy.view()));
    truncate_half(dir / name);
    Result<ImageFile> cut = read_image(dir / name);
    ASSERT_FALSE(cut);
    EXPECT_TRUE(starts_with_path(cut.error(), dir / name)) << cut.error().message;
    EXPECT_EQ(cut.error().message.find('\n'), std::string::npos);
  }
  EXPECT_NE(read_image(dir / "cut.jpg").error().message.find("Premature end of JPEG file"),
            std::string::npos);
}

TEST(ImageFile, MoreThanFourChannelsAreNamedAsUnsupported) {
  TempDir dir;
  const auto path = dir / "five.tif";
  {
    auto out = OIIO::ImageOutput::create("tiff");
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(4, 2, 5, OIIO::TypeDesc::UINT8);
    spec.channelnames = {"R", "G", "B", "A", "Z"};
    spec.alpha_channel = 3;
    ASSERT_TRUE(out->open(path.string(), spec));
    const std::vector<unsigned char> pixels(4 * 2 * 5, 100);
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
    ASSERT_TRUE(out->close());
  }
  Result<ImageFile> r = read_image(path);
  ASSERT_FALSE(r);
  // (TIFF stores no channel names: OpenImageIO names the fifth "channel4".)
  EXPECT_NE(r.error().message.find(": 5 channels (R, G, B, A, "), std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find(") are unsupported; expected 1 (grey), 2 (grey, alpha), 3 "
                                   "(RGB) or 4 (RGBA)"),
            std::string::npos);
}

TEST(ImageFile, FileTypesByExtension) {
  EXPECT_EQ(*file_type_by_extension("a.PNG"), FileType::PNG);
  EXPECT_EQ(*file_type_by_extension("a.tiff"), FileType::TIFF);
  EXPECT_EQ(*file_type_by_extension("a.jpeg"), FileType::JPEG);
  EXPECT_EQ(*file_type_by_extension("dir.x/a.exr"), FileType::OpenEXR);
  EXPECT_EQ(*file_type_by_extension("a.bmp"), FileType::BMP);
  EXPECT_EQ(*file_type_by_extension("a.tga"), FileType::TGA);
  EXPECT_FALSE(file_type_by_extension("a"));
  EXPECT_FALSE(file_type_by_extension("a.gif"));
}

}  // namespace
}  // namespace colourconv::fb

namespace colourconv::fb {
namespace {

// A packed frame-buffer format goes into files as unpacked_format() says,
// and without loss: every pixel of every 16-bit packed format (all 65536
// words), and a spread of 32-bit words, comes back through the unpacked
// format to the same bytes. Other formats are their own unpacked format.
TEST(UnpackedFormat, PackedFormatsWidenWithoutLossAndTheRestStay) {
  for (const PixelFormat& f : pixel_formats()) {
    SCOPED_TRACE(std::string(f.name));
    const PixelFormat wide = unpacked_format(f);
    if (f.packing != Packing::Word) {
      EXPECT_EQ(wide, f);
      continue;
    }
    EXPECT_EQ(wide.packing, Packing::Bytes);
    EXPECT_EQ(wide.has_alpha(), f.has_alpha());
    EXPECT_TRUE(file_pixel_format(FileType::PNG, wide));
    const std::size_t n = f.bits_per_pixel == 16 ? 65536 : 70001;
    Image packed = *Image::make(n, 1, f);
    std::byte* row = packed.view().row(0);
    for (std::size_t x = 0; x < n; ++x) {
      // 16 bits: every word; 32 bits: an odd stride through them all.
      const std::uint32_t word = f.bits_per_pixel == 16
                                     ? static_cast<std::uint32_t>(x)
                                     : static_cast<std::uint32_t>(x * 2654435761u);
      for (std::size_t b = 0; b < f.bits_per_pixel / 8; ++b)
        row[x * f.bits_per_pixel / 8 + b] = static_cast<std::byte>(word >> (8 * b));
    }
    // Padding bits are not kept: the round trip writes them as ones.
    Image widened = *Image::make(n, 1, wide);
    ASSERT_TRUE(convert(std::as_const(packed).view(), widened.view()));
    Image back = *Image::make(n, 1, f);
    ASSERT_TRUE(convert(std::as_const(widened).view(), back.view()));
    Image expected = *Image::make(n, 1, f);
    Image floats = *Image::make(n, 1, formats::RGBA32F);
    ASSERT_TRUE(convert(std::as_const(packed).view(), floats.view()));
    ASSERT_TRUE(convert(std::as_const(floats).view(), expected.view()));
    EXPECT_TRUE(std::equal(back.bytes().begin(), back.bytes().end(), expected.bytes().begin()));
  }
}

}  // namespace
}  // namespace colourconv::fb
