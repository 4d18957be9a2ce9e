// The Hybrid Log-Gamma system of ITU-R BT.2100-2 (07/2018) beyond its OETF:
// the reference opto-optical transfer function (OOTF), scene light → display
// light, and the reference electro-optical transfer function (EOTF) of an
// HLG display, signal → display light, each with its inverse. The OETF and
// its inverse are transfer.hpp's HLG_OETF / HLG_OETF_inverse (transfer
// function "hlg"); nothing here is applied unless asked for by name (the
// functions below, or the colour space rec2100-hlg of
// conversion/colour_space.hpp).
//
// Source: Recommendation ITU-R BT.2100-2, HLG reference OOTF and EOTF, in the
// form colour-science implements it (colour/models/rgb/transfer_functions/
// itur_bt_2100.py: ootf_BT2100_HLG_2, ootf_inverse_BT2100_HLG_2,
// eotf_BT2100_HLG_2, eotf_inverse_BT2100_HLG_2, gamma_function_BT2100_HLG,
// black_level_lift_BT2100_HLG; the method "ITU-R BT.2100-2", its default):
//
//   OOTF   F_D = α · Y_S^(γ−1) · E       for E each of R_S, G_S, B_S
//          Y_S = 0.2627 R_S + 0.6780 G_S + 0.0593 B_S,   α = L_W
//   γ      1.2 at L_W = 1000 cd/m²;  1.2 + 0.42 log10(L_W / 1000) for other
//          peaks, applied at any peak as colour-science does (far from
//          1000 cd/m² an extrapolation; BT.2390's further adjustments, for
//          the surround or an extended range, are not offered)
//   EOTF   F_D = OOTF[OETF⁻¹[(1 − β) E′ + β]]
//          β = √(3 (L_B / L_W)^(1/γ))   (the black level lift; 0 for L_B = 0)
//
// The OOTF is not per channel: each component is scaled by a function of the
// pixel's luminance, so it is no TransferFunction and no RgbSpace carries it.
// The older BT.2100-0/-1 OOTF (α = L_W − L_B, plus β = L_B in display light)
// is not implemented; for L_B = 0 the two are the same.
//
// Domain and range: scene light E (R_S, G_S, B_S) 0–1; the signal E′
// (R′, G′, B′) 0–1; display light F_D (R_D, G_D, B_D) in cd/m², L_B for the
// black signal and L_W (to the rounding of the OETF constants) for signal
// (1, 1, 1). Peak L_W, black L_B and an optional system gamma make an
// HLGDisplay; check_HLG_display validates one, the functions assume a valid
// one (they are noexcept and do not check).
//
// Edge cases (not errors), as colour-science: negative components keep their
// sign and |Y_S| is used, so OOTF(−E) = −OOTF(E); the EOTF takes the signal
// through the mirrored OETF⁻¹ of transfer.hpp, so out-of-gamut values stay
// invertible. BT.2100-2 writes the lifted signal max(0, (1 − β)E′ + β), as
// hdr-toys (transfer-function/hlg_inv.glsl) and Unicolour (its Hlg class)
// implement it; colour-science leaves the max out, and so does this: the two
// differ only for E′ < −β/(1 − β), below any legal signal. Where Y_S = 0 the
// factor Y_S^(γ−1) is its limit for γ ≥ 1 (0, or 1 when γ = 1: a pure
// scaling) and is taken as 0 for γ < 1 (L_W below about 334 cd/m²), where it
// has none: black stays black, and zero-luminance out-of-gamut colours
// (components of mixed sign) go to black too. Likewise the inverse's factor
// (|Y_D|/α)^((1−γ)/γ) is taken as 0 at Y_D = 0 for γ > 1. A NaN component
// gives NaN in all three (the luminance is shared).
//
// Worked examples (colour-science docstrings and test_itur_bt_2100.py, default
// display L_W = 1000, L_B = 0, γ = 1.2):
//   HLG_OOTF({0.1, 0.1, 0.1}) = 63.0957344… each
//   HLG_OOTF({0.1, 0.0, −0.1}) = (45.884942278760597, 0, −45.884942278760597)
//   HLG_EOTF({0.212132034355964, …}) = 6.476039825649814 each;
//     with L_B = 0.01: 7.3321975… each
//   HLG_EOTF({0.25, 0.50, 0.75}) = (12.49759413, 49.99037650, 158.94693786)
//   HLG_system_gamma(2000) = 1.326432598178872
//   HLG_black_level_lift({.L_B = 0.01}) = 0.0142964…
#pragma once

#include <optional>

#include "colourconv/models/rgb.hpp"
#include "colourconv/result.hpp"

namespace colourconv {

// A reference HLG display. BT.2100's reference is L_W = 1000 cd/m², L_B = 0.
struct HLGDisplay {
  double L_W = 1000;            // nominal peak luminance for achromatic pixels, cd/m²
  double L_B = 0;               // luminance for black, cd/m²
  std::optional<double> gamma;  // the system gamma; HLG_system_gamma(L_W) when empty
  friend bool operator==(const HLGDisplay&, const HLGDisplay&) = default;
};

// The display unchanged, or an error when L_W is not a finite number > 0,
// L_B is not finite in 0 ≤ L_B < L_W, or the system gamma (given, or from
// L_W: below L_W ≈ 1.4 cd/m² the formula gives γ ≤ 0) is not finite and > 0.
Result<HLGDisplay> check_HLG_display(const HLGDisplay& display);

// γ = 1.2 + 0.42 log10(L_W / 1000); exactly 1.2 at 1000 cd/m².
double HLG_system_gamma(double L_W) noexcept;
// The display's gamma: its own if given, else HLG_system_gamma(L_W).
double HLG_gamma(const HLGDisplay& display) noexcept;
// β = √(3 (L_B / L_W)^(1/γ)), in signal units (0–1).
double HLG_black_level_lift(const HLGDisplay& display) noexcept;

// Scene light E (0–1) → display light F_D (cd/m²), and the inverse.
RGB HLG_OOTF(const RGB& scene, const HLGDisplay& display = {}) noexcept;
RGB HLG_OOTF_inverse(const RGB& display_light, const HLGDisplay& display = {}) noexcept;

// Signal E′ (0–1) → display light F_D (cd/m²): the OETF inverse with the
// black level lift, then the OOTF; and the inverse,
// E′ = (OETF[OOTF⁻¹[F_D]] − β) / (1 − β).
RGB HLG_EOTF(const RGB& signal, const HLGDisplay& display = {}) noexcept;
RGB HLG_EOTF_inverse(const RGB& display_light, const HLGDisplay& display = {}) noexcept;

}  // namespace colourconv
