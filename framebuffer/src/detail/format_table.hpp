// The built-in pixel formats as one constexpr table, in the order of the
// documentation's table: pixel_formats() returns it, and the row codecs
// (pixel_codec.hpp) are specialised by position in it.
#pragma once

#include <array>

#include "colourconv/fb/pixel_format.hpp"

namespace colourconv::fb::detail {

// clang-format off
inline constexpr std::array<PixelFormat, 42> kBuiltinFormats = {
    formats::GREY1,        formats::GREY2,        formats::GREY4,        formats::GREY8,
    formats::GREY16,       formats::GREYA88,      formats::GREYA1616,    formats::GREY32F,
    formats::INDEXED1,     formats::INDEXED2,     formats::INDEXED4,     formats::INDEXED8,
    formats::RGB888,       formats::BGR888,       formats::RGBA8888,     formats::BGRA8888,
    formats::ARGB8888,     formats::ABGR8888,     formats::RGBA8888_PRE, formats::BGRA8888_PRE,
    formats::ARGB8888_PRE, formats::RGBX8888,     formats::BGRX8888,     formats::XRGB8888,
    formats::RGB565,       formats::BGR565,       formats::RGBA5551,     formats::ARGB1555,
    formats::RGBA4444,     formats::ARGB4444,     formats::RGBA1010102,  formats::ARGB2101010,
    formats::ABGR2101010,  formats::RGB161616,    formats::RGBA16161616, formats::RGBA16161616_PRE,
    formats::RGB16F,       formats::RGBA16F,      formats::RGBA16F_PRE,  formats::RGB32F,
    formats::RGBA32F,      formats::RGBA32F_PRE,
};
// clang-format on

// Whether two descriptors lay pixels out identically (PixelFormat's own ==
// compares names only).
constexpr bool same_layout(const PixelFormat& a, const PixelFormat& b) noexcept {
  if (a.packing != b.packing || a.sample != b.sample || a.alpha != b.alpha ||
      a.bits_per_pixel != b.bits_per_pixel || a.channel_count != b.channel_count)
    return false;
  for (std::size_t i = 0; i < a.channel_count; ++i)
    if (a.fields[i].channel != b.fields[i].channel || a.fields[i].shift != b.fields[i].shift ||
        a.fields[i].bits != b.fields[i].bits)
      return false;
  return true;
}

}  // namespace colourconv::fb::detail
