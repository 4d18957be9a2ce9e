#include "colourconv/fb/pixel_format.hpp"

#include <algorithm>
#include <cctype>
#include <limits>

#include "colourconv/name_table.hpp"
#include "detail/format_table.hpp"

namespace colourconv::fb {

namespace {

using namespace formats;

constexpr const auto& kFormats = detail::kBuiltinFormats;

// DRM (drm_fourcc.h: "[31:0] A:R:G:B 8:8:8:8 little endian") and SDL's packed
// formats (SDL_pixels.h, SDL_PACKEDORDER_*) name a little-endian word from its
// most significant bit, so for whole bytes they read backwards against ours;
// for the packed 16- and 32-bit words the names agree. SDL's RGB24/BGR24 and
// RGBA32 family are byte-order names like ours.
constexpr FormatAlias kAliases[] = {
    {"drm:C8", "INDEXED8"},
    {"drm:R8", "GREY8"},
    {"drm:RGB888", "BGR888"},
    {"drm:BGR888", "RGB888"},
    {"drm:ARGB8888", "BGRA8888"},
    {"drm:ABGR8888", "RGBA8888"},
    {"drm:BGRA8888", "ARGB8888"},
    {"drm:RGBA8888", "ABGR8888"},
    {"drm:XRGB8888", "BGRX8888"},
    {"drm:XBGR8888", "RGBX8888"},
    {"drm:BGRX8888", "XRGB8888"},
    {"drm:RGB565", "RGB565"},
    {"drm:BGR565", "BGR565"},
    {"drm:RGBA5551", "RGBA5551"},
    {"drm:ARGB1555", "ARGB1555"},
    {"drm:RGBA4444", "RGBA4444"},
    {"drm:ARGB4444", "ARGB4444"},
    {"drm:RGBA1010102", "RGBA1010102"},
    {"drm:ARGB2101010", "ARGB2101010"},
    {"drm:ABGR2101010", "ABGR2101010"},
    {"sdl:RGB24", "RGB888"},
    {"sdl:BGR24", "BGR888"},
    {"sdl:RGBA32", "RGBA8888"},
    {"sdl:BGRA32", "BGRA8888"},
    {"sdl:ARGB32", "ARGB8888"},
    {"sdl:ABGR32", "ABGR8888"},
    {"sdl:ARGB8888", "BGRA8888"},
    {"sdl:ABGR8888", "RGBA8888"},
    {"sdl:BGRA8888", "ARGB8888"},
    {"sdl:RGBA8888", "ABGR8888"},
    {"sdl:XRGB8888", "BGRX8888"},
    {"sdl:XBGR8888", "RGBX8888"},
    {"sdl:RGB565", "RGB565"},
    {"sdl:BGR565", "BGR565"},
    {"sdl:RGBA5551", "RGBA5551"},
    {"sdl:ARGB1555", "ARGB1555"},
    {"sdl:RGBA4444", "RGBA4444"},
    {"sdl:ARGB4444", "ARGB4444"},
    {"sdl:ARGB2101010", "ARGB2101010"},
    {"GRAY1", "GREY1"},
    {"GRAY2", "GREY2"},
    {"GRAY4", "GREY4"},
    {"GRAY8", "GREY8"},
    {"GRAY16", "GREY16"},
    {"GREY", "GREY8"},
    {"GRAY", "GREY8"},
    {"PAL8", "INDEXED8"},
    {"RGB24", "RGB888"},
    {"BGR24", "BGR888"},
    {"RGB48", "RGB161616"},
    {"RGBA64", "RGBA16161616"},
    {"RGB_HALF", "RGB16F"},
    {"RGBA_HALF", "RGBA16F"},
    {"RGB_FLOAT", "RGB32F"},
    {"RGBA_FLOAT", "RGBA32F"},
};

const PixelFormat* find_format(std::string_view name) {
  for (const PixelFormat& p : kFormats)
    if (same_name(p.name, name)) return &p;
  return nullptr;
}

}  // namespace

std::span<const PixelFormat> pixel_formats() noexcept {
  return kFormats;
}
std::span<const FormatAlias> pixel_format_aliases() noexcept {
  return kAliases;
}

Result<PixelFormat> pixel_format_by_name(std::string_view name) {
  if (const PixelFormat* p = find_format(name)) return *p;
  for (const FormatAlias& a : kAliases)
    if (same_name(a.alias, name)) return *find_format(a.format);
  std::string known;
  for (const PixelFormat& p : kFormats) {
    if (!known.empty()) known += ", ";
    known += p.name;
  }
  return Error{"unknown pixel format '" + std::string(name) + "': expected one of " + known +
               " (or an alias such as drm:ARGB8888; `colourconv list` lists them)"};
}

namespace {
std::string_view channel_letter(Channel c) {
  switch (c) {
    case Channel::R:
      return "R";
    case Channel::G:
      return "G";
    case Channel::B:
      return "B";
    case Channel::A:
      return "A";
    case Channel::X:
      return "X";
    case Channel::Grey:
      return "Y";
    case Channel::Index:
      return "I";
  }
  return "?";
}
}  // namespace

std::string_view alpha_kind_name(AlphaKind alpha) noexcept {
  switch (alpha) {
    case AlphaKind::None:
      return "none";
    case AlphaKind::Straight:
      return "straight";
    case AlphaKind::Premultiplied:
      return "premultiplied";
  }
  return "none";
}

// Built with += rather than chains of operator+: g++ 12 at -O3 reports a
// false -Wrestrict inside such chains (GCC bug 105329).
std::string describe_layout(const PixelFormat& f) {
  std::string s;
  switch (f.packing) {
    case Packing::SubByte:
      s += std::to_string(f.bits_per_pixel);
      s += "-bit ";
      s += channel_letter(f.fields[0].channel);
      s += ", ";
      s += std::to_string(8 / f.bits_per_pixel);
      s += " pixels a byte, leftmost in the high bits";
      return s;
    case Packing::Word:
      s += std::to_string(f.bits_per_pixel);
      s += "-bit little-endian word";
      for (std::size_t i = 0; i < f.channel_count; ++i) {
        const ChannelField& c = f.fields[i];
        s += ' ';
        s += channel_letter(c.channel);
        s += ' ';
        s += std::to_string(c.shift + c.bits - 1);
        if (c.bits > 1) {
          s += '-';
          s += std::to_string(c.shift);
        }
      }
      return s;
    case Packing::Bytes:
      s += f.fields[0].bits == 8           ? "bytes"
           : f.sample == SampleType::Half  ? "half floats (little-endian)"
           : f.sample == SampleType::Float ? "floats (little-endian)"
                                           : "16-bit little-endian samples";
      for (std::size_t i = 0; i < f.channel_count; ++i) {
        s += ' ';
        s += channel_letter(f.fields[i].channel);
      }
      return s;
  }
  return s;
}

std::size_t row_bytes(const PixelFormat& format, std::size_t width) noexcept {
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  if (width > (kMax - 7) / format.bits_per_pixel) return 0;
  return (width * format.bits_per_pixel + 7) / 8;
}

}  // namespace colourconv::fb
