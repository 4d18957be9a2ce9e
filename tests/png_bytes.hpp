// PNG files put together byte by byte, for tests that need one no encoder
// would write: a header claiming more than the data, a stream cut short.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <string>

namespace colourconv::test {

inline void put_be32(std::string& s, std::uint32_t v) {
  for (int i = 3; i >= 0; --i) s += static_cast<char>(v >> (8 * i));
}

// A chunk: length, type, data, CRC-32 over type and data (PNG 2nd ed., 5.3).
inline std::string png_chunk(const std::string& type, const std::string& data) {
  std::string c;
  put_be32(c, static_cast<std::uint32_t>(data.size()));
  const std::string body = type + data;
  c += body;
  put_be32(c, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()),
                                               static_cast<uInt>(body.size()))));
  return c;
}

// The signature and the IHDR chunk of an 8-bit RGB PNG of width × height
// (deflate, adaptive filters, not interlaced).
inline std::string rgb_png_start(std::uint32_t width, std::uint32_t height) {
  std::string ihdr;
  put_be32(ihdr, width);
  put_be32(ihdr, height);
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr);
}

}  // namespace colourconv::test
