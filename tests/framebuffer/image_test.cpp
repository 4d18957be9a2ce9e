#include "colourconv/fb/image.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace colourconv::fb {
namespace {

using namespace formats;

// The course text's addresses: A = x + W·y for one byte a pixel, A = 3x + S·y
// for RGB888 with a stride S; in general x·bytes_per_pixel + y·stride.
TEST(ImageView, PixelsSitWhereTheAddressFormulaSays) {
  for (const PixelFormat& f : pixel_formats()) {
    if (f.packing == Packing::SubByte) continue;
    SCOPED_TRACE(std::string(f.name));
    const std::size_t width = 7, height = 5, stride = f.bytes_per_pixel() * width + 3;
    auto image = Image::make(width, height, f, stride);
    ASSERT_TRUE(image);
    const ImageView v = image->view();
    for (std::size_t y = 0; y < height; ++y) {
      const std::ptrdiff_t row = v.row(y) - v.data();
      EXPECT_EQ(row, static_cast<std::ptrdiff_t>(y * stride));
    }
    EXPECT_EQ(v.layout().size_bytes(), stride * (height - 1) + f.bytes_per_pixel() * width);
  }
  auto grey = Image::make(10, 4, GREY8);
  ASSERT_TRUE(grey);
  EXPECT_EQ(grey->view().row(3) + 2 - grey->view().data(), 2 + 10 * 3);  // A = x + W·y
  auto rgb = Image::make(10, 4, RGB888, 32);
  ASSERT_TRUE(rgb);
  EXPECT_EQ(rgb->view().row(3) + 3 * 2 - rgb->view().data(), 3 * 2 + 32 * 3);  // A = 3x + S·y
}

TEST(ImageView, CropSharesStorageAndKeepsTheStride) {
  auto image = Image::make(16, 8, RGBA8888, 80);
  ASSERT_TRUE(image);
  const ImageView v = image->view();
  auto crop = v.crop(3, 2, 5, 4);
  ASSERT_TRUE(crop);
  EXPECT_EQ(crop->data(), v.data() + 2 * 80 + 3 * 4);
  EXPECT_EQ(crop->stride(), 80u);
  EXPECT_EQ(crop->width(), 5u);
  EXPECT_FALSE(v.crop(12, 0, 5, 1));  // beyond the right edge
  auto bits = Image::make(16, 2, GREY1);
  ASSERT_TRUE(bits);
  EXPECT_TRUE(bits->view().crop(8, 0, 8, 2));
  EXPECT_FALSE(bits->view().crop(3, 0, 8, 2));  // not on a byte
}

TEST(ScanOrder, InterleaveIsAPermutationThatGroupsEveryNthRow) {
  for (std::size_t height : {1u, 2u, 7u, 8u, 100u, 201u})
    for (std::size_t ways : {1u, 2u, 3u, 4u, 8u}) {
      const ScanOrder order = ScanOrder::interleaved(ways);
      std::vector<std::size_t> stored(height);
      for (std::size_t y = 0; y < height; ++y) stored[y] = order.stored_row(y, height);
      std::vector<std::size_t> sorted = stored;
      std::sort(sorted.begin(), sorted.end());
      std::vector<std::size_t> all(height);
      std::iota(all.begin(), all.end(), 0);
      EXPECT_EQ(sorted, all) << height << " rows, " << ways << " ways";
      // Rows 0, n, 2n, … come first, in order, then 1, n+1, …
      std::size_t next = 0;
      for (std::size_t g = 0; g < ways; ++g)
        for (std::size_t y = g; y < height; y += ways) EXPECT_EQ(stored[y], next++);
    }
}

// The ZX Spectrum's bitmap: display row y (0–191) starts at address
// 0x4000 + 32·stored(y), with the address bits 010 y7 y6 y2 y1 y0 y5 y4 y3 x4…x0
// — the Spectrum's memory map, written here as the hardware computes it.
TEST(ScanOrder, ZXSpectrumMatchesTheScreenAddressBits) {
  const ScanOrder zx = ScanOrder::zx_spectrum();
  for (std::size_t y = 0; y < 192; ++y) {
    const std::size_t address = 0x4000 | ((y >> 6) & 3) << 11 | (y & 7) << 8 | ((y >> 3) & 7) << 5;
    EXPECT_EQ(0x4000 + 32 * zx.stored_row(y, 192), address) << "row " << y;
  }
  EXPECT_EQ(zx.stored_row(1, 192), 8u);  // the second scan line is 256 bytes on
  EXPECT_EQ(zx.stored_row(8, 192), 1u);  // the second character row is 32 bytes on
  EXPECT_FALSE(zx.check(100));
  auto screen = Image::make(256, 192, GREY1, 0, zx);
  ASSERT_TRUE(screen);
  EXPECT_EQ(screen->view().row(1) - screen->view().data(), 8 * 32);
}

TEST(ScanOrder, Names) {
  EXPECT_EQ(scan_order_by_name("interleave:4")->ways, 4u);
  EXPECT_EQ(scan_order_by_name("zx-spectrum")->kind, ScanOrderKind::ZXSpectrum);
  EXPECT_FALSE(scan_order_by_name("interleave:0"));
  EXPECT_FALSE(scan_order_by_name("interleave:x"));
  EXPECT_FALSE(scan_order_by_name("spiral"));
}

TEST(Image, BadLayoutsAreErrorsThatSayWhy) {
  const auto message = [](const Result<Image>& r) { return r ? std::string() : r.error().message; };
  EXPECT_NE(message(Image::make(0, 5, RGB888)).find("at least 1"), std::string::npos);
  EXPECT_NE(message(Image::make(5, 0, RGB888)).find("at least 1"), std::string::npos);
  EXPECT_NE(message(Image::make(10, 2, RGB888, 29)).find("smaller than a row"), std::string::npos);
  EXPECT_NE(message(Image::make(std::size_t{1} << 40, std::size_t{1} << 40, RGBA32F)).find("limit"),
            std::string::npos);
  EXPECT_NE(message(Image::make(std::size_t{1} << 62, 1, RGBA32F)).find("does not fit"),
            std::string::npos);
}

TEST(ImageView, TooSmallABufferIsRefused) {
  std::vector<std::byte> bytes(10 * 3 * 2 - 1);
  auto layout = make_layout(10, 2, RGB888);
  ASSERT_TRUE(layout);
  const auto v = ImageView::make(bytes, *layout);
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().message.find("too small"), std::string::npos);
  bytes.push_back(std::byte{0});
  EXPECT_TRUE(ImageView::make(bytes, *layout));
}

