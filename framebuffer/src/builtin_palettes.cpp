#include "colourconv/fb/builtin_palettes.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cstdint>

#include "colourconv/fb/sample_rules.hpp"

namespace colourconv::fb {
namespace {

constexpr std::array<BuiltinPaletteInfo, 7> kPalettes{{
    {"cga", 16, "IBM CGA 16 colours (RGBI, entry 6 brown)"},
    {"ega", 64, "IBM EGA 64 colours (rgbRGB, 2 bits a channel)"},
    {"vga16", 16, "VGA default 16-colour palette"},
    {"vga256", 256, "VGA mode 13h default palette"},
    {"web", 216, "web-safe 6x6x6 cube"},
    {"grey:N", 0, "N evenly spaced greys, 2 to 256"},
    {"mono", 2, "black and white"},
}};

std::uint8_t dac6_to_8(unsigned v) {
  return static_cast<std::uint8_t>(rescale_code(v, 6, 8));
}
Rgba8 dac6(unsigned r, unsigned g, unsigned b) {
  return {dac6_to_8(r), dac6_to_8(g), dac6_to_8(b), 255};
}

std::vector<Rgba8> cga() {
  std::vector<Rgba8> p;
  for (unsigned i = 0; i < 16; ++i) {
    const unsigned intensity = (i >> 3) & 1;
    const auto channel = [&](unsigned bit) { return 0x2Au * ((i >> bit) & 1) + 0x15u * intensity; };
    // Entry 6 (dark yellow) has its green halved to make brown.
    const unsigned green = i == 6 ? 0x15u : channel(1);
    p.push_back(dac6(channel(2), green, channel(0)));
  }
  return p;
}

std::vector<Rgba8> ega() {
  std::vector<Rgba8> p;
  for (unsigned i = 0; i < 64; ++i) {
    // Bits 5–0: r g b R G B, the upper case bits worth 2/3, the lower 1/3.
    const auto channel = [&](unsigned high_bit, unsigned low_bit) {
      return 0x2Au * ((i >> high_bit) & 1) + 0x15u * ((i >> low_bit) & 1);
    };
    p.push_back(dac6(channel(2, 5), channel(1, 4), channel(0, 3)));
  }
  return p;
}

std::vector<Rgba8> vga16() {
  // The default attribute-controller palette registers 0–15.
  constexpr std::array<unsigned, 16> kAttribute{0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x14, 0x07,
                                                0x38, 0x39, 0x3A, 0x3B, 0x3C, 0x3D, 0x3E, 0x3F};
  const std::vector<Rgba8> e = ega();
  std::vector<Rgba8> p;
  for (unsigned a : kAttribute) p.push_back(e[a]);
  return p;
}

std::vector<Rgba8> vga256() {
  // 6-bit DAC levels of the mode 13h table (SeaBIOS palette3, DOSBox vga_palette).
  constexpr std::array<unsigned, 16> kGreys{0x00, 0x05, 0x08, 0x0B, 0x0E, 0x11, 0x14, 0x18,
                                            0x1C, 0x20, 0x24, 0x28, 0x2D, 0x32, 0x38, 0x3F};
  // Each run: low, three intermediate, high; three intensities (high 0x3F,
  // 0x1C, 0x10) × three saturations (low level 0, then higher).
  constexpr std::array<std::array<unsigned, 5>, 9> kRuns{{
      {0x00, 0x10, 0x1F, 0x2F, 0x3F},
      {0x1F, 0x27, 0x2F, 0x37, 0x3F},
      {0x2D, 0x31, 0x36, 0x3A, 0x3F},
      {0x00, 0x07, 0x0E, 0x15, 0x1C},
      {0x0E, 0x11, 0x15, 0x18, 0x1C},
      {0x14, 0x16, 0x18, 0x1A, 0x1C},
      {0x00, 0x04, 0x08, 0x0C, 0x10},
      {0x08, 0x0A, 0x0C, 0x0E, 0x10},
      {0x0B, 0x0C, 0x0D, 0x0F, 0x10},
  }};
  std::vector<Rgba8> p = vga16();
  for (unsigned g : kGreys) p.push_back(dac6(g, g, g));
  for (const auto& run : kRuns) {
    const unsigned lo = run[0], hi = run[4];
    // Six legs of four steps around the hue circle, starting at blue:
    // R rises, B falls, G rises, R falls, B rises, G falls.
    for (unsigned leg = 0; leg < 6; ++leg)
      for (unsigned t = 0; t < 4; ++t) {
        const unsigned up = run[t], down = run[4 - t];
        switch (leg) {
          case 0:
            p.push_back(dac6(up, lo, hi));
            break;
          case 1:
            p.push_back(dac6(hi, lo, down));
            break;
          case 2:
            p.push_back(dac6(hi, up, lo));
            break;
          case 3:
            p.push_back(dac6(down, hi, lo));
            break;
          case 4:
            p.push_back(dac6(lo, hi, up));
            break;
          default:
            p.push_back(dac6(lo, down, hi));
            break;
        }
      }
  }
  while (p.size() < 256) p.push_back(dac6(0, 0, 0));
  return p;
}

std::vector<Rgba8> web() {
  std::vector<Rgba8> p;
  for (unsigned r = 0; r < 6; ++r)
    for (unsigned g = 0; g < 6; ++g)
      for (unsigned b = 0; b < 6; ++b)
        p.push_back({static_cast<std::uint8_t>(0x33 * r), static_cast<std::uint8_t>(0x33 * g),
                     static_cast<std::uint8_t>(0x33 * b), 255});
  return p;
}

std::vector<Rgba8> greys(unsigned n) {
  std::vector<Rgba8> p;
  for (unsigned i = 0; i < n; ++i) {
    // round(255 i / (n − 1)) in integers; the halves round up.
    const auto v = static_cast<std::uint8_t>((2 * 255 * i + (n - 1)) / (2 * (n - 1)));
    p.push_back({v, v, v, 255});
  }
  return p;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string names_list() {
  std::string out;
  for (const BuiltinPaletteInfo& p : kPalettes) {
    if (!out.empty()) out += ", ";
    out += p.name;
  }
  return out;
}

}  // namespace

std::span<const BuiltinPaletteInfo> builtin_palettes() noexcept {
  return kPalettes;
}

std::vector<std::string> builtin_palette_names() {
  std::vector<std::string> out;
  for (const BuiltinPaletteInfo& p : kPalettes) out.emplace_back(p.name);
  return out;
}

Result<Palette> builtin_palette(std::string_view name) {
  const std::string n = lower(name);
  std::vector<Rgba8> entries;
  if (n == "cga") {
    entries = cga();
  } else if (n == "ega") {
    entries = ega();
  } else if (n == "vga16") {
    entries = vga16();
  } else if (n == "vga256") {
    entries = vga256();
  } else if (n == "web") {
    entries = web();
  } else if (n == "mono") {
    entries = greys(2);
  } else if (n.starts_with("grey:") || n.starts_with("gray:")) {
    const std::string_view digits = std::string_view(n).substr(5);
    unsigned levels = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), levels);
    if (digits.empty() || ec != std::errc{} || end != digits.data() + digits.size() || levels < 2 ||
        levels > 256)
      return Error{"palette '" + std::string(name) +
                   "': expected grey:N with N a whole number from 2 to 256"};
    entries = greys(levels);
  } else {
    return Error{"unknown palette '" + std::string(name) + "': expected one of " + names_list()};
  }
  return Palette::make(std::move(entries));
}

}  // namespace colourconv::fb
