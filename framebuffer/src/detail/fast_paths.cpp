// The fast-path row kernels, written once with Highway and compiled for
// every target (simd_targets.hpp). This file is included once per target by
// foreach_target.h.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "detail/fast_paths.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <bit>
#include <cstring>
#include <string>

#include "colourconv/fb/sample_rules.hpp"
#include "detail/fast_paths.hpp"
#include "detail/simd_targets.hpp"

#ifndef COLOURCONV_FAST_PATHS_ONCE
#define COLOURCONV_FAST_PATHS_ONCE
namespace colourconv::fb::detail {
namespace {

// round(v·31/255) and round(v·63/255) for every 8-bit v (the narrowing rule
// of sample_rules.hpp), as a multiply, an add and a shift that fit 16-bit
// lanes: found by exhaustive search over v = 0–255 and checked again by the
// tests against rescale_code.
constexpr std::uint16_t kTo5Mul = 249, kTo5Add = 1014, kTo5Shift = 11;
constexpr std::uint16_t kTo6Mul = 253, kTo6Add = 505, kTo6Shift = 10;

constexpr std::uint8_t u8(std::byte b) {
  return static_cast<std::uint8_t>(b);
}

// --- one pixel or sample: the reference, and the vector loops' tails ------------

template <std::size_t From, std::size_t To>
void permute_pixels(const std::byte* src, std::byte* dst, std::size_t width,
                    const KernelParams& p) {
  for (std::size_t x = 0; x < width; ++x, src += From, dst += To)
    for (std::size_t j = 0; j < To; ++j)
      dst[j] = p.source_byte[j] == kOpaque ? std::byte{0xFF} : src[p.source_byte[j]];
}

void to565_pixels(const std::byte* src, std::byte* dst, std::size_t width, const KernelParams& p) {
  for (std::size_t x = 0; x < width; ++x, src += 3, dst += 2) {
    const std::uint32_t hi = rescale_code(u8(src[p.source_byte[0]]), 8, 5),
                        mid = rescale_code(u8(src[p.source_byte[1]]), 8, 6),
                        lo = rescale_code(u8(src[p.source_byte[2]]), 8, 5);
    const std::uint32_t w = hi << 11 | mid << 5 | lo;
    dst[0] = std::byte(w & 0xFF), dst[1] = std::byte(w >> 8);
  }
}

void u8_to_f32_samples(const std::byte* src, std::byte* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const float f = code_to_float(u8(src[i]), 8);
    std::memcpy(dst + 4 * i, &f, 4);
  }
}

void f32_to_u8_samples(const std::byte* src, std::byte* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    float f;
    std::memcpy(&f, src + 4 * i, 4);
    dst[i] = std::byte(float_to_code(f, 8));
  }
}

}  // namespace
}  // namespace colourconv::fb::detail
#endif

HWY_BEFORE_NAMESPACE();
namespace colourconv::fb::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Source channel k of a de-interleaved pixel (k < 4), or all ones for
// kOpaque. Vectors are passed by value: on SVE they are sizeless and may not
// sit in an array.
template <class D, class V>
HWY_INLINE V Pick(D d, std::uint8_t k, V c0, V c1, V c2, V c3) {
  switch (k) {
    case 0:
      return c0;
    case 1:
      return c1;
    case 2:
      return c2;
    case 3:
      return c3;
    default:
      return hn::Set(d, 0xFF);
  }
}

