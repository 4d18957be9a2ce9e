// The byte kernel of ordered dithering between 8-bit images: each sample
// against its place's boundary code, out = in > boundary ? high : low, in
// byte lanes, written once with Highway for every SIMD target
// (simd_targets.hpp). The boundaries are the ordered engine's own decisions
// tabulated (dither_ordered.cpp): for two levels a channel the level of a
// code is monotone in the code, so each (mask cell, channel) is one code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "detail/simd_targets.hpp"

namespace colourconv::fb::detail {

// out[i] = in[i] > boundary[i] ? high[i] : low[i] for i < n.
using ThresholdBytesKernel = void (*)(const std::uint8_t* in, const std::uint8_t* boundary,
                                      const std::uint8_t* low, const std::uint8_t* high,
                                      std::uint8_t* out, std::size_t n);

struct ThresholdBytesPath {
  std::string name;  // "ordered-bytes/avx3"
  ThresholdBytesKernel kernel = nullptr;
};

ThresholdBytesPath find_threshold_bytes_kernel(const SimdTarget& target);

}  // namespace colourconv::fb::detail
