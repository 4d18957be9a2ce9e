// The compositing kernels on every SIMD target this machine runs, Highway's
// portable fallback included, against the general path of composite():
// byte for byte, for every operator and every pair of formats the fast path
// takes, at every width to 70 (every vector tail of every target) and about
// 256, and for every (colour, α) pair of bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "colourconv/fb/composite.hpp"
#include "detail/composite_kernels.hpp"
#include "detail/simd_targets.hpp"
#include "framebuffer/byte_pairs.hpp"

namespace colourconv::fb::detail {
namespace {

using namespace formats;

Image random_image(const PixelFormat& f, std::size_t w, std::size_t h, std::uint32_t seed) {
  Image image = *Image::make(w, h, f);
  std::mt19937 rng(seed);
  for (std::byte& b : image.bytes()) b = static_cast<std::byte>(rng() & 0xFF);
  return image;
}

// The general path's bytes for fg over bg, whole images of one size.
Image general(CompositeOperator op, const Image& fg, const Image& bg) {
  Image out = bg;
  CompositeOptions o;
  o.op = op;
  o.fast_paths = false;
  EXPECT_TRUE(composite(fg.view(), out.view(), o));
  return out;
}

Image kernel_result(const CompositePath& path, const Image& fg, const Image& bg) {
  Image out = bg;
  for (std::size_t y = 0; y < fg.height(); ++y)
    path(std::as_const(fg).view().row(y), out.view().row(y), fg.width());
  return out;
}

bool same_bytes(const Image& a, const Image& b) {
  return std::equal(a.bytes().begin(), a.bytes().end(), b.bytes().begin(), b.bytes().end());
}

TEST(CompositeKernels, EveryTargetWritesTheGeneralPathsBytes) {
  const std::vector<SimdTarget> targets = available_simd_targets();
  ASSERT_FALSE(targets.empty());
  // The fallback is always built: EMU128, or SCALAR where the compiler's
  // EMU128 is broken (GCC before 12.3).
  const std::string fallback = targets.back().name;
  EXPECT_TRUE(fallback == "emu128" || fallback == "scalar") << fallback;
  std::string names;
  for (const SimdTarget& t : targets) names += " " + t.name;
  RecordProperty("simd_targets", names);
  const std::pair<PixelFormat, PixelFormat> pairs[] = {
      {RGBA8888_PRE, RGBA8888_PRE}, {RGBA8888, RGBA8888_PRE}, {BGRA8888_PRE, BGRA8888_PRE},
      {BGRA8888, BGRA8888_PRE},     {RGBA8888, RGB888},       {RGBA8888_PRE, RGB888},
      {BGRA8888, BGR888},           {BGRA8888_PRE, BGR888},   {RGBA8888, RGBA8888},
      {RGBA8888_PRE, RGBA8888},     {BGRA8888, BGRA8888},     {BGRA8888_PRE, BGRA8888}};
  std::vector<std::size_t> widths;
  for (std::size_t w = 1; w <= 70; ++w) widths.push_back(w);
  widths.insert(widths.end(), {255, 256, 257});
  // Onto opaque rows only the operators whose result stays opaque.
  const auto opaque_ops = {CompositeOperator::SrcOver, CompositeOperator::DstOver,
                           CompositeOperator::SrcAtop, CompositeOperator::Dst,
                           CompositeOperator::Plus};
  for (const PorterDuff& pd : kPorterDuff) {
    const CompositeOperator op = pd.op;
    for (const SimdTarget& target : targets)
      for (const auto& [ff, bf] : pairs) {
        SCOPED_TRACE(target.name + ": " + std::string(ff.name) + " " + std::string(pd.name) + " " +
                     std::string(bf.name));
        const std::optional<CompositePath> path = find_composite_kernel(op, ff, bf, target);
        const bool opaque = !bf.has_alpha();
        if (opaque && std::find(opaque_ops.begin(), opaque_ops.end(), op) == opaque_ops.end()) {
          EXPECT_FALSE(path);
          continue;
        }
        ASSERT_TRUE(path);
        EXPECT_EQ(path->name.substr(path->name.find('/') + 1), target.name);
        EXPECT_EQ(path->name.substr(0, pd.name.size()), pd.name);
        for (const std::size_t w : widths) {
          const Image fg = random_image(ff, w, 3, static_cast<std::uint32_t>(w));
          Image bg = random_image(bf, w, 3, static_cast<std::uint32_t>(w + 1000));
          if (bf.has_alpha() && w % 3 == 0)  // opaque backgrounds too
            for (std::size_t i = 3; i < bg.bytes().size(); i += 4) bg.bytes()[i] = std::byte{255};
          ASSERT_TRUE(same_bytes(kernel_result(*path, fg, bg), general(op, fg, bg)))
              << "width " << w;
        }
        const Image fg = test::every_colour_alpha_pair(ff);
        const Image bg = random_image(bf, 256, 256, 7);
        EXPECT_TRUE(same_bytes(kernel_result(*path, fg, bg), general(op, fg, bg)));
      }
  }
}

// composite() takes the kernel for every operator, and names it.
TEST(CompositeKernels, CompositeTakesThemForEveryOperator) {
  for (const PorterDuff& pd : kPorterDuff) {
    const Image fg = random_image(RGBA8888, 64, 4, 1);
    Image bg = random_image(RGBA8888, 64, 4, 2);
    const Image expected = general(pd.op, fg, bg);
    CompositeOptions o;
    o.op = pd.op;
    const Result<CompositeReport> r = composite(fg.view(), bg.view(), o);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->path, std::string(pd.name) + "-rgba8888/" + simd_target_for(SimdLevel::Best).name);
    EXPECT_TRUE(same_bytes(bg, expected)) << pd.name;
  }
}

// A level picks the best target it allows: Scalar the fallback, Best the
// best this machine has.
TEST(CompositeKernels, LevelsChooseTargets) {
  const std::vector<SimdTarget> targets = available_simd_targets();
  EXPECT_EQ(simd_target_for(SimdLevel::Scalar).name, targets.back().name);
  EXPECT_EQ(simd_target_for(SimdLevel::Best).name, targets.front().name);
  const std::string avx2 = simd_target_for(SimdLevel::AVX2).name;
  EXPECT_TRUE(avx2 != "avx3" && avx2 != "avx3_dl") << avx2;
}

}  // namespace
}  // namespace colourconv::fb::detail
