// The ordered-dithering byte kernel: on every SIMD target this machine runs
// (Highway's fallback included) against its rule, and dither() with it
// against the float engine (DitherOptions::fast_paths false), byte for
// byte, for every mask method, both domains, RGB888 and GREY8, and widths
// that end every vector tail and every mask period.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "colourconv/fb/dither.hpp"
#include "detail/threshold_kernels.hpp"
#include "framebuffer/photo_like_image.hpp"

namespace colourconv::fb::detail {
namespace {

TEST(ThresholdBytesKernel, EveryTargetFollowsTheRule) {
  std::mt19937 random(5);
  for (const SimdTarget& target : available_simd_targets()) {
    const ThresholdBytesPath path = find_threshold_bytes_kernel(target);
    EXPECT_EQ(path.name, "ordered-bytes/" + target.name);
    for (std::size_t n = 0; n <= 200; ++n) {
      std::vector<std::uint8_t> in(n), boundary(n), low(n), high(n), out(n, 0x5A), want(n);
      for (std::size_t i = 0; i < n; ++i) {
        in[i] = static_cast<std::uint8_t>(random()), low[i] = static_cast<std::uint8_t>(random());
        high[i] = static_cast<std::uint8_t>(random());
        // Boundaries at, below and above the sample, and the extremes.
        const int pick = static_cast<int>(random() % 5);
        boundary[i] = pick == 0   ? in[i]
                      : pick == 1 ? std::uint8_t{255}
                      : pick == 2 ? std::uint8_t{0}
                                  : static_cast<std::uint8_t>(random());
        want[i] = in[i] > boundary[i] ? high[i] : low[i];
      }
      path.kernel(in.data(), boundary.data(), low.data(), high.data(), out.data(), n);
      EXPECT_EQ(out, want) << target.name << " n = " << n;
    }
  }
}

Image dithered(const Image& image, const DitherTarget& target, DitherOptions o, bool fast,
               SimdLevel level) {
  o.fast_paths = fast;
  o.simd = level;
  Result<Image> out = dither(image.view(), target, o);
  EXPECT_TRUE(out) << (out ? "" : out.error().message);
  return out ? *out : Image();
}

bool same_bytes(const Image& a, const Image& b) {
  return a.format() == b.format() &&
         std::equal(a.bytes().begin(), a.bytes().end(), b.bytes().begin(), b.bytes().end());
}

// Every code in every channel at every place of the mask: a 256-wide ramp
// of codes per row, shifted by the row, beside a photograph-like image.
Image ramps(const PixelFormat& f, std::size_t w, std::size_t h) {
  Image image = *Image::make(w, h, f);
  const std::size_t C = f.bits_per_pixel / 8;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t i = 0; i < C * w; ++i)
      image.view().row(y)[i] = static_cast<std::byte>((i / C * 7 + y * 3 + i % C * 85) & 0xFF);
  return image;
}

TEST(OrderedBytes, DitherWritesTheFloatEnginesBytes) {
  const DitherMethod methods[] = {DitherMethod::Threshold, DitherMethod::Bayer2,
                                  DitherMethod::Bayer4,    DitherMethod::Bayer8,
                                  DitherMethod::Bayer16,   DitherMethod::BlueNoise,
                                  DitherMethod::Halftone,  DitherMethod::Screen};
  const DitherTarget targets[] = {DitherTarget::per_channel(2),
                                  DitherTarget::code_levels({{{30, 200}, {0, 255}, {100, 101}}})};
  for (const PixelFormat& f : {formats::RGB888, formats::GREY8}) {
    Image photo = test::photo_like_image(97, 41, 3);
    if (f == formats::GREY8) {
      Image grey = *Image::make(photo.width(), photo.height(), formats::GREY8);
      EXPECT_TRUE(convert(std::as_const(photo).view(), grey.view()));
      photo = grey;
    }
    for (const Image& image : {photo, ramps(f, 301, 37), ramps(f, 13, 5)})
      for (const DitherMethod m : methods)
        for (const Domain domain : {Domain::Encoded, Domain::Linear})
          for (const DitherTarget& target : targets) {
            if (f == formats::GREY8 && target.kind == DitherTarget::Kind::CodeLevels) continue;
            DitherOptions o;
            o.method = m;
            o.domain = domain;
            if (m == DitherMethod::BlueNoise) o.blue_noise_size = 16;
            SCOPED_TRACE(std::string(f.name) + " " + std::to_string(static_cast<int>(m)) +
                         (domain == Domain::Linear ? " linear" : " encoded") + " width " +
                         std::to_string(image.width()));
            const Image general = dithered(image, target, o, false, SimdLevel::Best);
            for (const SimdLevel level : {SimdLevel::Best, SimdLevel::AVX2, SimdLevel::Scalar})
              EXPECT_TRUE(same_bytes(dithered(image, target, o, true, level), general));
          }
  }
}

}  // namespace
}  // namespace colourconv::fb::detail
