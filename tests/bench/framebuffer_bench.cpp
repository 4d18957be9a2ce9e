// Frame-buffer conversions on a 4096×4096 image (48–256 MiB, beyond any
// cache) beside, in the same run, memcpy of the same bytes and a naive
// per-pixel loop doing the same work. Items are pixels; bytes are the bytes
// read plus the bytes written (memcpy's are twice its size), so the
// bytes-per-second columns compare directly.
#include <benchmark/benchmark.h>

#include <cstring>
#include <random>
#include <utility>
#include <vector>

#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/pipeline.hpp"
#include "colourconv/fb/sample_rules.hpp"

namespace {

using namespace colourconv::fb;
using namespace colourconv::fb::formats;

constexpr std::size_t kSide = 4096;

Image random_image(const PixelFormat& f) {
  Image image = *Image::make(kSide, kSide, f);
  std::mt19937 random(7);
  for (auto& b : image.bytes()) b = static_cast<std::byte>(random());
  return image;
}

void count(benchmark::State& state, std::size_t bytes_read, std::size_t bytes_written) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kSide * kSide));
  state.SetBytesProcessed(
      static_cast<std::int64_t>(state.iterations() * (bytes_read + bytes_written)));
}

void BM_memcpy(benchmark::State& state) {
  const std::size_t bytes = static_cast<std::size_t>(state.range(0)) * kSide * kSide;
  std::vector<unsigned char> src(bytes, 0x5a), dst(bytes);
  for (auto _ : state) {
    std::memcpy(dst.data(), src.data(), bytes);
    benchmark::ClobberMemory();
  }
  count(state, bytes, bytes);
}
// 3 and 4 bytes a pixel: the RGB888 and RGBA8888 images.
BENCHMARK(BM_memcpy)->Arg(3)->Arg(4)->Unit(benchmark::kMillisecond);

// A prebuilt plan, RGB888 sRGB → Display P3 (decode, matrix, encode per
// pixel), on 1 and 2 workers: the strips' scaling, in the same run. Real
// time, since the work is on other threads.
void BM_pipeline_threads(benchmark::State& state) {
  const Image src = random_image(RGB888);
  Image dst = *Image::make(kSide, kSide, RGB888);
  dst.set_space(*colourconv::rgb_space_by_name("display-p3"));
  const Pipeline plan = *Pipeline::make(src.view(), std::as_const(dst).view());
  const RunOptions run{static_cast<unsigned>(state.range(0)), nullptr};
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan.run(src.view(), dst.view(), run));
    benchmark::ClobberMemory();
  }
  count(state, src.bytes().size(), dst.bytes().size());
}
BENCHMARK(BM_pipeline_threads)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void convert_benchmark(benchmark::State& state, const PixelFormat& from, const PixelFormat& to,
                       SimdLevel level) {
  const Image src = random_image(from);
  Image dst = *Image::make(kSide, kSide, to);
  ConvertOptions options;
  options.simd = level;
  options.threads = 1;  // the kernels against memcpy and the naive loops, one core each
  for (auto _ : state) {
    benchmark::DoNotOptimize(convert(src.view(), dst.view(), options));
    benchmark::ClobberMemory();
  }
  count(state, src.bytes().size(), dst.bytes().size());
}

BENCHMARK_CAPTURE(convert_benchmark, RGB888_to_BGR888, RGB888, BGR888, SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_benchmark, RGB888_to_BGR888_scalar, RGB888, BGR888, SimdLevel::Scalar)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_benchmark, RGBA8888_to_BGRA8888, RGBA8888, BGRA8888, SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_benchmark, RGBA8888_to_BGRA8888_scalar, RGBA8888, BGRA8888,
                  SimdLevel::Scalar)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_benchmark, RGB888_to_RGBA8888, RGB888, RGBA8888, SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_benchmark, RGB888_to_RGBA8888_scalar, RGB888, RGBA8888, SimdLevel::Scalar)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_benchmark, RGB888_to_RGB565, RGB888, RGB565, SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_benchmark, RGB888_to_RGB565_scalar, RGB888, RGB565, SimdLevel::Scalar)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_benchmark, RGB888_to_RGB32F, RGB888, RGB32F, SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_benchmark, RGB888_to_RGB32F_scalar, RGB888, RGB32F, SimdLevel::Scalar)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_benchmark, RGB32F_to_RGB888, RGB32F, RGB888, SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_benchmark, RGB32F_to_RGB888_scalar, RGB32F, RGB888, SimdLevel::Scalar)
    ->Unit(benchmark::kMillisecond);

