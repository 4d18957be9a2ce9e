// Palette files: GIMP (.gpl), JASC / Paint Shop Pro (.pal) and hex lists
// (.hex, .txt), read and written.
//
// GIMP Palette (.gpl), as GIMP writes it:
//     GIMP Palette
//     Name: Ocean            (optional)
//     Columns: 8             (optional)
//     # a comment
//       0   0 255	Blue      ("R G B", then an optional name)
// JASC-PAL (.pal):
//     JASC-PAL
//     0100                   (the version)
//     16                     (the number of colours)
//     0 0 255                ("R G B", as many lines as the count says)
// Hex list (.hex, .txt), one colour a line: rrggbb or #rrggbb, or with
// alpha rrggbbaa / #rrggbbaa (CSS order; not Paint.NET's AARRGGBB); blank
// lines and lines starting with ';' are skipped.
//
// All three: values are whole numbers 0–255 separated by spaces or tabs,
// lines end in LF or CR LF, a UTF-8 byte-order mark is skipped, and a file
// holds 1 to 256 colours. GIMP and JASC files carry no alpha (entries read
// are opaque); writing a palette with a translucent entry to them is an
// error that names the entry, rather than a silent loss.
//
// Errors are one line, "FILE:LINE: what was found and what was expected"
// (or "FILE: …" for the file as a whole), e.g.
//     ocean.gpl:4: value 300 is above 255 (expected R G B [name], each 0-255)
//     ocean.pal:3: the header says 16 colours, the file has 15
// Writing goes to a temporary file beside the target, then renames it, so
// no partial file is left behind.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "colourconv/fb/palette.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

enum class PaletteFileFormat : std::uint8_t { GIMP, JASC, Hex };

// A palette with what the files say beside the colours.
struct PaletteFile {
  Palette palette;
  std::string name;                      // GIMP "Name:"; empty if none
  std::size_t columns = 0;               // GIMP "Columns:"; 0 if none
  std::vector<std::string> entry_names;  // GIMP names; empty, or one per entry ("" for none)
};

// By the extension, case-insensitive: .gpl, .pal, .hex or .txt.
Result<PaletteFileFormat> palette_file_format(const std::filesystem::path& path);

// `source` names the text in errors (a file name).
Result<PaletteFile> parse_palette(std::string_view text, PaletteFileFormat format,
                                  std::string_view source = "<palette>");
Result<std::string> format_palette(const PaletteFile& file, PaletteFileFormat format);

Result<PaletteFile> read_palette_file(const std::filesystem::path& path);
Result<bool> write_palette_file(const std::filesystem::path& path, const PaletteFile& file);

}  // namespace colourconv::fb
