// Image files through OpenImageIO: every format it reads except PNG (TIFF,
// JPEG, OpenEXR, BMP other than palette ones, Targa, GIF, …) and TIFF,
// OpenEXR, BMP (24/32-bit) and Targa for writing (JPEG is written through
// libjpeg: jpeg_file.hpp).
//
// OpenImageIO is not linked into the library: its code lives in the module
// libcolourconv-oiio.so (framebuffer/modules/oiio_module.cpp, behind
// oiio_module_abi.hpp), opened the first time one of these is called
// (module_loader.hpp says where it is looked for). When it cannot be opened
// both return one Error naming it and why, e.g. "photo.tif: reading TIFF
// needs the OpenImageIO module libcolourconv-oiio.so: <dlerror>".
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/fb/image.hpp"
#include "colourconv/fb/io/image_file.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb::io_detail {

struct OiioRead {
  Image image;         // sRGB until the caller sets the space
  std::string format;  // OpenImageIO's format name: "tiff", "jpeg", "openexr", "bmp", "targa", …
  std::optional<std::vector<std::byte>> icc;        // "ICCProfile"
  std::optional<std::array<xy, 4>> chromaticities;  // OpenEXR "chromaticities": R, G, B, white
  std::string colour_space;                         // "oiio:ColorSpace"
  std::vector<std::string> notes;
};

// Pixels mapped to the nearest PixelFormat: 1 channel GREY8/16/32F, 2
// GREYA88/1616 (float: RGBA32F), 3 RGB888/161616/16F/32F, 4 (the fourth
// alpha) RGBA8888/16161616/16F/32F, pre-multiplied where the file's alpha
// is associated (OpenEXR always; TIFF when its ExtraSamples says so). Other
// sample types (32-bit integers, doubles, signed) are read as float.
// An image over `limits` is refused once its header is read, before its
// pixels are allocated.
Result<OiioRead> read_with_oiio(const std::filesystem::path& path, const ReadLimits& limits);

struct OiioWrite {
  std::string format;                               // "tiff", "jpeg", "openexr", "bmp", "targa"
  std::vector<std::byte> icc;                       // embedded when not empty
  std::optional<std::array<xy, 4>> chromaticities;  // OpenEXR
  int jpeg_quality = 95;
};

// `image` is in a format the file type holds (GREY8/16/32F, GREYA88/1616,
// RGB and RGBA 8/16/16F/32F, straight or, for TIFF and OpenEXR,
// pre-multiplied alpha).
Result<bool> write_with_oiio(const std::filesystem::path& file, const std::filesystem::path& name,
                             const ConstImageView& image, const OiioWrite& how);

}  // namespace colourconv::fb::io_detail
