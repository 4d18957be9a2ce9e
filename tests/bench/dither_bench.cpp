// Dithering a 2048×2048 photograph-like RGB888 image (12 MiB; the size the
// issue fixes, because Debian's ImageMagick policy caps its memory and
// bigger images measure its disk cache), each beside ImageMagick doing the
// same work on the same image, and memcpy of the same bytes:
// - Floyd–Steinberg to 1 bit, the image's grey (linear light, our default;
//   and in code values, ImageMagick's domain) against
//   `convert in.ppm -colorspace gray -dither FloydSteinberg -monochrome out.pbm`;
// - Floyd–Steinberg to a 16-colour palette (k-means of the image, made once)
//   against `convert in.ppm -dither FloydSteinberg -remap palette.ppm out.ppm`;
// - Bayer 8×8 per channel (2 levels each) against
//   `convert in.ppm -ordered-dither o8x8 out.ppm`;
// - blue noise per channel, with the 64×64 mask made inside the call (as the
//   command line does) and given ready-made; ImageMagick has no blue-noise
//   mask, so its o8x8 run above, the same work per pixel (one threshold
//   lookup and compare per channel), is the comparison.
// ImageMagick runs as a process, timed by the wall clock (manual time),
// minus the baseline `convert in.ppm out.ppm` (decode and encode) measured
// in the same iteration. PPM keeps the codec cost small and near the same
// in both; the 1-bit case writes a PBM, 24 times smaller than the baseline's
// PPM, so its difference slightly understates ImageMagick's dithering time.
// Without `convert` on PATH those runs are skipped with an error.
// Items are pixels: items_per_second / 1e6 is Mpx/s, from the wall clock for
// every run (ours by UseRealTime), so the columns compare when the machine
// is shared.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "../framebuffer/photo_like_image.hpp"
#include "bench/external_process.hpp"
#include "colourconv/fb/dither.hpp"
#include "colourconv/fb/quantise.hpp"

namespace {

using namespace colourconv;
using namespace colourconv::fb;
namespace fs = std::filesystem;

constexpr std::size_t kSide = 2048;
constexpr std::int64_t kPixels = static_cast<std::int64_t>(kSide * kSide);

const Image& photo() {
  static const Image image = test::photo_like_image(kSide, kSide, 2024);
  return image;
}

const Palette& palette16() {
  static const Palette p = [] {
    QuantiseOptions o;
    o.colours = 16;
    return quantise(photo().view(), o)->palette;
  }();
  return p;
}

void pixels(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations() * kPixels);
}

void BM_memcpy_rgb888_2048(benchmark::State& state) {
  const std::size_t bytes = 3 * kSide * kSide;
  std::vector<unsigned char> src(bytes, 0x5a), dst(bytes);
  for (auto _ : state) {
    std::memcpy(dst.data(), src.data(), bytes);
    benchmark::ClobberMemory();
  }
  pixels(state);
}
BENCHMARK(BM_memcpy_rgb888_2048)->UseRealTime()->Unit(benchmark::kMillisecond);

void run_dither(benchmark::State& state, const DitherTarget& target, const DitherOptions& o) {
  const Image& image = photo();
  for (auto _ : state) {
    Result<Image> out = dither(image.view(), target, o);
    if (!out) {
      state.SkipWithError(out.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(out->bytes().data());
  }
  pixels(state);
}

// One worker, as ImageMagick is held to below; the _threads benchmarks set
// their own count.
DitherOptions options(DitherMethod method, std::int64_t encoded) {
  DitherOptions o;
  o.method = method;
  o.domain = encoded ? Domain::Encoded : Domain::Linear;
  o.threads = 1;
  return o;
}

// Arg: 0 linear light, 1 code values.
void BM_floyd_steinberg_grey1(benchmark::State& state) {
  run_dither(state, DitherTarget::grey(2), options(DitherMethod::FloydSteinberg, state.range(0)));
}
BENCHMARK(BM_floyd_steinberg_grey1)
    ->UseRealTime()
    ->Arg(0)
    ->Arg(1)
    ->ArgName("encoded")
    ->Unit(benchmark::kMillisecond);

void BM_floyd_steinberg_grey1_serpentine(benchmark::State& state) {
  DitherOptions o = options(DitherMethod::FloydSteinberg, 0);
  o.serpentine = true;
  run_dither(state, DitherTarget::grey(2), o);
}
BENCHMARK(BM_floyd_steinberg_grey1_serpentine)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_jarvis_judice_ninke_grey1(benchmark::State& state) {
  run_dither(state, DitherTarget::grey(2), options(DitherMethod::JarvisJudiceNinke, 0));
}
BENCHMARK(BM_jarvis_judice_ninke_grey1)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_floyd_steinberg_palette16(benchmark::State& state) {
  palette16();
  run_dither(state, DitherTarget::to_palette(palette16()),
             options(DitherMethod::FloydSteinberg, state.range(0)));
}
BENCHMARK(BM_floyd_steinberg_palette16)
    ->UseRealTime()
    ->Arg(0)
    ->Arg(1)
    ->ArgName("encoded")
    ->Unit(benchmark::kMillisecond);

// The wavefront: Arg the workers (1: one pass on the calling thread), in
// linear light; the same bytes for every count.
void BM_floyd_steinberg_palette16_threads(benchmark::State& state) {
  DitherOptions o = options(DitherMethod::FloydSteinberg, 0);
  o.threads = static_cast<unsigned>(state.range(0));
  run_dither(state, DitherTarget::to_palette(palette16()), o);
}
BENCHMARK(BM_floyd_steinberg_palette16_threads)
    ->UseRealTime()
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond);

void BM_floyd_steinberg_rgb565_threads(benchmark::State& state) {
  DitherOptions o = options(DitherMethod::FloydSteinberg, 0);
  o.threads = static_cast<unsigned>(state.range(0));
  run_dither(state, DitherTarget::pixel_format(formats::RGB565), o);
}
BENCHMARK(BM_floyd_steinberg_rgb565_threads)
    ->UseRealTime()
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond);

