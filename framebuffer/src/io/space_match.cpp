#include "io/space_match.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "colourconv/colorimetry/white_point.hpp"
#include "colourconv/fb/io/icc_profile.hpp"

namespace colourconv::fb::io_detail {

namespace {

bool close(const xy& a, const xy& b, double tolerance) {
  return std::abs(a.x - b.x) <= tolerance && std::abs(a.y - b.y) <= tolerance;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", v);
  std::string s = text;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

std::string short_number(double e) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", e);
  return text;
}

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<RgbSpace> builtin_spaces() {
  std::vector<RgbSpace> spaces;
  for (const std::string& name : rgb_space_names())
    if (!ends_with(name, "-linear"))
      if (Result<RgbSpace> s = rgb_space_by_name(name)) spaces.push_back(*s);
  return spaces;
}

// The gamma of a power law through the samples, by least squares on
// log c = γ log e over the middle of the range (the ends carry no slope
// information and toes/noise there would bias it).
double fitted_gamma(const SampledCurve& curve) {
  double num = 0, den = 0;
  const auto n = static_cast<double>(curve.size() - 1);
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const double e = static_cast<double>(i) / n;
    if (e < 0.05 || e > 0.95 || !(curve[i] > 0)) continue;
    num += std::log(curve[i]) * std::log(e);
    den += std::log(e) * std::log(e);
  }
  return den > 0 ? num / den : 1.0;
}

}  // namespace

SampledCurve sample_decode(const TransferFunction& transfer) {
  SampledCurve c(kCurveSamples);
  for (int i = 0; i < kCurveSamples; ++i)
    c[static_cast<std::size_t>(i)] = transfer.decode(static_cast<double>(i) / (kCurveSamples - 1));
  return c;
}

double curve_distance(const SampledCurve& a, const SampledCurve& b) {
  double d = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    const double e = std::abs(a[i] - b[i]);
    if (!(e <= d)) d = e;  // NaN counts as far
  }
  return d;
}

TransferFunction transfer_from_gamma(double gamma) {
  if (std::abs(gamma - 563.0 / 256.0) <= 5e-4) return TransferFunction(TransferKind::adobe_RGB);
  const double grid = std::round(gamma * 100) / 100;
  if (std::abs(gamma - grid) <= 5e-4) gamma = grid;
  if (gamma == 1) return TransferFunction(TransferKind::linear);
  return TransferFunction::pure_gamma(gamma);
}

TransferMatch nearest_transfer(const SampledCurve& curve) {
  // Named curves and the exact gammas first; a fitted gamma only when none
  // of them is within the tolerance (it would otherwise win by rounding).
  std::vector<TransferFunction> exact = {
      TransferFunction(TransferKind::linear),      TransferFunction(TransferKind::sRGB),
      TransferFunction(TransferKind::rec709_OETF), TransferFunction(TransferKind::rec2020_OETF),
      TransferFunction(TransferKind::ProPhoto),    TransferFunction(TransferKind::Lstar),
      TransferFunction(TransferKind::PQ),          TransferFunction(TransferKind::HLG),
      TransferFunction(TransferKind::adobe_RGB),
  };
  const double g = fitted_gamma(curve);
  const double grid = std::round(g * 100) / 100;
  if (grid >= 0.1 && grid <= 10 && grid != 1) exact.push_back(TransferFunction::pure_gamma(grid));
  TransferMatch best{exact[0], curve_distance(curve, sample_decode(exact[0]))};
  for (const TransferFunction& t : exact) {
    const double d = curve_distance(curve, sample_decode(t));
    if (d < best.error) best = {t, d};
  }
  if (best.error > kTransferCurveTolerance && g >= 0.1 && g <= 10) {
    const TransferFunction t = TransferFunction::pure_gamma(g);
    const double d = curve_distance(curve, sample_decode(t));
    if (d < best.error) best = {t, d};
  }
  return best;
}

std::string custom_space_name(const xy& red, const xy& green, const xy& blue, const xy& white,
                              const TransferFunction& transfer) {
  std::string white_name;
  if (close(white, kD65_RGB, 1e-6))
    white_name = "D65";
  else if (close(white, kD50_RGB, 1e-6))
    white_name = "D50";
  else
    white_name = number(white.x) + "," + number(white.y);
  return "rgb:" + number(red.x) + "," + number(red.y) + "," + number(green.x) + "," +
         number(green.y) + "," + number(blue.x) + "," + number(blue.y) + "," + white_name + "," +
         transfer.name();
}

Result<SpaceMatch> identify_space(const xy& red, const xy& green, const xy& blue, const xy& white,
                                  const SampledCurve& curve, const std::string& what) {
  const SampledCurve linear = sample_decode(TransferFunction(TransferKind::linear));
  std::optional<RgbSpace> primaries_match;
  for (const RgbSpace& s : builtin_spaces()) {
    const double t = kIccChromaticityTolerance;
    if (!close(s.red, red, t) || !close(s.green, green, t) || !close(s.blue, blue, t) ||
        !close(s.white, white, t))
      continue;
    if (!primaries_match) primaries_match = s;
    if (curve_distance(curve, sample_decode(s.transfer)) <= kTransferCurveTolerance)
      return SpaceMatch{s, true, {}};
    if (curve_distance(curve, linear) <= kTransferCurveTolerance)
      return SpaceMatch{linear_form(s), true, {}};
  }
  const TransferMatch transfer = nearest_transfer(curve);
  SpaceMatch match;
  if (transfer.error > kTransferCurveTolerance)
    match.notes.push_back(what + ": its tone curve is none of the known transfer functions; " +
                          "the nearest, " + transfer.transfer.name() + ", differs by up to " +
                          short_number(transfer.error) + " in linear light");
  const RgbSpace base =
      primaries_match ? *primaries_match : RgbSpace{"", red, green, blue, white, transfer.transfer};
  // Made from its name, so that the name states the space exactly (6 decimals).
  Result<RgbSpace> space = rgb_space_by_name(
      custom_space_name(base.red, base.green, base.blue, base.white, transfer.transfer));
  if (!space) return Error{what + ": " + space.error().message};
  match.space = *space;
  return match;
}

RgbSpace linear_form(const RgbSpace& space) {
  RgbSpace s = space;
  s.transfer = TransferFunction(TransferKind::linear);
  if (space.transfer.is_linear()) return s;
  for (const RgbSpace& b : builtin_spaces())
    if (b.name == space.name) {
      s.name = space.name + "-linear";
      return s;
    }
  s.name = custom_space_name(s.red, s.green, s.blue, s.white, s.transfer);
  return s;
}

bool same_primaries(const RgbSpace& a, const RgbSpace& b) {
  return a.red == b.red && a.green == b.green && a.blue == b.blue && a.white == b.white;
}

}  // namespace colourconv::fb::io_detail
