#include "colourconv/fb/io/raw.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "framebuffer/io/io_test_support.hpp"

namespace colourconv::fb {
namespace {

using namespace formats;
using test::TempDir;

std::vector<std::uint8_t> file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Pixels and padding both patterned, so that a lost or moved byte shows.
Image padded(const PixelFormat& f, std::size_t w, std::size_t h, std::size_t stride,
             ScanOrder order = {}) {
  Image image = *Image::make(*make_layout(w, h, f, stride, order));
  for (std::size_t i = 0; i < image.bytes().size(); ++i)
    image.bytes()[i] = static_cast<std::byte>(i * 31 + 7);
  return image;
}

TEST(Raw, AsLaidKeepsStridePaddingAndScanOrder) {
  for (const ScanOrder order : {ScanOrder::linear(), ScanOrder::interleaved(3)}) {
    TempDir dir;
    const Image image = padded(RGB888, 20, 20, 64, order);
    const auto path = dir / "fb.raw";
    Result<std::size_t> n = write_raw(path, image.view());
    ASSERT_TRUE(n) << n.error().message;
    EXPECT_EQ(*n, 64u * 19 + 60);  // the last row's padding is not part of a dump
    EXPECT_EQ(std::filesystem::file_size(path), *n);
    const auto bytes = file_bytes(path);
    for (std::size_t i = 0; i < bytes.size(); ++i)
      ASSERT_EQ(bytes[i], static_cast<std::uint8_t>(image.bytes()[i])) << i;

    Result<Image> back = read_raw(path, image.layout());
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->layout().stride, 64u);
    EXPECT_EQ(back->layout().order, order);
    for (std::size_t i = 0; i < *n; ++i) ASSERT_EQ(back->bytes()[i], image.bytes()[i]) << i;
    EXPECT_EQ(dir.entries(), std::set<std::string>{"fb.raw"});
  }
}

TEST(Raw, TightWritesDisplayRowsWithoutPadding) {
  TempDir dir;
  const Image image = padded(GREY1, 13, 9, 4, ScanOrder::interleaved(2));
  const auto path = dir / "tight.raw";
  Result<std::size_t> n = write_raw(path, image.view(), RawWrite::Tight);
  ASSERT_TRUE(n) << n.error().message;
  EXPECT_EQ(*n, 2u * 9);  // 13 one-bit pixels: 2 bytes a row
  Result<Image> back = read_raw(path, *make_layout(13, 9, GREY1));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(test::pixel_bytes(std::as_const(*back).view()), test::pixel_bytes(image.view()));
}

TEST(Raw, ATruncatedFileSaysHowBigItIsAndWhatWasExpected) {
  TempDir dir;
  const auto path = dir / "file.raw";
  std::ofstream(path, std::ios::binary) << std::string(1000, 'x');
  Result<Image> r = read_raw(path, *make_layout(20, 20, RGB888, 60));
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message,
            path.string() + " is 1000 bytes, 1200 expected for 20x20 RGB888 with stride 60");
  Result<Image> at = read_raw(path, *make_layout(10, 10, GREY8), 950);
  ASSERT_FALSE(at);
  EXPECT_EQ(at.error().message, path.string() +
                                    " is 1000 bytes, 1050 expected for 10x10 GREY8 with stride "
                                    "10 at offset 950");
  // Exactly enough, and more than enough (a trailer), are fine.
  EXPECT_TRUE(read_raw(path, *make_layout(10, 10, GREY8), 900));
  EXPECT_TRUE(read_raw(path, *make_layout(10, 10, GREY8)));
}

TEST(Raw, OffsetSkipsAHeader) {
  TempDir dir;
  const auto path = dir / "with-header.raw";
  std::string bytes = "HEAD";
  for (int i = 0; i < 6; ++i) bytes += static_cast<char>(10 + i);
  std::ofstream(path, std::ios::binary) << bytes;
  Result<Image> r = read_raw(path, *make_layout(3, 2, GREY8), 4);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(static_cast<int>(r->view().row(1)[2]), 15);
}

TEST(Raw, ErrorsNameTheFile) {
  TempDir dir;
  Result<Image> missing = read_raw(dir / "none.raw", *make_layout(2, 2, GREY8));
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message.rfind((dir / "none.raw").string() + ": cannot open", 0), 0u)
      << missing.error().message;
  ImageLayout bad{4, 4, 2, RGB888, {}};  // stride below the row
  Result<Image> layout = read_raw(dir / "none.raw", bad);
  ASSERT_FALSE(layout);
  EXPECT_NE(layout.error().message.find("stride 2 is smaller"), std::string::npos);
  Result<std::size_t> nowhere =
      write_raw(dir / "no-such-folder" / "x.raw", test::pattern_image(GREY8).view());
  ASSERT_FALSE(nowhere);
  EXPECT_NE(nowhere.error().message.find("cannot create a temporary file"), std::string::npos)
      << nowhere.error().message;
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace colourconv::fb
