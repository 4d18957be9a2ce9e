// A photograph-like RGB888 test image, the same on every machine: smooth
// gradients (sky, sun glow, water), regions with soft edges (hills, a red
// barn) and sensor-like noise from a fixed seed (splitmix64; the noise is a
// sum of four uniforms, roughly Gaussian, σ ≈ `noise` codes).
// For the palette tests, the quality comparison and the benchmarks.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "colourconv/fb/image.hpp"

namespace colourconv::test {

inline std::uint64_t splitmix64(std::uint64_t& state) noexcept {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline fb::Image photo_like_image(std::size_t width, std::size_t height, std::uint64_t seed = 1,
                                  double noise = 3.0) {
  fb::Image image = *fb::Image::make(width, height, fb::formats::RGB888);
  std::uint64_t state = seed;
  const auto uniform = [&] { return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53; };
  const auto mix = [](double a, double b, double t) { return a + (b - a) * t; };
  const auto smooth = [](double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
  };
  const fb::ImageView v = image.view();
  for (std::size_t y = 0; y < height; ++y) {
    std::byte* row = v.row(y);
    for (std::size_t x = 0; x < width; ++x) {
      const double u = (x + 0.5) / width, w = (y + 0.5) / height;
      // Sky: deep blue above to pale at the horizon, a warm sun and its glow.
      double c[3];
      const double t = smooth(0.0, 0.55, w);
      c[0] = mix(40, 205, t), c[1] = mix(85, 215, t), c[2] = mix(170, 235, t);
      const double sun = std::hypot(u - 0.72, (w - 0.22) * height / width);
      const double glow = std::exp(-sun * 9.0);
      c[0] = mix(c[0], 255, glow), c[1] = mix(c[1], 235, glow), c[2] = mix(c[2], 190, glow * 0.8);
      if (sun < 0.05) c[0] = 255, c[1] = 248, c[2] = 225;
      // Far hills, bluish grey; near hills, green with shading.
      const double far_ridge = 0.48 + 0.05 * std::sin(u * 9.0 + 1.0) + 0.02 * std::sin(u * 23.0);
      const double far = smooth(far_ridge - 0.004, far_ridge + 0.004, w);
      for (int k = 0; k < 3; ++k) c[k] = mix(c[k], mix(110, 125, u) + 10 * k, far);
      const double near_ridge = 0.60 + 0.06 * std::sin(u * 5.0 + 2.5) + 0.015 * std::sin(u * 31.0);
      const double near = smooth(near_ridge - 0.003, near_ridge + 0.003, w);
      const double shade = 0.75 + 0.25 * std::sin(u * 7.0 + w * 4.0);
      const double green[3] = {mix(70, 35, w) * shade, mix(130, 80, w) * shade,
                               mix(45, 30, w) * shade};
      for (int k = 0; k < 3; ++k) c[k] = mix(c[k], green[k], near);
      // A red barn with a dark roof.
      if (u > 0.18 && u < 0.32 && w > 0.58 && w < 0.72) {
        const double light = u < 0.25 ? 1.0 : 0.78;
        c[0] = 175 * light, c[1] = 45 * light, c[2] = 35 * light;
        if (w < 0.61) c[0] = 60, c[1] = 45, c[2] = 40;
      }
      // Water below, with ripples reflecting the sky.
      if (w > 0.8) {
        const double ripple = 0.5 + 0.5 * std::sin(w * 180.0 + std::sin(u * 12.0) * 3.0);
        c[0] = mix(25, 70, ripple * 0.4), c[1] = mix(60, 110, ripple * 0.4),
        c[2] = mix(110, 170, ripple * 0.5);
      }
      for (int k = 0; k < 3; ++k) {
        const double n = (uniform() + uniform() + uniform() + uniform() - 2.0) * noise * 1.7320508;
        row[3 * x + k] = static_cast<std::byte>(std::clamp(std::lround(c[k] + n), 0L, 255L));
      }
    }
  }
  return image;
}

}  // namespace colourconv::test
