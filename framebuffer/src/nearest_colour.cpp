#include "colourconv/fb/nearest_colour.hpp"

#include <limits>

#include "colourconv/models/lab.hpp"
#include "colourconv/models/oklab.hpp"

namespace colourconv::fb {

Result<MatchSpace> match_space_by_name(std::string_view name) {
  if (name == "lab" || name == "cielab") return MatchSpace::CIELAB;
  if (name == "oklab") return MatchSpace::OKLab;
  return Error{"unknown matching space '" + std::string(name) + "': expected lab or oklab"};
}

NearestColour::NearestColour(const Palette& palette, const RgbSpace& space, MatchSpace match)
    : space_(space), match_(match) {
  // OKLab is defined on D65 XYZ, CIELAB here on the space's own white.
  const Matrix3 m = match == MatchSpace::OKLab ? RGB_to_XYZ_matrix(space, xy{0.3127, 0.3290})
                                               : normalised_primary_matrix(space);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) linear_to_xyz_[3 * i + j] = static_cast<float>(m[i][j]);
  for (const Rgba8& e : palette.entries()) {
    rgb8_.push_back({e.r, e.g, e.b});
    entries_.push_back(coordinates(e.r / 255.0f, e.g / 255.0f, e.b / 255.0f));
  }
}

std::array<float, 3> NearestColour::coordinates(float r, float g, float b) const noexcept {
  const TransferFunction& tf = space_.transfer;
  const double R = tf.decode(r), G = tf.decode(g), B = tf.decode(b);
  const float* m = linear_to_xyz_;
  const XYZ c{m[0] * R + m[1] * G + m[2] * B, m[3] * R + m[4] * G + m[5] * B,
              m[6] * R + m[7] * G + m[8] * B};
  if (match_ == MatchSpace::OKLab) {
    const OKLab o = XYZ_to_OKLab(c);
    return {static_cast<float>(o.L), static_cast<float>(o.a), static_cast<float>(o.b)};
  }
  const Lab l = XYZ_to_Lab(c, xy_to_XYZ(space_.white));
  return {static_cast<float>(l.L), static_cast<float>(l.a), static_cast<float>(l.b)};
}

std::uint8_t NearestColour::nearest(float r, float g, float b) const noexcept {
  const std::array<float, 3> q = coordinates(r, g, b);
  std::size_t best = 0;
  float best_d = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const float d0 = entries_[i][0] - q[0], d1 = entries_[i][1] - q[1], d2 = entries_[i][2] - q[2];
    const float d = d0 * d0 + d1 * d1 + d2 * d2;
    if (d < best_d) best_d = d, best = i;
  }
  return static_cast<std::uint8_t>(best);
}

std::uint8_t NearestColour::nearest8(std::uint8_t r, std::uint8_t g,
                                     std::uint8_t b) const noexcept {
  for (std::size_t i = 0; i < rgb8_.size(); ++i)
    if (rgb8_[i][0] == r && rgb8_[i][1] == g && rgb8_[i][2] == b)
      return static_cast<std::uint8_t>(i);
  return nearest(r / 255.0f, g / 255.0f, b / 255.0f);
}

}  // namespace colourconv::fb
