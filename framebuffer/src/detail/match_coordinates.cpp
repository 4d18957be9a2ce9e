#include "detail/match_coordinates.hpp"

#include <algorithm>
#include <cmath>

#include "colourconv/models/lab.hpp"
#include "colourconv/models/oklab.hpp"

namespace colourconv::fb::detail {
namespace {
constexpr xy kD65{0.3127, 0.3290};
}

MatchCoordinates::MatchCoordinates(const RgbSpace& space, MatchSpace match)
    : space_(space), match_(match), white_(xy_to_XYZ(space.white)) {
  // OKLab is defined on D65 XYZ, CIELAB here on the space's own white.
  const Matrix3 m = match == MatchSpace::OKLab ? RGB_to_XYZ_matrix(space, kD65)
                                               : normalised_primary_matrix(space);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) linear_to_xyz_[3 * i + j] = static_cast<float>(m[i][j]);
  Matrix3 mf;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) mf[i][j] = linear_to_xyz_[3 * i + j];
  xyz_to_linear_ = inverse(mf);
  for (int c = 0; c < 256; ++c)
    decoded8_[c] = space_.transfer.decode(static_cast<float>(c) / 255.0f);
}

Point3 MatchCoordinates::from_linear(double R, double G, double B) const noexcept {
  const float* m = linear_to_xyz_;
  const XYZ c{m[0] * R + m[1] * G + m[2] * B, m[3] * R + m[4] * G + m[5] * B,
              m[6] * R + m[7] * G + m[8] * B};
  if (match_ == MatchSpace::OKLab) {
    const OKLab o = XYZ_to_OKLab(c);
    return {static_cast<float>(o.L), static_cast<float>(o.a), static_cast<float>(o.b)};
  }
  const Lab l = XYZ_to_Lab(c, white_);
  return {static_cast<float>(l.L), static_cast<float>(l.a), static_cast<float>(l.b)};
}

Rgba8 MatchCoordinates::to_rgb8(const std::array<double, 3>& c) const noexcept {
  const XYZ xyz = match_ == MatchSpace::OKLab ? OKLab_to_XYZ({c[0], c[1], c[2]})
                                              : Lab_to_XYZ({c[0], c[1], c[2]}, white_);
  const Vector3 linear = xyz_to_linear_ * to_vector(xyz);
  std::uint8_t out[3];
  for (int i = 0; i < 3; ++i) {
    const double l = std::isnan(linear[i]) ? 0.0 : std::clamp(linear[i], 0.0, 1.0);
    const double e = std::clamp(space_.transfer.encode(l), 0.0, 1.0);
    out[i] = static_cast<std::uint8_t>(std::lround(e * 255.0));
  }
  return {out[0], out[1], out[2], 255};
}

}  // namespace colourconv::fb::detail
