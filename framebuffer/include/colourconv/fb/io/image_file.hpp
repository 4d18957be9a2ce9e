// Image files: read_image and write_image, the frame buffer ↔ PNG, TIFF,
// JPEG, OpenEXR, BMP and Targa, each file carrying its colour space.
//
// Reading. PNGs are read with libpng: palettes kept as INDEXED1/2/4/8 with
// their PLTE and tRNS alpha, 1/2/4-bit grey as GREY1/2/4, the rest as
// GREY8/16, GREYA88/1616, RGB888/161616, RGBA8888/16161616 (a tRNS colour key
// becomes alpha). Uncompressed 1/4/8-bit palette BMPs are read here too
// (a colour table that is the full grey ramp gives GREY1/4/8). Every other
// file goes through OpenImageIO and is mapped to the nearest PixelFormat
// (oiio_file.hpp: GREY8/16/32F, GREYA88/1616, RGB888/161616/16F/32F,
// RGBA8888/16161616/16F/32F, pre-multiplied for OpenEXR and associated-alpha
// TIFF); more than four channels, or four that are not RGBA (CMYK), are
// errors naming them. (Why PNG does not go through OpenImageIO: png_file.hpp.)
//
// The colour space, from the first of these the file has:
//   1. an embedded ICC profile (PNG iCCP, TIFF tag, JPEG APP2): icc_profile.hpp;
//   2. PNG sRGB chunk → srgb;
//   3. PNG cHRM and/or gAMA: the primaries (sRGB's when only gAMA) with the
//      gamma 1/gAMA, a built-in space when they are one (space_from_icc's
//      tolerances);
//   4. OpenEXR: its chromaticities attribute, linear; without one Rec.709
//      primaries, linear (rec709-linear), as the OpenEXR specification says;
//   5. OpenImageIO's "oiio:ColorSpace" when it names a space (sRGB, Linear,
//      Rec709, AdobeRGB, GammaCorrectedG, …);
//   6. nothing: sRGB, as browsers and Exif assume.
// What could not be honoured (a LUT profile approximated, an Exif rotation
// not applied, a second subimage) is listed in ImageFile::notes, each note
// beginning with the file's name as errors do.
//
// Writing (by extension: .png, .tif/.tiff, .jpg/.jpeg, .exr, .bmp, .tga).
// The pixels are written in the format the type holds natively, else in the
// nearest one, converted with fb::convert (WriteReport::format says which):
//   PNG   GREY1/2/4/8/16, GREYA88/1616, RGB888/161616, RGBA8888/16161616 and
//         indexed, through libpng; indexed images at the smallest depth that
//         holds the palette (≤ 2 entries 1 bit, ≤ 4 2, ≤ 16 4, else 8) with a
//         tRNS chunk when any entry has alpha < 255. Float → 16-bit.
//   TIFF  grey, grey + alpha, RGB, RGBA in 8 and 16 bits, half and float,
//         straight or associated alpha.
//   JPEG  GREY8 and RGB888 (16-bit and float → 8-bit); no alpha; through
//         libjpeg (baseline quantisation tables at jpeg_quality, 4:2:0).
//   EXR   RGB16F, RGBA16F_PRE, RGB32F, RGBA32F_PRE, GREY32F (Y), linear:
//         values are converted to the linear form of their space, 8-bit
//         samples to half, 16-bit to float, straight alpha pre-multiplied.
//   BMP   indexed (opaque palettes) and GREY1/4/8 as palette BMPs written
//         here; RGB888 and RGBA8888 (24/32-bit) through OpenImageIO.
//   TGA   GREY8, GREYA88, RGB888, RGBA8888.
// Everywhere: sample order is normalised (BGR888 → RGB888, ARGB8888 →
// RGBA8888, RGBX8888 → RGB888), pre-multiplied alpha is made straight where
// the type holds straight alpha, an indexed image whose type has no palettes
// is expanded to RGB888 / RGBA8888, sub-byte grey widens to GREY8. Errors:
// packed formats (RGB565, RGBA4444, RGBA1010102, …: write them with
// write_raw, or convert them first), alpha into JPEG, a palette with alpha
// into BMP, and a colour space BMP or Targa cannot record (they carry none:
// only sRGB, or sRGB primaries with another transfer, which is re-encoded to
// sRGB, can be written).
// The colour space travels as: PNG — the sRGB chunk (with gAMA and cHRM) for
// srgb, otherwise iCCP plus, when the transfer is a pure power law, cHRM and
// gAMA for decoders without ICC support; TIFF and JPEG — an ICC profile;
// OpenEXR — chromaticities. Grey pixels carry a grey profile (tone curve and
// white; the ICC allows no other on grey data), so they come back with sRGB's
// primaries, which for grey is the same colorimetry. With
// WriteOptions::tag_space false nothing is recorded (the file reads as sRGB;
// OpenEXR as linear Rec.709) and BMP/Targa take any space's values as they
// are. A 16-bit or float image written to an 8-bit type is rounded (no
// dither).
// The file is written to a temporary file beside the target and renamed over
// it when complete; on any error nothing is left behind.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/image.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

