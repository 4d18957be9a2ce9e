// PNG through libpng (ISO/IEC 15948, W3C PNG 2nd ed.), reading and writing:
// palette PNGs keep their indices, PLTE and tRNS; 1/2/4-bit grey stays
// packed; the colour chunks (sRGB, iCCP, cHRM, gAMA) are read and written
// exactly as chosen.
//
// Every PNG is read here rather than through OpenImageIO: OpenImageIO 2.4's
// PNG reader reports a corrupt file by longjmp across its own C++ frames
// (leaking, and undefined behaviour) after libpng's default handler has
// printed "libpng error: …" on stderr, which would break the one-line error
// rule; with our handlers a corrupt PNG is one Error and nothing else.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/fb/image.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb::io_detail {

bool is_png_signature(const unsigned char* bytes, std::size_t size);

struct PngColourChunks {
  bool srgb = false;                                // sRGB chunk
  std::optional<std::vector<std::byte>> icc;        // iCCP, decompressed
  std::string icc_name;                             // the iCCP chunk's profile name
  std::optional<std::array<xy, 4>> chromaticities;  // cHRM: red, green, blue, white
  std::optional<double> file_gamma;                 // gAMA: 1/γ (0.45455 for γ = 2.2)
};

struct PngInfo {
  std::size_t width = 0, height = 0;
  int bit_depth = 0;
  bool palette = false;  // colour type 3
  bool grey = false;     // colour type 0
  bool trns = false;     // a tRNS chunk
  PngColourChunks colour;
  std::vector<std::string> warnings;  // libpng's, as notes
};

struct PngImage {
  PngInfo info;
  // GREY1/2/4/8/16, GREYA88/1616, RGB888/161616, RGBA8888/16161616 (a tRNS
  // colour key becomes alpha), or INDEXED1/2/4/8 with its palette (PLTE,
  // alpha from tRNS). Samples as stored (no gamma applied), 16-bit ones
  // little-endian as in memory.
  Image image;
};
// Fails for a corrupt file, and when a pixel's index is beyond the palette
// (the PNG specification's rule).
Result<PngImage> read_png(const std::filesystem::path& path);

struct PngColourTag {
  bool srgb = false;           // sRGB chunk (with its gAMA and cHRM, PNG §11.3.3.5)
  std::vector<std::byte> icc;  // iCCP when not empty
  std::string icc_name;        // iCCP profile name (1–79 Latin-1 characters)
  std::optional<std::array<xy, 4>> chromaticities;  // cHRM
  std::optional<double> file_gamma;                 // gAMA
};

// Writes `image` — GREY1/2/4/8/16, GREYA88/1616, RGB888/161616,
// RGBA8888/16161616 or INDEXED1/2/4/8 with a palette of at most 2^bits
// entries — to `file`; `name` is the target's name for messages.
Result<bool> write_png(const std::filesystem::path& file, const std::filesystem::path& name,
                       const ConstImageView& image, const PngColourTag& tag);

}  // namespace colourconv::fb::io_detail
