// Raw frame-buffer dumps: the bytes of a frame buffer with no header, whose
// layout (format, width, height, stride, scan order) the caller states.
//
// A dump of a layout is the memory from its first pixel to the end of its
// last row's pixels — ImageLayout::size_bytes() = stride·(height − 1) +
// row bytes — rows in stored (scan) order, each row's padding as it is in
// memory; the last row's padding is not part of it (a view need not own
// memory past its last pixel). So write_raw → read_raw with the same layout
// gives back every pixel and every padding byte.
//
// Example: a 20×20 RGB888 buffer with stride 64 is 64·19 + 60 = 1276 bytes;
// read_raw of a 1000-byte file with that layout fails with
// "f.raw is 1000 bytes, 1276 expected for 20x20 RGB888 with stride 64".
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "colourconv/fb/image.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

// Reads `layout` (stride 0 = tightly packed) from `offset` bytes into the
// file. The file must hold at least offset + layout.size_bytes() bytes;
// more is allowed (a dump of a larger memory, a trailer) and not read
// (ImageReader::open_raw says so in a note). A one-row image gets a tight
// stride whatever the layout's: its padding holds nothing. The
// image is sRGB (set_space / set_palette to say otherwise; an indexed image
// needs a palette before it is converted).
Result<Image> read_raw(const std::filesystem::path& path, const ImageLayout& layout,
                       std::uint64_t offset = 0);

enum class RawWrite : std::uint8_t {
  AsLaid,  // the view's memory as described above (stride, padding, scan order kept)
  Tight,   // rows of row-bytes in display order: the layout with stride = row bytes, linear
};

// Writes the dump atomically (a temporary file renamed into place; nothing is
// left on failure) and returns the number of bytes written.
Result<std::size_t> write_raw(const std::filesystem::path& path, ConstImageView image,
                              RawWrite mode = RawWrite::AsLaid);

// "20x20 RGB888 with stride 60" (and ", interleave:2" / ", zx-spectrum").
std::string describe_layout(const ImageLayout& layout);

}  // namespace colourconv::fb
