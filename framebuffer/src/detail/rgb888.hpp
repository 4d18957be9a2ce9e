// Working form of the palette operations: RGB888 in a stated RGB space, and
// the CIELAB of its 8-bit colours.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "colourconv/fb/image.hpp"
#include "colourconv/models/lab.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb::detail {

// `view` is RGB888 in `space`: the source itself when it already is, else a
// converted copy held in `storage`.
struct Rgb888 {
  std::optional<Image> storage;
  ConstImageView view;
};
Result<Rgb888> to_rgb888(ConstImageView src, const RgbSpace& space);

inline std::uint32_t pack_rgb(const std::byte* p) noexcept {
  return static_cast<std::uint32_t>(p[0]) << 16 | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]);
}

// CIELAB of 8-bit colours encoded in a space, relative to the space's white.
class Lab8 {
 public:
  explicit Lab8(const RgbSpace& space);
  Lab operator()(std::uint32_t packed) const noexcept;

 private:
  std::array<double, 256> linear_{};
  Matrix3 to_xyz_;
  XYZ white_;
};

}  // namespace colourconv::fb::detail
