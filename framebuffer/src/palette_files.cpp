#include "colourconv/fb/palette_files.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "io/atomic_file.hpp"

namespace colourconv::fb {
namespace {

constexpr std::string_view kValues = "(expected R G B [name], each 0-255)";

struct Line {
  std::size_t number = 0;  // 1-based
  std::string_view text;   // without the line end
};

std::vector<Line> split_lines(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::vector<Line> lines;
  std::size_t number = 1;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (line.ends_with('\r')) line.remove_suffix(1);
    lines.push_back({number++, line});
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

bool is_space(char c) {
  return c == ' ' || c == '\t';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (is_space(s.front()) || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (is_space(s.back()) || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::string where(std::string_view source, std::size_t line) {
  return std::string(source) + ":" + std::to_string(line) + ": ";
}

std::string quoted(std::string_view s) {
  constexpr std::size_t kShown = 40;
  std::string out(1, '\'');
  out.append(s.substr(0, kShown));
  if (s.size() > kShown) out.append("...");
  out.push_back('\'');
  return out;
}

// Reads a whole number 0–255 from the front of s; what was wrong if not.
Result<std::uint8_t> take_value(std::string_view& s, std::string_view source, const Line& line,
                                std::string_view expected) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  std::size_t digits = 0;
  while (digits < s.size() && std::isdigit(static_cast<unsigned char>(s[digits]))) ++digits;
  if (digits == 0 || (digits < s.size() && !is_space(s[digits])))
    return Error{where(source, line.number) + "malformed line " + quoted(trim(line.text)) + " " +
                 std::string(expected)};
  unsigned long value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + digits, value);
  (void)end;
  if (ec != std::errc{} || value > 255)
    return Error{where(source, line.number) + "value " + std::string(s.substr(0, digits)) +
                 " is above 255 " + std::string(expected)};
  s.remove_prefix(digits);
  return static_cast<std::uint8_t>(value);
}

Result<Rgba8> take_rgb(std::string_view& s, std::string_view source, const Line& line,
                       std::string_view expected) {
  std::uint8_t v[3];
  for (auto& c : v) {
    Result<std::uint8_t> r = take_value(s, source, line, expected);
    if (!r) return r.error();
    c = *r;
  }
  return Rgba8{v[0], v[1], v[2], 255};
}

Error too_many(std::string_view source, const Line& line) {
  return Error{where(source, line.number) + "more than 256 colours (a palette holds 1 to 256)"};
}

Error no_colours(std::string_view source, std::string_view expected) {
  return Error{std::string(source) + ": no colours (expected at least one " +
               std::string(expected) + " line)"};
}

Result<PaletteFile> finish(std::vector<Rgba8> colours, PaletteFile file) {
  Result<Palette> p = Palette::make(std::move(colours));
  if (!p) return p.error();
  file.palette = std::move(*p);
  return file;
}

Result<PaletteFile> parse_gimp(std::string_view text, std::string_view source) {
  const std::vector<Line> lines = split_lines(text);
  if (lines.empty() || trim(lines[0].text) != "GIMP Palette")
    return Error{where(source, 1) + "expected the header 'GIMP Palette', found " +
                 quoted(lines.empty() ? std::string_view{} : trim(lines[0].text))};
  PaletteFile file;
  std::vector<Rgba8> colours;
  bool any_name = false;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const Line& line = lines[i];
    const std::string_view t = trim(line.text);
    if (t.empty() || t.front() == '#') continue;
    if (colours.empty() && t.starts_with("Name:")) {
      file.name = std::string(trim(t.substr(5)));
      continue;
    }
    if (colours.empty() && t.starts_with("Columns:")) {
      const std::string_view n = trim(t.substr(8));
      std::size_t columns = 0;
      const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), columns);
      if (n.empty() || ec != std::errc{} || end != n.data() + n.size() || columns > 256)
        return Error{where(source, line.number) + "malformed line " + quoted(t) +
                     " (expected Columns: N, a whole number 0-256)"};
      file.columns = columns;
      continue;
    }
    if (colours.size() == Palette::kMaxEntries) return too_many(source, line);
    std::string_view rest = t;
    Result<Rgba8> c = take_rgb(rest, source, line, kValues);
    if (!c) return c.error();
    colours.push_back(*c);
    const std::string_view name = trim(rest);
    file.entry_names.emplace_back(name);
    any_name = any_name || !name.empty();
  }
  if (colours.empty()) return no_colours(source, "R G B");
  if (!any_name) file.entry_names.clear();
  return finish(std::move(colours), std::move(file));
}

Result<PaletteFile> parse_jasc(std::string_view text, std::string_view source) {
  const std::vector<Line> lines = split_lines(text);
  constexpr std::string_view kHeader =
      "(expected JASC-PAL, 0100, the number of colours, then R G B lines)";
  if (lines.empty() || trim(lines[0].text) != "JASC-PAL")
    return Error{where(source, 1) + "expected the header 'JASC-PAL', found " +
                 quoted(lines.empty() ? std::string_view{} : trim(lines[0].text))};
  if (lines.size() < 2 || trim(lines[1].text) != "0100")
    return Error{where(source, 2) + "expected the version '0100', found " +
                 quoted(lines.size() < 2 ? std::string_view{} : trim(lines[1].text)) + " " +
                 std::string(kHeader)};
  if (lines.size() < 3)
    return Error{where(source, 3) + "expected the number of colours " + std::string(kHeader)};
  const Line& count_line = lines[2];
  const std::string_view n = trim(count_line.text);
  std::size_t count = 0;
  const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), count);
  if (n.empty() || ec != std::errc{} || end != n.data() + n.size())
    return Error{where(source, 3) + "expected the number of colours, found " + quoted(n)};
  if (count == 0) return no_colours(source, "R G B");
  if (count > Palette::kMaxEntries)
    return Error{where(source, 3) + "the header says " + std::to_string(count) +
                 " colours; a palette holds 1 to 256"};
  constexpr std::string_view kJascValues = "(expected R G B, each 0-255)";
  std::vector<Rgba8> colours;
  for (std::size_t i = 3; i < lines.size(); ++i) {
    const Line& line = lines[i];
    const std::string_view t = trim(line.text);
    if (t.empty()) continue;
    if (colours.size() == count)
      return Error{where(source, line.number) + "more colours than the " + std::to_string(count) +
                   " the header (line 3) says"};
    std::string_view rest = t;
    Result<Rgba8> c = take_rgb(rest, source, line, kJascValues);
    if (!c) return c.error();
    if (!trim(rest).empty())
      return Error{where(source, line.number) + "malformed line " + quoted(t) + " " +
                   std::string(kJascValues)};
    colours.push_back(*c);
  }
  if (colours.size() != count)
    return Error{where(source, 3) + "the header says " + std::to_string(count) +
                 " colours, the file has " + std::to_string(colours.size())};
  return finish(std::move(colours), {});
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

