#include "colourconv/fb/pixel_format.hpp"

#include <gtest/gtest.h>

#include <bitset>
#include <set>
#include <string>
#include <vector>

#include "colourconv/fb/image.hpp"
#include "colourconv/name_table.hpp"

namespace colourconv::fb {
namespace {

using namespace formats;

TEST(PixelFormat, EveryFormatsFieldsFillItsBitsWithoutOverlap) {
  for (const PixelFormat& f : pixel_formats()) {
    SCOPED_TRACE(std::string(f.name));
    std::bitset<128> used;
    int total = 0;
    for (std::size_t i = 0; i < f.channel_count; ++i) {
      const ChannelField& c = f.fields[i];
      for (int b = c.shift; b < c.shift + c.bits; ++b) {
        EXPECT_FALSE(used[b]) << "field " << i << " overlaps at bit " << b;
        used[b] = true;
      }
      total += c.bits;
    }
    EXPECT_EQ(total, f.bits_per_pixel);
    if (f.packing == Packing::SubByte) {
      EXPECT_TRUE(f.bits_per_pixel == 1 || f.bits_per_pixel == 2 || f.bits_per_pixel == 4);
    } else {
      EXPECT_EQ(f.bits_per_pixel % 8, 0);
    }
    EXPECT_EQ(f.has_alpha(), f.has(Channel::A));
  }
}

TEST(PixelFormat, NamesAreUniqueAndFoundWhateverTheirCase) {
  std::set<std::string> names;
  for (const PixelFormat& f : pixel_formats()) {
    EXPECT_TRUE(names.insert(std::string(f.name)).second) << f.name;
    std::string lower(f.name);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const auto found = pixel_format_by_name(lower);
    ASSERT_TRUE(found) << lower;
    EXPECT_EQ(found->name, f.name);
  }
  EXPECT_GE(names.size(), 30u);
}

// Case and separators aside a name is one name (NameTable's rule), for
// formats, their aliases and scan orders; and no two of the names are one.
TEST(PixelFormat, NamesMatchCaseAndSeparatorsAside) {
  EXPECT_EQ(pixel_format_by_name("rgba8888-pre")->name, "RGBA8888_PRE");
  EXPECT_EQ(pixel_format_by_name("Rgb_565")->name, "RGB565");
  EXPECT_EQ(pixel_format_by_name("DRM:xrgb8888")->name, pixel_format_by_name("drm:XRGB8888")->name);
  EXPECT_EQ(scan_order_by_name("ZX_Spectrum")->kind, ScanOrderKind::ZXSpectrum);
  EXPECT_EQ(scan_order_by_name("Inter-Leave:4")->ways, 4u);
  EXPECT_FALSE(scan_order_by_name("interleave:0"));
  std::vector<std::string_view> all;
  for (const PixelFormat& f : pixel_formats()) all.push_back(f.name);
  for (const FormatAlias& a : pixel_format_aliases()) all.push_back(a.alias);
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j)
      EXPECT_FALSE(same_name(all[i], all[j])) << all[i] << " and " << all[j];
}

// Byte order in memory of the 8-bit formats, as the issue defines it.
TEST(PixelFormat, ByteFormatsNameTheirBytesInMemoryOrder) {
  const auto byte_of = [](const PixelFormat& f, Channel c) { return f.field(c)->shift / 8; };
  EXPECT_EQ(byte_of(RGBA8888, Channel::R), 0);
  EXPECT_EQ(byte_of(RGBA8888, Channel::A), 3);
  EXPECT_EQ(byte_of(BGR888, Channel::B), 0);
  EXPECT_EQ(byte_of(BGR888, Channel::R), 2);
  EXPECT_EQ(byte_of(ARGB8888, Channel::A), 0);
  EXPECT_EQ(byte_of(ARGB8888, Channel::B), 3);
}

// Packed words are named from the most significant bit: RGB565 has R in
// bits 15–11, G in 10–5, B in 4–0; RGBA1010102 R in 31–22 … A in 1–0.
TEST(PixelFormat, PackedWordsAreNamedFromTheMostSignificantBit) {
  EXPECT_EQ(RGB565.field(Channel::R)->shift, 11);
  EXPECT_EQ(RGB565.field(Channel::G)->shift, 5);
  EXPECT_EQ(RGB565.field(Channel::G)->bits, 6);
  EXPECT_EQ(RGB565.field(Channel::B)->shift, 0);
  EXPECT_EQ(BGR565.field(Channel::B)->shift, 11);
  EXPECT_EQ(RGBA5551.field(Channel::A)->shift, 0);
  EXPECT_EQ(ARGB1555.field(Channel::A)->shift, 15);
  EXPECT_EQ(RGBA4444.field(Channel::R)->shift, 12);
  EXPECT_EQ(RGBA1010102.field(Channel::R)->shift, 22);
  EXPECT_EQ(RGBA1010102.field(Channel::A)->bits, 2);
  EXPECT_EQ(ARGB2101010.field(Channel::B)->shift, 0);
}

// DRM and SDL name a little-endian 32-bit word from its top bit, so their
// ARGB8888 stores the bytes B, G, R, A (drm_fourcc.h: "[31:0] A:R:G:B
// 8:8:8:8 little endian"); SDL's RGBA32 is a byte-order name.
TEST(PixelFormat, AliasesOfOtherApisResolveToTheSameBytes) {
  EXPECT_EQ(pixel_format_by_name("drm:ARGB8888")->name, "BGRA8888");
  EXPECT_EQ(pixel_format_by_name("DRM:xrgb8888")->name, "BGRX8888");
  EXPECT_EQ(pixel_format_by_name("drm:RGB888")->name, "BGR888");
  EXPECT_EQ(pixel_format_by_name("sdl:ARGB8888")->name, "BGRA8888");
  EXPECT_EQ(pixel_format_by_name("sdl:RGBA32")->name, "RGBA8888");
  EXPECT_EQ(pixel_format_by_name("drm:RGB565")->name, "RGB565");
  EXPECT_EQ(pixel_format_by_name("gray8")->name, "GREY8");
  for (const FormatAlias& a : pixel_format_aliases()) EXPECT_TRUE(pixel_format_by_name(a.alias));
}

TEST(PixelFormat, UnknownNameIsAnErrorListingTheNames) {
  const auto r = pixel_format_by_name("RGB999");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("RGB999"), std::string::npos);
  EXPECT_NE(r.error().message.find("RGBA8888"), std::string::npos);
}

TEST(PixelFormat, RowBytesRoundSubByteRowsUp) {
  EXPECT_EQ(row_bytes(RGB888, 5), 15u);
  EXPECT_EQ(row_bytes(GREY1, 9), 2u);
  EXPECT_EQ(row_bytes(INDEXED4, 3), 2u);
  EXPECT_EQ(row_bytes(RGBA32F, 3), 48u);
  EXPECT_EQ(row_bytes(RGBA32F, std::size_t{1} << 62), 0u);  // does not fit
}

}  // namespace
}  // namespace colourconv::fb
