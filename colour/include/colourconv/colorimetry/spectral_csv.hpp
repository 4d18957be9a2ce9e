// Reading spectral tables from CSV text.
//
// The form is the one of data/: a header line `wavelength_nm,<name>,...`
// (the first column may have any name), then one row per wavelength with a
// value for every column. Wavelengths are in nm and strictly increasing; they
// need not be evenly spaced. Blank lines and lines starting with '#' are
// skipped; LF, CRLF and lone CR line endings, a UTF-8 byte-order mark and
// spaces around cells are accepted. A first line of numbers is refused as a
// missing header, not taken for one.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "colourconv/result.hpp"

namespace colourconv {

struct SpectralTable {
  std::string source;                        // file name (or "<stdin>"), for messages
  std::vector<std::string> names;            // one per value column
  std::vector<double> wavelengths_nm;        // strictly increasing
  std::vector<std::vector<double>> columns;  // columns[c][row]
};

// Parses CSV text. `source` names the text in error messages, which have the
// form "SOURCE:LINE:COLUMN: what was wrong; expected ..." — LINE counted from
// 1 in the text, COLUMN the 1-based cell (an empty text is at 1:1).
Result<SpectralTable> parse_spectral_csv(std::string_view text, std::string_view source);

// Reads and parses a file; "-" reads standard input.
Result<SpectralTable> load_spectral_csv(const std::string& path);

// A generic table (header + text cells) for the non-spectral data files such
// as whitepoints.csv.
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
Result<TextTable> parse_text_csv(std::string_view text, std::string_view source);

}  // namespace colourconv