void BM_floyd_steinberg_rgb565(benchmark::State& state) {
  run_dither(state, DitherTarget::pixel_format(formats::RGB565),
             options(DitherMethod::FloydSteinberg, state.range(0)));
}
BENCHMARK(BM_floyd_steinberg_rgb565)
    ->UseRealTime()
    ->Arg(0)
    ->Arg(1)
    ->ArgName("encoded")
    ->Unit(benchmark::kMillisecond);

void BM_bayer8_rgb(benchmark::State& state) {
  run_dither(state, DitherTarget::per_channel(2), options(DitherMethod::Bayer8, 1));
}
BENCHMARK(BM_bayer8_rgb)->UseRealTime()->Unit(benchmark::kMillisecond);

// The byte kernel at Highway's portable fallback, and the float engine it replaces.
void BM_bayer8_rgb_scalar(benchmark::State& state) {
  DitherOptions o = options(DitherMethod::Bayer8, 1);
  o.simd = SimdLevel::Scalar;
  run_dither(state, DitherTarget::per_channel(2), o);
}
BENCHMARK(BM_bayer8_rgb_scalar)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_bayer8_rgb_float_engine(benchmark::State& state) {
  DitherOptions o = options(DitherMethod::Bayer8, 1);
  o.fast_paths = false;
  run_dither(state, DitherTarget::per_channel(2), o);
}
BENCHMARK(BM_bayer8_rgb_float_engine)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_bayer8_grey1(benchmark::State& state) {
  run_dither(state, DitherTarget::grey(2), options(DitherMethod::Bayer8, 1));
}
BENCHMARK(BM_bayer8_grey1)->UseRealTime()->Unit(benchmark::kMillisecond);

// Arg: 0 the mask made in each call, 1 made once and given.
void BM_blue_noise_rgb(benchmark::State& state) {
  DitherOptions o = options(DitherMethod::BlueNoise, 1);
  if (state.range(0)) o.mask = std::make_shared<const ThresholdMask>(*blue_noise_mask());
  run_dither(state, DitherTarget::per_channel(2), o);
}
BENCHMARK(BM_blue_noise_rgb)
    ->UseRealTime()
    ->Arg(0)
    ->Arg(1)
    ->ArgName("cached_mask")
    ->Unit(benchmark::kMillisecond);

// --- ImageMagick ------------------------------------------------------------------------

// The photograph and the palette as PPMs in a scratch folder, written once,
// removed at exit.
struct MagickFiles {
  quality::TempDir dir{"dither_bench"};
  fs::path in = dir / "in.ppm", palette = dir / "palette.ppm", out = dir / "out.ppm",
           out_bits = dir / "out.pbm";
  MagickFiles() {
    quality::write_ppm(in, photo());
    quality::write_ppm(palette, quality::palette_strip(palette16()));
  }
};

const MagickFiles& magick_files() {
  static const MagickFiles files;
  return files;
}

// `convert in.ppm ARGS OUT` minus `convert in.ppm out.ppm`, each iteration,
// on one thread (MAGICK_THREAD_LIMIT=1: its OpenMP loops, ordered dithering
// among them, would otherwise take every core).
void imagemagick(benchmark::State& state, const std::string& args, bool bits) {
  const MagickFiles& f = magick_files();
  using quality::quote;
  const std::string convert = "MAGICK_THREAD_LIMIT=1 convert ";
  bench::time_against_baseline(
      state, "convert", convert + quote(f.in) + " " + args + " " + quote(bits ? f.out_bits : f.out),
      convert + quote(f.in) + " " + quote(f.out));
  pixels(state);
}

void BM_imagemagick_floyd_steinberg_grey1(benchmark::State& state) {
  imagemagick(state, "-colorspace gray -dither FloydSteinberg -monochrome", true);
}
BENCHMARK(BM_imagemagick_floyd_steinberg_grey1)
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

void BM_imagemagick_floyd_steinberg_palette16(benchmark::State& state) {
  imagemagick(state, "-dither FloydSteinberg -remap " + quality::quote(magick_files().palette),
              false);
}
BENCHMARK(BM_imagemagick_floyd_steinberg_palette16)
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

void BM_imagemagick_ordered_o8x8(benchmark::State& state) {
  imagemagick(state, "-ordered-dither o8x8", false);
}
BENCHMARK(BM_imagemagick_ordered_o8x8)
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

}  // namespace
