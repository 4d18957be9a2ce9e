#include "colourconv/fb/builtin_palettes.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "colourconv/fb/sample_rules.hpp"

namespace colourconv::fb {
namespace {

Palette named(std::string_view name) {
  Result<Palette> p = builtin_palette(name);
  EXPECT_TRUE(p) << (p ? "" : p.error().message);
  return p ? *p : Palette{};
}

Rgba8 rgb(unsigned hex) {
  return {static_cast<std::uint8_t>(hex >> 16), static_cast<std::uint8_t>(hex >> 8),
          static_cast<std::uint8_t>(hex), 255};
}

// A 6-bit DAC colour as the VGA BIOS tables give it, widened by the library's rule.
Rgba8 dac6(unsigned r, unsigned g, unsigned b) {
  return {static_cast<std::uint8_t>(rescale_code(r, 6, 8)),
          static_cast<std::uint8_t>(rescale_code(g, 6, 8)),
          static_cast<std::uint8_t>(rescale_code(b, 6, 8)), 255};
}

// Header example; the CGA colours as Wikipedia's "Color Graphics Adapter"
// table gives them (#0000AA blue, #AA5500 brown, #555555 dark grey, …).
TEST(BuiltinPalettes, CgaIsRgbiWithTheBrownOfEntry6) {
  const Palette p = named("CGA");
  ASSERT_EQ(p.size(), 16u);
  EXPECT_EQ(p[0], rgb(0x000000));
  EXPECT_EQ(p[1], rgb(0x0000AA));
  EXPECT_EQ(p[4], rgb(0xAA0000));
  EXPECT_EQ(p[6], rgb(0xAA5500));
  EXPECT_EQ(p[7], rgb(0xAAAAAA));
  EXPECT_EQ(p[8], rgb(0x555555));
  EXPECT_EQ(p[9], rgb(0x5555FF));
  EXPECT_EQ(p[14], rgb(0xFFFF55));
  EXPECT_EQ(p[15], rgb(0xFFFFFF));
  for (unsigned i = 0; i < 16; ++i) {
    if (i == 6) continue;
    const unsigned intensity = (i >> 3) & 1;
    const auto channel = [&](unsigned bit) {
      return static_cast<std::uint8_t>(0xAA * ((i >> bit) & 1) + 0x55 * intensity);
    };
    EXPECT_EQ(p[i], (Rgba8{channel(2), channel(1), channel(0), 255})) << "entry " << i;
  }
}

TEST(BuiltinPalettes, EgaIsEveryTwoBitColourInRgbRGBOrder) {
  const Palette p = named("ega");
  ASSERT_EQ(p.size(), 64u);
  std::set<std::uint32_t> distinct;
  for (unsigned i = 0; i < 64; ++i) {
    const auto level = [&](unsigned primary, unsigned secondary) {
      return static_cast<std::uint8_t>(0xAA * ((i >> primary) & 1) + 0x55 * ((i >> secondary) & 1));
    };
    EXPECT_EQ(p[i], (Rgba8{level(2, 5), level(1, 4), level(0, 3), 255})) << "entry " << i;
    distinct.insert(p[i].r << 16 | p[i].g << 8 | p[i].b);
  }
  EXPECT_EQ(distinct.size(), 64u);
  EXPECT_EQ(p[20], rgb(0xAA5500));  // brown is an EGA colour: g + R
  EXPECT_EQ(p[56], rgb(0x555555));
  EXPECT_EQ(p[63], rgb(0xFFFFFF));
}

// The VGA's 16-colour modes reach the CGA colours through the EGA table.
TEST(BuiltinPalettes, Vga16IsTheCgaColours) {
  EXPECT_EQ(named("vga16"), named("cga"));
}

// Spot values of the mode 13h DAC table (6-bit) from SeaBIOS
// vgasrc/stdvgamodes.c palette3 and DOSBox src/ints/int10_modes.cpp vga_palette.
TEST(BuiltinPalettes, Vga256IsTheMode13hDefaultDac) {
  const Palette p = named("vga256");
  ASSERT_EQ(p.size(), 256u);
  const Palette v16 = named("vga16");
  for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(p[i], v16[i]) << "entry " << i;
  EXPECT_EQ(p[16], dac6(0x00, 0x00, 0x00));
  EXPECT_EQ(p[17], dac6(0x05, 0x05, 0x05));
  EXPECT_EQ(p[19], dac6(0x0B, 0x0B, 0x0B));
  EXPECT_EQ(p[28], dac6(0x2D, 0x2D, 0x2D));
  EXPECT_EQ(p[31], dac6(0x3F, 0x3F, 0x3F));
  EXPECT_EQ(p[32], dac6(0x00, 0x00, 0x3F));
  EXPECT_EQ(p[33], dac6(0x10, 0x00, 0x3F));
  EXPECT_EQ(p[37], dac6(0x3F, 0x00, 0x2F));
  EXPECT_EQ(p[44], dac6(0x3F, 0x3F, 0x00));
  EXPECT_EQ(p[55], dac6(0x00, 0x10, 0x3F));
  EXPECT_EQ(p[57], dac6(0x27, 0x1F, 0x3F));
  EXPECT_EQ(p[83], dac6(0x3A, 0x2D, 0x3F));
  EXPECT_EQ(p[104], dac6(0x00, 0x00, 0x1C));
  EXPECT_EQ(p[131], dac6(0x18, 0x0E, 0x1C));
  EXPECT_EQ(p[157], dac6(0x1C, 0x14, 0x1A));
  EXPECT_EQ(p[176], dac6(0x00, 0x00, 0x10));
  EXPECT_EQ(p[203], dac6(0x0E, 0x08, 0x10));
  EXPECT_EQ(p[247], dac6(0x0B, 0x0C, 0x10));
  for (std::size_t i = 248; i < 256; ++i) EXPECT_EQ(p[i], dac6(0, 0, 0)) << "entry " << i;
  // The grey ramp rises.
  for (std::size_t i = 17; i < 32; ++i) EXPECT_GT(p[i].r, p[i - 1].r);
}

TEST(BuiltinPalettes, WebIsTheSixLevelCube) {
  const Palette p = named("web");
  ASSERT_EQ(p.size(), 216u);
  for (unsigned r = 0; r < 6; ++r)
    for (unsigned g = 0; g < 6; ++g)
      for (unsigned b = 0; b < 6; ++b) {
        const Rgba8 e = p[36 * r + 6 * g + b];
        EXPECT_EQ(e,
                  (Rgba8{static_cast<std::uint8_t>(0x33 * r), static_cast<std::uint8_t>(0x33 * g),
                         static_cast<std::uint8_t>(0x33 * b), 255}));
      }
}

TEST(BuiltinPalettes, GreysAreEvenlySpacedAndRounded) {
  const Palette g3 = named("grey:3");  // header example
  ASSERT_EQ(g3.size(), 3u);
  EXPECT_EQ(g3[0].r, 0);
  EXPECT_EQ(g3[1].r, 128);  // 127.5 rounds up
  EXPECT_EQ(g3[2].r, 255);
  const Palette g16 = named("grey:16");
  for (unsigned i = 0; i < 16; ++i)
    EXPECT_EQ(g16[i], (Rgba8{static_cast<std::uint8_t>(17 * i), static_cast<std::uint8_t>(17 * i),
                             static_cast<std::uint8_t>(17 * i), 255}));
  const Palette g256 = named("Gray:256");
  for (unsigned i = 0; i < 256; ++i) EXPECT_EQ(g256[i].g, i);
  for (unsigned n = 2; n <= 256; ++n) {
    const Palette g = named("grey:" + std::to_string(n));
    ASSERT_EQ(g.size(), n);
    for (unsigned i = 0; i < n; ++i) {
      const double exact = 255.0 * i / (n - 1);
      EXPECT_LE(std::abs(g[i].r - exact), 0.5) << n << " levels, level " << i;
    }
  }
  EXPECT_EQ(named("mono"), named("grey:2"));
  EXPECT_EQ(named("mono")[1], rgb(0xFFFFFF));
}

TEST(BuiltinPalettes, BadNamesSayWhatIsExpected) {
  for (const char* bad : {"grey:1", "grey:257", "grey:", "grey:x", "grey:16x", "grey:-2"}) {
    Result<Palette> p = builtin_palette(bad);
    ASSERT_FALSE(p) << bad;
    EXPECT_NE(p.error().message.find("grey:N with N a whole number from 2 to 256"),
              std::string::npos)
        << p.error().message;
  }
  Result<Palette> p = builtin_palette("amiga");
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().message,
            "unknown palette 'amiga': expected one of cga, ega, vga16, vga256, web, grey:N, mono");
}

TEST(BuiltinPalettes, TheListNamesEveryPalette) {
  EXPECT_EQ(builtin_palette_names(),
            (std::vector<std::string>{"cga", "ega", "vga16", "vga256", "web", "grey:N", "mono"}));
  for (const BuiltinPaletteInfo& info : builtin_palettes()) {
    if (info.entries == 0) continue;
    EXPECT_EQ(named(info.name).size(), info.entries) << info.name;
    EXPECT_FALSE(info.description.empty());
  }
}

}  // namespace
}  // namespace colourconv::fb
