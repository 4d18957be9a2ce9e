#include "colourconv/fb/nearest_colour.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "colourconv/fb/builtin_palettes.hpp"

namespace colourconv::fb {
namespace {

// The contract of nearest_colour.hpp, written out from the public
// coordinates: an exact match for 8-bit codes, else the least squared float
// distance, ties to the lowest index.
std::uint8_t reference(const NearestColour& nc, const Palette& p, float r, float g, float b) {
  const auto code = [](float v, int& c) {
    if (!(v >= 0 && v <= 1)) return false;
    c = static_cast<int>(std::lround(v * 255.0f));
    return static_cast<float>(c) / 255.0f == v;
  };
  int cr, cg, cb;
  if (code(r, cr) && code(g, cg) && code(b, cb))
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p[i].r == cr && p[i].g == cg && p[i].b == cb) return static_cast<std::uint8_t>(i);
  const std::array<float, 3> q = nc.coordinates(r, g, b);
  std::size_t best = 0;
  float best_d = std::numeric_limits<float>::infinity();
  const auto entries = nc.entry_coordinates();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const float d0 = entries[i][0] - q[0], d1 = entries[i][1] - q[1], d2 = entries[i][2] - q[2];
    const float d = d0 * d0 + d1 * d1 + d2 * d2;
    if (d < best_d) best_d = d, best = i;
  }
  return static_cast<std::uint8_t>(best);
}

Palette random_palette(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Rgba8> e;
  for (std::size_t i = 0; i < n; ++i)
    e.push_back({static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()),
                 static_cast<std::uint8_t>(rng()), 255});
  return *Palette::make(std::move(e));
}

// A palette with repeats and near neighbours, to exercise the ties.
Palette crowded_palette() {
  std::vector<Rgba8> e;
  for (int i = 0; i < 64; ++i) {
    const auto v = static_cast<std::uint8_t>(100 + i % 8);
    e.push_back({v, static_cast<std::uint8_t>(v + i / 8), 90, 255});
    e.push_back({v, static_cast<std::uint8_t>(v + i / 8), 90, 255});  // duplicate
  }
  return *Palette::make(std::move(e));
}

// 10^5 random colours for palettes of 2, 16 and 256 entries; 2·10^4 for the
// built-in ones and the crowded one (repeats and ties).
struct Case {
  const char* name;
  Palette palette;
  int samples;
};

std::vector<Case> cases() {
  return {
      {"random 2", random_palette(2, 1), 100000},     {"random 16", random_palette(16, 2), 100000},
      {"random 256", random_palette(256, 3), 100000}, {"vga256", *builtin_palette("vga256"), 20000},
      {"cga", *builtin_palette("cga"), 20000},        {"crowded", crowded_palette(), 20000}};
}

constexpr MatchSpace kSpaces[] = {MatchSpace::OKLab, MatchSpace::CIELAB};

TEST(NearestColour, EightBitQueriesEqualBruteForce) {
  for (const Case& c : cases())
    for (MatchSpace space : kSpaces) {
      SCOPED_TRACE(std::string(c.name) + (space == MatchSpace::OKLab ? " oklab" : " cielab"));
      const NearestColour nc(c.palette, sRGB_space(), space);
      std::mt19937 rng(42);
      int mismatches = 0;
      for (int i = 0; i < c.samples; ++i) {
        const auto r = static_cast<std::uint8_t>(rng()), g = static_cast<std::uint8_t>(rng()),
                   b = static_cast<std::uint8_t>(rng());
        const std::uint8_t want = reference(nc, c.palette, r / 255.0f, g / 255.0f, b / 255.0f);
        mismatches += nc.nearest8(r, g, b) != want;
        mismatches += nc.nearest(r / 255.0f, g / 255.0f, b / 255.0f) != want;
        mismatches += nc.nearest_brute_force(r / 255.0f, g / 255.0f, b / 255.0f) != want;
      }
      EXPECT_EQ(mismatches, 0);
    }
}

// Queries that are not 8-bit codes go through the k-d tree: values between
// codes, outside 0–1, and a few non-finite ones.
TEST(NearestColour, FloatQueriesEqualBruteForce) {
  for (const Case& c : cases())
    for (MatchSpace space : kSpaces) {
      SCOPED_TRACE(std::string(c.name) + (space == MatchSpace::OKLab ? " oklab" : " cielab"));
      const NearestColour nc(c.palette, sRGB_space(), space);
      std::mt19937 rng(7);
      std::uniform_real_distribution<float> inside(0.0f, 1.0f), wide(-0.25f, 1.25f);
      int mismatches = 0;
      for (int i = 0; i < c.samples; ++i) {
        float v[3];
        for (float& x : v) x = i % 4 == 3 ? wide(rng) : inside(rng);
        mismatches += nc.nearest(v[0], v[1], v[2]) != reference(nc, c.palette, v[0], v[1], v[2]);
      }
      const float inf = std::numeric_limits<float>::infinity(),
                  nan = std::numeric_limits<float>::quiet_NaN();
      for (const auto& v : std::vector<std::array<float, 3>>{
               {nan, 0.5f, 0.5f}, {inf, 0, 0}, {-inf, 0.5f, 1}, {nan, nan, nan}, {2, 2, 2}})
        mismatches += nc.nearest(v[0], v[1], v[2]) != reference(nc, c.palette, v[0], v[1], v[2]);
      EXPECT_EQ(mismatches, 0);
    }
}

