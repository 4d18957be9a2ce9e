#include "colourconv/models/rgb_space.hpp"

#include <fmt/format.h>

#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/white_point.hpp"
#include "colourconv/name_table.hpp"
#include "detail/text.hpp"

#include <cmath>

namespace colourconv {

namespace {

struct BuiltIn {
  const char* name;
  xy red, green, blue, white;
  TransferFunction transfer;
};

constexpr xy kC{0.31006, 0.31616};  // CIE 15:2004 Table T.3, 2°
constexpr xy kE{1.0 / 3, 1.0 / 3};

const BuiltIn kBuiltIns[] = {
    {"srgb",
     {0.64, 0.33},
     {0.30, 0.60},
     {0.15, 0.06},
     kD65_RGB,
     TransferFunction(TransferKind::sRGB)},
    {"display-p3",
     {0.680, 0.320},
     {0.265, 0.690},
     {0.150, 0.060},
     kD65_RGB,
     TransferFunction(TransferKind::sRGB)},
    {"adobe-rgb",
     {0.64, 0.33},
     {0.21, 0.71},
     {0.15, 0.06},
     kD65_RGB,
     TransferFunction(TransferKind::adobe_RGB)},
    {"rec709",
     {0.64, 0.33},
     {0.30, 0.60},
     {0.15, 0.06},
     kD65_RGB,
     TransferFunction(TransferKind::BT1886)},
    {"rec2020",
     {0.708, 0.292},
     {0.170, 0.797},
     {0.131, 0.046},
     kD65_RGB,
     TransferFunction(TransferKind::BT1886)},
    {"prophoto",
     {0.7347, 0.2653},
     {0.1596, 0.8404},
     {0.0366, 0.0001},
     kD50_RGB,
     TransferFunction(TransferKind::ProPhoto)},
    {"cie-rgb",
     {0.734742840005998, 0.265257159994002},
     {0.273779033824958, 0.717477700256116},
     {0.166555629580280, 0.008910726182545},
     kE,
     TransferFunction(TransferKind::linear)},
    {"ntsc1953", {0.67, 0.33}, {0.21, 0.71}, {0.14, 0.08}, kC, TransferFunction::pure_gamma(2.8)},
};

RgbSpace make(const BuiltIn& b) {
  return {b.name, b.red, b.green, b.blue, b.white, b.transfer};
}

bool valid_chromaticity(const xy& c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && c.y > 0;
}

// Twice the signed area of the triangle a, b, c.
double cross(const xy& a, const xy& b, const xy& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

Result<xy> named_white_2deg(std::string_view name) {
  const std::string n = detail::lower(name);
  if (n == "d65") return kD65_RGB;
  if (n == "d50") return kD50_RGB;
  if (n == "e") return kE;
  if (auto w = cie15_white_point(name, 2)) return *w;
  return Error{
      fmt::format("unknown white '{}' in a custom space; expected D65, D50, C, E, A, "
                  "D55, D75, F2, F7, F11 or two numbers xw,yw",
                  name)};
}

Result<RgbSpace> parse_custom(std::string_view spec) {
  const std::string_view body = spec.substr(4);  // after "rgb:"
  std::vector<std::string_view> items;
  for (std::size_t begin = 0;;) {
    const std::size_t comma = body.find(',', begin);
    items.push_back(
        body.substr(begin, comma == std::string_view::npos ? body.npos : comma - begin));
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  auto fail = [&](std::string_view what) {
    return Error{fmt::format(
        "custom space '{}': {}; expected rgb:xr,yr,xg,yg,xb,yb,WHITE[,TRANSFER]", spec, what)};
  };
  if (items.size() < 7) return fail(fmt::format("{} items", items.size()));
  double p[6];
  for (int i = 0; i < 6; ++i) {
    const auto v = detail::parse_number(items[static_cast<std::size_t>(i)]);
    if (!v) return fail(fmt::format("'{}' is not a number", items[static_cast<std::size_t>(i)]));
    p[i] = *v;
  }
  std::size_t next = 6;
  xy white;
  if (const auto xw = detail::parse_number(items[6]); xw && items.size() >= 8) {
    const auto yw = detail::parse_number(items[7]);
    if (!yw) return fail(fmt::format("'{}' is not a number", items[7]));
    white = {*xw, *yw};
    next = 8;
  } else {
    Result<xy> w = named_white_2deg(items[6]);
    if (!w) return fail(w.error().message);
    white = *w;
    next = 7;
  }
  TransferFunction transfer;
  if (next < items.size()) {
    Result<TransferFunction> t = TransferFunction::by_name(items[next]);
    if (!t) return fail(t.error().message);
    transfer = *t;
    ++next;
  }
  if (next != items.size()) return fail(fmt::format("{} items", items.size()));
  Result<RgbSpace> space = rgb_space_from_primaries(std::string(spec), {p[0], p[1]}, {p[2], p[3]},
                                                    {p[4], p[5]}, white, transfer);
  if (!space) return fail(space.error().message);
  return space;
}

}  // namespace

const RgbSpace& sRGB_space() {
  static const RgbSpace space = make(kBuiltIns[0]);
  return space;
}

std::vector<std::string> rgb_space_names() {
  std::vector<std::string> names;
  for (const BuiltIn& b : kBuiltIns) names.emplace_back(b.name);
  for (const BuiltIn& b : kBuiltIns) names.push_back(std::string(b.name) + "-linear");
  return names;
}

Result<RgbSpace> rgb_space_by_name(std::string_view name) {
  const std::string n = detail::lower(name);
  if (n.rfind("rgb:", 0) == 0) return parse_custom(name);
  for (const BuiltIn& b : kBuiltIns) {
    if (same_name(name, b.name)) return make(b);
    if (const std::string linear = std::string(b.name) + "-linear"; same_name(name, linear)) {
      RgbSpace s = make(b);
      s.name = linear;
      s.transfer = TransferFunction(TransferKind::linear);
      return s;
    }
  }
  return Error{
      fmt::format("unknown RGB space '{}'; expected one of srgb, display-p3, adobe-rgb, "
                  "rec709, rec2020, prophoto, cie-rgb, ntsc1953 (each also NAME-linear) "
                  "or rgb:xr,yr,xg,yg,xb,yb,WHITE[,TRANSFER]",
                  name)};
}

Result<RgbSpace> rgb_space_from_primaries(std::string name, const xy& red, const xy& green,
                                          const xy& blue, const xy& white,
                                          TransferFunction transfer) {
  for (const xy* c : {&red, &green, &blue, &white})
    if (!valid_chromaticity(*c))
      return Error{fmt::format(
          "chromaticity ({}, {}) is not valid; expected finite x, y with y > 0", c->x, c->y)};
  const double area = cross(red, green, blue);
  if (std::abs(area) < 1e-9) return Error{"the primaries are collinear: they span no gamut"};
  // Inside (or on the edge of) the triangle: the same side of all three edges.
  const double s1 = cross(red, green, white) * area;
  const double s2 = cross(green, blue, white) * area;
  const double s3 = cross(blue, red, white) * area;
  if (s1 < 0 || s2 < 0 || s3 < 0)
    return Error{
        fmt::format("the white ({}, {}) lies outside the primaries' triangle", white.x, white.y)};
  return RgbSpace{std::move(name), red, green, blue, white, transfer};
}

Result<RgbSpace> rgb_space_from_phosphor_XYZ(std::string name, const XYZ& red, const XYZ& green,
                                             const XYZ& blue, TransferFunction transfer) {
  const XYZ white{red.X + green.X + blue.X, red.Y + green.Y + blue.Y, red.Z + green.Z + blue.Z};
  for (const XYZ* c : {&red, &green, &blue})
    if (!(c->X >= 0 && c->Y > 0 && c->Z >= 0) || !std::isfinite(c->X + c->Y + c->Z))
      return Error{
          fmt::format("phosphor XYZ ({}, {}, {}) is not valid; expected finite X, Z ≥ 0 "
                      "and Y > 0",
                      c->X, c->Y, c->Z)};
  return rgb_space_from_primaries(std::move(name), XYZ_to_xy(red, {}), XYZ_to_xy(green, {}),
                                  XYZ_to_xy(blue, {}), XYZ_to_xy(white, {}), transfer);
}

Matrix3 XYZ_to_RGB_matrix(const RgbSpace& space) {
  return inverse(normalised_primary_matrix(space));
}

Matrix3 RGB_to_XYZ_matrix(const RgbSpace& space, const xy& white, AdaptationMethod method) {
  return adaptation_between(space.white, white, method) * normalised_primary_matrix(space);
}

Matrix3 XYZ_to_RGB_matrix(const RgbSpace& space, const xy& white, AdaptationMethod method) {
  return XYZ_to_RGB_matrix(space) * adaptation_between(white, space.white, method);
}

Matrix3 RGB_to_RGB_matrix(const RgbSpace& from, const RgbSpace& to, AdaptationMethod method) {
  return XYZ_to_RGB_matrix(to) * adaptation_between(from.white, to.white, method) *
         normalised_primary_matrix(from);
}

Matrix3 normalised_primary_matrix(const RgbSpace& space) {
  const Matrix3 P =
      Matrix3::from_columns(to_vector(xy_to_XYZ(space.red)), to_vector(xy_to_XYZ(space.green)),
                            to_vector(xy_to_XYZ(space.blue)));
  const Vector3 S = inverse(P) * to_vector(xy_to_XYZ(space.white));
  return P * Matrix3::diagonal(S);
}

namespace {

std::array<double, 3> white_balanced(std::array<double, 3> row) {
  const double m1 = row[1];
  for (int k = 0; k < 64; ++k) {
    // m1 moved by 0, +1, −1, +2, −2, ... ulps
    double moved = m1;
    for (int i = 0; i < (k + 1) / 2; ++i)
      moved = std::nextafter(moved, k % 2 ? INFINITY : -INFINITY);
    const double head = row[0] + moved;
    double m2 = 1 - head;
    for (int step = 0; step < 4 && head + m2 != 1; ++step)
      m2 = std::nextafter(m2, head + m2 < 1 ? INFINITY : -INFINITY);
    if (head + m2 == 1) return {row[0], moved, m2};
  }
  return row;  // not reached for the matrices of colorimetry; the white is then off by an ulp
}

}  // namespace

XYZ_to_linear_RGB::XYZ_to_linear_RGB(const RgbSpace& space, const XYZ& source_white,
                                     AdaptationMethod method)
    : cone_(cone_response_matrix(method)), source_cone_(cone_ * to_vector(source_white)) {
  // RGB = M⁻¹ · C⁻¹ · diag(ρ_destination) · (C·XYZ / ρ_source)
  const Vector3 destination_cone = cone_ * to_vector(xy_to_XYZ(space.white));
  cone_to_rgb_ = inverse(normalised_primary_matrix(space)) * inverse(cone_) *
                 Matrix3::diagonal(destination_cone);
  // For the source white, C·XYZ / ρ_source is exactly (1, 1, 1), and each
  // RGB component is the row's sum evaluated as (m0 + m1) + m2. Each row is
  // balanced so that this sum is exactly 1, by moving m1 and m2 by a few
  // units in the last place: m2 alone cannot always do it, since the sums
  // reachable by changing m2 are spaced by its ulp.
  for (auto& row : cone_to_rgb_.m) row = white_balanced(row);
}

Vector3 XYZ_to_linear_RGB::operator()(const XYZ& c) const noexcept {
  Vector3 q = cone_ * to_vector(c);
  for (int i = 0; i < 3; ++i) q[i] /= source_cone_[i];
  return cone_to_rgb_ * q;
}

bool out_of_gamut(const Vector3& rgb) noexcept {
  for (int i = 0; i < 3; ++i)
    if (!(rgb[i] >= -kGamutTolerance && rgb[i] <= 1 + kGamutTolerance)) return true;
  return false;
}

}  // namespace colourconv
