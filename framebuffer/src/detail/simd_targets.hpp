// The SIMD targets of the pixel kernels. Each kernel is written once with
// Google Highway and compiled for every target Highway can attain on the
// architecture (on x86 SSSE3, SSE4, AVX2, AVX-512, on Arm NEON and SVE) plus
// its portable fallback — EMU128, or SCALAR where the compiler's EMU128 is
// broken, as GCC's before 12.3 (HWY_COMPILE_ALL_ATTAINABLE, set for the
// whole library, so that every kernel file has the same set). A fast path
// takes one target's function once, when it is chosen, from the table
// HWY_EXPORT makes: `simd_target_for` picks the target, `dispatch_index`
// finds its entry.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "colourconv/fb/pipeline.hpp"

namespace colourconv::fb::detail {

struct SimdTarget {
  std::int64_t bits = 0;  // Highway's HWY_* bit
  std::string name;       // Highway's name in lower case: "avx2", "scalar"
};

// The targets compiled in and supported by this CPU, best first; the
// fallback last.
std::vector<SimdTarget> available_simd_targets();

// The best available target that `level` allows: Scalar the fallback, AVX2
// at most AVX2, AVX512 at most AVX-512, Best the best. (On Arm, AVX2 and
// AVX512 allow NEON and SVE.)
SimdTarget simd_target_for(SimdLevel level);

// The entry of `target` in a HWY_EXPORT table of any kernel file.
std::size_t dispatch_index(std::int64_t target) noexcept;

// A fast path's name, as reports give it: `parts` in lower case joined by
// '-', then '/' and the target's name — "rgb888-bgr888/avx3".
std::string kernel_name(std::initializer_list<std::string_view> parts, const SimdTarget& target);

}  // namespace colourconv::fb::detail
