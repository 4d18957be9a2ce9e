#include "io/bmp_file.hpp"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <vector>

#include "colourconv/fb/sample_rules.hpp"
#include "io/atomic_file.hpp"

namespace colourconv::fb::io_detail {

namespace {

constexpr std::size_t kFileHeader = 14;
constexpr std::uint32_t kInfoHeader = 40;       // BITMAPINFOHEADER
constexpr std::int32_t kPixelsPerMetre = 2835;  // 72 dpi

std::uint32_t u32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}
std::uint16_t u16(const unsigned char* p) {
  return static_cast<std::uint16_t>(p[0] | p[1] << 8);
}
std::int32_t i32(const unsigned char* p) {
  return static_cast<std::int32_t>(u32(p));
}

void put16(std::vector<unsigned char>& out, std::uint32_t v) {
  out.push_back(static_cast<unsigned char>(v));
  out.push_back(static_cast<unsigned char>(v >> 8));
}
void put32(std::vector<unsigned char>& out, std::uint32_t v) {
  put16(out, v & 0xFFFF);
  put16(out, v >> 16);
}

bool known_info_header(std::uint32_t size) {
  return size == 40 || size == 52 || size == 56 || size == 108 || size == 124;
}

// Bytes of one stored row: whole 32-bit words.
std::uint64_t bmp_row_bytes(std::uint64_t width, unsigned bits) {
  return (width * bits + 31) / 32 * 4;
}

bool is_grey_ramp(const std::vector<Rgba8>& entries, unsigned bits) {
  if (entries.size() != (std::size_t{1} << bits)) return false;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto v = static_cast<std::uint8_t>(
        rescale_code(static_cast<std::uint32_t>(i), static_cast<int>(bits), 8));
    if (entries[i].r != v || entries[i].g != v || entries[i].b != v) return false;
  }
  return true;
}

}  // namespace

bool is_palette_bmp(const unsigned char* b, std::size_t size) {
  if (size < kFileHeader + kInfoHeader || b[0] != 'B' || b[1] != 'M') return false;
  const std::uint16_t bits = u16(b + 28);
  return known_info_header(u32(b + 14)) && (bits == 1 || bits == 4 || bits == 8) &&
         u32(b + 30) == 0 /* BI_RGB */;
}

Result<Image> read_palette_bmp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return system_error(prefix(path) + "cannot open it", errno);
  const std::vector<unsigned char> file((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  if (in.bad()) return Error{prefix(path) + "read error"};
  if (!is_palette_bmp(file.data(), file.size()))
    return Error{prefix(path) + "not an uncompressed 1-, 4- or 8-bit palette BMP"};
  const unsigned char* b = file.data();
  const std::uint32_t pixels_at = u32(b + 10), header = u32(b + 14);
  const std::int32_t width = i32(b + 18), signed_height = i32(b + 22);
  const unsigned bits = u16(b + 28);
  const std::uint32_t used = u32(b + 46);
  if (width <= 0 || signed_height == 0 || signed_height == std::numeric_limits<std::int32_t>::min())
    return Error{prefix(path) + "a BMP of " + std::to_string(width) + "x" +
                 std::to_string(signed_height) + " pixels; expected a positive width and height"};
  const bool top_down = signed_height < 0;
  const auto w = static_cast<std::size_t>(width);
  const auto h = static_cast<std::size_t>(top_down ? -static_cast<std::int64_t>(signed_height)
                                                   : signed_height);
  const std::size_t max_entries = std::size_t{1} << bits;
  const std::size_t entries = used == 0 ? max_entries : used;
  if (entries > max_entries)
    return Error{prefix(path) + "a " + std::to_string(bits) + "-bit BMP with " +
                 std::to_string(used) + " colours; expected at most " +
                 std::to_string(max_entries)};
  const std::uint64_t table_at = kFileHeader + header;
  if (table_at + 4 * entries > file.size() || table_at + 4 * entries > pixels_at)
    return Error{prefix(path) + "its colour table of " + std::to_string(entries) +
                 " entries runs past the pixel data or the end of the file"};
  std::vector<Rgba8> colours(entries);
  for (std::size_t i = 0; i < entries; ++i) {
    const unsigned char* q = b + table_at + 4 * i;  // B, G, R, reserved
    colours[i] = {q[2], q[1], q[0], 255};
  }
  const std::uint64_t stored_row = bmp_row_bytes(w, bits);
  const std::uint64_t needed = pixels_at + stored_row * h;
  if (needed > file.size())
    return Error{prefix(path) + "truncated: " + std::to_string(file.size()) + " bytes, " +
                 std::to_string(needed) + " expected for " + std::to_string(w) + "x" +
                 std::to_string(h) + " pixels of " + std::to_string(bits) + " bits"};

  const bool grey = is_grey_ramp(colours, bits);
  using namespace formats;
  const PixelFormat format = grey ? (bits == 1   ? GREY1
                                     : bits == 4 ? GREY4
                                                 : GREY8)
                                  : (bits == 1   ? INDEXED1
                                     : bits == 4 ? INDEXED4
                                                 : INDEXED8);
  Result<Image> image = Image::make(w, h, format);
  if (!image) return image.error().prefixed(prefix(path));
  const std::size_t row = image->layout().row_bytes();
  const ImageView v = image->view();
  for (std::size_t y = 0; y < h; ++y) {
    const std::size_t stored = top_down ? y : h - 1 - y;
    const unsigned char* src = b + pixels_at + stored * stored_row;
    std::byte* dst = v.row(y);
    for (std::size_t i = 0; i < row; ++i) dst[i] = static_cast<std::byte>(src[i]);
    if (!grey)
      for (std::size_t x = 0; x < w; ++x) {
        const std::size_t bit = x * bits;
        const unsigned index = (src[bit / 8] >> (8 - bits - bit % 8)) & ((1u << bits) - 1);
        if (index >= entries)
          return Error{prefix(path) + "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                       ") has index " + std::to_string(index) + ", beyond the colour table's " +
                       std::to_string(entries) + " entries"};
      }
  }
  if (!grey) {
    Result<Palette> palette = Palette::make(std::move(colours));
    if (!palette) return palette.error().prefixed(prefix(path));
    image->set_palette(std::move(*palette));
  }
  return image;
}