// The general path on a pair without a fast path, for scale.
BENCHMARK_CAPTURE(convert_benchmark, RGB888_to_RGBA4444_general, RGB888, RGBA4444, SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);

// --- naive per-pixel loops: the obvious code for each job ---------------------------

void BM_naive_RGB888_to_BGR888(benchmark::State& state) {
  const Image src = random_image(RGB888);
  Image dst = *Image::make(kSide, kSide, BGR888);
  for (auto _ : state) {
    const std::byte* s = src.bytes().data();
    std::byte* d = dst.bytes().data();
    for (std::size_t i = 0; i < kSide * kSide; ++i, s += 3, d += 3)
      d[0] = s[2], d[1] = s[1], d[2] = s[0];
    benchmark::ClobberMemory();
  }
  count(state, src.bytes().size(), dst.bytes().size());
}
BENCHMARK(BM_naive_RGB888_to_BGR888)->Unit(benchmark::kMillisecond);

void BM_naive_RGBA8888_to_BGRA8888(benchmark::State& state) {
  const Image src = random_image(RGBA8888);
  Image dst = *Image::make(kSide, kSide, BGRA8888);
  for (auto _ : state) {
    const std::byte* s = src.bytes().data();
    std::byte* d = dst.bytes().data();
    for (std::size_t i = 0; i < kSide * kSide; ++i, s += 4, d += 4)
      d[0] = s[2], d[1] = s[1], d[2] = s[0], d[3] = s[3];
    benchmark::ClobberMemory();
  }
  count(state, src.bytes().size(), dst.bytes().size());
}
BENCHMARK(BM_naive_RGBA8888_to_BGRA8888)->Unit(benchmark::kMillisecond);

void BM_naive_RGB888_to_RGB565(benchmark::State& state) {
  const Image src = random_image(RGB888);
  Image dst = *Image::make(kSide, kSide, RGB565);
  for (auto _ : state) {
    const auto* s = reinterpret_cast<const std::uint8_t*>(src.bytes().data());
    auto* d = reinterpret_cast<std::uint8_t*>(dst.bytes().data());
    for (std::size_t i = 0; i < kSide * kSide; ++i, s += 3, d += 2) {
      const unsigned w = (s[0] * 31 * 2 + 255) / 510 << 11 | (s[1] * 63 * 2 + 255) / 510 << 5 |
                         (s[2] * 31 * 2 + 255) / 510;
      d[0] = static_cast<std::uint8_t>(w), d[1] = static_cast<std::uint8_t>(w >> 8);
    }
    benchmark::ClobberMemory();
  }
  count(state, src.bytes().size(), dst.bytes().size());
}
BENCHMARK(BM_naive_RGB888_to_RGB565)->Unit(benchmark::kMillisecond);

void BM_naive_RGB888_to_RGB32F(benchmark::State& state) {
  const Image src = random_image(RGB888);
  Image dst = *Image::make(kSide, kSide, RGB32F);
  for (auto _ : state) {
    const auto* s = reinterpret_cast<const std::uint8_t*>(src.bytes().data());
    auto* d = reinterpret_cast<float*>(dst.bytes().data());
    for (std::size_t i = 0; i < 3 * kSide * kSide; ++i) d[i] = s[i] / 255.0f;
    benchmark::ClobberMemory();
  }
  count(state, src.bytes().size(), dst.bytes().size());
}
BENCHMARK(BM_naive_RGB888_to_RGB32F)->Unit(benchmark::kMillisecond);

}  // namespace
