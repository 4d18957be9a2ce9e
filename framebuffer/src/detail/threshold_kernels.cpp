// The threshold byte kernel (threshold_kernels.hpp), written once with
// Highway. This file is included once per target by foreach_target.h.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "detail/threshold_kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include "detail/threshold_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace colourconv::fb::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Lanes(d) bytes a step, the tail one byte at a time by the same rule.
void ThresholdBytes(const std::uint8_t* HWY_RESTRICT in, const std::uint8_t* HWY_RESTRICT boundary,
                    const std::uint8_t* HWY_RESTRICT low, const std::uint8_t* HWY_RESTRICT high,
                    std::uint8_t* HWY_RESTRICT out, std::size_t n) {
  const hn::ScalableTag<std::uint8_t> d;
  const std::size_t lanes = hn::Lanes(d);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    const auto above = hn::Gt(hn::LoadU(d, in + i), hn::LoadU(d, boundary + i));
    hn::StoreU(hn::IfThenElse(above, hn::LoadU(d, high + i), hn::LoadU(d, low + i)), d, out + i);
  }
  for (; i < n; ++i) out[i] = in[i] > boundary[i] ? high[i] : low[i];
}

}  // namespace colourconv::fb::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace colourconv::fb::detail {

HWY_EXPORT(ThresholdBytes);

ThresholdBytesPath find_threshold_bytes_kernel(const SimdTarget& target) {
  return {kernel_name({"ordered-bytes"}, target),
          HWY_DISPATCH_TABLE(ThresholdBytes)[dispatch_index(target.bits)]};
}

}  // namespace colourconv::fb::detail
#endif  // HWY_ONCE
