// Gamut mapping: bringing a colour that an RGB space cannot show into its
// gamut, by one of three methods chosen by name.
//
// The working form is the target space's linear RGB (models/rgb_space.hpp),
// where the gamut is the unit cube [0, 1]³ and "out of gamut" is
// out_of_gamut(Vector3): a component outside 0–1 by more than
// kGamutTolerance. A colour already in gamut is returned unchanged, bit for
// bit, by every method (so within kGamutTolerance of the cube it stays where
// it is); every colour a method moves lands in [0, 1]³ exactly.
//
// - clip: each linear component clamped to 0–1. Cheap; shifts hue and
//   lightness (clamping encoded values is the same, as every transfer
//   function maps 0 → 0 and 1 → 1 and is monotonic).
// - white: the colour moves toward the space's white along the straight line
//   in xy, at constant luminance Y, until its chromaticity reaches the
//   triangle; if it is then still brighter than the space can show at that
//   chromaticity, its luminance is clipped: scaled down until the largest
//   component is 1, keeping the chromaticity. So the result's xy lies on the
//   segment from the colour's xy to the white (the dominant-wavelength
//   direction is kept). In linear RGB the line is exact and linear: the
//   mixtures of the colour with the white at its own luminance Y are
//   rgb + s·(Y·(1, 1, 1) − rgb), s in [0, 1], and the triangle's edges are
//   where a component is 0, so s is the smallest that makes every component
//   ≥ 0. A colour with Y ≤ 0 (no luminance to keep) maps to black.
// - chroma: CSS Color Module Level 4, "CSS Gamut Mapping to an RGB
//   Destination" (https://drafts.csswg.org/css-color-4/#css-gamut-map), the
//   binary search with local MINDE of its sample pseudocode (W3C Editor's
//   Draft as rewritten in csswg-drafts 5d806c1, Dec 2023): the chroma of the colour's OKLCh is
//   reduced at constant L and h by bisection, with JND = 0.02 (ΔEOK) and
//   epsilon = 0.0001, until clipping the candidate moves it by less than JND
//   (and by more than JND − epsilon, or until the bisection interval is
//   below epsilon); the clipped candidate is the result. L ≥ 1 maps to the
//   white (1, 1, 1) and L ≤ 0 to black (0, 0, 0), which are what
//   oklab(1 0 0) and oklab(0 0 0) are in any RGB space (steps 3 and 4,
//   returned exactly rather than through the OKLab matrices' 4e-8). One
//   difference in order: the in-gamut test (step 6) comes first, so that an
//   in-gamut colour whose L rounds to ≥ 1 is returned unchanged too.
//   Step 12 clamps the origin's own RGB (its OKLCh converted back would
//   differ only by rounding), so a colour that clipping moves by less than
//   JND maps exactly as clip does.
//   OKLab is taken as Conversion does (conversion/colour_space.hpp): the
//   target's linear RGB → XYZ → adapted to D65 when the space's white differs
//   → linear sRGB → Ottosson's LMS matrix. The result is within JND of a
//   colour with the original L and h: measured ≤ 0.019999 ΔEOK for sRGB,
//   Display P3 and Rec.2020 (gamut_mapping_test.cpp). The published step 19
//   returns the last clip computed even when the last step found E ≥ JND;
//   that matters only where OKLab is very steep, near a cone response of 0,
//   i.e. for imaginary colours such as ProPhoto's, where the result can end
//   up to 0.03 from the L, h line (the test shows a case).
//
// Non-finite input (not errors): clip follows std::clamp, +Inf → 1, −Inf →
// 0, NaN stays NaN (so the result is still out of gamut); white and chroma
// give (NaN, NaN, NaN) when any component is NaN or ±Inf, as there is no
// colour to move.
//
// Example (sRGB; linear RGB (1.2, 0.5, −0.1), luminance Y):
//   clip:   (1, 0.5, 0)
//   white:  (1, 6/13, 0) — blue reaches 0 at s = 0.1 / (0.1 + Y), where
//           (r, g) = (1.3 Y, 0.6 Y) / (0.1 + Y), whatever Y; then scaled by 1/r
//   chroma: (1, 0.5259…, 0)
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "colourconv/adaptation/chromatic_adaptation.hpp"
#include "colourconv/algebra/matrix3.hpp"
#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/models/oklab.hpp"
#include "colourconv/models/rgb_space.hpp"
#include "colourconv/result.hpp"

namespace colourconv {

enum class GamutMapping { none, clip, white, chroma };

// "clip", "white", "chroma" (and "none"), case-insensitive.
Result<GamutMapping> gamut_mapping_by_name(std::string_view name);
std::string_view name_of(GamutMapping mapping) noexcept;
// The mapping methods' names, "clip", "white", "chroma" (for `colourconv list`).
std::vector<std::string> gamut_mapping_names();

// CSS Color 4 gamut mapping constants (constants_issue3.md §6, steps 8 and 9).
inline constexpr double kCSSGamutMapJND = 0.02;        // ΔEOK
inline constexpr double kCSSGamutMapEpsilon = 0.0001;  // OKLCh chroma

// The plan: matrices fixed when built; operator() is const, thread-safe and
// allocation-free.
class GamutMapper {
 public:
  // `adaptation` brings the space's white to OKLab's D65 for `chroma`.
  GamutMapper(const RgbSpace& space, GamutMapping mapping,
              AdaptationMethod adaptation = AdaptationMethod::bradford);

  // Linear RGB of the space → mapped linear RGB of the space.
  Vector3 operator()(const Vector3& linear_rgb) const noexcept;
  // XYZ relative to the space's white (Y = 1) → mapped linear RGB.
  Vector3 map_XYZ(const XYZ& c) const noexcept;

  GamutMapping mapping() const noexcept { return mapping_; }

  // OKLab of linear RGB of the space and back, as `chroma` computes them.
  OKLab to_OKLab(const Vector3& linear_rgb) const noexcept;
  Vector3 from_OKLab(const OKLab& c) const noexcept;

 private:
  GamutMapping mapping_;
  Matrix3 rgb_to_XYZ_{};       // the space's NPM
  Matrix3 XYZ_to_rgb_{};       // its inverse
  Matrix3 rgb_to_d65_srgb_{};  // linear RGB → linear sRGB (D65)
  Matrix3 d65_srgb_to_rgb_{};

  Vector3 white(const Vector3& rgb) const noexcept;
  Vector3 chroma(const Vector3& rgb) const noexcept;
};

}  // namespace colourconv
