#include "detail/pixel_codec.hpp"

#include <cstring>
#include <string>
#include <utility>

#include "colourconv/fb/half.hpp"
#include "colourconv/fb/sample_rules.hpp"
#include "detail/format_table.hpp"

namespace colourconv::fb::detail {

namespace {

// Each loop below is written once over a descriptor and inlined into every
// table entry, where the descriptor is a compile-time constant: the switch on
// the packing and the loops over fields then fold away.

constexpr int kR = 0, kG = 1, kB = 2, kA = 3;

[[gnu::always_inline]] inline std::uint32_t load_le(const std::byte* p,
                                                    std::size_t bytes) noexcept {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < bytes; ++i) v |= static_cast<std::uint32_t>(p[i]) << (8 * i);
  return v;
}

[[gnu::always_inline]] inline void store_le(std::byte* p, std::uint32_t v,
                                            std::size_t bytes) noexcept {
  for (std::size_t i = 0; i < bytes; ++i) p[i] = static_cast<std::byte>(v >> (8 * i));
}

// The integer code of field c of pixel x (unsigned samples).
[[gnu::always_inline]] inline std::uint32_t read_code(const PixelFormat& f, const std::byte* row,
                                                      std::size_t x,
                                                      const ChannelField& c) noexcept {
  switch (f.packing) {
    case Packing::Bytes:
      return load_le(row + x * f.bytes_per_pixel() + c.shift / 8, c.bits / 8u);
    case Packing::Word:
      return (load_le(row + x * f.bytes_per_pixel(), f.bytes_per_pixel()) >> c.shift) &
             max_code(c.bits);
    case Packing::SubByte: {
      const std::size_t bit = x * c.bits;
      return (static_cast<std::uint32_t>(row[bit / 8]) >> (8 - c.bits - bit % 8)) &
             max_code(c.bits);
    }
  }
  return 0;
}

[[gnu::always_inline]] inline float read_float(const PixelFormat& f, const std::byte* row,
                                               std::size_t x, const ChannelField& c) noexcept {
  const std::byte* p = row + x * f.bytes_per_pixel() + c.shift / 8;
  if (f.sample == SampleType::Half) return half_to_float(static_cast<std::uint16_t>(load_le(p, 2)));
  float v;
  std::memcpy(&v, p, 4);
  return v;
}

// Writes the codes of one pixel, field by field in the format's order.
[[gnu::always_inline]] inline void write_codes(const PixelFormat& f, std::byte* row, std::size_t x,
                                               const std::uint32_t* codes) noexcept {
  switch (f.packing) {
    case Packing::Bytes:
      for (std::size_t i = 0; i < f.channel_count; ++i)
        store_le(row + x * f.bytes_per_pixel() + f.fields[i].shift / 8, codes[i],
                 f.fields[i].bits / 8u);
      return;
    case Packing::Word: {
      std::uint32_t w = 0;
      for (std::size_t i = 0; i < f.channel_count; ++i) w |= codes[i] << f.fields[i].shift;
      store_le(row + x * f.bytes_per_pixel(), w, f.bytes_per_pixel());
      return;
    }
    case Packing::SubByte: {
      const std::size_t bits = f.bits_per_pixel, bit = x * bits;
      const unsigned shift = static_cast<unsigned>(8 - bits - bit % 8);
      const auto mask = static_cast<std::uint32_t>(max_code(static_cast<int>(bits)) << shift);
      std::byte& b = row[bit / 8];
      b = static_cast<std::byte>((static_cast<std::uint32_t>(b) & ~mask) | (codes[0] << shift));
      return;
    }
  }
}

[[gnu::always_inline]] inline void write_floats(const PixelFormat& f, std::byte* row, std::size_t x,
                                                const float* v) noexcept {
  for (std::size_t i = 0; i < f.channel_count; ++i) {
    std::byte* p = row + x * f.bytes_per_pixel() + f.fields[i].shift / 8;
    if (f.sample == SampleType::Half)
      store_le(p, float_to_half(v[i]), 2);
    else
      std::memcpy(p, &v[i], 4);
  }
}

constexpr int canonical_slot(Channel c) noexcept {
  switch (c) {
    case Channel::R:
    case Channel::Grey:
      return kR;
    case Channel::G:
      return kG;
    case Channel::B:
      return kB;
    case Channel::A:
      return kA;
    default:
      return -1;
  }
}

// The fields that give R, G and B: grey's one field three times over.
[[gnu::always_inline]] inline std::array<const ChannelField*, 3> colour_fields(
    const PixelFormat& f) noexcept {
  if (f.is_grey()) return {f.field(Channel::Grey), f.field(Channel::Grey), f.field(Channel::Grey)};
  return {f.field(Channel::R), f.field(Channel::G), f.field(Channel::B)};
}

// --- the entries, over a descriptor ---------------------------------------------

[[gnu::always_inline]] inline std::size_t unpack_float_of(const PixelFormat& f,
                                                          const Palette* palette,
                                                          const std::byte* row, std::size_t width,
                                                          float* out) noexcept {
  if (f.is_indexed()) {
    for (std::size_t x = 0; x < width; ++x) {
      const std::uint32_t index = read_code(f, row, x, f.fields[0]);
      if (index >= palette->size()) return x;
      const Rgba8 e = (*palette)[index];
      float* p = out + 4 * x;
      p[kR] = code_to_float(e.r, 8), p[kG] = code_to_float(e.g, 8), p[kB] = code_to_float(e.b, 8);
      p[kA] = code_to_float(e.a, 8);
    }
    return kAllIndicesValid;
  }
  const ChannelField* alpha = f.field(Channel::A);
  const std::array<const ChannelField*, 3> fields = colour_fields(f);
  const auto sample = [&](std::size_t x, const ChannelField& c) {
    return f.is_float() ? read_float(f, row, x, c) : code_to_float(read_code(f, row, x, c), c.bits);
  };
  for (std::size_t x = 0; x < width; ++x) {
    float* p = out + 4 * x;
    for (int i = 0; i < 3; ++i) p[i] = sample(x, *fields[i]);
    p[kA] = alpha ? sample(x, *alpha) : 1.0f;
  }
  return kAllIndicesValid;
}

[[gnu::always_inline]] inline std::size_t unpack_integer_of(const PixelFormat& f,
                                                            const Palette* palette,
                                                            const std::byte* row, std::size_t width,
                                                            std::uint32_t* out) noexcept {
  if (f.is_indexed()) {
    for (std::size_t x = 0; x < width; ++x) {
      const std::uint32_t index = read_code(f, row, x, f.fields[0]);
      if (index >= palette->size()) return x;
      const Rgba8 e = (*palette)[index];
      std::uint32_t* p = out + 4 * x;
      p[kR] = e.r, p[kG] = e.g, p[kB] = e.b, p[kA] = e.a;
    }
    return kAllIndicesValid;
  }
  const ChannelField* alpha = f.field(Channel::A);
  const std::array<const ChannelField*, 3> fields = colour_fields(f);
  for (std::size_t x = 0; x < width; ++x) {
    std::uint32_t* p = out + 4 * x;
    for (int i = 0; i < 3; ++i) p[i] = read_code(f, row, x, *fields[i]);
    p[kA] = alpha ? read_code(f, row, x, *alpha) : 1;
  }
  return kAllIndicesValid;
}

[[gnu::always_inline]] inline void unpack_indices_of(const PixelFormat& f, const std::byte* row,
                                                     std::size_t width,
                                                     std::uint8_t* out) noexcept {
  for (std::size_t x = 0; x < width; ++x)
    out[x] = static_cast<std::uint8_t>(read_code(f, row, x, f.fields[0]));
}

[[gnu::always_inline]] inline void pack_float_of(const PixelFormat& f, const float* in,
                                                 std::size_t width, std::byte* row) noexcept {
  for (std::size_t x = 0; x < width; ++x) {
    const float* p = in + 4 * x;
    if (f.is_float()) {
      float v[4];
      for (std::size_t i = 0; i < f.channel_count; ++i) {
        const int slot = canonical_slot(f.fields[i].channel);
        v[i] = slot < 0 ? 1.0f : p[slot];
      }
      write_floats(f, row, x, v);
    } else {
      std::uint32_t codes[4];
      for (std::size_t i = 0; i < f.channel_count; ++i) {
        const ChannelField& c = f.fields[i];
        const int slot = canonical_slot(c.channel);
        codes[i] = slot < 0 ? max_code(c.bits) : float_to_code(p[slot], c.bits);
      }
      write_codes(f, row, x, codes);
    }
  }
}

[[gnu::always_inline]] inline void pack_integer_of(const PixelFormat& f,
                                                   const std::array<int, 4>& in_bits,
                                                   const std::uint32_t* in, std::size_t width,
                                                   std::byte* row) noexcept {
  std::uint32_t codes[4];
  for (std::size_t x = 0; x < width; ++x) {
    const std::uint32_t* p = in + 4 * x;
    for (std::size_t i = 0; i < f.channel_count; ++i) {
      const ChannelField& c = f.fields[i];
      const int slot = canonical_slot(c.channel);
      codes[i] = slot < 0 ? max_code(c.bits) : rescale_code(p[slot], in_bits[slot], c.bits);
    }
    write_codes(f, row, x, codes);
  }
}

[[gnu::always_inline]] inline void pack_indices_of(const PixelFormat& f, const std::uint8_t* in,
                                                   std::size_t width, std::byte* row) noexcept {
  // Indexed formats are one 8-bit sample or sub-byte.
  if (f.packing != Packing::SubByte) {
    for (std::size_t x = 0; x < width; ++x) row[x * f.bytes_per_pixel()] = std::byte{in[x]};
    return;
  }
  for (std::size_t x = 0; x < width; ++x) {
    const std::uint32_t index = in[x];
    write_codes(f, row, x, &index);
  }
}

// --- the table --------------------------------------------------------------------

// The general entry reads the descriptor it is given.
constexpr RowCodec kGeneral = {
    [](const PixelFormat& f, const Palette* p, const std::byte* row, std::size_t w,
       float* out) noexcept { return unpack_float_of(f, p, row, w, out); },
    [](const PixelFormat& f, const Palette* p, const std::byte* row, std::size_t w,
       std::uint32_t* out) noexcept { return unpack_integer_of(f, p, row, w, out); },
    [](const PixelFormat& f, const std::byte* row, std::size_t w, std::uint8_t* out) noexcept {
      unpack_indices_of(f, row, w, out);
    },
    [](const PixelFormat& f, const float* in, std::size_t w, std::byte* row) noexcept {
      pack_float_of(f, in, w, row);
    },
    [](const PixelFormat& f, const std::array<int, 4>& bits, const std::uint32_t* in, std::size_t w,
       std::byte* row) noexcept { pack_integer_of(f, bits, in, w, row); },
    [](const PixelFormat& f, const std::uint8_t* in, std::size_t w, std::byte* row) noexcept {
      pack_indices_of(f, in, w, row);
    },
};

// Entry I ignores the descriptor it is passed (row_codec() chose it because
// that descriptor lays pixels out as kBuiltinFormats[I] does) and uses the
// constant one.
template <std::size_t I>
constexpr RowCodec specialised() {
  constexpr const PixelFormat& F = kBuiltinFormats[I];
  return {
      [](const PixelFormat&, const Palette* p, const std::byte* row, std::size_t w,
         float* out) noexcept { return unpack_float_of(F, p, row, w, out); },
      [](const PixelFormat&, const Palette* p, const std::byte* row, std::size_t w,
         std::uint32_t* out) noexcept { return unpack_integer_of(F, p, row, w, out); },
      [](const PixelFormat&, const std::byte* row, std::size_t w, std::uint8_t* out) noexcept {
        unpack_indices_of(F, row, w, out);
      },
      [](const PixelFormat&, const float* in, std::size_t w, std::byte* row) noexcept {
        pack_float_of(F, in, w, row);
      },
      [](const PixelFormat&, const std::array<int, 4>& bits, const std::uint32_t* in, std::size_t w,
         std::byte* row) noexcept { pack_integer_of(F, bits, in, w, row); },
      [](const PixelFormat&, const std::uint8_t* in, std::size_t w, std::byte* row) noexcept {
        pack_indices_of(F, in, w, row);
      },
  };
}

template <std::size_t... I>
constexpr std::array<RowCodec, sizeof...(I)> make_table(std::index_sequence<I...>) {
  return {specialised<I>()...};
}

constexpr std::array<RowCodec, kBuiltinFormats.size()> kTable =
    make_table(std::make_index_sequence<kBuiltinFormats.size()>{});

}  // namespace

Error index_beyond_palette(std::uint32_t index, std::size_t x, std::size_t y,
                           std::size_t palette_size) {
  return Error{"pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") has index " +
               std::to_string(index) + ", beyond the palette's " + std::to_string(palette_size) +
               " entries"};
}

const RowCodec& row_codec(const PixelFormat& f) noexcept {
  for (std::size_t i = 0; i < kBuiltinFormats.size(); ++i)
    if (kBuiltinFormats[i].name == f.name)
      return same_layout(kBuiltinFormats[i], f) ? kTable[i] : kGeneral;
  return kGeneral;
}

const RowCodec& general_row_codec() noexcept {
  return kGeneral;
}

std::array<int, 4> integer_bits(const PixelFormat& f) noexcept {
  if (f.is_indexed()) return {8, 8, 8, 8};
  const ChannelField* alpha = f.field(Channel::A);
  const std::array<const ChannelField*, 3> fields = colour_fields(f);
  return {fields[0]->bits, fields[1]->bits, fields[2]->bits, alpha ? alpha->bits : 1};
}

}  // namespace colourconv::fb::detail
