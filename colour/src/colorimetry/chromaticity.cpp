#include "colourconv/colorimetry/chromaticity.hpp"

#include <cmath>

namespace colourconv {

xyY XYZ_to_xyY(const XYZ& c, const xy& if_black) noexcept {
  const double sum = c.X + c.Y + c.Z;
  if (sum == 0) return {if_black.x, if_black.y, 0};
  if (std::isinf(sum) && std::isfinite(c.X) && std::isfinite(c.Y) && std::isfinite(c.Z)) {
    // Finite components whose sum overflows (each near 1e308): the same
    // ratios from the components scaled down by a power of two, exactly.
    const double s = 0x1p-4;
    const double X = c.X * s, Y = c.Y * s, Z = c.Z * s, scaled = X + Y + Z;
    return {X / scaled, Y / scaled, c.Y};
  }
  return {c.X / sum, c.Y / sum, c.Y};
}

XYZ xyY_to_XYZ(const xyY& c) noexcept {
  if (c.y == 0) return {0, 0, 0};
  return {c.x * c.Y / c.y, c.Y, (1 - c.x - c.y) * c.Y / c.y};
}

xy XYZ_to_xy(const XYZ& c, const xy& if_black) noexcept {
  return to_xy(XYZ_to_xyY(c, if_black));
}

XYZ xy_to_XYZ(const xy& c, double Y) noexcept {
  return xyY_to_XYZ({c.x, c.y, Y});
}

// u = 4x / (−2x + 12y + 3), v = 6y / (−2x + 12y + 3)   (CIE 1960)
uv xy_to_uv(const xy& c) noexcept {
  const double d = -2 * c.x + 12 * c.y + 3;
  return {4 * c.x / d, 6 * c.y / d};
}

// x = 3u / (2u − 8v + 4), y = 2v / (2u − 8v + 4)
xy uv_to_xy(const uv& c) noexcept {
  const double d = 2 * c.u - 8 * c.v + 4;
  return {3 * c.u / d, 2 * c.v / d};
}

// u' = 4x / (−2x + 12y + 3), v' = 9y / (−2x + 12y + 3)   (CIE 1976)
uv_prime xy_to_uv_prime(const xy& c) noexcept {
  const double d = -2 * c.x + 12 * c.y + 3;
  return {4 * c.x / d, 9 * c.y / d};
}

// x = 9u' / (6u' − 16v' + 12), y = 4v' / (6u' − 16v' + 12)
xy uv_prime_to_xy(const uv_prime& c) noexcept {
  const double d = 6 * c.u - 16 * c.v + 12;
  return {9 * c.u / d, 4 * c.v / d};
}

uv_prime XYZ_to_uv_prime(const XYZ& c, const xy& if_black) noexcept {
  const double d = c.X + 15 * c.Y + 3 * c.Z;
  if (d == 0) return xy_to_uv_prime(if_black);
  return {4 * c.X / d, 9 * c.Y / d};
}

}  // namespace colourconv
