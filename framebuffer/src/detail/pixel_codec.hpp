// The unpack and pack formatters of the pixel plan (pipeline.hpp): one
// table, indexed by pixel format, of the functions that take a row of any
// format to the plan's canonical rows and back — the role of Little CMS's
// formatters and OpenColorIO's pixel-format packers. Every built-in format
// has its own entry, compiled with its fields as constants (format_table.hpp);
// a caller's own PixelFormat descriptor gets the general entry, which reads
// the fields at run time and gives the same results.
//
// Canonical rows hold four samples a pixel, R, G, B, A:
// - float: an unsigned code v of n bits as v/(2^n − 1) (sample_rules.hpp),
//   half and float samples as stored; grey in R, G and B; no alpha is 1;
// - integer: the codes as stored, at the bits integer_bits() gives per
//   slot; grey in R, G and B; no alpha is the 1-bit code 1 (opaque);
// an indexed row's colours are its palette's entries (8-bit codes, straight
// alpha), and an index beyond the palette stops the unpack and is reported.
// Packing writes each field from its slot — float by the rounding rule of
// sample_rules.hpp, integers rescaled from the slot's bits — and padding (X)
// as all ones; a sub-byte row is written read-modify-write, so the bits after
// its last pixel keep their values.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "colourconv/fb/palette.hpp"
#include "colourconv/fb/pixel_format.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb::detail {

// What an unpack returns: the first x whose index lies beyond the palette,
// or kAllIndicesValid.
inline constexpr std::size_t kAllIndicesValid = ~std::size_t{0};

struct RowCodec {
  std::size_t (*unpack_float)(const PixelFormat& f, const Palette* palette, const std::byte* row,
                              std::size_t width, float* out) noexcept;
  std::size_t (*unpack_integer)(const PixelFormat& f, const Palette* palette, const std::byte* row,
                                std::size_t width, std::uint32_t* out) noexcept;
  // Indexed formats: the indices as stored.
  void (*unpack_indices)(const PixelFormat& f, const std::byte* row, std::size_t width,
                         std::uint8_t* out) noexcept;

  void (*pack_float)(const PixelFormat& f, const float* in, std::size_t width,
                     std::byte* row) noexcept;
  void (*pack_integer)(const PixelFormat& f, const std::array<int, 4>& in_bits,
                       const std::uint32_t* in, std::size_t width, std::byte* row) noexcept;
  void (*pack_indices)(const PixelFormat& f, const std::uint8_t* in, std::size_t width,
                       std::byte* row) noexcept;
};

// The refusal of an index beyond the palette: the one wording of every
// reader, writer and plan that meets one.
Error index_beyond_palette(std::uint32_t index, std::size_t x, std::size_t y,
                           std::size_t palette_size);

// The codec of a format: its own entry for a built-in one, else the general.
const RowCodec& row_codec(const PixelFormat& f) noexcept;
// The general entry, which every specialised one must equal (tested).
const RowCodec& general_row_codec() noexcept;

// The bits of the integer row's R, G, B and A slots for a source format.
std::array<int, 4> integer_bits(const PixelFormat& f) noexcept;

}  // namespace colourconv::fb::detail