Result<bool> write_palette_bmp(const std::filesystem::path& file_path,
                               const std::filesystem::path& name, const ConstImageView& image) {
  const PixelFormat& f = image.format();
  const unsigned bits = f.bits_per_pixel;
  if (!(f.is_indexed() || f.is_grey()) || f.is_float() || (bits != 1 && bits != 4 && bits != 8))
    return Error{prefix(name) + std::string(f.name) + " has no palette BMP encoding"};
  std::vector<Rgba8> colours;
  if (f.is_indexed()) {
    const Palette* p = image.palette();
    if (p == nullptr || p->empty() || p->size() > (std::size_t{1} << bits))
      return Error{prefix(name) + "an " + std::string(f.name) + " image needs a palette of 1 to " +
                   std::to_string(1u << bits) + " entries"};
    colours.assign(p->entries().begin(), p->entries().end());
  } else {
    for (std::uint32_t i = 0; i < (1u << bits); ++i) {
      const auto v = static_cast<std::uint8_t>(rescale_code(i, static_cast<int>(bits), 8));
      colours.push_back({v, v, v, 255});
    }
  }
  const std::uint64_t stored_row = bmp_row_bytes(image.width(), bits);
  const std::uint64_t table = 4 * colours.size();
  const std::uint64_t pixels_at = kFileHeader + kInfoHeader + table;
  const std::uint64_t size = pixels_at + stored_row * image.height();
  if (size > std::numeric_limits<std::uint32_t>::max() ||
      image.width() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()) ||
      image.height() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    return Error{prefix(name) + "a BMP of " + std::to_string(image.width()) + "x" +
                 std::to_string(image.height()) + " pixels would exceed the format's 4 GiB"};

  std::vector<unsigned char> out;
  out.reserve(static_cast<std::size_t>(size));
  out.push_back('B'), out.push_back('M');
  put32(out, static_cast<std::uint32_t>(size));
  put32(out, 0);  // reserved
  put32(out, static_cast<std::uint32_t>(pixels_at));
  put32(out, kInfoHeader);
  put32(out, static_cast<std::uint32_t>(image.width()));
  put32(out, static_cast<std::uint32_t>(image.height()));  // positive: bottom-up rows
  put16(out, 1);                                           // planes
  put16(out, bits);
  put32(out, 0);  // BI_RGB
  put32(out, static_cast<std::uint32_t>(stored_row * image.height()));
  put32(out, kPixelsPerMetre);
  put32(out, kPixelsPerMetre);
  put32(out, static_cast<std::uint32_t>(colours.size()));
  put32(out, 0);  // all colours important
  for (const Rgba8& c : colours)
    out.push_back(c.b), out.push_back(c.g), out.push_back(c.r), out.push_back(0);
  const std::size_t row = image.layout().row_bytes();
  const std::size_t used_bits = image.width() * bits;
  for (std::size_t y = image.height(); y-- > 0;) {
    const std::byte* src = image.row(y);
    const std::size_t start = out.size();
    for (std::size_t i = 0; i < row; ++i) out.push_back(static_cast<unsigned char>(src[i]));
    if (used_bits % 8 != 0)  // the bits after the last pixel are zero in the file
      out.back() &= static_cast<unsigned char>(0xFF << (8 - used_bits % 8));
    out.resize(start + static_cast<std::size_t>(stored_row), 0);
  }
  std::FILE* file = std::fopen(file_path.c_str(), "wb");
  if (file == nullptr) return system_error(prefix(name) + "cannot open it for writing", errno);
  const bool wrote = std::fwrite(out.data(), 1, out.size(), file) == out.size();
  const int error = errno;
  if (std::fclose(file) != 0 || !wrote) return system_error(prefix(name) + "write error", error);
  return true;
}

}  // namespace colourconv::fb::io_detail
