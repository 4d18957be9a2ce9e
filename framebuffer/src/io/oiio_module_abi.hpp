// The interface between the framebuffer library and its OpenImageIO module,
// libcolourconv-oiio.so, which the library opens with dlopen the first time a
// file needs OpenImageIO (oiio_file.cpp), so that a program that reads or
// writes no such file never loads OpenImageIO and the many libraries it
// depends on.
//
// C linkage and plain structs of C types: the module holds no colourconv code
// and the library no OpenImageIO code, and neither side's C++ objects cross.
// Text and bytes cross as (pointer, size) handed to a function of the
// receiver; no exception crosses (each side catches its own). The module
// exports one function, colourconv_oiio_module_v1, returning its table of
// entry points; kOiioModuleAbi is bumped, and the exported name with it,
// whenever anything here changes.
#pragma once

#include <cstddef>
#include <cstdint>

namespace colourconv::fb::io_detail {

inline constexpr std::uint32_t kOiioModuleAbi = 1;
inline constexpr char kOiioModuleFile[] = "libcolourconv-oiio.so";
inline constexpr char kOiioModuleEntry[] = "colourconv_oiio_module_v1";

}  // namespace colourconv::fb::io_detail

extern "C" {

// Sample types of the pixels that cross, little-endian in memory.
enum colourconv_oiio_sample : std::int32_t {
  colourconv_oiio_uint8,
  colourconv_oiio_uint16,
  colourconv_oiio_half,
  colourconv_oiio_float,
};

enum colourconv_oiio_alpha : std::int32_t {
  colourconv_oiio_no_alpha,
  colourconv_oiio_straight,
  colourconv_oiio_premultiplied,
};

// Pixels as they cross: channels 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA,
// interleaved.
struct colourconv_oiio_layout {
  std::int32_t width, height, channels;
  colourconv_oiio_sample sample;
  colourconv_oiio_alpha alpha;
};

// What a read tells its caller besides the pixels.
enum colourconv_oiio_item : std::int32_t {
  colourconv_oiio_error,         // why the read failed (one line; the caller adds the path)
  colourconv_oiio_note,          // something approximated or ignored (the same)
  colourconv_oiio_format,        // OpenImageIO's format name: "tiff", "jpeg", "openexr", …
  colourconv_oiio_colour_space,  // "oiio:ColorSpace"
  colourconv_oiio_icc_profile,   // the "ICCProfile" bytes
};

// The caller of read. `pixels` is called once, after the header is read and
// before any pixel is: it returns where to store pixels of `layout` and sets
// `stride`, or returns null to stop the read (the caller keeps its own
// reason). `chromaticities` gets the OpenEXR attribute: x, y of red, green,
// blue and white.
struct colourconv_oiio_reader {
  void* context;
  void (*put)(void* context, colourconv_oiio_item item, const char* data, std::size_t size);
  unsigned char* (*pixels)(void* context, const colourconv_oiio_layout* layout,
                           std::ptrdiff_t* stride);
  void (*chromaticities)(void* context, const float xy[8]);
};

// One image to write: the pixels and what the file records about them.
struct colourconv_oiio_writing {
  const char* path;    // the file to create
  const char* format;  // "tiff", "jpeg", "openexr", "bmp", "targa"
  colourconv_oiio_layout layout;
  const unsigned char* const* rows;  // layout.height rows, top first
  const unsigned char* icc_profile;  // embedded when icc_size > 0
  std::size_t icc_size;
  const float* chromaticities;  // null, or 8 values as for the reader
  std::int32_t jpeg_quality;    // 1–100
};

// Receives the one-line reason a write failed.
struct colourconv_oiio_error_sink {
  void* context;
  void (*put)(void* context, const char* data, std::size_t size);
};

struct colourconv_oiio_module {
  std::uint32_t abi;  // kOiioModuleAbi
  // Both return 1 on success, 0 on failure (after reporting why).
  int (*read)(const char* path, const colourconv_oiio_reader* reader);
  int (*write)(const colourconv_oiio_writing* image, const colourconv_oiio_error_sink* error);
};

// The one symbol the module exports.
const colourconv_oiio_module* colourconv_oiio_module_v1(void);
}
