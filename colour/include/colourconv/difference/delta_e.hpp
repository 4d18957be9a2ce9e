// Colour differences: ΔE*ab (CIE 1976), ΔE94 (CIE 1994), ΔE00 (CIEDE2000)
// and ΔEOK (Euclidean distance in OKLab).
//
// Sources:
// - ΔE*ab: CIE 15:2004 (CIELAB colour difference), √(ΔL*² + Δa*² + Δb*²).
// - ΔE94: CIE 1994, as given by colour-science delta_E_CIE1994 (citing
//   Lindbloom 2011). S_L = 1,
//   S_C = 1 + K1·C*1, S_H = 1 + K2·C*1, ΔH² = Δa² + Δb² − ΔC² (clamped at 0
//   against rounding); graphic arts: k_L = 1, K1 = 0.045, K2 = 0.015;
//   textiles: k_L = 2, K1 = 0.048, K2 = 0.014; k_C = k_H = 1.
// - ΔE00: G. Sharma, W. Wu and E. N. Dalal, "The CIEDE2000 color-difference
//   formula: implementation notes, supplementary test data, and mathematical
//   observations", Color Res. Appl. 30(1) 21–30 (2005), with the constants
//   as in colour-science delta_E_CIE2000 (which cites it), and Sharma et al.'s
//   conventions: h' = 0 when a' = b = 0; when C'1·C'2 = 0, Δh' = 0 and the
//   mean hue h̄' = h'1 + h'2 (not halved); otherwise h̄' = (h'1 + h'2)/2 if
//   |h'1 − h'2| ≤ 180, else (h'1 + h'2 + 360)/2 if h'1 + h'2 < 360 and
//   (h'1 + h'2 − 360)/2 if not, so h̄' stays in [0, 360) (delta_e_test.cpp
//   shows a quoted value that took +360 in the last case).
// - ΔEOK: Ottosson 2020 / CSS Color 4 deltaEOK, √(ΔL² + Δa² + Δb²) in OKLab.
//
// Domain: CIELAB L* 0–100, a*, b* roughly −128…+128 (any real values are
// accepted); OKLab L 0–1. Range: ΔE ≥ 0, in the units of the space: ΔE*ab,
// ΔE94 and ΔE00 on L*'s 0–100 scale, ΔEOK on OKLab's 0–1 scale (CSS Color 4's
// gamut mapping takes 0.02 as its just-noticeable ΔEOK).
//
// Symmetry: ΔE*ab, ΔE00 and ΔEOK are symmetric in their arguments. ΔE94 is
// not: its weights use the chroma of the first argument, the reference
// (standard) against which the second, the sample, is judged.
//
// Edge cases (not errors): negative L* or any real a*, b* go through the
// formulas unchanged. A NaN component gives NaN; a ±Inf component gives a
// result that is not finite (+Inf or NaN). Nothing is clamped except ΔH² ≥ 0.
//
// Example (Sharma, Wu & Dalal 2005, Table 1, pair 1):
//   delta_E_2000({50, 2.6772, −79.7751}, {50, 0, −82.7485}) = 2.0425 (4 decimals).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "colourconv/models/lab.hpp"
#include "colourconv/models/oklab.hpp"
#include "colourconv/result.hpp"

namespace colourconv {

// Each is its formula as published, in double, with no clamping: a NaN or
// ±Inf input gives NaN or Inf, and so do finite colours large enough for a
// power to overflow (CIEDE2000 raises chroma to the 7th power: past about
// 1e44). Callers that need a number check std::isfinite.
double delta_E_1976(const Lab& a, const Lab& b) noexcept;

enum class DeltaE94Application { graphic_arts, textiles };

// Not symmetric: `reference` sets the chroma weights S_C and S_H.
double delta_E_1994(const Lab& reference, const Lab& sample,
                    DeltaE94Application application = DeltaE94Application::graphic_arts) noexcept;

// kL, kC, kH: the parametric factors (1 under the CIE reference conditions;
// kL = 2 is the usual textiles choice).
double delta_E_2000(const Lab& a, const Lab& b, double kL = 1, double kC = 1,
                    double kH = 1) noexcept;

double delta_E_OK(const OKLab& a, const OKLab& b) noexcept;

enum class DeltaEMethod { cie1976, cie1994, ciede2000, ok };

// "76", "94", "2000", "ok" (the names name_of gives), also "cie76",
// "cie1976", "cie94", "cie1994", "ciede2000", "de2000", case-insensitive.
Result<DeltaEMethod> delta_e_method_by_name(std::string_view name);
std::string_view name_of(DeltaEMethod method) noexcept;
// The names name_of gives, in enum order (for `colourconv list`).
std::vector<std::string> delta_e_method_names();

}  // namespace colourconv
