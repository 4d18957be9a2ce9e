// Parsing of the values the commands share: chromaticities, whites,
// observers, number lists.
#pragma once

#include <cctype>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "colourconv/colorimetry/chromaticity.hpp"
#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/observer.hpp"

namespace colourconv::cli {

// "a,b,c" (commas and/or spaces) as exactly `count` finite numbers; `what`
// names the argument in the error.
std::vector<double> parse_numbers(std::string_view text, std::size_t count, std::string_view what);

// "x,y" with 0 ≤ x, 0 < y and x + y ≤ 1.
xy parse_xy(std::string_view text, std::string_view what);

// A built-in observer by name, or a user's table: a CSV file (name ending
// in .csv) with the columns wavelength_nm,x_bar,y_bar,z_bar, loaded into
// `storage`, which must outlive the returned reference.
const Observer& parse_observer(std::string_view name, Observer& storage);

// A built-in illuminant by name, or the first value column of a CSV file.
Illuminant parse_illuminant(std::string_view name);

// A whole number of at least `minimum`, for the options held in unsigned
// types (whose parse would wrap "-16" round to 2⁶⁴ − 16) and counts that
// have no 0: "expected a whole number of at least 1, not '-5'".
CLI::Validator whole_number_at_least(unsigned long long minimum);

// OUT naming one of the inputs (the same file, by any name or hard link):
// refused unless `in_place` (--in-place), so that a slip of the keyboard
// does not replace an original. With --in-place it is safe: the output is
// written beside and renamed over the input only once it is complete.
void refuse_overwriting_an_input(const std::vector<std::string>& inputs, const std::string& out,
                                 bool in_place);

// A colour whose conversion gives no finite result (ConvertedColour::
// undefined): "WHAT: its SPACE is not finite (a value overflows); …".
[[noreturn]] void refuse_overflowing_colour(std::string_view what, std::string_view space);

// --max-pixels N for a command that reads image files: a file whose header
// claims more pixels is refused before anything is allocated for it.
void add_max_pixels_option(CLI::App& app, std::uint64_t& max_pixels);

inline bool names_a_file(std::string_view name) {
  if (name.size() <= 4) return false;
  std::string ext(name.substr(name.size() - 4));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".csv";
}
// "1931" or "1964" (or the observer's own name for a user's table).
std::string observer_key(const Observer& observer);

// A white given as `x,y` or a name: colorimetry/white_point.hpp.
xy resolve_white(std::string_view text, const Observer& observer);

// An --observer that only a white needs: a built-in observer's field size,
// whose tables are loaded only if the white is integrated from a spectrum
// (not for x,y or a tabulated white such as D65), or a user's table, loaded
// at once so that a bad file is reported as parse_observer reports it.
struct WhiteObserver {
  int builtin_degrees = 2;  // 2 or 10, when there is no table
  std::optional<Observer> table;
};
WhiteObserver parse_white_observer(std::string_view name);
xy resolve_white(std::string_view text, const WhiteObserver& observer);

}  // namespace colourconv::cli
