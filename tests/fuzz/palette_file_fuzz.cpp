// Palette files (palette_files.hpp): the first byte picks the format (GIMP
// .gpl, JASC-PAL, hex list), the rest is the file's text. A palette read is
// written back in its own format and read again: the same colours.
#include <cstddef>
#include <cstdint>

#include "colourconv/fb/palette_files.hpp"
#include "fuzz_check.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace colourconv;
  using fb::PaletteFileFormat;
  fuzz::Input in(data, size);
  const PaletteFileFormat format = static_cast<PaletteFileFormat>(in.byte() % 3);
  Result<fb::PaletteFile> file = fb::parse_palette(in.rest_text(), format, "fuzz");
  if (!file) {
    fuzz::check_one_line(file.error());
    return 0;
  }
  Result<std::string> text = fb::format_palette(*file, format);
  if (!text) {
    fuzz::check_one_line(text.error());
    return 0;
  }
  Result<fb::PaletteFile> again = fb::parse_palette(*text, format, "fuzz (written)");
  fuzz::check(again.ok(), "a written palette reads back");
  fuzz::check(again->palette == file->palette, "a written palette reads back the same");
  return 0;
}
