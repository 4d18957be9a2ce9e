#include "io/read_limits.hpp"

#include <algorithm>
#include <fstream>
#include <string>

#include "colourconv/printable.hpp"
#include "io/atomic_file.hpp"

namespace colourconv::fb::io_detail {

namespace {

std::uint32_t le16(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8;
}
std::uint32_t le32(const unsigned char* p) {
  return le16(p) | le16(p + 2) << 16;
}

std::string size_text(std::uint64_t width, std::uint64_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

Result<bool> check_rows_present(const std::filesystem::path& path, const char* type,
                                std::uint64_t width, std::uint64_t height, unsigned bits,
                                std::uint64_t data_at, std::uint64_t row_bytes,
                                std::uint64_t file_bytes) {
  // width and height are below 2³², bits at most 32: no product overflows.
  const std::uint64_t needed = data_at + row_bytes * height;
  if (needed > file_bytes)
    return Error{prefix(path) + "ends early: " + std::to_string(file_bytes) + " bytes, " +
                 std::to_string(needed) + " expected for an uncompressed " + type + " of " +
                 size_text(width, height) + " pixels of " + std::to_string(bits) + " bits"};
  return true;
}

// OpenEXR ("OpenEXR File Layout", openexr.com): the magic number 20000630
// and a version field, then each part's header — attributes of a name, a
// type name (each null-terminated), a 32-bit size and that many bytes — ended
// by an empty name; a multi-part file adds headers until an empty one. The
// OpenEXR library allocates each attribute's value by its size, and the
// line offset table by the data window, before OpenImageIO hands the image
// on: an attribute claiming more bytes than the file has left, or a data
// window over the limit, is refused here first.
Result<bool> check_exr_header(const std::filesystem::path& path, bool multipart,
                              std::uint64_t file_bytes, const ReadLimits& limits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return true;  // the reader says why
  in.seekg(8);
  std::uint64_t at = 8;
  const auto text = [&](std::string& out) {
    out.clear();
    for (char c; in.get(c);) {
      ++at;
      if (c == '\0') return true;
      if (out.size() == 255) return false;
      out += c;
    }
    return false;
  };
  std::string name, type;
  for (int part = 0; part < 1024; ++part) {
    bool attributes = false;  // in this header
    while (text(name) && !name.empty()) {
      attributes = true;
      unsigned char size_bytes[4];
      if (!text(type) || !in.read(reinterpret_cast<char*>(size_bytes), 4)) return true;
      at += 4;
      const auto size = static_cast<std::int32_t>(le32(size_bytes));
      const std::uint64_t left = file_bytes - std::min(at, file_bytes);
      if (size < 0 || static_cast<std::uint64_t>(size) > left)
        return Error{prefix(path) + "its OpenEXR attribute '" + printable(name, 64) + "' claims " +
                     std::to_string(size) + " bytes, more than the " + std::to_string(left) +
                     " left in the file; the file is damaged or ends early"};
      if (name == "dataWindow" && type == "box2i" && size == 16) {
        unsigned char box[16];
        if (!in.read(reinterpret_cast<char*>(box), 16)) return true;
        const std::int64_t x0 = static_cast<std::int32_t>(le32(box)),
                           y0 = static_cast<std::int32_t>(le32(box + 4)),
                           x1 = static_cast<std::int32_t>(le32(box + 8)),
                           y1 = static_cast<std::int32_t>(le32(box + 12));
        if (x1 >= x0 && y1 >= y0)
          if (Result<bool> ok = check_pixel_limit(path, static_cast<std::uint64_t>(x1 - x0 + 1),
                                                  static_cast<std::uint64_t>(y1 - y0 + 1), limits);
              !ok)
            return ok;
      } else {
        in.seekg(size, std::ios::cur);
      }
      at += static_cast<std::uint64_t>(size);
      if (!in) return true;  // ends early: the reader says so
    }
    if (!multipart || !attributes) return true;
  }
  return true;
}

}  // namespace

// Every caller's width and height are below 2³² (PNG's are 31 bits, BMP's
// and OpenImageIO's 32-bit integers, GIF's and Targa's 16 bits), so their
// product fits in 64 bits.
Result<bool> check_pixel_limit(const std::filesystem::path& path, std::uint64_t width,
                               std::uint64_t height, const ReadLimits& limits) {
  if (width != 0 && height > limits.max_pixels / width)
    return Error{prefix(path) + size_text(width, height) + " is " + std::to_string(width * height) +
                 " pixels, more than the limit of " + std::to_string(limits.max_pixels) +
                 "; expected a smaller image, or a higher pixel limit"};
  return true;
}

Result<bool> check_deflate_bound(const std::filesystem::path& path, std::uint64_t width,
                                 std::uint64_t height, unsigned bits_per_pixel,
                                 std::uint64_t file_bytes) {
  constexpr std::uint64_t kDeflateMaxRatio = 1032;
  // In bits, so that sub-byte pixels count exactly: the file's bits times
  // the ratio (no overflow below 2⁵⁰ bytes, past any file this meets)
  // against the pixels times their bits, compared by division.
  if (file_bytes >= std::uint64_t{1} << 50 || bits_per_pixel == 0) return true;
  const std::uint64_t most_bits = file_bytes * 8 * kDeflateMaxRatio;
  const std::uint64_t pixels = width * height;
  if (pixels > most_bits / bits_per_pixel)
    return Error{prefix(path) + "claims " + size_text(width, height) + " pixels of " +
                 std::to_string(bits_per_pixel) + " bits in a file of " +
                 std::to_string(file_bytes) + " bytes, which deflate cannot expand to more than " +
                 std::to_string(file_bytes * kDeflateMaxRatio) +
                 " bytes; the file is damaged or ends early"};
  return true;
}

Result<bool> check_header_claims(const std::filesystem::path& path, const unsigned char* b,
                                 std::size_t size, std::uint64_t file_bytes,
                                 const ReadLimits& limits) {
  // GIF (GIF89a, section 18): the logical screen's width and height, 16
  // bits each, after the 6-byte signature.
  if (size >= 10 && b[0] == 'G' && b[1] == 'I' && b[2] == 'F' && b[3] == '8')
    return check_pixel_limit(path, le16(b + 6), le16(b + 8), limits);

  // OpenEXR: the magic number 20000630, little-endian; bit 12 of the
  // version field marks a multi-part file.
  if (size >= 8 && le32(b) == 20000630)
    return check_exr_header(path, (le32(b + 4) & 0x1000) != 0, file_bytes, limits);

  // BMP: BITMAPFILEHEADER (14 bytes: the pixels' offset at 10) and a
  // BITMAPINFOHEADER or later (width at 18, height at 22, signed: negative
  // for top-down rows; bits at 28; compression at 30: 0 BI_RGB, 3
  // BI_BITFIELDS, 6 BI_ALPHABITFIELDS are uncompressed). Rows are padded to
  // 32 bits.
  if (size >= 34 && b[0] == 'B' && b[1] == 'M' && le32(b + 14) >= 40) {
    const auto width = static_cast<std::int32_t>(le32(b + 18));
    const auto height = static_cast<std::int32_t>(le32(b + 22));
    const std::uint32_t bits = le16(b + 28), compression = le32(b + 30);
    if (width <= 0 || height == 0 || height == INT32_MIN) return true;  // the reader says why
    const std::uint64_t w = static_cast<std::uint64_t>(width);
    const std::uint64_t h = height < 0
                                ? static_cast<std::uint64_t>(-static_cast<std::int64_t>(height))
                                : static_cast<std::uint64_t>(height);
    if (Result<bool> ok = check_pixel_limit(path, w, h, limits); !ok) return ok;
    if ((compression == 0 || compression == 3 || compression == 6) && bits >= 1 && bits <= 32)
      return check_rows_present(path, "BMP", w, h, bits, le32(b + 10), (w * bits + 31) / 32 * 4,
                                file_bytes);
    return true;
  }

  // Targa (Truevision TGA 2.0), which has no signature: by its extension.
  // The 18-byte header: ID length at 0, colour-map type at 1, image type at
  // 2 (1 colour-mapped, 2 true-colour, 3 grey: uncompressed; 9–11 RLE), the
  // colour map's length at 5 and entry bits at 7, width at 12, height at
  // 14, bits a pixel at 16.
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(c | 0x20);
  if (ext == ".tga" && size >= 18 && b[1] <= 1) {
    const unsigned type = b[2];
    const std::uint64_t w = le16(b + 12), h = le16(b + 14);
    const unsigned bits = b[16];
    if (w == 0 || h == 0) return true;
    if (Result<bool> ok = check_pixel_limit(path, w, h, limits); !ok) return ok;
    if ((type == 1 || type == 2 || type == 3) && bits >= 1 && bits <= 32) {
      const std::uint64_t colour_map =
          b[1] == 1 ? std::uint64_t{le16(b + 5)} * ((b[7] + 7u) / 8) : 0;
      return check_rows_present(path, "Targa", w, h, bits, 18 + std::uint64_t{b[0]} + colour_map,
                                w * ((bits + 7) / 8), file_bytes);
    }
  }
  return true;
}

}  // namespace colourconv::fb::io_detail