enum class FileType : std::uint8_t { PNG, TIFF, JPEG, OpenEXR, BMP, TGA };

// "PNG", "TIFF", "JPEG", "OpenEXR", "BMP", "TGA".
std::string_view file_type_name(FileType type) noexcept;
// From the extension, case-insensitive; the error lists the known ones.
Result<FileType> file_type_by_extension(const std::filesystem::path& path);

// Where an image's colour space came from.
enum class SpaceSource : std::uint8_t {
  Untagged,           // nothing in the file: sRGB
  IccProfile,         // an embedded ICC profile
  PngSrgb,            // the PNG sRGB chunk
  PngChromaticities,  // PNG cHRM and/or gAMA
  ExrChromaticities,  // the OpenEXR chromaticities attribute
  ExrDefault,         // OpenEXR without chromaticities: Rec.709 primaries, linear
  OiioColourSpace,    // OpenImageIO's oiio:ColorSpace
};

struct ImageFile {
  Image image;         // its space() and, for palette files, palette() set
  std::string format;  // the reader's name: "png", "bmp", "tiff", "jpeg", "openexr", …
  SpaceSource space_source = SpaceSource::Untagged;
  std::string space_detail;        // e.g. "ICC profile 'Display P3'", "sRGB chunk"
  std::vector<std::string> notes;  // what was approximated, assumed or ignored: "NAME: …"
};

// What a reader accepts before it allocates anything for an image. A file's
// header can claim any size — a 65-byte PNG can claim 40000 × 40000 pixels —
// so the claim is checked first: against max_pixels, and against the file's
// own size where the format bounds one by the other (a PNG's image data is
// at most 1032 times its deflated bytes; an uncompressed BMP or Targa holds
// every row). The image's memory is then taken as its rows are decoded, so
// a file that ends early costs only what it held. Raw dumps are bounded by
// their file: its size must cover the layout, whatever the count.
struct ReadLimits {
  // 2²⁸ = 16384²: 1 GiB as RGBA8888, 4 GiB as RGBA32F.
  static constexpr std::uint64_t kDefaultMaxPixels = std::uint64_t{1} << 28;
  std::uint64_t max_pixels = kDefaultMaxPixels;  // width × height
};

Result<ImageFile> read_image(const std::filesystem::path& path, const ReadLimits& limits = {});

struct WriteOptions {
  std::optional<FileType> type;  // default: from the extension
  int jpeg_quality = 95;         // 1–100
  bool tag_space = true;         // false: no ICC profile, colour chunks or chromaticities
  ConvertOptions convert;        // when the pixels must change format or space
};

struct WriteReport {
  FileType type = FileType::PNG;
  PixelFormat format;      // the pixels as stored in the file
  bool converted = false;  // they went through fb::convert first
  std::string
      space_tag;  // "sRGB chunk", "iCCP + cHRM + gAMA", "ICC profile", "chromaticities", "none"
};

// The format `type` stores an image of `format` in (the table above), or the
// error write_image would give. For an indexed format, `palette` decides
// the bit depth and whether alpha is needed.
Result<PixelFormat> file_pixel_format(FileType type, const PixelFormat& format,
                                      const Palette* palette = nullptr);

// The format an image file can hold the pixels of a packed frame-buffer
// format (RGB565, RGBA1010102 and the like, which no file type holds) in
// without loss: RGB888 or RGBA8888, RGB161616 or RGBA16161616 where a field
// has more than 8 bits. Any other format is returned as it is.
PixelFormat unpacked_format(const PixelFormat& format) noexcept;

Result<WriteReport> write_image(const std::filesystem::path& path, ConstImageView image,
                                const WriteOptions& options = {});

// Every writer (images, raw dumps, GIF animations, palette files) writes to
// a temporary file beside its target and renames it into place when done.
// This removes the temporary files of every write in progress in the
// process, for a handler of SIGINT, SIGTERM or SIGHUP that is about to end
// it: async-signal-safe (unlink(2) on paths kept in a fixed table, no
// allocation, no lock), so it may run at any point of a write. A write
// whose temporary was removed fails when it comes to rename it.
void remove_unfinished_outputs() noexcept;

}  // namespace colourconv::fb
