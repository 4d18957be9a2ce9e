// ICC profiles ↔ RgbSpace, through Little CMS 2 (ICC.1:2022 = ICC v4.4; v2
// profiles as ICC.1:2001-04).
//
// Reading (space_from_icc). A matrix-shaper profile stores its primaries as
// the XYZ of the red, green and blue colorants *adapted to the D50 PCS*, and
// a tone curve per channel. The native white and primaries are recovered as
// the profile states them:
// - a 'chad' tag (v4, and v2 profiles that carry one) is the adaptation from
//   the native white to D50: native = chad⁻¹ · stored, white = chad⁻¹ · D50;
// - without 'chad', when the colorants sum to D50 but the media white point
//   ('wtpt', the native white in v2 display profiles) is not D50, the
//   colorants are taken as Bradford-adapted from that white (what v2 profile
//   makers did) and adapted back;
// - when the colorants sum to the media white itself they are unadapted and
//   used as they are; otherwise the white is D50.
// The chromaticities are then compared with the built-in spaces (sRGB,
// Display P3, Adobe RGB, Rec.709, Rec.2020, ProPhoto, …): when the primaries
// and white are within kIccChromaticityTolerance of one and its tone curve
// (or linear) is within kTransferCurveTolerance of the profile's, the space
// is that built-in, exactly; otherwise it is a custom space from the
// profile's primaries (or the built-in's exact primaries, when only the
// curve differs) with the nearest transfer function, named in the
// `rgb:xr,yr,xg,yg,xb,yb,WHITE,TRANSFER` syntax that rgb_space_by_name
// parses back (its chromaticities rounded to the 6 decimals the name has).
// A LUT-based (not matrix-shaper) RGB profile is approximated — primaries
// from the colours it gives pure red, green, blue and white, tone curve from
// its neutral ramp — and a note says so. A grey profile gives sRGB's
// primaries and white with its grey tone curve (IccReading::grey: for grey
// pixels only the curve matters); CMYK, Lab and other data colour spaces are
// errors (the pixels they describe are not RGB).
//
// Writing (icc_profile_from_space): an ICC v4.3 display profile made by
// cmsCreateRGBProfile from the space's primaries and white ('chad' from the
// white to D50, Bradford) and one tone curve for the three channels — or,
// for grey pixels (PNG, JPEG and TIFF allow only a grey profile on grey
// data), cmsCreateGrayProfile with the white and the curve. The curve is
// parametric (ICC type 4, the IEC 61966-2-1 form) for sRGB, ProPhoto and the
// Rec.709/Rec.2020 camera curves, a pure gamma (type 1) for gamma:G,
// adobe-rgb (563/256), bt1886 (2.4 with Lb = 0) and linear, and a 4096-entry
// table for L*, PQ and HLG. Its description is the space's name, and its
// creation date a fixed one (2000-01-01), so that equal spaces give equal
// bytes and a written image file is the same on every run.
//
// Example: icc_profile_from_space(*rgb_space_by_name("display-p3")) is about
// 600 bytes; space_from_icc of it gives the space named "display-p3" with the
// primaries (0.680, 0.320), (0.265, 0.690), (0.150, 0.060) and D65 exactly
// (the profile itself holds them to 1e-5: s15Fixed16 XYZ).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/models/rgb_space.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

// How far (in CIE 1931 x and in y) a profile's primaries and white may lie
// from a built-in space's and still be that space: the standards state
// chromaticities to 3–4 decimals, profiles store XYZ in s15Fixed16 (1.5e-5)
// adapted to D50 and back by tools whose Bradford matrices differ in the 4th
// decimal.
inline constexpr double kIccChromaticityTolerance = 1e-3;
// How far a tone curve may be from a transfer function (largest difference in
// linear light over the encoded range 0–1, sampled at 1024 points) and still
// be that function: a quarter of an 8-bit step, well above the error of a
// 1024-entry 16-bit 'curv' table (~1e-5) and below the difference between
// any two of the built-in functions (sRGB and gamma 2.2 differ by 4e-3).
inline constexpr double kTransferCurveTolerance = 1.0 / 1024;

struct IccReading {
  RgbSpace space;
  bool builtin = false;            // space is one of rgb_space_by_name's built-ins
  bool matrix_shaper = false;      // false: approximated from a LUT-based profile
  bool grey = false;               // a grey profile: sRGB primaries and white assumed
  std::string description;         // the profile's 'desc' tag; empty when it has none
  xy red, green, blue, white;      // as recovered from the profile, before matching
  std::vector<std::string> notes;  // what was approximated or assumed
};

// A profile's bytes → the RGB space it describes. Fails when lcms2 cannot
// parse it, or when it is not for RGB or grey data.
Result<IccReading> space_from_icc(std::span<const std::byte> profile);

enum class IccData : std::uint8_t { RGB, Grey };

// An RGB space → an ICC v4 display profile for RGB or grey pixels. Fails
// only if lcms2 does.
Result<std::vector<std::byte>> icc_profile_from_space(const RgbSpace& space,
                                                      IccData data = IccData::RGB);

}  // namespace colourconv::fb
