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
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/fb/image.hpp"
#include "colourconv/fb/io/image_file.hpp"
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
// A PNG read row by row: open() reads the chunks before the pixels (so the
// format, palette and colour chunks are known), read_rows() the next rows in
// order. An interlaced file is decoded whole on the first read_rows() (Adam7
// passes cover the image) and served from memory.
class PngRowReader {
 public:
  // Refuses, before anything is allocated for the pixels, a PNG over the
  // limit or whose header claims more image data than its bytes can inflate
  // to (read_limits.hpp).
  static Result<std::unique_ptr<PngRowReader>> open(const std::filesystem::path& path,
                                                    const ReadLimits& limits = {});
  ~PngRowReader();
  PngRowReader(const PngRowReader&) = delete;
  PngRowReader& operator=(const PngRowReader&) = delete;

  const PngInfo& info() const noexcept { return info_; }
  // GREY1/2/4/8/16, GREYA88/1616, RGB888/161616, RGBA8888/16161616 (a tRNS
  // colour key becomes alpha), or INDEXED1/2/4/8 with palette().
  const PixelFormat& format() const noexcept { return format_; }
  const Palette* palette() const noexcept { return palette_ ? &*palette_ : nullptr; }
  // The next rows.height() rows into `rows` (of format()). Fails for a
  // corrupt file, and when a pixel's index is beyond the palette (the PNG
  // specification's rule), naming the pixel in image coordinates. The
  // warnings libpng gave so far are in info().warnings.
  Result<bool> read_rows(const ImageView& rows);
  // The chunks after the pixels (read after the last row).
  Result<bool> finish();

 private:
  struct State;
  explicit PngRowReader(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
  PngInfo info_;
  PixelFormat format_;
  std::optional<Palette> palette_;
  std::size_t next_row_ = 0;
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

// A PNG written row by row to `file` (`name` is the target's name for
// messages): GREY1/2/4/8/16, GREYA88/1616, RGB888/161616, RGBA8888/16161616
// or INDEXED1/2/4/8 with a palette of at most 2^bits entries.
class PngRowWriter {
 public:
  static Result<std::unique_ptr<PngRowWriter>> create(const std::filesystem::path& file,
                                                      const std::filesystem::path& name,
                                                      std::size_t width, std::size_t height,
                                                      const PixelFormat& format,
                                                      const Palette* palette,
                                                      const PngColourTag& tag, unsigned threads);
  ~PngRowWriter();
  PngRowWriter(const PngRowWriter&) = delete;
  PngRowWriter& operator=(const PngRowWriter&) = delete;

  // The next rows, in order; the image data is compressed on `threads`
  // workers (0: every core; png_idat.hpp), the same bytes for every count.
  Result<bool> write_rows(const ConstImageView& rows);
  // After the last row: the end of the file, flushed and closed.
  Result<bool> finish();

 private:
  struct State;
  explicit PngRowWriter(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// Writes `image` whole (PngRowWriter's formats).
Result<bool> write_png(const std::filesystem::path& file, const std::filesystem::path& name,
                       const ConstImageView& image, const PngColourTag& tag);

}  // namespace colourconv::fb::io_detail
