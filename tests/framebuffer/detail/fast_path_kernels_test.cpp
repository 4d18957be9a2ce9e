// convert()'s fast-path kernels on every SIMD target this machine runs,
// Highway's fallback included, against the general path: byte for byte,
// for every pair of formats that has a fast path, at every width to 70
// (every vector tail of every target) and a few wider rows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "colourconv/fb/convert.hpp"
#include "detail/fast_paths.hpp"
#include "detail/simd_targets.hpp"

namespace colourconv::fb::detail {
namespace {

// Random bytes; float samples random in −0.25…1.25 with NaN and ±Inf among
// them (the clamping rules are part of what must match).
Image random_row(const PixelFormat& f, std::size_t w, std::uint32_t seed) {
  Image image = *Image::make(w, 1, f);
  std::mt19937 rng(seed);
  if (f.sample != SampleType::Float) {
    for (std::byte& b : image.bytes()) b = static_cast<std::byte>(rng() & 0xFF);
    return image;
  }
  std::uniform_real_distribution<float> u(-0.25f, 1.25f);
  auto* v = reinterpret_cast<float*>(image.bytes().data());
  const std::size_t n = image.bytes().size() / 4;
  for (std::size_t i = 0; i < n; ++i) v[i] = u(rng);
  if (n > 2) v[1] = std::numeric_limits<float>::quiet_NaN(), v[n - 1] = INFINITY;
  if (n > 3) v[2] = -INFINITY;
  return image;
}

TEST(FastPathKernels, EveryTargetWritesTheGeneralPathsBytes) {
  const std::vector<SimdTarget> targets = available_simd_targets();
  int pairs = 0;
  for (const PixelFormat& a : pixel_formats())
    for (const PixelFormat& b : pixel_formats()) {
      if (!find_fast_path(a, b, targets.back())) continue;
      ++pairs;
      for (const SimdTarget& target : targets) {
        const std::optional<FastPath> path = find_fast_path(a, b, target);
        ASSERT_TRUE(path);
        EXPECT_EQ(path->name.substr(path->name.find('/') + 1), target.name);
        std::vector<std::size_t> widths;
        for (std::size_t w = 1; w <= 70; ++w) widths.push_back(w);
        widths.insert(widths.end(), {255, 256, 1001});
        for (const std::size_t w : widths) {
          SCOPED_TRACE(path->name + ", width " + std::to_string(w));
          const Image src = random_row(a, w, static_cast<std::uint32_t>(w));
          Image fast = *Image::make(w, 1, b), general = *Image::make(w, 1, b);
          path->kernel(std::as_const(src).view().row(0), fast.view().row(0), w, path->params);
          ConvertOptions o;
          o.fast_paths = false;
          ASSERT_TRUE(convert(src.view(), general.view(), o));
          ASSERT_EQ(std::memcmp(fast.view().row(0), general.view().row(0), row_bytes(b, w)), 0);
        }
      }
    }
  // RGB888 ↔ BGR888, the 4-byte swizzles, 3 ↔ 4 bytes, → 565, 8-bit ↔ float.
  EXPECT_GE(pairs, 40);
}

}  // namespace
}  // namespace colourconv::fb::detail
