// The memory-bandwidth baseline that frame-buffer benchmarks are reported
// against: memcpy of a 4096×4096 RGB888 buffer (48 MiB, beyond any cache).
#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

#include "colourconv/fb/pixel_format.hpp"

namespace {

void BM_memcpy_RGB888_4096x4096(benchmark::State& state) {
  const std::size_t bytes = colourconv::fb::row_bytes(colourconv::fb::formats::RGB888, 4096) * 4096;
  std::vector<unsigned char> src(bytes, 0x5a), dst(bytes);
  for (auto _ : state) {
    std::memcpy(dst.data(), src.data(), bytes);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_memcpy_RGB888_4096x4096)->Unit(benchmark::kMillisecond);

}  // namespace
