// The checks a reader makes before it allocates for an image (ReadLimits in
// image_file.hpp): the pixel count against the limit, and the size a file's
// header claims against the bytes the file has, where the format bounds
// one by the other.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "colourconv/fb/io/image_file.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb::io_detail {

// "NAME: 30000 x 30000 is 900000000 pixels, more than the limit of
// 268435456; expected a smaller image, or a higher pixel limit".
Result<bool> check_pixel_limit(const std::filesystem::path& path, std::uint64_t width,
                               std::uint64_t height, const ReadLimits& limits);

// Deflate expands its input at most 1032 times (a length/distance pair of
// at least 2 bits gives at most 258 bytes: zlib's "Technical details",
// zlib.org/zlib_tech.html), so a PNG of `file_bytes` cannot hold the
// width · height · bits_per_pixel / 8 bytes of pixel data its header claims
// when they are more than 1032 times that.
Result<bool> check_deflate_bound(const std::filesystem::path& path, std::uint64_t width,
                                 std::uint64_t height, unsigned bits_per_pixel,
                                 std::uint64_t file_bytes);

// For files OpenImageIO reads, from their first bytes (`head`, `size` of
// them) and the file's size: a GIF's logical screen, which OpenImageIO
// allocates whole (4 bytes a pixel) when it opens the file, against the
// pixel limit; an uncompressed BMP or Targa (.tga) against the bytes its
// rows need; an OpenEXR header's attributes against the bytes left in the
// file and its data window against the limit (the OpenEXR library allocates
// by both when the file is opened). Formats it does not recognise pass.
Result<bool> check_header_claims(const std::filesystem::path& path, const unsigned char* head,
                                 std::size_t size, std::uint64_t file_bytes,
                                 const ReadLimits& limits);

}  // namespace colourconv::fb::io_detail
