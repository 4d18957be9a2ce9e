#include "colourconv/colorimetry/observer.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "colourconv/name_table.hpp"
#include "detail/builtin_tables.hpp"
#include "detail/text.hpp"

namespace colourconv {
namespace {

Observer make_builtin(const char* file, const char* name, int degrees, const char* suffix) {
  using detail::builtin_spectrum;
  const std::string s(suffix);
  // The tables are at 1 nm, so interpolation only matters off the 1 nm grid.
  return Observer{name, degrees,
                  builtin_spectrum(file, "x_bar" + s, "x_bar" + s, Interpolation::sprague),
                  builtin_spectrum(file, "y_bar" + s, "y_bar" + s, Interpolation::sprague),
                  builtin_spectrum(file, "z_bar" + s, "z_bar" + s, Interpolation::sprague)};
}

}  // namespace

const Observer& cie1931_2deg() {
  static const Observer observer = make_builtin("cie1931_2deg_xyz.csv", "CIE 1931 2°", 2, "");
  return observer;
}

const Observer& cie1964_10deg() {
  static const Observer observer = make_builtin("cie1964_10deg_xyz.csv", "CIE 1964 10°", 10, "_10");
  return observer;
}

Result<int> builtin_observer_degrees(std::string_view name) {
  const auto any_of = [&](std::initializer_list<std::string_view> names) {
    return std::any_of(names.begin(), names.end(),
                       [&](std::string_view n) { return same_name(name, n); });
  };
  if (any_of({"1931", "2", "cie1931", "cie1931-2"})) return 2;
  if (any_of({"1964", "10", "cie1964", "cie1964-10"})) return 10;
  return Error{fmt::format("unknown observer '{}'; expected 1931 (or 2) or 1964 (or 10)", name)};
}

Result<const Observer*> observer_by_name(std::string_view name) {
  const Result<int> degrees = builtin_observer_degrees(name);
  if (!degrees) return degrees.error();
  return *degrees == 2 ? &cie1931_2deg() : &cie1964_10deg();
}

Result<Observer> observer_from_table(const SpectralTable& table) {
  if (table.names.size() != 3)
    return Error{fmt::format("{}: {} value columns; an observer table needs three (x̄, ȳ, z̄)",
                             table.source, table.names.size())};
  Observer o;
  o.name = table.source;
  o.field_degrees = 0;
  Spectrum* out[3] = {&o.x_bar, &o.y_bar, &o.z_bar};
  for (std::size_t c = 0; c < 3; ++c) {
    Result<Spectrum> s =
        Spectrum::from_samples(table.names[c], table.wavelengths_nm, table.columns[c]);
    if (!s) return s.error();
    *out[c] = std::move(s).value();
  }
  return o;
}

}  // namespace colourconv
