// Reference whites by name, as the command line and the RGB spaces use them.
//
// With the 1931 observer, D65 and D50 are the 4-decimal values the RGB
// standards state — D65 (0.3127, 0.3290) in IEC 61966-2-1 and ITU-R BT.709,
// D50 (0.3457, 0.3585) in ISO 22028-2 (ROMM) and the ICC PCS — so that
// sRGB → Lab relative to "D65" needs no adaptation. Every other name, and
// every name with the 1964 observer, is the CIE 15:2004 tabulated white
// (data/whitepoints.csv: A, C, D50, D55, D65, D75, E, F2, F7, F11) where it has
// one, and otherwise the illuminant's spectrum integrated at 1 nm
// (colorimetry/tristimulus.hpp). `x,y` is the chromaticity itself.
#pragma once

#include <string_view>

#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/colorimetry/observer.hpp"
#include "colourconv/result.hpp"

namespace colourconv {

inline constexpr xy kD65_RGB{0.3127, 0.3290};
inline constexpr xy kD50_RGB{0.3457, 0.3585};

// A name or "x,y" (0 ≤ x, 0 < y, x + y ≤ 1).
Result<xy> white_point_by_name(std::string_view name, const Observer& observer);

// The same for the built-in observer of `field_degrees` (2: cie1931_2deg,
// 10: cie1964_10deg), whose tables are loaded only when the white is not
// tabulated and must be integrated: white_point_by_name("D65", 10) is the
// CIE 15 10° white (0.31381, 0.33098) and parses no observer table.
Result<xy> white_point_by_name(std::string_view name, int field_degrees);

}  // namespace colourconv
