// RGB monitor spaces from their primaries, white and transfer function.
//
// The normalised primary matrix M (linear RGB → XYZ with Y of the white = 1)
// follows SMPTE RP 177-1993: with P the matrix whose columns are the
// primaries' XYZ (x/y, 1, (1−x−y)/y) and W the white's XYZ, S = P⁻¹ W and
// M = P · diag(S). The course text's "monitor matrix" is M, and a colour on
// monitor 1 is shown on monitor 2 by C₂ = M₂⁻¹ M₁ C₁, with chromatic
// adaptation folded in when the two whites differ.
//
// Built-in spaces (primaries and whites as colour-science's datasets give
// the standards cited, CIE 1931 xy):
// | name       | R            | G            | B             | white | transfer  | standard |
// | srgb       | 0.64, 0.33   | 0.30, 0.60   | 0.15, 0.06    | D65   | srgb      | IEC
// 61966-2-1:1999 | | display-p3 | 0.680, 0.320 | 0.265, 0.690 | 0.150, 0.060  | D65   | srgb      |
// Apple Display P3 (SMPTE EG 432-1 primaries) | | adobe-rgb  | 0.64, 0.33   | 0.21, 0.71   | 0.15,
// 0.06    | D65   | adobe-rgb | Adobe RGB (1998) | | rec709     | 0.64, 0.33   | 0.30, 0.60   |
// 0.15, 0.06    | D65   | bt1886    | ITU-R BT.709-6 | | rec2020    | 0.708, 0.292 | 0.170, 0.797 |
// 0.131, 0.046  | D65   | bt1886    | ITU-R BT.2020-2 | | prophoto   | 0.7347, 0.2653 | 0.1596,
// 0.8404 | 0.0366, 0.0001 | D50 | prophoto | ISO 22028-2 (ROMM RGB) | | cie-rgb    | 0.73474,
// 0.26526 | 0.27378, 0.71748 | 0.16656, 0.00891 (full precision in the source) | E | linear | CIE
// 1931 RGB (Fairman et al. 1997) | | ntsc1953   | 0.67, 0.33   | 0.21, 0.71   | 0.14, 0.08    | C
// | gamma:2.8 | FCC 1953 / ITU-R BT.470-6 (colour-science's NTSC (1953)) | D65 = (0.3127, 0.3290),
// D50 = (0.3457, 0.3585), C = (0.31006, 0.31616) (CIE 15:2004 Table T.3), E = (1/3, 1/3). Every
// name also has a `-linear` form (e.g. srgb-linear) with the same primaries and no transfer
// function.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "colourconv/adaptation/chromatic_adaptation.hpp"
#include "colourconv/algebra/matrix3.hpp"
#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/models/rgb.hpp"
#include "colourconv/models/transfer.hpp"
#include "colourconv/result.hpp"

namespace colourconv {

struct RgbSpace {
  std::string name;
  xy red, green, blue;
  xy white;
  TransferFunction transfer;
};

const RgbSpace& sRGB_space();

// Whether values encoded in `a` are the same colours in `b`: equal
// primaries, white and transfer function (the names may differ).
inline bool same_encoding(const RgbSpace& a, const RgbSpace& b) noexcept {
  return a.red == b.red && a.green == b.green && a.blue == b.blue && a.white == b.white &&
         a.transfer == b.transfer;
}

// A built-in space, its `-linear` form, or a custom monitor
// `rgb:xr,yr,xg,yg,xb,yb,WHITE[,TRANSFER]` where WHITE is a name (D65, D50,
// C, E, …) or two more numbers xw,yw, and TRANSFER a transfer-function name
// or a gamma (default linear). Case-insensitive.
Result<RgbSpace> rgb_space_by_name(std::string_view name);
std::vector<std::string> rgb_space_names();

// A space from the chromaticities of its primaries and white. Fails when a
// chromaticity is not finite or has y ≤ 0, when the primaries are collinear
// (no triangle), or when the white lies outside their triangle (then some
// primary would need negative intensity to make it).
Result<RgbSpace> rgb_space_from_primaries(std::string name, const xy& red, const xy& green,
                                          const xy& blue, const xy& white,
                                          TransferFunction transfer = {});

// A real monitor from the measured XYZ of each phosphor at full drive (the
// course text's case): the white is their sum. Fails as above.
Result<RgbSpace> rgb_space_from_phosphor_XYZ(std::string name, const XYZ& red, const XYZ& green,
                                             const XYZ& blue, TransferFunction transfer = {});

// RGB (linear) → XYZ with Y of the white = 1, and its inverse.
Matrix3 normalised_primary_matrix(const RgbSpace& space);
Matrix3 XYZ_to_RGB_matrix(const RgbSpace& space);

// Linear RGB → XYZ relative to `white` (Y = 1), the space's white adapted
// to it, and the inverse direction.
Matrix3 RGB_to_XYZ_matrix(const RgbSpace& space, const xy& white,
                          AdaptationMethod method = AdaptationMethod::bradford);
Matrix3 XYZ_to_RGB_matrix(const RgbSpace& space, const xy& white,
                          AdaptationMethod method = AdaptationMethod::bradford);

// Linear RGB of `from` → linear RGB of `to`: M_to⁻¹ · A · M_from, where A is
// the chromatic adaptation from `from`'s white to `to`'s (the identity when
// they are equal).
Matrix3 RGB_to_RGB_matrix(const RgbSpace& from, const RgbSpace& to,
                          AdaptationMethod method = AdaptationMethod::bradford);

// XYZ relative to `source_white` (Y = 1) → linear RGB of `space`, the white
// adapted by `method` when it differs from the space's. The plan keeps the
// white exact: XYZ equal to `source_white` gives exactly (1, 1, 1), so a
// perfect reflector is exactly RGB white whatever the illuminant.
class XYZ_to_linear_RGB {
 public:
  XYZ_to_linear_RGB(const RgbSpace& space, const XYZ& source_white,
                    AdaptationMethod method = AdaptationMethod::bradford);
  Vector3 operator()(const XYZ& c) const noexcept;

 private:
  Matrix3 cone_;         // XYZ → cone responses
  Vector3 source_cone_;  // cone responses of the source white
  Matrix3 cone_to_rgb_;  // relative cone responses → linear RGB
};

// Out of gamut: a linear component below 0 or above 1 by more than the
// double path's rounding.
inline constexpr double kGamutTolerance = 1e-9;
bool out_of_gamut(const Vector3& linear_rgb) noexcept;

}  // namespace colourconv
