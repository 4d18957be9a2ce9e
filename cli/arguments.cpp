#include "arguments.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/spectral_csv.hpp"
#include "colourconv/colorimetry/tristimulus.hpp"
#include "colourconv/colorimetry/white_point.hpp"
#include "colourconv/fb/io/image_file.hpp"
#include "command.hpp"

namespace colourconv::cli {

std::vector<double> parse_numbers(std::string_view text, std::size_t count, std::string_view what) {
  std::vector<double> values;
  std::size_t i = 0;
  auto separator = [](char c) { return c == ',' || c == ' ' || c == '\t'; };
  while (i < text.size()) {
    while (i < text.size() && separator(text[i])) ++i;
    if (i >= text.size()) break;
    std::size_t j = i;
    while (j < text.size() && !separator(text[j])) ++j;
    std::string_view token = text.substr(i, j - i);
    if (token.front() == '+') token.remove_prefix(1);
    double v = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || end != token.data() + token.size() || token.empty())
      throw InputError(
          fmt::format("{} '{}': '{}' is not a number; expected {} numbers separated "
                      "by commas",
                      what, text, text.substr(i, j - i), count));
    if (!std::isfinite(v))
      throw InputError(fmt::format("{} '{}': '{}' is not finite; expected finite numbers", what,
                                   text, text.substr(i, j - i)));
    values.push_back(v);
    i = j;
  }
  if (values.size() != count)
    throw InputError(
        fmt::format("{} '{}': {} numbers; expected {}", what, text, values.size(), count));
  return values;
}

xy parse_xy(std::string_view text, std::string_view what) {
  const std::vector<double> v = parse_numbers(text, 2, what);
  if (!(v[0] >= 0 && v[1] > 0 && v[0] + v[1] <= 1))
    throw InputError(
        fmt::format("{} '{}' is not a chromaticity; expected x,y with 0 <= x, 0 < y "
                    "and x + y <= 1",
                    what, text));
  return {v[0], v[1]};
}

const Observer& parse_observer(std::string_view name, Observer& storage) {
  if (!names_a_file(name)) return *take(observer_by_name(name));
  storage = take(observer_from_table(take(load_spectral_csv(std::string(name)))));
  return storage;
}

Illuminant parse_illuminant(std::string_view name) {
  if (!names_a_file(name)) return take(illuminant_by_name(name));
  const SpectralTable table = take(load_spectral_csv(std::string(name)));
  Spectrum spd =
      take(Spectrum::from_samples(table.source, table.wavelengths_nm, table.columns.front()),
           table.source);
  return Illuminant{table.source, std::move(spd), std::nullopt, false, false};
}

std::string observer_key(const Observer& observer) {
  switch (observer.field_degrees) {
    case 2:
      return "1931";
    case 10:
      return "1964";
    default:
      return observer.name;
  }
}

xy resolve_white(std::string_view text, const Observer& observer) {
  Result<xy> white = white_point_by_name(text, observer);
  if (!white) throw InputError("--white: " + white.error().message);
  return *white;
}

WhiteObserver parse_white_observer(std::string_view name) {
  if (!names_a_file(name)) return {take(builtin_observer_degrees(name)), std::nullopt};
  Observer table;
  parse_observer(name, table);
  return {0, std::move(table)};
}

xy resolve_white(std::string_view text, const WhiteObserver& observer) {
  Result<xy> white = observer.table ? white_point_by_name(text, *observer.table)
                                    : white_point_by_name(text, observer.builtin_degrees);
  if (!white) throw InputError("--white: " + white.error().message);
  return *white;
}

CLI::Validator whole_number_at_least(unsigned long long minimum) {
  return CLI::Validator(
      [minimum](std::string& text) -> std::string {
        // Unsigned, so that a seed may take all 64 bits; a sign is refused.
        unsigned long long value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (error == std::errc() && stop == end &&
            value >= static_cast<unsigned long long>(minimum))
          return {};
        return fmt::format("expected a whole number of at least {}, not '{}'", minimum, text);
      },
      fmt::format("N ≥ {}", minimum));
}

void refuse_overwriting_an_input(const std::vector<std::string>& inputs, const std::string& out,
                                 bool in_place) {
  if (in_place) return;
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (std::filesystem::equivalent(in, out, ec) && !ec)
      throw InputError(
          fmt::format("{} is the input {}: writing it would replace the input; give "
                      "another name, or --in-place to replace it",
                      out, in));
  }
}

void refuse_overflowing_colour(std::string_view what, std::string_view space) {
  throw InputError(fmt::format(
      "{}: its {} is not finite (a value overflows); expected values of a size the conversion "
      "can carry",
      what, space));
}

void add_max_pixels_option(CLI::App& app, std::uint64_t& max_pixels) {
  app.add_option("--max-pixels", max_pixels,
                 fmt::format("Refuse an input image of more pixels than N, before reading its "
                             "pixels (default {} = 16384², 1 GiB as 8-bit RGBA)",
                             fb::ReadLimits::kDefaultMaxPixels))
      ->check(whole_number_at_least(1))
      ->option_text("N");
}

}  // namespace colourconv::cli
