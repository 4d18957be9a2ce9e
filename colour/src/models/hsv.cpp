#include "colourconv/models/hsv.hpp"

#include <algorithm>
#include <cmath>

namespace colourconv {
namespace {

// Hue in degrees from the largest component (Smith 1978): each sextant of
// the hexcone spans 60°.
double hue_degrees(const RGB& c, double max, double delta) noexcept {
  if (delta == 0) return 0;
  double h;
  if (c.R == max)
    h = (c.G - c.B) / delta;
  else if (c.G == max)
    h = 2 + (c.B - c.R) / delta;
  else
    h = 4 + (c.R - c.G) / delta;
  h *= 60;
  if (h < 0) h += 360;
  return h >= 360 ? h - 360 : h;
}

// H wrapped into [0, 360); NaN stays NaN.
double wrapped(double h) noexcept {
  h = std::fmod(h, 360.0);
  return h < 0 ? h + 360 : h;
}

}  // namespace

HSV RGB_to_HSV(const RGB& c) noexcept {
  const double max = std::max({c.R, c.G, c.B});
  const double min = std::min({c.R, c.G, c.B});
  const double delta = max - min;
  return {hue_degrees(c, max, delta), max == 0 ? 0 : delta / max, max};
}

RGB HSV_to_RGB(const HSV& c) noexcept {
  if (c.S == 0) return {c.V, c.V, c.V};
  const double h = wrapped(c.H) / 60;
  // A hue that is NaN or ±Inf names no sextant: no colour.
  if (!std::isfinite(h)) return {h, h, h};
  const double sextant = std::floor(h);
  const double f = h - sextant;
  const double p = c.V * (1 - c.S);
  const double q = c.V * (1 - c.S * f);
  const double t = c.V * (1 - c.S * (1 - f));
  switch (static_cast<int>(sextant)) {
    case 0:
      return {c.V, t, p};
    case 1:
      return {q, c.V, p};
    case 2:
      return {p, c.V, t};
    case 3:
      return {p, q, c.V};
    case 4:
      return {t, p, c.V};
    default:
      return {c.V, p, q};
  }
}

HLS RGB_to_HLS(const RGB& c) noexcept {
  const double max = std::max({c.R, c.G, c.B});
  const double min = std::min({c.R, c.G, c.B});
  const double delta = max - min;
  const double L = (max + min) / 2;
  double S = 0;
  if (delta != 0) S = L <= 0.5 ? delta / (max + min) : delta / (2 - max - min);
  return {hue_degrees(c, max, delta), L, S};
}

namespace {

// Foley–van Dam's VALUE(n1, n2, hue).
double hls_value(double n1, double n2, double hue) noexcept {
  hue = wrapped(hue);
  if (hue < 60) return n1 + (n2 - n1) * hue / 60;
  if (hue < 180) return n2;
  if (hue < 240) return n1 + (n2 - n1) * (240 - hue) / 60;
  return n1;
}

}  // namespace

RGB HLS_to_RGB(const HLS& c) noexcept {
  if (c.S == 0) return {c.L, c.L, c.L};
  const double m2 = c.L <= 0.5 ? c.L * (1 + c.S) : c.L + c.S - c.L * c.S;
  const double m1 = 2 * c.L - m2;
  return {hls_value(m1, m2, c.H + 120), hls_value(m1, m2, c.H), hls_value(m1, m2, c.H - 120)};
}

}  // namespace colourconv
