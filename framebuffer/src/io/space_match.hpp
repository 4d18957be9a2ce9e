// Naming the RGB space a file describes: chromaticities and a tone curve
// (from an ICC profile, PNG cHRM/gAMA, EXR chromaticities) → the built-in
// space they are, or the custom space nearest to them. Shared by every reader
// so that the same colorimetry is always given the same space.
#pragma once

#include <string>
#include <vector>

#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/models/rgb_space.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb::io_detail {

// A decoding curve (encoded → linear) sampled at kCurveSamples evenly spaced
// encoded values 0, 1/(n−1), …, 1.
inline constexpr int kCurveSamples = 1024;
using SampledCurve = std::vector<double>;

SampledCurve sample_decode(const TransferFunction& transfer);
// Largest |a − b| over the samples.
double curve_distance(const SampledCurve& a, const SampledCurve& b);

struct TransferMatch {
  TransferFunction transfer;
  double error = 0;  // curve_distance to the samples
};
// The built-in transfer function, or pure gamma, nearest to the samples;
// exact constants are preferred (adobe-rgb's 563/256, gammas on a 0.01 grid)
// when they are as close as the fitted value within the tolerance.
TransferMatch nearest_transfer(const SampledCurve& curve);
// A gamma read from a file (PNG gAMA's 1/γ to 5 decimals, TGA's ratio):
// snapped to adobe-rgb's 563/256 or the 0.01 grid when within 5e-4.
TransferFunction transfer_from_gamma(double gamma);

struct SpaceMatch {
  RgbSpace space;
  bool builtin = false;
  std::vector<std::string> notes;
};
// `what` names the source in notes ("the ICC profile 'X'", "cHRM and gAMA").
Result<SpaceMatch> identify_space(const xy& red, const xy& green, const xy& blue, const xy& white,
                                  const SampledCurve& curve, const std::string& what);

// "rgb:xr,yr,xg,yg,xb,yb,WHITE,TRANSFER" with WHITE D65/D50 when it is one
// of them to 1e-6 and up to 6 decimals, as rgb_space_by_name parses it.
std::string custom_space_name(const xy& red, const xy& green, const xy& blue, const xy& white,
                              const TransferFunction& transfer);

// The space with the same primaries and white and a linear transfer
// function, named NAME-linear for a built-in.
RgbSpace linear_form(const RgbSpace& space);

bool same_primaries(const RgbSpace& a, const RgbSpace& b);  // primaries and white

}  // namespace colourconv::fb::io_detail
