// A 256×256 four-byte image holding every pair of a colour byte and an alpha
// byte: pixel (x, y) is (x, 255 − x, x/2, y) in byte order. For the exact
// tests of 8-bit compositing kernels.
#pragma once

#include <cstddef>

#include "colourconv/fb/image.hpp"

namespace colourconv::test {

inline fb::Image every_colour_alpha_pair(const fb::PixelFormat& four_bytes) {
  fb::Image image = *fb::Image::make(256, 256, four_bytes);
  for (std::size_t y = 0; y < 256; ++y)
    for (std::size_t x = 0; x < 256; ++x) {
      std::byte* p = image.view().row(y) + 4 * x;
      p[0] = std::byte(x), p[1] = std::byte(255 - x), p[2] = std::byte(x / 2), p[3] = std::byte(y);
    }
  return image;
}

}  // namespace colourconv::test
