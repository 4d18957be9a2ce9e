#include "colourconv/colorimetry/illuminant.hpp"

#include <cctype>
#include <cmath>
#include <map>
#include <mutex>

#include <fmt/format.h>

#include "colourconv/name_table.hpp"
#include "detail/builtin_tables.hpp"
#include "detail/embedded_data.hpp"
#include "detail/text.hpp"

namespace colourconv {
namespace {

constexpr double kC2_ITS90 = 1.4388e-2;  // m·K, second radiation constant (ITS-90, CIE 15)

struct Tabulated {
  const char* name;
  const char* file;
  const char* column;
  Interpolation interpolation;
  double nominal_CCT_K;  // 0: none
  bool daylight;
};

// D-series illuminants are interpolated linearly (the CIE's own 1 nm D65
// and D50 tables are linear interpolations of the 10 nm values); the others
// by Sprague (CIE 167).
constexpr Tabulated kTabulated[] = {
    {"A", "illuminant_a.csv", "A", Interpolation::sprague, 0, false},
    {"C", "illuminant_c.csv", "C", Interpolation::sprague, 0, false},
    {"D50", "illuminant_d50.csv", "D50", Interpolation::linear, 5000, true},
    {"D55", "illuminants_cie15_table_t1_5nm.csv", "D55", Interpolation::linear, 5500, true},
    {"D65", "illuminant_d65.csv", "D65", Interpolation::linear, 6500, true},
    {"D75", "illuminants_cie15_table_t1_5nm.csv", "D75", Interpolation::linear, 7500, true},
    {"F1", "illuminants_f1_f12.csv", "F1", Interpolation::sprague, 0, false},
    {"F2", "illuminants_f1_f12.csv", "F2", Interpolation::sprague, 0, false},
    {"F3", "illuminants_f1_f12.csv", "F3", Interpolation::sprague, 0, false},
    {"F4", "illuminants_f1_f12.csv", "F4", Interpolation::sprague, 0, false},
    {"F5", "illuminants_f1_f12.csv", "F5", Interpolation::sprague, 0, false},
    {"F6", "illuminants_f1_f12.csv", "F6", Interpolation::sprague, 0, false},
    {"F7", "illuminants_f1_f12.csv", "F7", Interpolation::sprague, 0, false},
    {"F8", "illuminants_f1_f12.csv", "F8", Interpolation::sprague, 0, false},
    {"F9", "illuminants_f1_f12.csv", "F9", Interpolation::sprague, 0, false},
    {"F10", "illuminants_f1_f12.csv", "F10", Interpolation::sprague, 0, false},
    {"F11", "illuminants_f1_f12.csv", "F11", Interpolation::sprague, 0, false},
    {"F12", "illuminants_f1_f12.csv", "F12", Interpolation::sprague, 0, false},
};

constexpr double kDaylightMin_K = 4000;
constexpr double kDaylightMax_K = 25000;
constexpr double kPlanckMin_K = 100;
constexpr double kPlanckMax_K = 1e7;

Result<double> parse_temperature(std::string_view text, std::string_view whole) {
  const std::optional<double> t = detail::parse_number(text);
  if (!t || *t <= 0)
    return Error{fmt::format(
        "'{}': '{}' is not a temperature; expected a positive number of kelvin", whole, text)};
  return *t;
}

}  // namespace

Result<xy> daylight_xy(double T) {
  if (!(T >= kDaylightMin_K && T <= kDaylightMax_K))
    return Error{
        fmt::format("daylight CCT {} K is outside the CIE daylight range; expected "
                    "{}–{} K",
                    T, kDaylightMin_K, kDaylightMax_K)};
  const double T2 = T * T;
  const double T3 = T2 * T;
  const double x = T <= 7000 ? -4.6070e9 / T3 + 2.9678e6 / T2 + 0.09911e3 / T + 0.244063
                             : -2.0064e9 / T3 + 1.9018e6 / T2 + 0.24748e3 / T + 0.237040;
  const double y = -3.000 * x * x + 2.870 * x - 0.275;
  return xy{x, y};
}

Result<Spectrum> daylight_spd(double T) {
  Result<xy> c = daylight_xy(T);
  if (!c) return c.error();
  const double x = c->x;
  const double y = c->y;
  // CIE 15:2004 §3.1, with M1 and M2 rounded to three decimals.
  const double M = 0.0241 + 0.2562 * x - 0.7341 * y;
  const double M1 = std::round((-1.3515 - 1.7703 * x + 5.9114 * y) / M * 1000) / 1000;
  const double M2 = std::round((0.0300 - 31.4424 * x + 30.0717 * y) / M * 1000) / 1000;
  const SpectralTable& basis = detail::builtin_table("daylight_basis_s0_s1_s2.csv");
  std::vector<double> values;
  double start = 0;
  for (std::size_t i = 0; i < basis.wavelengths_nm.size(); ++i) {
    const double wl = basis.wavelengths_nm[i];
    if (std::fmod(wl, 10.0) != 0) continue;  // the CIE method uses the 10 nm points
    if (values.empty()) start = wl;
    values.push_back(basis.columns[0][i] + M1 * basis.columns[1][i] + M2 * basis.columns[2][i]);
  }
  return Spectrum(fmt::format("daylight:{}", T), start, 10, std::move(values),
                  Interpolation::linear);
}

Result<Spectrum> planckian_spd(double T) {
  if (!(T >= kPlanckMin_K && T <= kPlanckMax_K))
    return Error{fmt::format("Planckian temperature {} K out of range; expected {}–{} K", T,
                             kPlanckMin_K, kPlanckMax_K)};
  // M(λ) ∝ λ⁻⁵ / (exp(c2/λT) − 1); relative to λ = 560 nm.
  auto radiance = [T](double nm) {
    const double lambda = nm * 1e-9;
    return std::pow(lambda, -5) / std::expm1(kC2_ITS90 / (lambda * T));
  };
  const double reference = radiance(560);
  const WavelengthGrid grid{300, 1, 531};  // 300–830 nm at 1 nm
  std::vector<double> values(grid.count);
  for (std::size_t i = 0; i < grid.count; ++i) values[i] = 100 * (radiance(grid[i]) / reference);
  return Spectrum(fmt::format("planck:{}", T), grid.start_nm, grid.step_nm, std::move(values),
                  Interpolation::sprague);
}

std::vector<std::string> illuminant_names() {
  std::vector<std::string> names;
  for (const Tabulated& t : kTabulated) names.emplace_back(t.name);
  names.insert(names.begin() + 6, "E");
  return names;
}

Result<Illuminant> illuminant_by_name(std::string_view name) {
  const std::string n = detail::lower(name);
  for (const Tabulated& t : kTabulated) {
    if (!same_name(t.name, name)) continue;
    Illuminant ill{t.name, detail::builtin_spectrum(t.file, t.column, t.name, t.interpolation),
                   std::nullopt, t.daylight, false};
    if (t.nominal_CCT_K > 0) ill.defining_CCT_K = t.nominal_CCT_K * kNominalToActualCCT;
    return ill;
  }
  if (n == "e") {
    const WavelengthGrid grid{300, 1, 531};  // 300–830 nm at 1 nm
    return Illuminant{
        "E", Spectrum("E", grid.start_nm, grid.step_nm, std::vector<double>(grid.count, 100.0)),
        std::nullopt, false, false};
  }
  auto after = [&](std::string_view prefix) -> std::optional<std::string_view> {
    if (n.size() > prefix.size() && n.compare(0, prefix.size(), prefix) == 0)
      return std::string_view(name).substr(prefix.size());
    return std::nullopt;
  };
  for (std::string_view prefix : {"daylight:", "d:"}) {
    if (auto rest = after(prefix)) {
      Result<double> T = parse_temperature(*rest, name);
      if (!T) return T.error();
      Result<Spectrum> spd = daylight_spd(*T);
      if (!spd) return Error{fmt::format("'{}': {}", name, spd.error().message)};
      return Illuminant{std::string(name), std::move(spd).value(), *T, true, false};
    }
  }
  std::optional<std::string_view> planck_T;
  for (std::string_view prefix : {"planck:", "blackbody:"})
    if (!planck_T) planck_T = after(prefix);
  // "5000K": a number followed by K (so that a name such as "black" is not
  // taken for a temperature).
  const bool numeric = n.size() > 1 && (std::isdigit(static_cast<unsigned char>(n.front())) ||
                                        n.front() == '.' || n.front() == '-' || n.front() == '+');
  if (!planck_T && numeric && n.back() == 'k')
    planck_T = std::string_view(name).substr(0, n.size() - 1);
  if (planck_T) {
    Result<double> T = parse_temperature(*planck_T, name);
    if (!T) return T.error();
    Result<Spectrum> spd = planckian_spd(*T);
    if (!spd) return Error{fmt::format("'{}': {}", name, spd.error().message)};
    return Illuminant{std::string(name), std::move(spd).value(), *T, false, true};
  }
  return Error{fmt::format(
      "unknown illuminant '{}'; expected A, C, D50, D55, D65, D75, E, F1…F12, daylight:T, "
      "planck:T or TK (e.g. 5000K)",
      name)};
}

std::optional<xy> cie15_white_point(std::string_view name, int observer_degrees) {
  static const TextTable table = [] {
    Result<TextTable> t =
        parse_text_csv(detail::embedded_file("whitepoints.csv"), "whitepoints.csv");
    return t ? std::move(t).value() : TextTable{};
  }();
  const std::string deg = std::to_string(observer_degrees);
  for (const std::vector<std::string>& row : table.rows) {
    if (!same_name(row[0], name) || row[1] != deg) continue;
    const auto x = detail::parse_number(row[2]);
    const auto y = detail::parse_number(row[3]);
    if (x && y) return xy{*x, *y};
  }
  return std::nullopt;
}

}  // namespace colourconv