// A byte permutation within each pixel: the pixels de-interleaved into one
// vector a channel, the destination's channels picked, interleaved back.
template <std::size_t From, std::size_t To>
void Permute(const std::byte* src_bytes, std::byte* dst_bytes, std::size_t width,
             const KernelParams& p) {
  const auto* HWY_RESTRICT src = reinterpret_cast<const std::uint8_t*>(src_bytes);
  auto* HWY_RESTRICT dst = reinterpret_cast<std::uint8_t*>(dst_bytes);
  const hn::ScalableTag<std::uint8_t> d;
  using V = hn::Vec<decltype(d)>;
  const std::size_t n = hn::Lanes(d);
  std::size_t x = 0;
  for (; x + n <= width; x += n) {
    V c0, c1, c2, c3;
    if constexpr (From == 4) {
      hn::LoadInterleaved4(d, src + 4 * x, c0, c1, c2, c3);
    } else {
      hn::LoadInterleaved3(d, src + 3 * x, c0, c1, c2);
      c3 = hn::Set(d, 0xFF);
    }
    const V o0 = Pick(d, p.source_byte[0], c0, c1, c2, c3);
    const V o1 = Pick(d, p.source_byte[1], c0, c1, c2, c3);
    const V o2 = Pick(d, p.source_byte[2], c0, c1, c2, c3);
    if constexpr (To == 4) {
      const V o3 = Pick(d, p.source_byte[3], c0, c1, c2, c3);
      hn::StoreInterleaved4(o0, o1, o2, o3, d, dst + 4 * x);
    } else {
      hn::StoreInterleaved3(o0, o1, o2, d, dst + 3 * x);
    }
  }
  permute_pixels<From, To>(src_bytes + From * x, dst_bytes + To * x, width - x, p);
}

void Permute33(const std::byte* s, std::byte* d, std::size_t w, const KernelParams& p) {
  Permute<3, 3>(s, d, w, p);
}
void Permute44(const std::byte* s, std::byte* d, std::size_t w, const KernelParams& p) {
  Permute<4, 4>(s, d, w, p);
}
void Permute34(const std::byte* s, std::byte* d, std::size_t w, const KernelParams& p) {
  Permute<3, 4>(s, d, w, p);
}
void Permute43(const std::byte* s, std::byte* d, std::size_t w, const KernelParams& p) {
  Permute<4, 3>(s, d, w, p);
}

// Three 8-bit samples to a 5-6-5 word: each narrowed by its multiply, add
// and shift in 16-bit lanes, the fields shifted into place, the words
// stored little-endian.
void To565(const std::byte* src_bytes, std::byte* dst_bytes, std::size_t width,
           const KernelParams& p) {
  const auto* HWY_RESTRICT src = reinterpret_cast<const std::uint8_t*>(src_bytes);
  const hn::ScalableTag<std::uint16_t> d16;
  const hn::Rebind<std::uint8_t, decltype(d16)> d8;
  using V = hn::Vec<decltype(d16)>;
  const std::size_t n = hn::Lanes(d16);
  const auto narrow5 = [&](V v) {
    return hn::ShiftRight<kTo5Shift>(
        hn::Add(hn::Mul(v, hn::Set(d16, kTo5Mul)), hn::Set(d16, kTo5Add)));
  };
  const auto narrow6 = [&](V v) {
    return hn::ShiftRight<kTo6Shift>(
        hn::Add(hn::Mul(v, hn::Set(d16, kTo6Mul)), hn::Set(d16, kTo6Add)));
  };
  std::size_t x = 0;
  for (; x + n <= width; x += n) {
    hn::Vec<decltype(d8)> a, b, c;
    hn::LoadInterleaved3(d8, src + 3 * x, a, b, c);
    const V c0 = hn::PromoteTo(d16, a), c1 = hn::PromoteTo(d16, b), c2 = hn::PromoteTo(d16, c);
    const V zero = hn::Zero(d16);
    const V hi = narrow5(Pick(d16, p.source_byte[0], c0, c1, c2, zero));
    const V mid = narrow6(Pick(d16, p.source_byte[1], c0, c1, c2, zero));
    const V lo = narrow5(Pick(d16, p.source_byte[2], c0, c1, c2, zero));
    const V w = hn::Or(hn::Or(hn::ShiftLeft<11>(hi), hn::ShiftLeft<5>(mid)), lo);
    // The words' bytes in memory order, little-endian as the 565 word's.
    static_assert(std::endian::native == std::endian::little);
    hn::StoreU(w, d16, reinterpret_cast<std::uint16_t*>(dst_bytes + 2 * x));
  }
  to565_pixels(src_bytes + 3 * x, dst_bytes + 2 * x, width - x, p);
}