Result<PaletteFile> parse_hex(std::string_view text, std::string_view source) {
  std::vector<Rgba8> colours;
  for (const Line& line : split_lines(text)) {
    const std::string_view t = trim(line.text);
    if (t.empty() || t.front() == ';') continue;
    std::string_view h = t;
    if (h.front() == '#') h.remove_prefix(1);
    bool ok = h.size() == 6 || h.size() == 8;
    std::uint8_t v[4] = {0, 0, 0, 255};
    for (std::size_t k = 0; ok && k < h.size(); k += 2) {
      const int hi = hex_digit(h[k]), lo = hex_digit(h[k + 1]);
      ok = hi >= 0 && lo >= 0;
      if (ok) v[k / 2] = static_cast<std::uint8_t>(16 * hi + lo);
    }
    if (!ok)
      return Error{where(source, line.number) + "malformed line " + quoted(t) +
                   " (expected rrggbb, #rrggbb or #rrggbbaa in hexadecimal)"};
    if (colours.size() == Palette::kMaxEntries) return too_many(source, line);
    colours.push_back({v[0], v[1], v[2], v[3]});
  }
  if (colours.empty()) return no_colours(source, "rrggbb");
  return finish(std::move(colours), {});
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

Result<bool> opaque(const Palette& p, std::string_view format) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i].a != 255)
      return Error{std::string(format) + " palettes hold no alpha: entry " + std::to_string(i) +
                   " has alpha " + std::to_string(p[i].a) +
                   " (write a hex list, .hex, to keep it)"};
  return true;
}

std::string rgb_line(const Rgba8& c, const char* format) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, c.r, c.g, c.b);
  return buffer;
}

}  // namespace

