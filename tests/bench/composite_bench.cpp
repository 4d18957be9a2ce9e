// 8-bit src-over of two RGBA images (2048² and 4096²: 16 and 64 MiB each,
// beyond the caches) beside, in the same run, memcpy of the background's
// bytes, a naive per-pixel float loop doing the same work, and ImageMagick
// compositing the same 2048² images as PNG files.
//
// Items are pixels. Bytes are those read plus those written: src-over reads
// both images and writes the background (12 bytes a pixel); memcpy of the
// background reads and writes it (8 bytes a pixel) — so items per second
// compare the work and bytes per second the memory traffic.
//
// The images are random bytes: random alpha, so every pixel takes the full
// path; the background is restored before each iteration (untimed) so that
// every iteration does that work. Pre-multiplied backgrounds take the SIMD
// kernel; straight ones (PNG's form) the float working form (composite.hpp
// says why). The `opaque` run gives the background alpha 255, the common
// case of a logo over a photograph.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "bench/external_process.hpp"
#include "colourconv/fb/composite.hpp"
#include "colourconv/fb/io/image_file.hpp"
#include "colourconv/fb/sample_rules.hpp"

namespace {

using namespace colourconv;
using namespace colourconv::fb;
using namespace colourconv::fb::formats;
namespace fs = std::filesystem;

Image random_image(std::size_t side, const PixelFormat& f, unsigned seed) {
  Image image = *Image::make(side, side, f);
  std::mt19937 random(seed);
  for (auto& b : image.bytes()) b = static_cast<std::byte>(random());
  if (f.alpha == AlphaKind::Premultiplied)  // valid pre-multiplied pixels: colour ≤ α
    for (std::size_t i = 0; i < image.bytes().size(); i += 4)
      for (std::size_t c = 0; c < 3; ++c)
        image.bytes()[i + c] = std::min(image.bytes()[i + c], image.bytes()[i + 3]);
  return image;
}

void count(benchmark::State& state, std::size_t pixels, std::size_t bytes) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * pixels));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}

void BM_memcpy_background(benchmark::State& state) {
  const auto side = static_cast<std::size_t>(state.range(0));
  const std::size_t bytes = 4 * side * side;
  std::vector<unsigned char> src(bytes, 0x5a), dst(bytes);
  for (auto _ : state) {
    std::memcpy(dst.data(), src.data(), bytes);
    benchmark::ClobberMemory();
  }
  count(state, side * side, 2 * bytes);
}
BENCHMARK(BM_memcpy_background)->Arg(2048)->Arg(4096)->Unit(benchmark::kMillisecond);

void src_over(benchmark::State& state, const PixelFormat& fg_format, const PixelFormat& bg_format,
              SimdLevel level, bool fast, bool opaque,
              CompositeOperator op = CompositeOperator::SrcOver) {
  const auto side = static_cast<std::size_t>(state.range(0));
  const Image fg = random_image(side, fg_format, 1);
  Image bg0 = random_image(side, bg_format, 2);
  if (opaque)
    for (std::size_t i = 3; i < bg0.bytes().size(); i += 4) bg0.bytes()[i] = std::byte{255};
  Image bg = bg0;
  CompositeOptions options;
  options.op = op;
  options.simd = level;
  options.fast_paths = fast;
  options.convert.threads = 1;  // one core, as memcpy and the naive loop
  std::string path;
  for (auto _ : state) {
    state.PauseTiming();
    std::memcpy(bg.bytes().data(), bg0.bytes().data(), bg.bytes().size());
    state.ResumeTiming();
    const auto r = composite(fg.view(), bg.view(), options);
    benchmark::DoNotOptimize(r);
    path = r ? r->path : r.error().message;
    benchmark::ClobberMemory();
  }
  state.SetLabel(path);
  count(state, side * side, 12 * side * side);
}
// Onto a pre-multiplied background: the SIMD kernel.
BENCHMARK_CAPTURE(src_over, RGBA8888_PRE, RGBA8888_PRE, RGBA8888_PRE, SimdLevel::Best, true, false)
    ->Arg(2048)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(src_over, RGBA8888_onto_PRE, RGBA8888, RGBA8888_PRE, SimdLevel::Best, true, false)
    ->Arg(2048)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(src_over, RGBA8888_PRE_scalar, RGBA8888_PRE, RGBA8888_PRE, SimdLevel::Scalar,
                  true, false)
    ->Arg(2048)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);
// The general 8-bit path (row conversions into the 8-bit working form and back), for scale.
BENCHMARK_CAPTURE(src_over, RGBA8888_PRE_general, RGBA8888_PRE, RGBA8888_PRE, SimdLevel::Best,
                  false, false)
    ->Arg(2048)
    ->Unit(benchmark::kMillisecond);