// A lattice through the whole cube, corners included, for a palette of 16
// and one of 256.
TEST(NearestColour, ALatticeThroughTheCubeEqualsBruteForce) {
  for (const Palette& p : {*builtin_palette("cga"), random_palette(256, 9)})
    for (MatchSpace space : kSpaces) {
      const NearestColour nc(p, sRGB_space(), space);
      int mismatches = 0;
      const auto axis = [](int step) {
        std::vector<int> v;
        for (int c = 0; c < 255; c += step) v.push_back(c);
        v.push_back(255);
        return v;
      };
      for (int r : axis(7))
        for (int g : axis(9))
          for (int b : axis(11))
            mismatches += nc.nearest8(static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g),
                                      static_cast<std::uint8_t>(b)) !=
                          reference(nc, p, r / 255.0f, g / 255.0f, b / 255.0f);
      EXPECT_EQ(mismatches, 0);
    }
}

TEST(NearestColour, EveryEntryFindsItselfOrItsFirstDuplicate) {
  for (const Case& c : cases())
    for (MatchSpace space : kSpaces) {
      const NearestColour nc(c.palette, sRGB_space(), space);
      for (std::size_t i = 0; i < c.palette.size(); ++i) {
        const Rgba8 e = c.palette[i];
        const std::uint8_t got = nc.nearest8(e.r, e.g, e.b);
        EXPECT_EQ(c.palette[got], e) << c.name << " entry " << i;
        EXPECT_LE(got, i);
        for (std::size_t j = 0; j < got; ++j) EXPECT_NE(c.palette[j], e);
      }
    }
  // vga256 ends in eight blacks; black is entry 0.
  const Palette vga = *builtin_palette("vga256");
  EXPECT_EQ(NearestColour(vga).nearest8(0, 0, 0), 0);
}

// Header example.
TEST(NearestColour, BlackAndWhiteExample) {
  const Palette bw = *builtin_palette("mono");
  const NearestColour nc(bw);
  EXPECT_EQ(nc.nearest8(200, 200, 200), 1);
  EXPECT_EQ(nc.nearest8(60, 60, 60), 0);
  EXPECT_NEAR(nc.coordinates(200 / 255.0f, 200 / 255.0f, 200 / 255.0f)[0], 0.83, 0.005);
  EXPECT_NEAR(nc.coordinates(60 / 255.0f, 60 / 255.0f, 60 / 255.0f)[0], 0.36, 0.005);
  EXPECT_NEAR(nc.entry_coordinates()[1][0], 1.0, 1e-5);  // white: L = 1 to float rounding
  EXPECT_EQ(nc.size(), 2u);
  EXPECT_EQ(nc.match(), MatchSpace::OKLab);
}

// Another RGB space: the palette's colours are encoded in it.
TEST(NearestColour, OtherSpacesEqualBruteForce) {
  const Palette p = random_palette(64, 11);
  for (const char* name : {"display-p3", "prophoto", "rec2020", "srgb-linear"}) {
    const RgbSpace space = *rgb_space_by_name(name);
    for (MatchSpace match : kSpaces) {
      const NearestColour nc(p, space, match);
      std::mt19937 rng(5);
      int mismatches = 0;
      for (int i = 0; i < 20000; ++i) {
        const auto r = static_cast<std::uint8_t>(rng()), g = static_cast<std::uint8_t>(rng()),
                   b = static_cast<std::uint8_t>(rng());
        mismatches += nc.nearest8(r, g, b) != reference(nc, p, r / 255.0f, g / 255.0f, b / 255.0f);
      }
      EXPECT_EQ(mismatches, 0) << name;
    }
  }
}

// Shared by threads, the lazily filled table gives every thread the same
// answers as brute force.
TEST(NearestColour, ThreadsSharingOneSearchAgree) {
  const Palette p = random_palette(256, 13);
  const NearestColour nc(p);
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      std::mt19937 rng(100);  // the same colours in every thread, so cells are contended
      for (int i = 0; i < 30000; ++i) {
        const auto r = static_cast<std::uint8_t>(rng() & 0x3F),
                   g = static_cast<std::uint8_t>(rng()), b = static_cast<std::uint8_t>(rng());
        mismatches[t] +=
            nc.nearest8(r, g, b) != reference(nc, p, r / 255.0f, g / 255.0f, b / 255.0f);
      }
    });
  for (std::thread& th : threads) th.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
  const NearestColour copy = nc;  // copies share the table
  EXPECT_EQ(copy.nearest8(10, 20, 30), nc.nearest8(10, 20, 30));
}

TEST(NearestColour, MatchSpaceByName) {
  EXPECT_EQ(*match_space_by_name("OKLab"), MatchSpace::OKLab);
  EXPECT_EQ(*match_space_by_name("lab"), MatchSpace::CIELAB);
  EXPECT_EQ(*match_space_by_name("CIELAB"), MatchSpace::CIELAB);
  ASSERT_FALSE(match_space_by_name("luv"));
  EXPECT_EQ(match_space_by_name("luv").error().message,
            "unknown matching space 'luv': expected lab or oklab");
}

}  // namespace
}  // namespace colourconv::fb
