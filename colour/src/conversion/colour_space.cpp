#include "colourconv/conversion/colour_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "colourconv/colorimetry/white_point.hpp"
#include "colourconv/models/hlg.hpp"
#include "colourconv/models/hsv.hpp"
#include "colourconv/models/lab.hpp"
#include "colourconv/models/lch.hpp"
#include "colourconv/models/luv.hpp"
#include "colourconv/models/oklab.hpp"
#include "colourconv/name_table.hpp"
#include "detail/text.hpp"

namespace colourconv {
namespace {

struct Named {
  SpaceKind kind;
  const char* name;
};
constexpr Named kNames[] = {
    {SpaceKind::XYZ, "xyz"},     {SpaceKind::xyY, "xyy"},     {SpaceKind::Lab, "lab"},
    {SpaceKind::Luv, "luv"},     {SpaceKind::LCh_ab, "lch"},  {SpaceKind::LCh_uv, "lchuv"},
    {SpaceKind::OKLab, "oklab"}, {SpaceKind::OKLCh, "oklch"}, {SpaceKind::HSV, "hsv"},
    {SpaceKind::HLS, "hls"},     {SpaceKind::CMY, "cmy"},     {SpaceKind::CMYK, "cmyk"},
    {SpaceKind::hex, "hex"},
};

RGB rgb_of(std::span<const double> v) {
  return {v[0], v[1], v[2]};
}

bool outside_unit(double v) {
  return !(v >= -kGamutTolerance && v <= 1 + kGamutTolerance);
}

// The nearest of the 256 codes of an encoded value, clamped; NaN is 0.
int hex_byte(double v) {
  return static_cast<int>(std::lround((std::isnan(v) ? 0.0 : std::clamp(v, 0.0, 1.0)) * 255));
}

double hex_code(double v) {
  return hex_byte(v) / 255.0;
}

// rec2100-hlg: the BT.2100 reference display, or rec2100-hlg:LW[,LB].
constexpr std::string_view kHLGName = "rec2100-hlg";

Result<ColourSpace> hlg_space(std::string_view name) {
  const std::string n = detail::lower(name);
  HLGDisplay display;
  if (n.size() > kHLGName.size()) {
    std::string_view params = std::string_view(n).substr(kHLGName.size() + 1);
    const std::size_t comma = params.find(',');
    const std::optional<double> L_W = detail::parse_number(params.substr(0, comma));
    std::optional<double> L_B = 0.0;
    if (comma != std::string_view::npos) L_B = detail::parse_number(params.substr(comma + 1));
    if (!L_W || !L_B)
      return Error{
          fmt::format("colour space '{}': expected rec2100-hlg:LW or rec2100-hlg:LW,LB "
                      "(peak and black luminance in cd/m²)",
                      name)};
    display = {*L_W, *L_B, std::nullopt};
  }
  Result<HLGDisplay> checked = check_HLG_display(display);
  if (!checked) return Error{fmt::format("colour space '{}': {}", name, checked.error().message)};
  return ColourSpace{SpaceKind::HLG, n, rgb_space_by_name("rec2020-linear").value(), *checked};
}

bool is_hlg_name(std::string_view lowered) {
  return lowered == kHLGName ||
         (lowered.rfind(kHLGName, 0) == 0 && lowered.size() > kHLGName.size() &&
          lowered[kHLGName.size()] == ':');
}

// Signal → display light relative to the peak L_W, and back.
Vector3 hlg_signal_to_linear(const RGB& signal, const HLGDisplay& d) noexcept {
  const RGB F = HLG_EOTF(signal, d);
  return {{F.R / d.L_W, F.G / d.L_W, F.B / d.L_W}};
}

RGB hlg_linear_to_signal(const Vector3& linear, const HLGDisplay& d) noexcept {
  return HLG_EOTF_inverse({linear[0] * d.L_W, linear[1] * d.L_W, linear[2] * d.L_W}, d);
}

}  // namespace

std::size_t ColourSpace::channels() const noexcept {
  return kind == SpaceKind::CMYK ? 4 : 3;
}

bool ColourSpace::over_rgb() const noexcept {
  switch (kind) {
    case SpaceKind::RGB:
    case SpaceKind::HSV:
    case SpaceKind::HLS:
    case SpaceKind::CMY:
    case SpaceKind::CMYK:
    case SpaceKind::hex:
    case SpaceKind::HLG:
      return true;
    default:
      return false;
  }
}

Result<ColourSpace> colour_space_by_name(std::string_view name, const RgbSpace& rgb) {
  const std::string n = detail::lower(name);
  for (const Named& k : kNames)
    if (same_name(name, k.name)) return ColourSpace{k.kind, k.name, rgb};
  if (is_hlg_name(n)) return hlg_space(name);
  Result<RgbSpace> space = rgb_space_by_name(name);
  if (space) return ColourSpace{SpaceKind::RGB, space->name, *space};
  if (n.rfind("rgb:", 0) == 0) return space.error();  // the custom space's own complaint
  return Error{
      fmt::format("unknown colour space '{}'; expected xyz, xyy, lab, luv, lch, lchuv, "
                  "oklab, oklch, hsv, hls, cmy, cmyk, hex, rec2100-hlg[:LW[,LB]], an RGB "
                  "space (colourconv list) or rgb:xr,yr,xg,yg,xb,yb,WHITE[,TRANSFER]",
                  name)};
}

std::vector<std::string> colour_space_names() {
  std::vector<std::string> names;
  for (const Named& k : kNames) names.emplace_back(k.name);
  names.emplace_back(kHLGName);
  for (const std::string& s : rgb_space_names()) names.push_back(s);
  return names;
}

Result<Conversion> Conversion::make(const ColourSpace& from, const ColourSpace& to,
                                    const ConversionOptions& options) {
  // CIELAB and CIELUV divide by the white's X, Y and Z: all three positive.
  const xy& w = options.white;
  if (!std::isfinite(w.x) || !std::isfinite(w.y) || !(w.x > 0) || !(w.y > 0) ||
      !(1 - w.x - w.y > 0))
    return Error{
        fmt::format("the white ({}, {}) has no positive X, Y and Z; expected x > 0, "
                    "y > 0 and x + y < 1",
                    w.x, w.y)};
  if (to.kind == SpaceKind::CMYK) {
    Result<CMYKOptions> checked = check_CMYK_options(options.cmyk);
    if (!checked) return checked.error();
  }
  Conversion c;
  c.from_ = from;
  c.to_ = to;
  c.options_ = options;
  c.white_ = xy_to_XYZ(options.white);
  if (from.over_rgb())
    c.from_rgb_to_hub_ = RGB_to_XYZ_matrix(from.rgb, options.white, options.adaptation);
  if (to.over_rgb()) c.hub_to_rgb_ = XYZ_to_RGB_matrix(to.rgb, options.white, options.adaptation);
  c.d65_srgb_to_hub_ = RGB_to_XYZ_matrix(sRGB_space(), options.white, options.adaptation);
  c.hub_to_d65_srgb_ = XYZ_to_RGB_matrix(sRGB_space(), options.white, options.adaptation);
  return c;
}

// OKLab through Ottosson's linear-sRGB matrices: XYZ relative to W → D65 →
// linear sRGB → OKLab. His XYZ matrix M1 and his sRGB matrix disagree by
// about 1e-4 (M1 takes D65 (0.3127, 0.3290) to b = −1.2e-4); the sRGB route,
// which CSS Color 4 also recomputes its XYZ matrix from, keeps the white at
// (1, 0, 0) to 4e-8.
OKLab Conversion::to_OKLab(const XYZ& c) const noexcept {
  const Vector3 rgb = hub_to_d65_srgb_ * to_vector(c);
  return linear_sRGB_to_OKLab({rgb[0], rgb[1], rgb[2]});
}

XYZ Conversion::from_OKLab(const OKLab& c) const noexcept {
  const RGB rgb = OKLab_to_linear_sRGB(c);
  return to_XYZ(d65_srgb_to_hub_ * Vector3{{rgb.R, rgb.G, rgb.B}});
}

XYZ Conversion::to_hub(std::span<const double> v) const noexcept {
  const XYZ& W = white_;
  switch (from_.kind) {
    case SpaceKind::XYZ:
      return {v[0], v[1], v[2]};
    case SpaceKind::xyY:
      return xyY_to_XYZ({v[0], v[1], v[2]});
    case SpaceKind::Lab:
      return Lab_to_XYZ({v[0], v[1], v[2]}, W);
    case SpaceKind::Luv:
      return Luv_to_XYZ({v[0], v[1], v[2]}, W);
    case SpaceKind::LCh_ab:
      return Lab_to_XYZ(LCh_to_Lab({v[0], v[1], v[2]}), W);
    case SpaceKind::LCh_uv:
      return Luv_to_XYZ(LCh_uv_to_Luv({v[0], v[1], v[2]}), W);
    case SpaceKind::OKLab:
      return from_OKLab({v[0], v[1], v[2]});
    case SpaceKind::OKLCh:
      return from_OKLab(OKLCh_to_OKLab({v[0], v[1], v[2]}));
    case SpaceKind::HLG:
      return to_XYZ(from_rgb_to_hub_ * hlg_signal_to_linear(rgb_of(v), from_.hlg));
    default:
      break;
  }
  RGB encoded;
  switch (from_.kind) {
    case SpaceKind::HSV:
      encoded = HSV_to_RGB({v[0], v[1], v[2]});
      break;
    case SpaceKind::HLS:
      encoded = HLS_to_RGB({v[0], v[1], v[2]});
      break;
    case SpaceKind::CMY:
      encoded = CMY_to_RGB({v[0], v[1], v[2]});
      break;
    case SpaceKind::CMYK:
      encoded = CMY_to_RGB(CMYK_to_CMY({v[0], v[1], v[2], v[3]}, options_.cmyk.generation));
      break;
    default:
      encoded = rgb_of(v);
      break;  // RGB, hex
  }
  const TransferFunction& t = from_.rgb.transfer;
  const Vector3 linear{{t.decode(encoded.R), t.decode(encoded.G), t.decode(encoded.B)}};
  return to_XYZ(from_rgb_to_hub_ * linear);
}

namespace {

bool all_finite(std::span<const double> v) noexcept {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// ConvertedColour's rule: no colour rather than part of one.
ConvertedColour no_colour() noexcept {
  ConvertedColour none;
  none.values.fill(std::numeric_limits<double>::quiet_NaN());
  none.undefined = true;
  return none;
}

// `out`, unless it or what it came from (`finite` false) is not finite.
ConvertedColour checked(ConvertedColour out, std::size_t channels, bool finite) noexcept {
  for (std::size_t i = 0; i < channels; ++i) finite = finite && std::isfinite(out.values[i]);
  return finite ? out : no_colour();
}

}  // namespace

ConvertedColour Conversion::apply(std::span<const double> in) const noexcept {
  const bool finite = all_finite(in.first(std::min(in.size(), from_.channels())));
  if (!finite) return no_colour();
  const XYZ c = to_hub(in);
  const XYZ& W = white_;
  ConvertedColour out;
  auto set = [&](double a, double b, double d) { out.values = {a, b, d, 0}; };
  const auto done = [&] {
    return checked(out, 3, std::isfinite(c.X) && std::isfinite(c.Y) && std::isfinite(c.Z));
  };
  switch (to_.kind) {
    case SpaceKind::XYZ:
      set(c.X, c.Y, c.Z);
      return done();
    case SpaceKind::xyY: {
      const xyY v = XYZ_to_xyY(c, options_.white);
      set(v.x, v.y, v.Y);
      return done();
    }
    case SpaceKind::Lab: {
      const Lab v = XYZ_to_Lab(c, W);
      set(v.L, v.a, v.b);
      return done();
    }
    case SpaceKind::Luv: {
      const Luv v = XYZ_to_Luv(c, W);
      set(v.L, v.u, v.v);
      return done();
    }
    case SpaceKind::LCh_ab: {
      const LCh v = Lab_to_LCh(XYZ_to_Lab(c, W));
      set(v.L, v.C, v.h);
      return done();
    }
    case SpaceKind::LCh_uv: {
      const LCh v = Luv_to_LCh_uv(XYZ_to_Luv(c, W));
      set(v.L, v.C, v.h);
      return done();
    }
    case SpaceKind::OKLab: {
      const OKLab v = to_OKLab(c);
      set(v.L, v.a, v.b);
      return done();
    }
    case SpaceKind::OKLCh: {
      const LCh v = OKLab_to_OKLCh(to_OKLab(c));
      set(v.L, v.C, v.h);
      return done();
    }
    default:
      break;
  }
  return from_linear_RGB(hub_to_rgb_ * to_vector(c));
}

Vector3 Conversion::to_linear_RGB(std::span<const double> in) const noexcept {
  return hub_to_rgb_ * to_vector(to_hub(in));
}

ConvertedColour Conversion::from_linear_RGB(const Vector3& linear) const noexcept {
  if (!all_finite(linear.v)) return no_colour();
  ConvertedColour out;
  auto set = [&](double a, double b, double d) { out.values = {a, b, d, 0}; };
  out.out_of_gamut = out_of_gamut(linear);
  const TransferFunction& t = to_.rgb.transfer;
  const RGB encoded = to_.kind == SpaceKind::HLG
                          ? hlg_linear_to_signal(linear, to_.hlg)
                          : RGB{t.encode(linear[0]), t.encode(linear[1]), t.encode(linear[2])};
  switch (to_.kind) {
    case SpaceKind::HSV: {
      const HSV v = RGB_to_HSV(encoded);
      set(v.H, v.S, v.V);
      break;
    }
    case SpaceKind::HLS: {
      const HLS v = RGB_to_HLS(encoded);
      set(v.H, v.L, v.S);
      break;
    }
    case SpaceKind::CMY: {
      const CMY v = RGB_to_CMY(encoded);
      set(v.C, v.M, v.Y);
      break;
    }
    case SpaceKind::CMYK: {
      const CMYKResult r = CMY_to_CMYK(RGB_to_CMY(encoded), options_.cmyk);
      out.values = {r.value.C, r.value.M, r.value.Y, r.value.K};
      out.ink_limited = r.ink_limited;
      out.colour_changed = r.colour_changed;
      break;
    }
    case SpaceKind::hex:
      set(hex_code(encoded.R), hex_code(encoded.G), hex_code(encoded.B));
      out.out_of_gamut = out.out_of_gamut || outside_unit(encoded.R) || outside_unit(encoded.G) ||
                         outside_unit(encoded.B);
      break;
    case SpaceKind::HLG:
      // Display light inside 0–1 may still need scene light above 1 (the
      // OOTF's gain is below 1 for saturated colours): the signal must be
      // legal too.
      set(encoded.R, encoded.G, encoded.B);
      out.out_of_gamut = out.out_of_gamut || outside_unit(encoded.R) || outside_unit(encoded.G) ||
                         outside_unit(encoded.B);
      break;
    default:
      set(encoded.R, encoded.G, encoded.B);
      break;
  }
  // hex rounds (and clamps) the encoded values: they are the ones to check.
  return checked(out, to_.channels(),
                 std::isfinite(encoded.R) && std::isfinite(encoded.G) && std::isfinite(encoded.B));
}

Result<RGB> parse_hex(std::string_view text) {
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '#') digits.remove_prefix(1);
  auto bad = [&] {
    return Error{
        fmt::format("hex colour '{}': expected #rrggbb or #rgb (hexadecimal digits)", text)};
  };
  if (digits.size() != 6 && digits.size() != 3) return bad();
  int v[6];
  for (std::size_t i = 0; i < digits.size(); ++i) {
    const char ch = static_cast<char>(std::tolower(static_cast<unsigned char>(digits[i])));
    if (ch >= '0' && ch <= '9')
      v[i] = ch - '0';
    else if (ch >= 'a' && ch <= 'f')
      v[i] = ch - 'a' + 10;
    else
      return bad();
  }
  if (digits.size() == 3) return RGB{v[0] * 17 / 255.0, v[1] * 17 / 255.0, v[2] * 17 / 255.0};
  return RGB{(v[0] * 16 + v[1]) / 255.0, (v[2] * 16 + v[3]) / 255.0, (v[4] * 16 + v[5]) / 255.0};
}

std::string format_hex(const RGB& c) {
  return fmt::format("#{:02x}{:02x}{:02x}", hex_byte(c.R), hex_byte(c.G), hex_byte(c.B));
}

}  // namespace colourconv
