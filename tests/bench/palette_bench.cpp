// Nearest-colour mapping of a 3840×2160 RGB888 photograph-like image to a
// palette of 16 (cga) and 256 (vga256) entries, in OKLab:
// - map_to_palette with a fresh NearestColour each iteration (cold: the
//   8-bit table is filled as the image is mapped), as a caller pays it once,
//   on 1 and 2 threads;
// - the same search reused (warm: the table already filled);
// - convert() RGB888 → INDEXED8, which goes through NearestColour::nearest;
// - the worst case for the table: uniformly random pixels (every cell of
//   the table is filled, as for no real image);
// - the naive loop: each pixel's coordinates, then every entry
//   (NearestColour::nearest_brute_force), the reference the others equal.
// Items are pixels: items_per_second / 1e6 is Mpx/s. The map_to_palette
// runs report wall time and the whole process's CPU time (two threads).
#include <benchmark/benchmark.h>

#include "../framebuffer/photo_like_image.hpp"
#include "colourconv/fb/builtin_palettes.hpp"
#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/nearest_colour.hpp"
#include "colourconv/fb/quantise.hpp"

namespace {

using namespace colourconv;
using namespace colourconv::fb;

constexpr std::size_t kWidth = 3840, kHeight = 2160;

const Image& image_4k() {
  static const Image image = test::photo_like_image(kWidth, kHeight, 2024);
  return image;
}

const Image& noise_4k() {
  static const Image image = [] {
    Image im = *Image::make(kWidth, kHeight, formats::RGB888);
    std::uint64_t state = 99;
    for (std::size_t y = 0; y < kHeight; ++y)
      for (std::size_t x = 0; x < 3 * kWidth; ++x)
        im.view().row(y)[x] = static_cast<std::byte>(test::splitmix64(state) >> 56);
    return im;
  }();
  return image;
}

const Palette& palette_of(std::int64_t entries) {
  static const Palette cga = *builtin_palette("cga"), vga = *builtin_palette("vga256");
  return entries == 16 ? cga : vga;
}

void set_pixels(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kWidth * kHeight));
}

// random_pixels 0: the photograph; 1: the worst case, uniform noise.
void BM_map_to_palette_cold(benchmark::State& state) {
  const Image& image = state.range(2) ? noise_4k() : image_4k();
  const Palette& palette = palette_of(state.range(0));
  for (auto _ : state) {
    Result<Image> out = map_to_palette(image.view(), palette, MatchSpace::OKLab,
                                       static_cast<std::size_t>(state.range(1)));
    benchmark::DoNotOptimize(out);
  }
  set_pixels(state);
}
BENCHMARK(BM_map_to_palette_cold)
    ->ArgsProduct({{16, 256}, {1, 2}, {0, 1}})
    ->ArgNames({"entries", "threads", "random_pixels"})
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_nearest8_warm(benchmark::State& state) {
  const Image& image = image_4k();
  const NearestColour nearest(palette_of(state.range(0)));
  Image out = *Image::make(kWidth, kHeight, formats::INDEXED8);
  const auto map = [&] {
    for (std::size_t y = 0; y < kHeight; ++y) {
      const std::byte* src = image.view().row(y);
      std::byte* dst = out.view().row(y);
      for (std::size_t x = 0; x < kWidth; ++x, src += 3)
        dst[x] = static_cast<std::byte>(nearest.nearest8(static_cast<std::uint8_t>(src[0]),
                                                         static_cast<std::uint8_t>(src[1]),
                                                         static_cast<std::uint8_t>(src[2])));
    }
  };
  map();  // fill the table
  for (auto _ : state) {
    map();
    benchmark::ClobberMemory();
  }
  set_pixels(state);
}
BENCHMARK(BM_nearest8_warm)->Arg(16)->Arg(256)->Unit(benchmark::kMillisecond);

void BM_convert_to_indexed8(benchmark::State& state) {
  const Image& image = image_4k();
  Image out = *Image::make(kWidth, kHeight, formats::INDEXED8);
  out.set_palette(palette_of(state.range(0)));
  for (auto _ : state) {
    Result<ConvertReport> r = convert(image.view(), out.view());
    benchmark::DoNotOptimize(r);
  }
  set_pixels(state);
}
BENCHMARK(BM_convert_to_indexed8)->Arg(16)->Arg(256)->Unit(benchmark::kMillisecond);

void BM_naive_brute_force(benchmark::State& state) {
  const Image& image = image_4k();
  const NearestColour nearest(palette_of(state.range(0)));
  Image out = *Image::make(kWidth, kHeight, formats::INDEXED8);
  for (auto _ : state) {
    for (std::size_t y = 0; y < kHeight; ++y) {
      const std::byte* src = image.view().row(y);
      std::byte* dst = out.view().row(y);
      for (std::size_t x = 0; x < kWidth; ++x, src += 3)
        dst[x] = static_cast<std::byte>(nearest.nearest_brute_force(
            static_cast<std::uint8_t>(src[0]) / 255.0f, static_cast<std::uint8_t>(src[1]) / 255.0f,
            static_cast<std::uint8_t>(src[2]) / 255.0f));
    }
    benchmark::ClobberMemory();
  }
  set_pixels(state);
}
BENCHMARK(BM_naive_brute_force)->Arg(16)->Arg(256)->Unit(benchmark::kMillisecond)->Iterations(1);

// quantise() to 256 colours (k-means seeded by median cut, in OKLab) of a
// 1024² photograph-like image with sensor-like noise (σ 3 and 12 codes: many
// distinct colours, as in a real photograph), on 1 thread and on all; the
// baseline in the same run is map_to_palette of the result (one cold
// NearestColour), which any quantiser must also pay.
void BM_quantise_256(benchmark::State& state) {
  static const Image low = test::photo_like_image(1024, 1024, 5, 3.0),
                     high = test::photo_like_image(1024, 1024, 5, 12.0);
  const Image& image = state.range(0) == 3 ? low : high;
  QuantiseOptions o;
  o.colours = 256;
  o.threads = static_cast<std::size_t>(state.range(1));
  QuantiseQuality q;
  for (auto _ : state) {
    Result<Quantisation> r = quantise(image.view(), o);
    q = r->quality;
    benchmark::DoNotOptimize(r);
  }
  state.counters["distinct"] = static_cast<double>(q.distinct_colours);
  state.counters["iterations"] = q.iterations;
  state.counters["mean_dE00"] = q.mean_delta_E_2000;
  state.SetItemsProcessed(state.iterations() * 1024 * 1024);
}
BENCHMARK(BM_quantise_256)
    ->ArgsProduct({{3, 12}, {1, 0}})
    ->ArgNames({"noise", "threads"})
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_quantise_256_baseline_map(benchmark::State& state) {
  static const Image image = test::photo_like_image(1024, 1024, 5, 12.0);
  static const Palette palette = quantise(image.view())->palette;
  for (auto _ : state) {
    Result<Image> out = map_to_palette(image.view(), palette);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations() * 1024 * 1024);
}
BENCHMARK(BM_quantise_256_baseline_map)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
