// Palette BMPs, read and written here because OpenImageIO expands them to RGB
// on reading and writes only 8-bit grey ones: Windows bitmaps with a
// BITMAPINFOHEADER (or its V4/V5 extensions), 1, 4 or 8 bits a pixel,
// uncompressed (BI_RGB), with a colour table of RGBQUADs (Microsoft,
// "Bitmap Storage", Windows GDI documentation).
//
// A colour table that is the full grey ramp of its depth (2, 16 or 256
// entries, entry i = i·255/(2^bits − 1)) is a grey image, read as GREY1/4/8
// and written for them; any other table gives INDEXED1/4/8. BMP palettes hold
// no alpha (the fourth byte of an RGBQUAD is reserved).
#pragma once

#include <cstddef>
#include <filesystem>

#include "colourconv/fb/image.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb::io_detail {

// Whether the first bytes (at least 54) are a BMP this module reads: the
// rest (RLE, 16/24/32 bits, OS/2 headers) go to OpenImageIO.
bool is_palette_bmp(const unsigned char* bytes, std::size_t size);

Result<Image> read_palette_bmp(const std::filesystem::path& path);

// `image` is INDEXED1/4/8 (palette entries opaque) or GREY1/4/8.
Result<bool> write_palette_bmp(const std::filesystem::path& file, const std::filesystem::path& name,
                               const ConstImageView& image);

}  // namespace colourconv::fb::io_detail
