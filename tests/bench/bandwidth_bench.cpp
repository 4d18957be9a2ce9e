// The memory-bandwidth baseline that frame-buffer benchmarks are reported
// against: memcpy of a 4096×4096 RGB888 buffer (48 MiB, beyond any cache);
// and the cost of one table lookup, which bounds the table-driven kernels.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstring>
#include <random>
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

// Lookups at random indices into a table of 2048 words (8 KiB, in the first
// level cache, the size of the 8-bit encoding's threshold cells): items per
// second are lookups. The 8-bit transform kernel makes six a pixel.
void BM_table_lookup(benchmark::State& state) {
  constexpr std::size_t kTable = 2048, kLookups = 1 << 20;
  std::vector<std::uint32_t> table(kTable), index(kLookups), out(kLookups);
  std::mt19937 random(5);
  for (auto& v : table) v = random();
  for (auto& i : index) i = random() % kTable;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kLookups; ++i) out[i] = table[index[i]];
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kLookups));
}
BENCHMARK(BM_table_lookup)->Unit(benchmark::kMicrosecond);

}  // namespace
