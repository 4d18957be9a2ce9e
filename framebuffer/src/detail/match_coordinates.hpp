// The coordinates every nearest-colour search and quantiser of the library
// measures in: encoded RGB of an RgbSpace → linear (the space's transfer
// function) → XYZ → OKLab (XYZ relative to D65, as Ottosson defines it) or
// CIELAB (relative to the space's own white), rounded to float.
//
// One definition, so that a search over a k-d tree, a cached 8-bit search and
// a brute-force loop compare the same floats and agree exactly.
#pragma once

#include <array>
#include <cstdint>

#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/fb/nearest_colour.hpp"
#include "colourconv/fb/palette.hpp"
#include "colourconv/models/rgb_space.hpp"

namespace colourconv::fb::detail {

using Point3 = std::array<float, 3>;

class MatchCoordinates {
 public:
  MatchCoordinates(const RgbSpace& space, MatchSpace match);

  // Encoded RGB, nominally 0–1 (values outside go through the formulas).
  Point3 operator()(float r, float g, float b) const noexcept {
    const TransferFunction& tf = space_.transfer;
    return from_linear(tf.decode(r), tf.decode(g), tf.decode(b));
  }
  // 8-bit codes: bit for bit (*this)(r / 255.0f, g / 255.0f, b / 255.0f),
  // the decoding taken from a table.
  Point3 from8(std::uint8_t r, std::uint8_t g, std::uint8_t b) const noexcept {
    return from_linear(decoded8_[r], decoded8_[g], decoded8_[b]);
  }
  // The inverse for a point of the matching space (a mean of coordinates):
  // linear RGB clamped to 0–1, encoded, rounded to the nearest 8-bit code;
  // alpha 255.
  Rgba8 to_rgb8(const std::array<double, 3>& c) const noexcept;

  MatchSpace match() const noexcept { return match_; }
  const RgbSpace& space() const noexcept { return space_; }

 private:
  Point3 from_linear(double R, double G, double B) const noexcept;

  RgbSpace space_;
  MatchSpace match_;
  float linear_to_xyz_[9] = {};
  Matrix3 xyz_to_linear_;
  XYZ white_;  // CIELAB's reference white
  std::array<double, 256> decoded8_{};
};

// Whether v is exactly the float of an 8-bit code, c / 255.0f; if so, c.
inline bool is_code8(float v, std::uint8_t& c) noexcept {
  if (!(v >= 0.0f && v <= 1.0f)) return false;
  c = static_cast<std::uint8_t>(v * 255.0f + 0.5f);
  return static_cast<float>(c) / 255.0f == v;
}

}  // namespace colourconv::fb::detail
