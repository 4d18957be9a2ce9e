// OKLab and OKLCh: B. Ottosson, "A perceptual color space for image
// processing" (2020, matrices as updated 2021-01-25),
// https://bottosson.github.io/posts/oklab/.
//
//   (l, m, s) = M1 · (X, Y, Z);  (l', m', s') = (∛l, ∛m, ∛s);  (L, a, b) = M2 · (l', m', s')
// with Ottosson's M1 and M2 (10 decimals, as published). The inverses are
// computed in double from those matrices: he prints no M1⁻¹, and the M2⁻¹
// of his code is the inverse of M2 only to 5.5e-8; so XYZ → OKLab → XYZ is
// exact to rounding (his printed inverse is compared in oklab_test.cpp).
//
// The linear sRGB pair uses his direct matrix linear sRGB → LMS (from the
// C++ code on the same page) and its double inverse. It is not XYZ_to_OKLab
// of an sRGB → XYZ matrix: M1 sends D65 xy (0.3127, 0.3290) to b = −1.2e-4,
// the direct matrix sends RGB (1, 1, 1) to within 4e-8 of (1, 0, 0), and the
// two routes differ by up to 1.2e-4 over the sRGB cube (oklab_test.cpp).
//
// Domain: XYZ relative to D65 with Y of the white = 1 (Ottosson: "XYZ
// coordinates, with a D65 whitepoint and white as Y=1"); linear (not encoded)
// sRGB, nominally 0–1. Range: L 0–1 (the white is L = 1, a = b = 0: within
// 4e-8 from RGB (1, 1, 1), within Ottosson's 3 decimals from D65 XYZ), a and
// b roughly −0.4…+0.4 for real colours.
// OKLCh is the LCh (lch.hpp) of OKLab: C on the same 0–0.4 scale, h in
// degrees in [0, 360), achromatic colours h = 0.
//
// Edge cases (not errors): negative l, m or s (out-of-gamut XYZ or RGB) use
// the real, sign-keeping cube root, as Ottosson's code does. XYZ → OKLab →
// XYZ is exact to rounding everywhere; OKLab → XYZ → OKLab is too inside
// the sRGB gamut, but near a cone response of 0 (far outside any gamut) the
// cube root's infinite slope amplifies the rounding of l'³. NaN in any
// component gives NaN in all three (no matrix entry is 0); ±Inf gives
// non-finite components. Nothing is clamped.
//
// Example (Ottosson's table "of example XYZ and Oklab pairs", 3 decimals):
//   XYZ_to_OKLab({1, 0, 0}) = (0.450, 1.236, −0.019) to 3 decimals.
#pragma once

#include "colourconv/algebra/matrix3.hpp"
#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/models/lch.hpp"
#include "colourconv/models/rgb.hpp"

namespace colourconv {

struct OKLab {
  double L = 0, a = 0, b = 0;
  friend bool operator==(const OKLab&, const OKLab&) = default;
};

OKLab XYZ_to_OKLab(const XYZ& c) noexcept;
XYZ OKLab_to_XYZ(const OKLab& c) noexcept;

// Ottosson's two matrices (same page): M1 takes XYZ to cone-like LMS, M2 the
// cube roots of LMS to (L, a, b). XYZ_to_OKLab(c) = M2 · ∛(M1 · c), for code
// that folds M1 into a matrix of its own (the nearest-colour search does).
const Matrix3& OKLab_M1() noexcept;
const Matrix3& OKLab_M2() noexcept;

OKLab linear_sRGB_to_OKLab(const RGB& c) noexcept;
RGB OKLab_to_linear_sRGB(const OKLab& c) noexcept;

// OKLCh: L unchanged (0–1), C = √(a² + b²), h = atan2(b, a) in degrees.
LCh OKLab_to_OKLCh(const OKLab& c) noexcept;
OKLab OKLCh_to_OKLab(const LCh& c) noexcept;

}  // namespace colourconv