Result<PaletteFileFormat> palette_file_format(const std::filesystem::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".gpl") return PaletteFileFormat::GIMP;
  if (ext == ".pal") return PaletteFileFormat::JASC;
  if (ext == ".hex" || ext == ".txt") return PaletteFileFormat::Hex;
  return Error{path.string() + ": unknown palette file type '" + path.extension().string() +
               "' (expected .gpl for GIMP, .pal for JASC-PAL, .hex or .txt for a hex list)"};
}

Result<PaletteFile> parse_palette(std::string_view text, PaletteFileFormat format,
                                  std::string_view source) {
  switch (format) {
    case PaletteFileFormat::GIMP:
      return parse_gimp(text, source);
    case PaletteFileFormat::JASC:
      return parse_jasc(text, source);
    case PaletteFileFormat::Hex:
      break;
  }
  return parse_hex(text, source);
}

Result<std::string> format_palette(const PaletteFile& file, PaletteFileFormat format) {
  const Palette& p = file.palette;
  if (p.empty()) return Error{"a palette file needs at least one colour"};
  if (!file.entry_names.empty() && file.entry_names.size() != p.size())
    return Error{"the palette has " + std::to_string(p.size()) + " entries but " +
                 std::to_string(file.entry_names.size()) + " entry names"};
  std::string out;
  switch (format) {
    case PaletteFileFormat::GIMP: {
      Result<bool> ok = opaque(p, "GIMP");
      if (!ok) return ok.error();
      if (file.name.find_first_of("\r\n") != std::string::npos)
        return Error{"a GIMP palette name cannot hold a line break"};
      for (const std::string& name : file.entry_names)
        if (name.find_first_of("\r\n") != std::string::npos)
          return Error{"a GIMP colour name cannot hold a line break"};
      out = "GIMP Palette\n";
      if (!file.name.empty()) out += "Name: " + file.name + "\n";
      if (file.columns != 0) out += "Columns: " + std::to_string(file.columns) + "\n";
      out += "#\n";
      for (std::size_t i = 0; i < p.size(); ++i) {
        out += rgb_line(p[i], "%3u %3u %3u");
        if (!file.entry_names.empty() && !file.entry_names[i].empty())
          out += "\t" + file.entry_names[i];
        out += "\n";
      }
      return out;
    }
    case PaletteFileFormat::JASC: {
      Result<bool> ok = opaque(p, "JASC");
      if (!ok) return ok.error();
      out = "JASC-PAL\n0100\n" + std::to_string(p.size()) + "\n";
      for (const Rgba8& c : p.entries()) out += rgb_line(c, "%u %u %u") + "\n";
      return out;
    }
    case PaletteFileFormat::Hex:
      break;
  }
  for (const Rgba8& c : p.entries()) {
    char buffer[16];
    if (c.a == 255)
      std::snprintf(buffer, sizeof buffer, "%02x%02x%02x\n", c.r, c.g, c.b);
    else
      std::snprintf(buffer, sizeof buffer, "%02x%02x%02x%02x\n", c.r, c.g, c.b, c.a);
    out += buffer;
  }
  return out;
}

Result<PaletteFile> read_palette_file(const std::filesystem::path& path) {
  Result<PaletteFileFormat> format = palette_file_format(path);
  if (!format) return format.error();
  std::ifstream in(path, std::ios::binary);
  if (!in) return system_error(path.string() + ": cannot open the file for reading", errno);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = std::move(text).str();
  if (*format == PaletteFileFormat::JASC && s.starts_with("RIFF"))
    return Error{path.string() +
                 ": a RIFF (Microsoft) palette, not JASC-PAL text (expected JASC-PAL)"};
  return parse_palette(s, *format, path.string());
}

Result<bool> write_palette_file(const std::filesystem::path& path, const PaletteFile& file) {
  Result<PaletteFileFormat> format = palette_file_format(path);
  if (!format) return format.error();
  Result<std::string> text = format_palette(file, *format);
  if (!text) return text.error();
  // An exclusive temporary beside the target (io/atomic_file.hpp), never a
  // fixed name: "P.tmp" could be another user's file, or a symlink to one.
  Result<io_detail::TempFile> temporary = io_detail::TempFile::create(path);
  if (!temporary) return temporary.error();
  {
    std::ofstream out(temporary->path(), std::ios::binary);
    if (!out)
      return system_error(path.string() + ": cannot open a temporary file for writing", errno);
    out << *text;
    out.flush();
    if (!out) return system_error(path.string() + ": writing failed", errno);
  }
  if (Result<bool> committed = temporary->commit(); !committed) return committed.error();
  return true;
}

}  // namespace colourconv::fb
