// The PNG writer's image data, made on several threads (png_idat.hpp):
// for every format a PNG holds, the same bytes on 1, 2 and 3 threads; the
// pixels read back as written; and, inflated, the very filtered rows that
// libpng's own writer makes with its default filter heuristic.
#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "colourconv/fb/io/image_file.hpp"
#include "framebuffer/io/io_test_support.hpp"

namespace colourconv::fb {
namespace {

using test::TempDir;

std::vector<std::uint8_t> file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The IDAT chunks' data joined and inflated (RFC 1950): the filtered rows,
// `size` bytes of them.
std::vector<std::uint8_t> inflated_idat(const std::vector<std::uint8_t>& png, std::size_t size) {
  std::vector<std::uint8_t> stream;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t length = std::uint32_t{png[at]} << 24 | std::uint32_t{png[at + 1]} << 16 |
                                 std::uint32_t{png[at + 2]} << 8 | png[at + 3];
    if (std::string(png.begin() + static_cast<std::ptrdiff_t>(at + 4),
                    png.begin() + static_cast<std::ptrdiff_t>(at + 8)) == "IDAT")
      stream.insert(stream.end(), png.begin() + static_cast<std::ptrdiff_t>(at + 8),
                    png.begin() + static_cast<std::ptrdiff_t>(at + 8 + length));
    at += 12 + length;
  }
  std::vector<std::uint8_t> out(size + 1);  // one more: a longer stream shows
  uLongf got = static_cast<uLongf>(out.size());
  EXPECT_EQ(uncompress(out.data(), &got, stream.data(), static_cast<uLong>(stream.size())), Z_OK);
  out.resize(got);
  return out;
}

// libpng's writer with its defaults (filters, zlib level and strategy).
bool write_with_libpng(png_structp png, png_infop info, std::FILE* file, const ConstImageView* v,
                       int bit_depth, int colour_type, const png_color* plte, int plte_size,
                       std::vector<png_bytep>* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(v->width()),
               static_cast<png_uint_32>(v->height()), bit_depth, colour_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (plte_size > 0) png_set_PLTE(png, info, plte, plte_size);
  png_write_info(png, info);
  if (bit_depth == 16) png_set_swap(png);
  png_write_image(png, rows->data());
  png_write_end(png, info);
  return true;
}

std::vector<std::uint8_t> libpng_filtered_rows(const ConstImageView& v,
                                               const std::filesystem::path& path) {
  const PixelFormat& f = v.format();
  int colour_type = PNG_COLOR_TYPE_GRAY, channels = 1;
  if (f.is_indexed()) colour_type = PNG_COLOR_TYPE_PALETTE;
  if (f == formats::GREYA88 || f == formats::GREYA1616)
    colour_type = PNG_COLOR_TYPE_GRAY_ALPHA, channels = 2;
  if (f == formats::RGB888 || f == formats::RGB161616)
    colour_type = PNG_COLOR_TYPE_RGB, channels = 3;
  if (f == formats::RGBA8888 || f == formats::RGBA16161616)
    colour_type = PNG_COLOR_TYPE_RGB_ALPHA, channels = 4;
  const int bit_depth = static_cast<int>(f.bits_per_pixel) / channels;
  std::vector<png_color> plte;
  if (v.palette())
    for (const Rgba8& e : v.palette()->entries()) plte.push_back({e.r, e.g, e.b});
  std::vector<png_bytep> rows;
  for (std::size_t y = 0; y < v.height(); ++y)
    rows.push_back(reinterpret_cast<png_bytep>(const_cast<std::byte*>(v.row(y))));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::FILE* file = std::fopen(path.c_str(), "wb");
  const bool ok = write_with_libpng(png, info, file, &v, bit_depth, colour_type, plte.data(),
                                    static_cast<int>(plte.size()), &rows);
  std::fclose(file);
  png_destroy_write_struct(&png, &info);
  EXPECT_TRUE(ok) << f.name;
  return inflated_idat(file_bytes(path), v.height() * (v.layout().row_bytes() + 1));
}

// Smooth ramps with noise, so that every filter wins on some rows.
Image test_image(const PixelFormat& f, std::size_t w, std::size_t h, std::uint32_t seed) {
  Image image = *Image::make(w, h, f);
  std::mt19937 rng(seed);
  const std::size_t row = image.layout().row_bytes();
  for (std::size_t y = 0; y < h; ++y) {
    std::byte* p = image.view().row(y);
    const unsigned kind = (y / 7) % 4;
    for (std::size_t i = 0; i < row; ++i) {
      const unsigned ramp = static_cast<unsigned>(i * 3 + y * 2);
      const unsigned v = kind == 0   ? static_cast<unsigned>(rng())
                         : kind == 1 ? ramp
                         : kind == 2 ? ramp + rng() % 5
                                     : static_cast<unsigned>((i / 9) * 40 + y);
      p[i] = static_cast<std::byte>(v);
    }
  }
  if (f.is_indexed()) {
    std::vector<Rgba8> entries(std::size_t{1} << f.bits_per_pixel);
    for (std::size_t i = 0; i < entries.size(); ++i)
      entries[i] = {static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(255 - i), 7, 255};
    image.set_palette(*Palette::make(entries));
  }
  return image;
}

TEST(PngImageData, SameBytesOnEveryThreadCountAndLibpngsFilteredRows) {
  using namespace formats;
  const PixelFormat kFormats[] = {GREY1,        GREY2,     GREY4,    GREY8,     GREY16,
                                  GREYA88,      GREYA1616, RGB888,   RGB161616, RGBA8888,
                                  RGBA16161616, INDEXED1,  INDEXED2, INDEXED4,  INDEXED8};
  TempDir dir;
  // 1×1; a few rows; and rows enough for several 256 KiB segments.
  const std::size_t sizes[][2] = {{1, 1}, {37, 5}, {700, 400}};
  for (const PixelFormat& f : kFormats)
    for (const auto& size : sizes) {
      const Image image = test_image(f, size[0], size[1], 7);
      const std::string what =
          std::string(f.name) + " " + std::to_string(size[0]) + "x" + std::to_string(size[1]);
      std::vector<std::uint8_t> first;
      for (unsigned threads : {1u, 2u, 3u}) {
        WriteOptions o;
        o.convert.threads = threads;
        const std::filesystem::path path = dir / (threads == 1 ? "t1.png" : "tn.png");
        ASSERT_TRUE(write_image(path, image.view(), o)) << what;
        const std::vector<std::uint8_t> bytes = file_bytes(path);
        if (threads == 1)
          first = bytes;
        else
          ASSERT_EQ(bytes, first) << what << ", " << threads << " threads";
      }
      const std::filesystem::path path = dir / "t1.png";
      Result<ImageFile> back = read_image(path);
      ASSERT_TRUE(back) << what << ": " << back.error().message;
      ASSERT_EQ(back->image.format(), f) << what;
      EXPECT_EQ(test::pixel_bytes(back->image.view()), test::pixel_bytes(image.view())) << what;
      const std::vector<std::uint8_t> ours =
          inflated_idat(first, image.height() * (image.layout().row_bytes() + 1));
      EXPECT_EQ(ours.size(), image.height() * (image.layout().row_bytes() + 1)) << what;
      EXPECT_EQ(ours, libpng_filtered_rows(image.view(), dir / "libpng.png")) << what;
    }
}

}  // namespace
}  // namespace colourconv::fb
