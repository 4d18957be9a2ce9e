// ColourSpace: every space colourconv converts between, by name, and the
// plan that converts colours from one to another through CIE XYZ.
//
// Any-to-any conversion is routed through one hub, XYZ relative to the
// conversion's white W with Y_W = 1 (the libvips way: a table of spaces, not
// n² functions):
//   xyz, xyy                 XYZ relative to W
//   lab, luv, lch, lchuv     CIELAB/CIELUV (and their LCh) relative to W
//   oklab, oklch             Ottosson 2020, defined relative to D65: adapted
//                            from D65 to W when W differs, and taken through
//                            his linear-sRGB matrices (white exactly (1,0,0)
//                            to 4e-8; his XYZ matrix gives b = −1.2e-4)
//   RGB spaces (srgb, …)     encoded RGB → linear → the space's NPM → XYZ
//                            relative to its own white → adapted to W
//   rec2100-hlg              an HLG signal on a BT.2100 reference display
//                            (models/hlg.hpp): BT.2020 primaries, D65; the
//                            HLG EOTF (OETF⁻¹ then the OOTF, which is not per
//                            channel) gives display light in cd/m², divided
//                            by the peak L_W: linear RGB with the peak white
//                            at Y = 1, then as an RGB space. L_W = 1000 cd/m²
//                            and L_B = 0 unless named rec2100-hlg:LW[,LB].
//                            Only this name applies the OOTF; the transfer
//                            function "hlg" is the OETF alone.
//   hsv, hls, cmy, cmyk, hex over encoded RGB of an RGB space (sRGB unless
//                            options.rgb names another)
// Chromatic adaptation uses options.adaptation (Bradford by default).
//
// Scales: XYZ with Y_W = 1; L* 0–100; RGB, CMY, CMYK, S, V, L 0–1; hue in
// degrees; hex "#rrggbb". Out-of-range values are converted, not clipped,
// and flagged (ConvertedColour::out_of_gamut) when an RGB-based result falls
// outside 0–1. For rec2100-hlg both its linear display light and its signal
// must lie in 0–1: the OOTF maps the signal cube onto only part of the
// display's cube (BT.2020 red at full drive needs a signal above 1), and a
// gamut mapping, which works on the linear display light, does not move a
// colour into that part, so a mapped colour can still be flagged.
#pragma once

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "colourconv/adaptation/chromatic_adaptation.hpp"
#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/models/cmyk.hpp"
#include "colourconv/models/hlg.hpp"
#include "colourconv/models/oklab.hpp"
#include "colourconv/models/rgb_space.hpp"
#include "colourconv/result.hpp"

namespace colourconv {

enum class SpaceKind {
  XYZ,
  xyY,
  Lab,
  Luv,
  LCh_ab,
  LCh_uv,
  OKLab,
  OKLCh,
  RGB,
  HSV,
  HLS,
  CMY,
  CMYK,
  hex,
  HLG  // rec2100-hlg: RGB through the HLG EOTF of `hlg`, not a per-channel transfer
};

struct ColourSpace {
  SpaceKind kind = SpaceKind::XYZ;
  std::string name;
  RgbSpace rgb;      // for RGB and the spaces over RGB (hsv, hls, cmy, cmyk, hex);
                     // for HLG the linear display RGB (rec2020-linear)
  HLGDisplay hlg{};  // HLG only: the display whose EOTF decodes the signal

  // Values per colour: 3, or 4 for cmyk. hex is encoded RGB rounded to 8
  // bits (values k/255); parse_hex and format_hex read and write "#rrggbb".
  std::size_t channels() const noexcept;
  bool over_rgb() const noexcept;
};

// "xyz", "xyy", "lab", "luv", "lch", "lchuv", "oklab", "oklch", "hsv", "hls",
// "cmy", "cmyk", "hex", "rec2100-hlg" (or rec2100-hlg:LW, rec2100-hlg:LW,LB
// for another display, in cd/m²), or an RGB space (models/rgb_space.hpp);
// `rgb` is the RGB space under hsv, hls, cmy, cmyk and hex.
Result<ColourSpace> colour_space_by_name(std::string_view name, const RgbSpace& rgb = sRGB_space());
std::vector<std::string> colour_space_names();

struct ConversionOptions {
  xy white{0.3127, 0.3290};  // W for XYZ, xyY, Lab, Luv and their LCh
  AdaptationMethod adaptation = AdaptationMethod::bradford;
  CMYKOptions cmyk;
};

// NaN, ±Inf and overflow: a value that is not finite, or a result that is
// not (1e308 in sRGB decodes past the largest double), gives no colour
// rather than part of one — every value NaN and `undefined` set, the other
// flags false. Finite values that give a finite result are converted
// however far outside their space's range they are.
struct ConvertedColour {
  std::array<double, 4> values{};  // channels() of them
  bool undefined = false;          // the input or the result was not finite: values are NaN
  bool out_of_gamut = false;       // an RGB-based result outside 0–1
  bool ink_limited = false;        // cmyk: the ink limit moved the separation
  bool colour_changed = false;     // cmyk: the separation prints another colour
};

// The plan: spaces, white and matrices fixed when built; apply() is const,
// thread-safe and allocation-free.
class Conversion {
 public:
  static Result<Conversion> make(const ColourSpace& from, const ColourSpace& to,
                                 const ConversionOptions& options = {});

  // `in` holds from.channels() values.
  ConvertedColour apply(std::span<const double> in) const noexcept;

  // The hub values of `in`: XYZ relative to the white W (Y_W = 1).
  XYZ to_hub(std::span<const double> in) const noexcept;

  // For a target over RGB (to().over_rgb()), the two halves of apply(): the
  // target's linear RGB of `in`, before its transfer function, and the
  // result for given linear RGB, so that
  //   apply(in) == from_linear_RGB(to_linear_RGB(in))
  // bit for bit. Gamut mapping (gamut/gamut_mapping.hpp) goes between them.
  // For other targets the linear RGB is (0, 0, 0) and meaningless.
  Vector3 to_linear_RGB(std::span<const double> in) const noexcept;
  ConvertedColour from_linear_RGB(const Vector3& linear) const noexcept;

  const ColourSpace& from() const noexcept { return from_; }
  const ColourSpace& to() const noexcept { return to_; }

 private:
  ColourSpace from_, to_;
  ConversionOptions options_;
  XYZ white_;                  // W as XYZ, Y = 1
  Matrix3 from_rgb_to_hub_{};  // linear RGB of from → XYZ relative to W
  Matrix3 hub_to_rgb_{};       // XYZ relative to W → linear RGB of to
  Matrix3 d65_srgb_to_hub_{};  // linear sRGB (OKLab's D65) → XYZ relative to W
  Matrix3 hub_to_d65_srgb_{};

  OKLab to_OKLab(const XYZ& c) const noexcept;
  XYZ from_OKLab(const OKLab& c) const noexcept;
};

// "#rrggbb", "rrggbb", "#rgb" or "rgb" (case-insensitive) as encoded RGB 0–1.
Result<RGB> parse_hex(std::string_view text);
// Encoded RGB as "#rrggbb", each component clamped to 0–1 and rounded to the
// nearest of 256 codes.
std::string format_hex(const RGB& c);

}  // namespace colourconv
