// Sample sets and error bookkeeping shared by the cross-checks against
// Little CMS 2 and OpenColorIO.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "colourconv/conversion/colour_space.hpp"

namespace colourconv::test {

using Triple = std::array<double, 3>;

// `n` colours uniform in [lo, hi]³ from a fixed seed, each component a float
// (so that the float pipelines of lcms2 and OCIO see exactly the value our
// double path sees), followed by the 8 corners of the cube.
inline std::vector<Triple> seeded_float_colours(std::size_t n, std::uint32_t seed, double lo = 0,
                                                double hi = 1) {
  std::mt19937 engine(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Triple> out;
  out.reserve(n + 8);
  for (std::size_t i = 0; i < n; ++i)
    out.push_back({double(float(u(engine))), double(float(u(engine))), double(float(u(engine)))});
  for (int c = 0; c < 8; ++c)
    out.push_back({double(float(c & 1 ? hi : lo)), double(float(c & 2 ? hi : lo)),
                   double(float(c & 4 ? hi : lo))});
  return out;
}

// 8-bit codes: each channel in turn runs through all 256 codes while the other
// two take the 16 codes 0, 17, …, 255 — every code of every channel against a
// grid of the others, 3 × 256 × 16² = 196 608 colours.
inline std::vector<std::array<std::uint8_t, 3>> every_8bit_code_on_a_grid() {
  std::vector<std::array<std::uint8_t, 3>> out;
  out.reserve(3 * 256 * 16 * 16);
  for (int channel = 0; channel < 3; ++channel)
    for (int sweep = 0; sweep < 256; ++sweep)
      for (int p = 0; p < 256; p += 17)
        for (int q = 0; q < 256; q += 17) {
          std::array<std::uint8_t, 3> c{};
          c[channel] = static_cast<std::uint8_t>(sweep);
          c[(channel + 1) % 3] = static_cast<std::uint8_t>(p);
          c[(channel + 2) % 3] = static_cast<std::uint8_t>(q);
          out.push_back(c);
        }
  return out;
}

// 16-bit codes: `n` seeded random triples, the 65 536 greys and the 8 corners.
inline std::vector<std::array<std::uint16_t, 3>> seeded_16bit_codes(std::size_t n,
                                                                    std::uint32_t seed) {
  std::mt19937 engine(seed);
  std::uniform_int_distribution<int> u(0, 65535);
  std::vector<std::array<std::uint16_t, 3>> out;
  out.reserve(n + 65536 + 8);
  for (std::size_t i = 0; i < n; ++i)
    out.push_back({static_cast<std::uint16_t>(u(engine)), static_cast<std::uint16_t>(u(engine)),
                   static_cast<std::uint16_t>(u(engine))});
  for (int g = 0; g < 65536; ++g) {
    const auto v = static_cast<std::uint16_t>(g);
    out.push_back({v, v, v});
  }
  for (int c = 0; c < 8; ++c)
    out.push_back({static_cast<std::uint16_t>(c & 1 ? 65535 : 0),
                   static_cast<std::uint16_t>(c & 2 ? 65535 : 0),
                   static_cast<std::uint16_t>(c & 4 ? 65535 : 0)});
  return out;
}

// The largest error seen, with the input that produced it.
struct Worst {
  double error = 0;
  Triple input{};
  std::size_t count = 0;  // comparisons made

  void update(double e, const Triple& in) {
    ++count;
    if (!(e <= error)) error = e, input = in;  // NaN counts as worst
  }
  // One line for the log: the worst sample and where it is.
  void print(const std::string& what, const std::string& unit) const {
    std::printf("[crosscheck] %-58s max %.3g %s over %zu at (%.9g, %.9g, %.9g)\n", what.c_str(),
                error, unit.c_str(), count, input[0], input[1], input[2]);
  }
};

inline ColourSpace space(const std::string& name) {
  return colour_space_by_name(name).value();
}

inline Triple apply(const Conversion& c, const Triple& in) {
  const ConvertedColour out = c.apply(in);
  return {out.values[0], out.values[1], out.values[2]};
}

// Our double result as the nearest of `max_code` + 1 integer codes (clamped),
// as an integer Transform would store it.
inline double quantise(double v, double max_code) {
  return std::nearbyint(std::fmin(std::fmax(v, 0.0), 1.0) * max_code);
}

}  // namespace colourconv::test
