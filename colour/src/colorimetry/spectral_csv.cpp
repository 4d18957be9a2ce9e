#include "colourconv/colorimetry/spectral_csv.hpp"

#include "colourconv/colorimetry/spectrum.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include <fmt/format.h>

namespace colourconv {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  size_t begin = 0;
  for (;;) {
    const size_t comma = line.find(',', begin);
    cells.push_back(
        trim(line.substr(begin, comma == std::string_view::npos ? line.npos : comma - begin)));
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return cells;
}

struct Line {
  size_t number;  // 1-based
  std::string_view text;
};

// Lines end at LF, CRLF or a lone CR (the classic Mac OS ending, which some
// instruments still write); a UTF-8 byte-order mark before the first line is
// not part of it.
std::vector<Line> content_lines(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::vector<Line> lines;
  size_t number = 0;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t end = text.find_first_of("\r\n", begin);
    const std::string_view raw =
        text.substr(begin, end == std::string_view::npos ? text.npos : end - begin);
    ++number;
    const std::string_view t = trim(raw);
    if (!t.empty() && t.front() != '#') lines.push_back({number, t});
    if (end == std::string_view::npos) break;
    begin = end + (text.compare(end, 2, "\r\n") == 0 ? 2 : 1);
  }
  return lines;
}

// Parses a plain decimal or exponent number; NaN and Inf are refused.
bool parse_finite(std::string_view cell, double& out, std::string& why) {
  if (cell.empty()) {
    why = "empty cell";
    return false;
  }
  if (cell.front() == '+') cell.remove_prefix(1);
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), out);
  if (ec != std::errc() || end != cell.data() + cell.size()) {
    why = fmt::format("'{}' is not a number", cell);
    return false;
  }
  if (!std::isfinite(out)) {
    why = fmt::format("'{}' is not a finite number", cell);
    return false;
  }
  return true;
}

Error at(std::string_view source, size_t line, size_t column, std::string_view what) {
  return Error{fmt::format("{}:{}:{}: {}", source, line, column, what)};
}

}  // namespace

Result<TextTable> parse_text_csv(std::string_view text, std::string_view source) {
  const std::vector<Line> lines = content_lines(text);
  if (lines.empty())
    return Error{fmt::format("{}: empty file; expected a header line and rows", source)};
  TextTable table;
  for (std::string_view c : split_cells(lines.front().text)) table.header.emplace_back(c);
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> row;
    for (std::string_view c : split_cells(lines[i].text)) row.emplace_back(c);
    if (row.size() != table.header.size())
      return at(
          source, lines[i].number, 1,
          fmt::format("{} cells; expected {} as in the header", row.size(), table.header.size()));
    table.rows.push_back(std::move(row));
  }
  return table;
}

Result<SpectralTable> parse_spectral_csv(std::string_view text, std::string_view source) {
  const std::vector<Line> lines = content_lines(text);
  if (lines.empty())
    return at(source, 1, 1,
              "empty file; expected a header 'wavelength_nm,NAME...' and rows of numbers");

  SpectralTable table;
  table.source = std::string(source);
  const std::vector<std::string_view> header = split_cells(lines.front().text);
  {
    double probe = 0;
    std::string why;
    if (parse_finite(header.front(), probe, why))
      return at(source, lines.front().number, 1,
                "missing header; expected a first line 'wavelength_nm,NAME...' naming the columns");
  }
  if (header.size() < 2)
    return at(source, lines.front().number, 1,
              "header names no value column; expected 'wavelength_nm,NAME...'");
  for (size_t c = 1; c < header.size(); ++c) {
    if (header[c].empty())
      return at(source, lines.front().number, c + 1,
                "empty column name in the header; expected a name for every column");
    table.names.emplace_back(header[c]);
  }
  table.columns.resize(table.names.size());
  if (lines.size() < 2)
    return at(source, lines.front().number, 1,
              "no data rows after the header; expected one row of numbers per wavelength");

  for (size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string_view> cells = split_cells(lines[i].text);
    if (cells.size() != header.size())
      return at(source, lines[i].number, 1,
                fmt::format("{} cells; expected {} as in the header", cells.size(), header.size()));
    for (size_t c = 0; c < cells.size(); ++c) {
      double v = 0;
      std::string why;
      if (!parse_finite(cells[c], v, why))
        return at(source, lines[i].number, c + 1,
                  fmt::format("{}; expected a finite decimal number", why));
      if (c == 0) {
        if (!(v >= kMinWavelength_nm && v <= kMaxWavelength_nm))
          return at(source, lines[i].number, 1,
                    fmt::format("wavelength {} nm; expected a wavelength in nm, {}–{}", cells[0],
                                kMinWavelength_nm, kMaxWavelength_nm));
        if (!table.wavelengths_nm.empty() && v <= table.wavelengths_nm.back())
          return at(source, lines[i].number, 1,
                    fmt::format("wavelength {} nm {} the previous row's {} nm; expected strictly "
                                "increasing wavelengths",
                                cells[0], v == table.wavelengths_nm.back() ? "repeats" : "is below",
                                table.wavelengths_nm.back()));
        table.wavelengths_nm.push_back(v);
      } else {
        table.columns[c - 1].push_back(v);
      }
    }
  }
  return table;
}

Result<SpectralTable> load_spectral_csv(const std::string& path) {
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    return parse_spectral_csv(text, "<stdin>");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return system_error(path + ": cannot open file for reading", errno);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return system_error(path + ": read error", errno);
  return parse_spectral_csv(buffer.str(), path);
}

}  // namespace colourconv
