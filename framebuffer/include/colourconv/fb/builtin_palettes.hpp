// Built-in palettes: the colour look-up tables of the IBM PC display
// adapters, the web-safe cube, evenly spaced greys and black/white.
//
// clang-format off
// | name   | entries | what it is                                                           |
// | cga    | 16  | IBM CGA, RGBI: index bits I R G B, each channel 0xAA·C + 0x55·I;     |
// |        |     | entry 6 brown, its green 0x55 instead of 0xAA                        |
// | ega    | 64  | IBM EGA: index bits r g b R G B, each channel 0xAA·C + 0x55·c        |
// | vga16  | 16  | VGA 16-colour modes: the default attribute registers pick EGA        |
// |        |     | colours 0–5, 20, 7, 56–63                                            |
// | vga256 | 256 | VGA mode 13h default DAC: vga16, 16 greys, 9 runs of 24 hues, 8 black |
// | web    | 216 | web-safe cube: levels 0x00, 0x33, …, 0xFF; index 36·r + 6·g + b      |
// | grey:N | N   | N greys, 2 ≤ N ≤ 256: level i = round(255·i / (N − 1))               |
// | mono   | 2   | black, white                                                         |
// clang-format on
//
// Sources:
// - CGA: IBM's RGBI signal with the 5153/5154 monitors' brown (Wikipedia,
//   "Color Graphics Adapter": the IBM 5154 "amounts to halving the green
//   signal's amplitude" for colour 6), which is also what the VGA BIOS
//   loads into the DAC for CGA modes: 6-bit DAC values (0x2A, 0x15, 0x00) for
//   entry 6 in SeaBIOS vgasrc/stdvgamodes.c (palette1, from the LGPL VGABios)
//   and DOSBox src/ints/int10_modes.cpp (cga_palette).
// - EGA: the 6-bit rgbRGB colour number (Wikipedia, "Enhanced Graphics
//   Adapter"); the same table is SeaBIOS's palette2 (0x15 for the 1/3 bits,
//   0x2A for the 2/3 bits).
// - vga16: SeaBIOS's actl_10 / actl_01 attribute-controller defaults
//   (0x00–0x05, 0x14, 0x07, 0x38–0x3F) applied to the EGA table; it gives
//   the same 16 colours as cga (a test checks it).
// - vga256: the 6-bit DAC table the BIOS loads for mode 13h, SeaBIOS's
//   palette3 (LGPL VGABios) and DOSBox's vga_palette (248 entries; the rest
//   are left black), which agree value for value. It is held here as its
//   structure: the 16 grey levels and, for each run of 24 hues, its low,
//   three intermediate and high levels, every run taking the same hue order
//   (blue → magenta → red → yellow → green → cyan).
// The adapters' DACs have 6 bits per channel; they are widened to 8 bits by
// the library's rule (sample_rules.hpp, bit replication: 0x15 → 0x55,
// 0x2A → 0xAA, 0x3F → 0xFF), so cga, ega and vga16 land on the 0x55 steps.
//
// Example: builtin_palette("CGA") has entry 6 = (0xAA, 0x55, 0x00) and
// entry 14 = (0xFF, 0xFF, 0x55); builtin_palette("grey:3") is 0, 128, 255.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "colourconv/fb/palette.hpp"
#include "colourconv/result.hpp"

namespace colourconv::fb {

struct BuiltinPaletteInfo {
  std::string_view name;  // as builtin_palette() takes it ("grey:N" stands for grey:2 … grey:256)
  std::size_t entries;    // 0 for grey:N (N entries)
  std::string_view description;
};

// Every built-in palette, in the order of the table above.
std::span<const BuiltinPaletteInfo> builtin_palettes() noexcept;
std::vector<std::string> builtin_palette_names();

// A palette by name, case-insensitive ("gray:N" is accepted for grey:N).
// The error lists the names.
Result<Palette> builtin_palette(std::string_view name);

}  // namespace colourconv::fb
