#include "colourconv/gamut/gamut_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "colourconv/difference/delta_e.hpp"
#include "colourconv/name_table.hpp"

namespace colourconv {
namespace {

// "none" is accepted but not offered: it is the absence of a mapping.
constexpr NameTable<GamutMapping, 4> kNames{"gamut mapping",
                                            {{{"clip", GamutMapping::clip},
                                              {"white", GamutMapping::white},
                                              {"chroma", GamutMapping::chroma},
                                              {"none", GamutMapping::none, true}}}};

bool finite(const Vector3& v) noexcept {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

Vector3 not_a_colour() noexcept {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {{nan, nan, nan}};
}

Vector3 clamped(const Vector3& v) noexcept {
  return {{std::clamp(v[0], 0.0, 1.0), std::clamp(v[1], 0.0, 1.0), std::clamp(v[2], 0.0, 1.0)}};
}

}  // namespace

Result<GamutMapping> gamut_mapping_by_name(std::string_view name) {
  return kNames.parse(name);
}

std::string_view name_of(GamutMapping mapping) noexcept {
  return kNames.name(mapping);
}

std::vector<std::string> gamut_mapping_names() {
  return kNames.names();
}

GamutMapper::GamutMapper(const RgbSpace& space, GamutMapping mapping, AdaptationMethod adaptation)
    : mapping_(mapping),
      rgb_to_XYZ_(normalised_primary_matrix(space)),
      XYZ_to_rgb_(XYZ_to_RGB_matrix(space)) {
  const RgbSpace& srgb = sRGB_space();
  const bool is_srgb = space.red == srgb.red && space.green == srgb.green &&
                       space.blue == srgb.blue && space.white == srgb.white;
  rgb_to_d65_srgb_ = is_srgb ? Matrix3::identity() : RGB_to_RGB_matrix(space, srgb, adaptation);
  d65_srgb_to_rgb_ = is_srgb ? Matrix3::identity() : RGB_to_RGB_matrix(srgb, space, adaptation);
}

OKLab GamutMapper::to_OKLab(const Vector3& rgb) const noexcept {
  const Vector3 s = rgb_to_d65_srgb_ * rgb;
  return linear_sRGB_to_OKLab({s[0], s[1], s[2]});
}

Vector3 GamutMapper::from_OKLab(const OKLab& c) const noexcept {
  const RGB s = OKLab_to_linear_sRGB(c);
  return d65_srgb_to_rgb_ * Vector3{{s.R, s.G, s.B}};
}

Vector3 GamutMapper::operator()(const Vector3& rgb) const noexcept {
  if (mapping_ == GamutMapping::none || !out_of_gamut(rgb)) return rgb;
  switch (mapping_) {
    case GamutMapping::clip:
      return clamped(rgb);
    case GamutMapping::white:
      return white(rgb);
    case GamutMapping::chroma:
      return chroma(rgb);
    case GamutMapping::none:
      break;
  }
  return rgb;
}

Vector3 GamutMapper::map_XYZ(const XYZ& c) const noexcept {
  return (*this)(XYZ_to_rgb_ * to_vector(c));
}

// Toward the white at constant Y: rgb + s (Y·1 − rgb), the smallest s in
// [0, 1] that makes every component ≥ 0 (a component r < 0 reaches 0 at
// s = r / (r − Y)); then the luminance clip, rgb / max(rgb) when above 1.
Vector3 GamutMapper::white(const Vector3& rgb) const noexcept {
  if (!finite(rgb)) return not_a_colour();
  const double Y =
      (rgb_to_XYZ_[1][0] * rgb[0] + rgb_to_XYZ_[1][1] * rgb[1]) + rgb_to_XYZ_[1][2] * rgb[2];
  if (!(Y > 0)) return {{0, 0, 0}};
  double s = 0;
  int zeroed = -1;
  for (int i = 0; i < 3; ++i) {
    if (rgb[i] < 0) {
      const double si = rgb[i] / (rgb[i] - Y);
      if (si > s) s = si, zeroed = i;
    }
  }
  Vector3 moved;
  for (int i = 0; i < 3; ++i) moved[i] = rgb[i] + s * (Y - rgb[i]);
  if (zeroed >= 0) moved[zeroed] = 0;  // on the edge exactly, not a rounding below it
  const double top = std::max({moved[0], moved[1], moved[2]});
  if (top > 1)
    for (int i = 0; i < 3; ++i) moved[i] /= top;
  return clamped(moved);  // rounding only: components are within 1e-16 of 0–1 here
}

// CSS Color 4 "binary search gamut mapping with local MINDE"
// (constants_issue3.md §6; step numbers in the comments).
Vector3 GamutMapper::chroma(const Vector3& rgb) const noexcept {
  if (!finite(rgb)) return not_a_colour();
  const LCh origin = OKLab_to_OKLCh(to_OKLab(rgb));  // 2
  if (origin.L >= 1) return {{1, 1, 1}};             // 3
  if (origin.L <= 0) return {{0, 0, 0}};             // 4
  auto in_gamut = [&](const LCh& c) {                // 5
    return !out_of_gamut(from_OKLab(OKLCh_to_OKLab(c)));
  };
  auto clip = [&](const LCh& c) { return clamped(from_OKLab(OKLCh_to_OKLab(c))); };  // 10
  auto delta = [&](const Vector3& clipped, const LCh& c) {                           // 7
    return delta_E_OK(to_OKLab(clipped), OKLCh_to_OKLab(c));
  };
  // 11–13, with the origin's own RGB for clip(current): converting its OKLCh
  // back would only add rounding.
  LCh current = origin;
  Vector3 clipped = clamped(rgb);
  double E = delta_E_OK(to_OKLab(clipped), to_OKLab(rgb));
  if (E < kCSSGamutMapJND) return clipped;    // 14
  double min = 0;                             // 15
  double max = origin.C;                      // 16
  bool min_in_gamut = true;                   // 17
  while (max - min > kCSSGamutMapEpsilon) {   // 18
    const double chroma = (min + max) / 2;    // 18.1
    current.C = chroma;                       // 18.2
    if (min_in_gamut && in_gamut(current)) {  // 18.3
      min = chroma;
      continue;
    }
    clipped = clip(current);                                          // 18.4.1
    E = delta(clipped, current);                                      // 18.4.2
    if (E < kCSSGamutMapJND) {                                        // 18.4.3
      if (kCSSGamutMapJND - E < kCSSGamutMapEpsilon) return clipped;  // 18.4.3.1
      min_in_gamut = false;                                           // 18.4.3.2
      min = chroma;
    } else {
      max = chroma;  // 18.4.4
    }
  }
  return clipped;  // 19
}

}  // namespace colourconv