TEST(Image, StorageIsZeroedPaddingIncluded) {
  auto image = Image::make(3, 3, RGB888, 12);
  ASSERT_TRUE(image);
  EXPECT_EQ(image->bytes().size(), 36u);
  EXPECT_TRUE(std::all_of(image->bytes().begin(), image->bytes().end(),
                          [](std::byte b) { return b == std::byte{0}; }));
}

// make_for_overwrite leaves the pixels to the decoder that writes them all,
// but clears the padding after every row, which no decoder writes: a raw
// dump of the image, padding included, is the same from run to run.
TEST(Image, StorageForOverwriteHasItsPaddingCleared) {
  auto layout = make_layout(3, 4, RGB888, 16);
  ASSERT_TRUE(layout);
  auto image = Image::make_for_overwrite(*layout);
  ASSERT_TRUE(image);
  EXPECT_EQ(image->bytes().size(), 64u);
  for (std::size_t y = 0; y < 4; ++y)
    for (std::size_t i = 9; i < 16; ++i) EXPECT_EQ(image->bytes()[16 * y + i], std::byte{0}) << y;
  EXPECT_FALSE(Image::make_for_overwrite(ImageLayout{0, 5, 0, RGB888, {}}));
  EXPECT_FALSE(Image::make_for_overwrite(ImageLayout{10, 2, 29, RGB888, {}}));
}

// Storage of 2 MiB or more comes from the huge-page allocator: on a 2 MiB
// boundary, zeroed like any other, and copied and moved whole.
TEST(Image, LargeStorageIsOnAHugePageBoundaryZeroedAndCopiedWhole) {
  auto image = Image::make(1024, 1024, RGBA8888);  // 4 MiB
  ASSERT_TRUE(image);
  const auto address = reinterpret_cast<std::uintptr_t>(image->bytes().data());
  EXPECT_EQ(address % (std::uintptr_t{2} << 20), 0u);
  EXPECT_TRUE(std::all_of(image->bytes().begin(), image->bytes().end(),
                          [](std::byte b) { return b == std::byte{0}; }));
  std::iota(reinterpret_cast<unsigned char*>(image->bytes().data()),
            reinterpret_cast<unsigned char*>(image->bytes().data() + image->bytes().size()),
            static_cast<unsigned char>(0));
  const Image copy = *image;
  EXPECT_TRUE(std::equal(copy.bytes().begin(), copy.bytes().end(), image->bytes().begin(),
                         image->bytes().end()));
  const Image moved = std::move(*image);
  EXPECT_EQ(moved.bytes()[4097], std::byte{4097 % 256});
  // Below 2 MiB the storage is ordinary memory, still zeroed.
  auto small = Image::make(100, 100, RGBA8888);
  ASSERT_TRUE(small);
  EXPECT_TRUE(std::all_of(small->bytes().begin(), small->bytes().end(),
                          [](std::byte b) { return b == std::byte{0}; }));
}

}  // namespace
}  // namespace colourconv::fb