// 8-bit codes to floats, c/255 (code_to_float), a sample at a time.
void U8ToF32(const std::byte* src_bytes, std::byte* dst_bytes, std::size_t width,
             const KernelParams& p) {
  const auto* HWY_RESTRICT src = reinterpret_cast<const std::uint8_t*>(src_bytes);
  auto* HWY_RESTRICT dst = reinterpret_cast<float*>(dst_bytes);
  const hn::ScalableTag<float> df;
  const hn::Rebind<std::int32_t, decltype(df)> di;
  const hn::Rebind<std::uint8_t, decltype(df)> d8;
  const std::size_t samples = width * p.source_byte[0], n = hn::Lanes(df);
  const auto scale = hn::Set(df, 255.0f);
  std::size_t i = 0;
  for (; i + n <= samples; i += n) {
    const auto codes = hn::PromoteTo(di, hn::LoadU(d8, src + i));
    hn::StoreU(hn::Div(hn::ConvertTo(df, codes), scale), df, dst + i);
  }
  u8_to_f32_samples(src_bytes + i, dst_bytes + 4 * i, samples - i);
}

// Floats to 8-bit codes, float_to_code's rule: NaN 0, clamped to 0–1,
// ⌊255·v + ½⌋.
void F32ToU8(const std::byte* src_bytes, std::byte* dst_bytes, std::size_t width,
             const KernelParams& p) {
  const auto* HWY_RESTRICT src = reinterpret_cast<const float*>(src_bytes);
  auto* HWY_RESTRICT dst = reinterpret_cast<std::uint8_t*>(dst_bytes);
  const hn::ScalableTag<float> df;
  const hn::Rebind<std::int32_t, decltype(df)> di;
  const hn::Rebind<std::uint8_t, decltype(df)> d8;
  const std::size_t samples = width * p.source_byte[0], n = hn::Lanes(df);
  const auto zero = hn::Zero(df), one = hn::Set(df, 1.0f), scale = hn::Set(df, 255.0f),
             half = hn::Set(df, 0.5f);
  std::size_t i = 0;
  for (; i + n <= samples; i += n) {
    const auto f = hn::LoadU(df, src + i);
    // Min and Max leave NaN to the target; the comparison clears it.
    const auto v = hn::IfThenElseZero(hn::Eq(f, f), hn::Min(hn::Max(f, zero), one));
    const auto codes = hn::ConvertTo(di, hn::Add(hn::Mul(v, scale), half));
    hn::StoreU(hn::DemoteTo(d8, codes), d8, dst + i);
  }
  f32_to_u8_samples(src_bytes + 4 * i, dst_bytes + i, samples - i);
}

}  // namespace colourconv::fb::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace colourconv::fb::detail {
namespace {

HWY_EXPORT(Permute33);
HWY_EXPORT(Permute44);
HWY_EXPORT(Permute34);
HWY_EXPORT(Permute43);
HWY_EXPORT(To565);
HWY_EXPORT(U8ToF32);
HWY_EXPORT(F32ToU8);

bool all_8bit_bytes(const PixelFormat& f) {
  if (f.packing != Packing::Bytes || f.sample != SampleType::Unsigned) return false;
  for (std::size_t i = 0; i < f.channel_count; ++i)
    if (f.fields[i].bits != 8) return false;
  return true;
}

}  // namespace
}  // namespace colourconv::fb::detail

