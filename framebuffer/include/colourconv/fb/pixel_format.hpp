// PixelFormat: how one pixel is laid out in memory — a constexpr descriptor
// of channel order, bits per channel, packing and alpha kind.
//
// Naming (docs/pixel-formats.md has the table of every format's bytes and bits):
// - formats of whole 8-, 16- or 32-bit samples name the samples in memory
//   order: RGBA8888 is the bytes R, G, B, A; BGR888 is B, G, R, as Windows
//   bitmaps store it; 16-bit and float samples are little-endian;
// - packed formats (565, 5551, 1555, 4444, 1010102, 2101010) are one
//   little-endian 16- or 32-bit word named from its most significant bit:
//   RGB565 has R in bits 15–11, G in 10–5, B in 4–0;
// - sub-byte formats (GREY1/2/4, INDEXED1/2/4) hold the leftmost pixel in the
//   most significant bits of each byte, as BMP and PNG do.
// Other APIs name packed words from the most significant bit even for whole
// bytes (DRM and SDL "ARGB8888" is the bytes B, G, R, A); those names are
// accepted with a prefix, "drm:ARGB8888", "sdl:ARGB8888" (pixel_format_by_name).
//
// The colour space is not part of the format: one encoding (RGB888) carries
// many spaces, so the space belongs to the image (image.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "colourconv/result.hpp"

namespace colourconv::fb {

enum class Channel : std::uint8_t { R, G, B, A, X /* padding */, Grey, Index };

// Bytes: each channel a whole sample (8, 16 or 32 bits) at its own offset.
// Word: the channels are bit fields of one little-endian 16- or 32-bit word.
// SubByte: one channel of 1, 2 or 4 bits, several pixels to a byte.
enum class Packing : std::uint8_t { Bytes, Word, SubByte };

enum class SampleType : std::uint8_t { Unsigned, Half, Float };

enum class AlphaKind : std::uint8_t { None, Straight, Premultiplied };

struct ChannelField {
  Channel channel = Channel::X;
  std::uint8_t shift = 0;  // Bytes: bit offset of the sample in the pixel (8 × byte offset);
                           // Word: bit position of the field's least significant bit
  std::uint8_t bits = 0;
};

struct PixelFormat {
  std::string_view name;
  Packing packing = Packing::Bytes;
  SampleType sample = SampleType::Unsigned;
  AlphaKind alpha = AlphaKind::None;
  std::uint8_t bits_per_pixel = 0;
  std::uint8_t channel_count = 0;  // fields in use, padding included
  std::array<ChannelField, 4> fields{};

  // Whole bytes per pixel; 0 for sub-byte formats.
  constexpr std::size_t bytes_per_pixel() const noexcept {
    return bits_per_pixel >= 8 ? bits_per_pixel / 8u : 0u;
  }
  constexpr const ChannelField* field(Channel c) const noexcept {
    for (std::size_t i = 0; i < channel_count; ++i)
      if (fields[i].channel == c) return &fields[i];
    return nullptr;
  }
  constexpr bool has(Channel c) const noexcept { return field(c) != nullptr; }
  constexpr bool has_alpha() const noexcept { return alpha != AlphaKind::None; }
  constexpr bool is_indexed() const noexcept { return has(Channel::Index); }
  constexpr bool is_grey() const noexcept { return has(Channel::Grey); }
  constexpr bool is_rgb() const noexcept { return has(Channel::R); }
  constexpr bool is_float() const noexcept { return sample != SampleType::Unsigned; }

