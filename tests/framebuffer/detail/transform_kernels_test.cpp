// The 8-bit RGB transform kernel on every SIMD target this machine runs,
// Highway's fallback included, against Transform::apply byte for byte: every
// layout pair on every width to 70 (every vector tail), for a common curve
// and for a 0.1 power so steep at white that some threshold cells hold two
// codes (the always-fall-back flag); and the pipeline choosing the kernel.
// tests/exhaustive runs all 2²⁴ colours.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "colourconv/fb/convert.hpp"
#include "detail/transform_kernels.hpp"

namespace colourconv::fb::detail {
namespace {

Transform make_transform(const std::string& from, const std::string& to) {
  return Transform::make(colour_space_by_name(from).value(), colour_space_by_name(to).value())
      .value();
}

// Random pixels in every layout pair of 3- and 4-byte RGB formats, at every
// width to 70 and a few wider rows, on every target.
TEST(TransformKernels, EveryLayoutAndWidthIsTransformApplys) {
  const std::vector<SimdTarget> targets = available_simd_targets();
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"display-p3", "srgb"}, {"srgb", "rgb:0.64,0.33,0.30,0.60,0.15,0.06,D65,gamma:0.1"}}) {
    const Transform t = make_transform(from, to);
    ASSERT_NE(t.eight_bit_plan().thresholds, nullptr);
    const PixelFormat layouts[] = {formats::RGB888,   formats::BGR888,   formats::RGBA8888,
                                   formats::BGRA8888, formats::ARGB8888, formats::RGBX8888};
    std::mt19937 rng(2026);
    int pairs = 0;
    if (to != "srgb") {
      EXPECT_GT(t.eight_bit_plan().thresholds->undecided_cells(), 0u);
    }
    for (const PixelFormat& a : layouts)
      for (const PixelFormat& b : layouts) {
        if (!find_transform8_path(a, b, t, targets.back())) continue;
        ++pairs;
        std::vector<std::size_t> widths;
        for (std::size_t w = 1; w <= 70; ++w) widths.push_back(w);
        widths.insert(widths.end(), {255, 1001});
        for (const std::size_t w : widths) {
          Image src = *Image::make(w, 1, a);
          for (std::byte& v : src.bytes()) v = static_cast<std::byte>(rng() & 0xFF);
          // The reference: the colours as RGB888 through Transform::apply, the
          // alpha the general path writes.
          Image general = *Image::make(w, 1, b);
          ConvertOptions off;
          off.fast_paths = false;
          ASSERT_TRUE(convert(src.view(), general.view(), off));
          Image rgb_in = *Image::make(w, 1, formats::RGB888), rgb_out = rgb_in;
          ASSERT_TRUE(convert(src.view(), rgb_in.view(), off));
          const auto* in =
              reinterpret_cast<const std::uint8_t*>(std::as_const(rgb_in).view().row(0));
          t.apply(std::span<const std::uint8_t>(in, 3 * w),
                  std::span<std::uint8_t>(reinterpret_cast<std::uint8_t*>(rgb_out.view().row(0)),
                                          3 * w));
          Image want = *Image::make(w, 1, b);
          ASSERT_TRUE(convert(rgb_out.view(), want.view(), off));
          for (std::size_t x = 0; x < w; ++x)  // the alpha, or X, of the general path
            for (std::size_t j = 0; j < b.channel_count; ++j)
              if (b.fields[j].channel == Channel::A || b.fields[j].channel == Channel::X) {
                const std::size_t byte = b.bytes_per_pixel() * x + b.fields[j].shift / 8;
                want.bytes()[byte] = general.bytes()[byte];
              }
          for (const SimdTarget& target : targets) {
            const auto path = find_transform8_path(a, b, t, target);
            ASSERT_TRUE(path);
            SCOPED_TRACE(path->name + ", width " + std::to_string(w));
            Image got = *Image::make(w, 1, b);
            path->kernel(t, std::as_const(src).view().row(0), got.view().row(0), w, path->params);
            ASSERT_TRUE(std::equal(got.bytes().begin(), got.bytes().end(), want.bytes().begin()));
          }
        }
      }
    EXPECT_EQ(pairs, 36);
  }
}

// convert() takes the kernel for 8-bit RGB between spaces, and not where a
// pre-multiplied colour must be divided first.
TEST(TransformKernels, ConvertChoosesTheKernel) {
  Image src = *Image::make(64, 2, formats::RGBA8888);
  Image dst = *Image::make(64, 2, formats::RGBA8888);
  dst.set_space(*rgb_space_by_name("display-p3"));
  Result<ConvertReport> r = convert(src.view(), dst.view());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->path.substr(0, r->path.find('/')), "rgba8888-rgba8888-transform");
  Image pre = *Image::make(64, 2, formats::RGBA8888_PRE);
  r = convert(pre.view(), dst.view());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->path, "general/float");
}

}  // namespace
}  // namespace colourconv::fb::detail

namespace colourconv::fb::detail {
namespace {

// 16-bit RGB images between spaces go through Transform::apply's correctly
// rounded 16-bit path, alpha passed through, in every layout of RGB161616
// and RGBA16161616.
TEST(TransformKernels, SixteenBitImagesTakeTheTransformsSixteenBitPath) {
  const Transform t = make_transform("srgb", "display-p3");
  std::mt19937 rng(16);
  for (const PixelFormat& a : {formats::RGB161616, formats::RGBA16161616})
    for (const PixelFormat& b : {formats::RGB161616, formats::RGBA16161616}) {
      SCOPED_TRACE(std::string(a.name) + " → " + std::string(b.name));
      const std::size_t w = 333;
      Image src = *Image::make(w, 2, a);
      for (std::byte& v : src.bytes()) v = static_cast<std::byte>(rng() & 0xFF);
      Image dst = *Image::make(w, 2, b);
      dst.set_space(*rgb_space_by_name("display-p3"));
      const Result<ConvertReport> r = convert(std::as_const(src).view(), dst.view());
      ASSERT_TRUE(r);
      EXPECT_EQ(r->path, "general/transform16");
      const std::size_t na = a.channel_count, nb = b.channel_count;
      for (std::size_t y = 0; y < 2; ++y) {
        const auto* s = reinterpret_cast<const std::uint16_t*>(std::as_const(src).view().row(y));
        const auto* d = reinterpret_cast<const std::uint16_t*>(std::as_const(dst).view().row(y));
        std::vector<std::uint16_t> rgb(3 * w), want(3 * w);
        for (std::size_t x = 0; x < w; ++x)
          for (std::size_t c = 0; c < 3; ++c) rgb[3 * x + c] = s[na * x + c];
        t.apply(std::span<const std::uint16_t>(rgb), std::span<std::uint16_t>(want));
        for (std::size_t x = 0; x < w; ++x) {
          for (std::size_t c = 0; c < 3; ++c) ASSERT_EQ(d[nb * x + c], want[3 * x + c]) << x;
          if (nb == 4) {
            ASSERT_EQ(d[nb * x + 3], na == 4 ? s[na * x + 3] : 65535) << x;
          }
        }
      }
    }
}

}  // namespace
}  // namespace colourconv::fb::detail