namespace colourconv::fb {

SimdLevel cpu_simd_level() noexcept {
  static const SimdLevel level = [] {
    const std::string best = detail::simd_target_for(SimdLevel::Best).name;
    if (best == detail::simd_target_for(SimdLevel::Scalar).name) return SimdLevel::Scalar;
    if (best == detail::simd_target_for(SimdLevel::AVX2).name) return SimdLevel::AVX2;
    return SimdLevel::AVX512;
  }();
  return level;
}

std::string_view simd_level_name(SimdLevel level) noexcept {
  switch (level) {
    case SimdLevel::Scalar:
      return "scalar";
    case SimdLevel::AVX2:
      return "avx2";
    case SimdLevel::AVX512:
      return "avx512";
    case SimdLevel::Best:
      return "best";
  }
  return "scalar";
}

}  // namespace colourconv::fb

namespace colourconv::fb::detail {

std::optional<FastPath> find_fast_path(const PixelFormat& src, const PixelFormat& dst,
                                       SimdLevel level) {
  return find_fast_path(src, dst, simd_target_for(level));
}

std::optional<FastPath> find_fast_path(const PixelFormat& src, const PixelFormat& dst,
                                       const SimdTarget& target) {
  KernelParams params;
  const std::size_t i = dispatch_index(target.bits);
  RowKernel kernel = nullptr;
  const std::size_t sb = src.bytes_per_pixel(), db = dst.bytes_per_pixel();

  const bool colour_pair = src.is_rgb() && dst.is_rgb();
  // The alpha the general path writes must be a byte copy or 0xFF.
  const bool alpha_copyable = !dst.has_alpha() ? src.alpha != AlphaKind::Premultiplied
                                               : (!src.has_alpha() || src.alpha == dst.alpha);

  if (colour_pair && alpha_copyable && all_8bit_bytes(src) && all_8bit_bytes(dst) &&
      (sb == 3 || sb == 4) && (db == 3 || db == 4)) {
    for (std::size_t j = 0; j < db; ++j) {
      const ChannelField& d = dst.fields[j];
      const ChannelField* s = src.field(d.channel);
      params.source_byte[j] = (d.channel == Channel::X || s == nullptr)
                                  ? kOpaque
                                  : static_cast<std::uint8_t>(s->shift / 8);
    }
    kernel = sb == 3
                 ? (db == 3 ? HWY_DISPATCH_TABLE(Permute33)[i] : HWY_DISPATCH_TABLE(Permute34)[i])
                 : (db == 4 ? HWY_DISPATCH_TABLE(Permute44)[i] : HWY_DISPATCH_TABLE(Permute43)[i]);
  } else if (colour_pair && all_8bit_bytes(src) && sb == 3 && dst.packing == Packing::Word &&
             dst.bits_per_pixel == 16 && !dst.has_alpha() && dst.fields[0].bits == 5 &&
             dst.fields[1].bits == 6 && dst.fields[2].bits == 5) {
    for (std::size_t j = 0; j < 3; ++j)
      params.source_byte[j] =
          static_cast<std::uint8_t>(src.field(dst.fields[j].channel)->shift / 8);
    kernel = HWY_DISPATCH_TABLE(To565)[i];
  } else if (src.channel_count == dst.channel_count && src.alpha == dst.alpha &&
             src.field(Channel::X) == nullptr && !src.is_indexed() &&
             ((all_8bit_bytes(src) && dst.sample == SampleType::Float) ||
              (src.sample == SampleType::Float && all_8bit_bytes(dst)))) {
    for (std::size_t j = 0; j < src.channel_count; ++j)
      if (src.fields[j].channel != dst.fields[j].channel) return std::nullopt;
    params.source_byte[0] = src.channel_count;
    kernel = src.sample == SampleType::Float ? HWY_DISPATCH_TABLE(F32ToU8)[i]
                                             : HWY_DISPATCH_TABLE(U8ToF32)[i];
  } else {
    return std::nullopt;
  }
  return FastPath{kernel_name({src.name, dst.name}, target), kernel, params};
}

}  // namespace colourconv::fb::detail
#endif  // HWY_ONCE