// Straight onto straight (PNG's form, and ImageMagick's work below): the
// float-lane kernel (the float route's bytes), random and opaque backgrounds.
BENCHMARK_CAPTURE(src_over, RGBA8888, RGBA8888, RGBA8888, SimdLevel::Best, true, false)
    ->Arg(2048)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(src_over, RGBA8888_scalar, RGBA8888, RGBA8888, SimdLevel::Scalar, true, false)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(src_over, RGBA8888_opaque_bg, RGBA8888, RGBA8888, SimdLevel::Best, true, true)
    ->Arg(2048)
    ->Unit(benchmark::kMillisecond);

// The other operators: in 32-bit lanes onto pre-multiplied rows (src-atop
// and xor weigh both sides), the float-lane kernel onto straight ones, and
// the general path for scale.
BENCHMARK_CAPTURE(src_over, src_atop_RGBA8888_onto_PRE, RGBA8888, RGBA8888_PRE, SimdLevel::Best,
                  true, false, CompositeOperator::SrcAtop)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(src_over, xor_RGBA8888_PRE, RGBA8888_PRE, RGBA8888_PRE, SimdLevel::Best, true,
                  false, CompositeOperator::Xor)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(src_over, xor_RGBA8888_PRE_scalar, RGBA8888_PRE, RGBA8888_PRE, SimdLevel::Scalar,
                  true, false, CompositeOperator::Xor)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(src_over, xor_RGBA8888, RGBA8888, RGBA8888, SimdLevel::Best, true, false,
                  CompositeOperator::Xor)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(src_over, xor_RGBA8888_general, RGBA8888, RGBA8888, SimdLevel::Best, false, false,
                  CompositeOperator::Xor)
    ->Arg(2048)
    ->Unit(benchmark::kMillisecond);

// The obvious code: each pixel to float, straight → pre-multiplied, over,
// back to straight, rounded to bytes.
void BM_naive_float_src_over(benchmark::State& state) {
  const auto side = static_cast<std::size_t>(state.range(0));
  const Image fg = random_image(side, RGBA8888, 1);
  const Image bg0 = random_image(side, RGBA8888, 2);
  Image bg = bg0;
  for (auto _ : state) {
    state.PauseTiming();
    std::memcpy(bg.bytes().data(), bg0.bytes().data(), bg.bytes().size());
    state.ResumeTiming();
    const auto* s = reinterpret_cast<const std::uint8_t*>(fg.bytes().data());
    auto* d = reinterpret_cast<std::uint8_t*>(bg.bytes().data());
    for (std::size_t i = 0; i < side * side; ++i, s += 4, d += 4) {
      const float sa = s[3] / 255.0f, da = d[3] / 255.0f;
      const float oa = sa + da * (1 - sa);
      for (int c = 0; c < 3; ++c) {
        const float o = s[c] / 255.0f * sa + d[c] / 255.0f * da * (1 - sa);
        d[c] = static_cast<std::uint8_t>(float_to_code(oa > 0 ? o / oa : 0.0f, 8));
      }
      d[3] = static_cast<std::uint8_t>(float_to_code(oa, 8));
    }
    benchmark::ClobberMemory();
  }
  count(state, side * side, 12 * side * side);
}
BENCHMARK(BM_naive_float_src_over)->Arg(2048)->Arg(4096)->Unit(benchmark::kMillisecond);

// --- ImageMagick, as a process ----------------------------------------------------

// Two 2048² RGBA PNGs in a scratch folder, written once, removed at exit.
struct MagickFiles {
  quality::TempDir dir{"composite_bench"};
  fs::path fg = dir / "fg.png", bg = dir / "bg.png", out = dir / "out.png";
  bool ok = write_image(fg, random_image(2048, RGBA8888, 1).view()) &&
            write_image(bg, random_image(2048, RGBA8888, 2).view());
};

const MagickFiles& magick_files() {
  static const MagickFiles files;
  return files;
}

// `composite -compose src-over FG BG OUT` (decode both PNGs, composite,
// encode one) minus `convert BG FG -delete 0 OUT` (decode both, encode one):
// the time ImageMagick spends compositing. Counters give both wholes.
void BM_imagemagick_src_over_2048(benchmark::State& state) {
  const MagickFiles& f = magick_files();
  if (!f.ok) {
    state.SkipWithError("could not write the test PNGs");
    return;
  }
  using quality::quote;
  bench::time_against_baseline(
      state, "composite",
      "composite -compose src-over " + quote(f.fg) + " " + quote(f.bg) + " " + quote(f.out),
      "convert " + quote(f.bg) + " " + quote(f.fg) + " -delete 0 " + quote(f.out));
  count(state, 2048 * 2048, 12 * 2048 * 2048);
}
BENCHMARK(BM_imagemagick_src_over_2048)
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

}  // namespace