  friend constexpr bool operator==(const PixelFormat& a, const PixelFormat& b) noexcept {
    return a.name == b.name;
  }
};

namespace format_detail {
constexpr ChannelField f(Channel c, int shift, int bits) {
  return {c, static_cast<std::uint8_t>(shift), static_cast<std::uint8_t>(bits)};
}
constexpr PixelFormat bytes(std::string_view name, AlphaKind alpha, int sample_bits,
                            SampleType type, std::initializer_list<Channel> order) {
  PixelFormat p{name, Packing::Bytes, type, alpha, 0, 0, {}};
  int shift = 0;
  for (Channel c : order) {
    p.fields[p.channel_count++] = f(c, shift, sample_bits);
    shift += sample_bits;
  }
  p.bits_per_pixel = static_cast<std::uint8_t>(shift);
  return p;
}
constexpr PixelFormat u8(std::string_view name, AlphaKind alpha,
                         std::initializer_list<Channel> order) {
  return bytes(name, alpha, 8, SampleType::Unsigned, order);
}
// A packed word; fields listed from the most significant bit down.
constexpr PixelFormat word(std::string_view name, AlphaKind alpha, int word_bits,
                           std::initializer_list<ChannelField> from_msb) {
  PixelFormat p{
      name, Packing::Word, SampleType::Unsigned, alpha, static_cast<std::uint8_t>(word_bits), 0,
      {}};
  int top = word_bits;
  for (ChannelField c : from_msb) {
    top -= c.bits;
    p.fields[p.channel_count++] = f(c.channel, top, c.bits);
  }
  return p;
}
constexpr PixelFormat sub_byte(std::string_view name, Channel c, int bits) {
  return {name,
          Packing::SubByte,
          SampleType::Unsigned,
          AlphaKind::None,
          static_cast<std::uint8_t>(bits),
          1,
          {f(c, 0, bits)}};
}
using enum Channel;
constexpr auto kNone = AlphaKind::None, kStraight = AlphaKind::Straight,
               kPre = AlphaKind::Premultiplied;
}  // namespace format_detail

// clang-format off
namespace formats {
using namespace format_detail;
inline constexpr PixelFormat GREY1 = sub_byte("GREY1", Grey, 1);
inline constexpr PixelFormat GREY2 = sub_byte("GREY2", Grey, 2);
inline constexpr PixelFormat GREY4 = sub_byte("GREY4", Grey, 4);
inline constexpr PixelFormat GREY8 = u8("GREY8", kNone, {Grey});
inline constexpr PixelFormat GREY16 = bytes("GREY16", kNone, 16, SampleType::Unsigned, {Grey});
inline constexpr PixelFormat GREYA88 = u8("GREYA88", kStraight, {Grey, A});
inline constexpr PixelFormat GREYA1616 = bytes("GREYA1616", kStraight, 16, SampleType::Unsigned, {Grey, A});
inline constexpr PixelFormat INDEXED1 = sub_byte("INDEXED1", Index, 1);
inline constexpr PixelFormat INDEXED2 = sub_byte("INDEXED2", Index, 2);
inline constexpr PixelFormat INDEXED4 = sub_byte("INDEXED4", Index, 4);
inline constexpr PixelFormat INDEXED8 = u8("INDEXED8", kNone, {Index});
inline constexpr PixelFormat RGB888 = u8("RGB888", kNone, {R, G, B});
inline constexpr PixelFormat BGR888 = u8("BGR888", kNone, {B, G, R});
inline constexpr PixelFormat RGBA8888 = u8("RGBA8888", kStraight, {R, G, B, A});
inline constexpr PixelFormat BGRA8888 = u8("BGRA8888", kStraight, {B, G, R, A});
inline constexpr PixelFormat ARGB8888 = u8("ARGB8888", kStraight, {A, R, G, B});
inline constexpr PixelFormat ABGR8888 = u8("ABGR8888", kStraight, {A, B, G, R});
inline constexpr PixelFormat RGBA8888_PRE = u8("RGBA8888_PRE", kPre, {R, G, B, A});
inline constexpr PixelFormat BGRA8888_PRE = u8("BGRA8888_PRE", kPre, {B, G, R, A});
inline constexpr PixelFormat ARGB8888_PRE = u8("ARGB8888_PRE", kPre, {A, R, G, B});
inline constexpr PixelFormat RGBX8888 = u8("RGBX8888", kNone, {R, G, B, X});
inline constexpr PixelFormat BGRX8888 = u8("BGRX8888", kNone, {B, G, R, X});
inline constexpr PixelFormat XRGB8888 = u8("XRGB8888", kNone, {X, R, G, B});
inline constexpr PixelFormat RGB565 = word("RGB565", kNone, 16, {f(R, 0, 5), f(G, 0, 6), f(B, 0, 5)});
inline constexpr PixelFormat BGR565 = word("BGR565", kNone, 16, {f(B, 0, 5), f(G, 0, 6), f(R, 0, 5)});
inline constexpr PixelFormat RGBA5551 = word("RGBA5551", kStraight, 16, {f(R, 0, 5), f(G, 0, 5), f(B, 0, 5), f(A, 0, 1)});
inline constexpr PixelFormat ARGB1555 = word("ARGB1555", kStraight, 16, {f(A, 0, 1), f(R, 0, 5), f(G, 0, 5), f(B, 0, 5)});
inline constexpr PixelFormat RGBA4444 = word("RGBA4444", kStraight, 16, {f(R, 0, 4), f(G, 0, 4), f(B, 0, 4), f(A, 0, 4)});
inline constexpr PixelFormat ARGB4444 = word("ARGB4444", kStraight, 16, {f(A, 0, 4), f(R, 0, 4), f(G, 0, 4), f(B, 0, 4)});
inline constexpr PixelFormat RGBA1010102 = word("RGBA1010102", kStraight, 32, {f(R, 0, 10), f(G, 0, 10), f(B, 0, 10), f(A, 0, 2)});
inline constexpr PixelFormat ARGB2101010 = word("ARGB2101010", kStraight, 32, {f(A, 0, 2), f(R, 0, 10), f(G, 0, 10), f(B, 0, 10)});
inline constexpr PixelFormat ABGR2101010 = word("ABGR2101010", kStraight, 32, {f(A, 0, 2), f(B, 0, 10), f(G, 0, 10), f(R, 0, 10)});
inline constexpr PixelFormat RGB161616 = bytes("RGB161616", kNone, 16, SampleType::Unsigned, {R, G, B});
inline constexpr PixelFormat RGBA16161616 = bytes("RGBA16161616", kStraight, 16, SampleType::Unsigned, {R, G, B, A});
inline constexpr PixelFormat RGBA16161616_PRE = bytes("RGBA16161616_PRE", kPre, 16, SampleType::Unsigned, {R, G, B, A});
inline constexpr PixelFormat RGB16F = bytes("RGB16F", kNone, 16, SampleType::Half, {R, G, B});
inline constexpr PixelFormat RGBA16F = bytes("RGBA16F", kStraight, 16, SampleType::Half, {R, G, B, A});
inline constexpr PixelFormat RGBA16F_PRE = bytes("RGBA16F_PRE", kPre, 16, SampleType::Half, {R, G, B, A});
inline constexpr PixelFormat RGB32F = bytes("RGB32F", kNone, 32, SampleType::Float, {R, G, B});
inline constexpr PixelFormat RGBA32F = bytes("RGBA32F", kStraight, 32, SampleType::Float, {R, G, B, A});
inline constexpr PixelFormat RGBA32F_PRE = bytes("RGBA32F_PRE", kPre, 32, SampleType::Float, {R, G, B, A});
inline constexpr PixelFormat GREY32F = bytes("GREY32F", kNone, 32, SampleType::Float, {Grey});
}  // namespace formats
// clang-format on

// Every built-in format, in the order of the documentation's table.
std::span<const PixelFormat> pixel_formats() noexcept;

// A format by its name or an alias (case-insensitive): the names above,
// "drm:NAME" and "sdl:NAME" for those APIs' packed-word names, and the
// spellings GRAY*, RGBA32/BGRA32 (SDL's byte-order names), RGBA_HALF,
// RGBA_FLOAT and the like. The error lists the names.
Result<PixelFormat> pixel_format_by_name(std::string_view name);

struct FormatAlias {
  std::string_view alias;
  std::string_view format;
};
std::span<const FormatAlias> pixel_format_aliases() noexcept;

// The layout in words, as docs/pixel-formats.md tabulates it: "bytes R G B A",
// "16-bit word R 15-11 G 10-5 B 4-0", "4 bits, leftmost pixel high", with the
// sample type for 16- and 32-bit samples.
std::string describe_layout(const PixelFormat& format);
std::string_view alpha_kind_name(AlphaKind alpha) noexcept;

// Bytes of one row of `width` pixels (sub-byte rows rounded up to whole
// bytes); 0 when the size does not fit in std::size_t.
std::size_t row_bytes(const PixelFormat& format, std::size_t width) noexcept;

}  // namespace colourconv::fb
