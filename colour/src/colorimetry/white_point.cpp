#include "colourconv/colorimetry/white_point.hpp"

#include <optional>

#include <fmt/format.h>

#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/tristimulus.hpp"
#include "colourconv/name_table.hpp"
#include "detail/text.hpp"

namespace colourconv {

namespace {

// x,y, or a white tabulated for the observer of `field_degrees` (0: none):
// nullopt when the name must be integrated from its illuminant's spectrum.
Result<std::optional<xy>> given_or_tabulated(std::string_view name, int field_degrees) {
  if (const std::size_t comma = name.find(','); comma != std::string_view::npos) {
    const auto x = detail::parse_number(name.substr(0, comma));
    const auto y = detail::parse_number(name.substr(comma + 1));
    if (!x || !y || !(*x >= 0 && *y > 0 && *x + *y <= 1))
      return Error{
          fmt::format("white '{}' is not a chromaticity; expected x,y with 0 <= x, 0 < y "
                      "and x + y <= 1",
                      name)};
    return std::optional<xy>(xy{*x, *y});
  }
  if (field_degrees == 2 && same_name(name, "d65")) return std::optional<xy>(kD65_RGB);
  if (field_degrees == 2 && same_name(name, "d50")) return std::optional<xy>(kD50_RGB);
  if (field_degrees != 0)
    if (auto w = cie15_white_point(name, field_degrees)) return std::optional<xy>(*w);
  return std::optional<xy>();
}

Result<xy> integrated(std::string_view name, const Observer& observer) {
  Result<Illuminant> illuminant = illuminant_by_name(name);
  if (!illuminant)
    return Error{fmt::format("{}; or give the white as x,y", illuminant.error().message)};
  Result<XYZ> white = illuminant_white_XYZ(illuminant->spd, observer);
  if (!white) return white.error();
  return XYZ_to_xy(*white, {});
}

}  // namespace

Result<xy> white_point_by_name(std::string_view name, const Observer& observer) {
  Result<std::optional<xy>> w = given_or_tabulated(name, observer.field_degrees);
  if (!w) return w.error();
  if (*w) return **w;
  return integrated(name, observer);
}

Result<xy> white_point_by_name(std::string_view name, int field_degrees) {
  if (field_degrees != 2 && field_degrees != 10)
    return Error{fmt::format("no built-in observer of {}°; expected 2 or 10", field_degrees)};
  Result<std::optional<xy>> w = given_or_tabulated(name, field_degrees);
  if (!w) return w.error();
  if (*w) return **w;
  return integrated(name, field_degrees == 2 ? cie1931_2deg() : cie1964_10deg());
}

}  // namespace colourconv
