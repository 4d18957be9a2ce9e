// CIELUV (CIE 1976 L*u*v*), CIE 15 §8.2.2 (CIE 015:2004 p. 24, as implemented
// by colour-science colour/models/cie_luv.py).
//
//   L* = 116 f(Y/Yn) − 16, with CIELAB's f (lab.hpp: exact fractions
//        (6/29)³ and 841/108, so L* is bit-for-bit XYZ_to_Lab's L*)
//   u* = 13 L* (u' − u'n),  v* = 13 L* (v' − v'n)
//   u' = 4X / (X + 15Y + 3Z),  v' = 9Y / (X + 15Y + 3Z)   (chromaticity.hpp)
// and the inverse from u' = u*/(13 L*) + u'n, v' = v*/(13 L*) + v'n:
//   X = Y · 9u' / (4v'),  Z = Y · (12 − 3u' − 20v') / (4v').
//
// Domain: XYZ relative to `white` (any white; Y of the white = 1 in this
// library, but only ratios to the white matter). Range: L* 0–100 for
// Y/Yn in 0–1; u*, v* roughly −200…+200 for real colours. The white is
// (100, 0, 0) and every neutral (XYZ ∝ white) has u* = v* = 0.
//
// Edge cases (not errors; tested in luv_test.cpp):
// - Black: X + 15Y + 3Z = 0 has no chromaticity; it is taken as the white's,
//   so XYZ (0, 0, 0) gives Luv (0, 0, 0), never NaN. Any Y = 0 input with
//   finite X, Z gives (0, 0, 0): with L* = 0 the chroma 13 L* (u' − u'n) is 0
//   whatever u' is. Luv_to_XYZ of L* = 0 is XYZ (0, 0, 0) whatever u*, v*.
// - Negative Y follows the linear branch of f (negative L*), as in CIELAB;
//   other negative components go through the formulas unchanged.
// - NaN propagates: to L* only from Y, to u*, v* from any component.
//   ±Inf in X or Y gives NaN u*, v* (∞/∞ in u' or v'), and ±Inf L* for Y;
//   ±Inf in Z alone gives u' = v' = 0, their limit, so finite u*, v*.
//   Nothing is clamped.
// - Luv with L* ≠ 0 but v' = v*/(13 L*) + v'n = 0 is the image of no XYZ;
//   Luv_to_XYZ then returns non-finite X and Z.
//
// Example (colour-science colour/models/cie_luv.py docstring, white D65
// xy (0.3127, 0.3290) with Y = 1):
//   XYZ_to_Luv({0.20654008, 0.12197225, 0.05136952}, D65)
//     = (41.5278752…, 96.8362605…, 17.7521014…)
#pragma once

#include "colourconv/colorimetry/chromaticity.hpp"

namespace colourconv {

struct Luv {
  double L = 0, u = 0, v = 0;
  friend bool operator==(const Luv&, const Luv&) = default;
};

Luv XYZ_to_Luv(const XYZ& c, const XYZ& white) noexcept;
XYZ Luv_to_XYZ(const Luv& c, const XYZ& white) noexcept;

}  // namespace colourconv
