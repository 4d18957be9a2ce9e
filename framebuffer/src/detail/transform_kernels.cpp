// The 8-bit RGB transform kernel (transform_kernels.hpp), written once with
// Highway. This file is included once per target by foreach_target.h.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "detail/transform_kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include "detail/transform_kernels.hpp"

#ifndef COLOURCONV_TRANSFORM_KERNELS_ONCE
#define COLOURCONV_TRANSFORM_KERNELS_ONCE
namespace colourconv::fb::detail {
namespace {

using P = Transform8Params;

std::uint8_t u8(std::byte b) {
  return static_cast<std::uint8_t>(b);
}

// Destination pixel `out` from the source pixel `in` and its converted R, G, B.
void write_pixel(const std::byte* in, const std::uint8_t* rgb, std::byte* out, const P& p) {
  for (std::size_t j = 0; j < p.out_bytes; ++j) {
    const std::uint8_t s = p.destination[j];
    out[j] = s < 3                 ? std::byte{rgb[s]}
             : s == P::kOpaqueByte ? std::byte{0xFF}
                                   : in[s - P::kFromSource];
  }
}

// The R, G, B of source pixel `in`.
void read_rgb(const std::byte* in, std::uint8_t* rgb, const P& p) {
  for (std::size_t c = 0; c < 3; ++c) rgb[c] = u8(in[p.source_rgb[c]]);
}

// Pixels one at a time through Transform::apply: the reference the vector
// loop reproduces, and its tail.
void transform_pixels(const Transform& t, const std::byte* src, std::byte* dst, std::size_t width,
                      const P& p) {
  std::uint8_t in[3], out[3];
  for (std::size_t x = 0; x < width; ++x, src += p.in_bytes, dst += p.out_bytes) {
    read_rgb(src, in, p);
    t.apply(std::span<const std::uint8_t>(in, 3), std::span<std::uint8_t>(out, 3));
    write_pixel(src, out, dst, p);
  }
}

// The pixels of a vector the kernel marked near a threshold, by the double path.
void redo_exactly(const Transform& t, const std::byte* src, std::byte* dst,
                  const std::int32_t* near, std::size_t lanes, const P& p) {
  std::uint8_t in[3], out[3];
  for (std::size_t x = 0; x < lanes; ++x) {
    if (near[x] == 0) continue;
    const std::byte* s = src + p.in_bytes * x;
    read_rgb(s, in, p);
    t.apply_exactly(in, out);
    write_pixel(s, out, dst + p.out_bytes * x, p);
  }
}

}  // namespace
}  // namespace colourconv::fb::detail
#endif

HWY_BEFORE_NAMESPACE();
namespace colourconv::fb::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D8, class V8>
HWY_INLINE V8 PickByte(D8 d8, std::uint8_t s, V8 r, V8 g, V8 b, V8 c0, V8 c1, V8 c2, V8 c3) {
  switch (s) {
    case 0:
      return r;
    case 1:
      return g;
    case 2:
      return b;
    case P::kFromSource:
      return c0;
    case P::kFromSource + 1:
      return c1;
    case P::kFromSource + 2:
      return c2;
    case P::kFromSource + 3:
      return c3;
    default:
      return hn::Set(d8, 0xFF);
  }
}

template <class V8>
HWY_INLINE V8 PickSource(std::uint8_t s, V8 c0, V8 c1, V8 c2, V8 c3) {
  return s == 0 ? c0 : s == 1 ? c1 : s == 2 ? c2 : c3;
}

// One lane count of pixels (that of float vectors) at a time: the samples
// decoded by table, the folded matrix and the error bound in float, the
// codes from the threshold cells, as Transform::apply and
// CodeThresholds::decide compute them in scalar. The six table lookups a
// pixel (three decodings, three cells) are most of the time: a lookup costs
// about as much as a load per lane on every x86 target, gathered or not
// (BM_table_lookup in the benchmarks). Splitting the loop in two passes, so
// that the cells' gathers wait on loads rather than on arithmetic, measured
// no faster.
template <std::size_t In, std::size_t Out, bool Undecided>
void Transform8Rows(const Transform& t, const std::byte* src_bytes, std::byte* dst_bytes,
                    std::size_t width, const P& p) {
  const Transform::EightBitPlan plan = t.eight_bit_plan();
  const CodeThresholds& cells = *plan.thresholds;
  const auto* HWY_RESTRICT src = reinterpret_cast<const std::uint8_t*>(src_bytes);
  auto* HWY_RESTRICT dst = reinterpret_cast<std::uint8_t*>(dst_bytes);
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::RebindToUnsigned<decltype(df)> du;
  const hn::Rebind<std::uint8_t, decltype(df)> d8;
  using VF = hn::Vec<decltype(df)>;
  using VI = hn::Vec<decltype(di)>;
  using V8 = hn::Vec<decltype(d8)>;
  const std::size_t n = hn::Lanes(df);

  const VF zero = hn::Zero(df), one = hn::Set(df, 1.0f), first = hn::Set(df, cells.first());
  const auto first_bits = hn::Set(du, cells.first_bits());
  const auto last_cell = hn::Set(du, cells.last_cell());
  const auto fraction_mask = hn::Set(du, CodeThresholds::kFractionMask);
  const auto undecided = hn::Set(du, CodeThresholds::kUndecided);
  const VF fraction_unit = hn::Set(df, CodeThresholds::kFractionUnit);
  const VF floor_noise = hn::Set(df, cells.floor_noise());
  const VF margin = hn::Set(df, cells.margin());
  const VF lowest = hn::Set(df, cells.lowest()), highest = hn::Set(df, cells.highest());
  const int shift = cells.shift();
  const float* HWY_RESTRICT m = plan.matrix;
  const float* HWY_RESTRICT e = plan.noise;
  const std::uint32_t* HWY_RESTRICT table = cells.cells();

  // Output channel k: its code, and whether it lies near a threshold.
  const auto channel = [&](std::size_t k, VF r, VF g, VF b, auto& near) {
    const VF v =
        hn::Add(hn::Add(hn::Mul(hn::Set(df, m[3 * k]), r), hn::Mul(hn::Set(df, m[3 * k + 1]), g)),
                hn::Mul(hn::Set(df, m[3 * k + 2]), b));
    const VF noise =
        hn::Add(hn::Add(hn::Mul(hn::Set(df, e[3 * k]), r), hn::Mul(hn::Set(df, e[3 * k + 1]), g)),
                hn::Mul(hn::Set(df, e[3 * k + 2]), b));
    const VF c = hn::Min(hn::Max(v, zero), one);
    auto i = hn::ShiftRightSame(hn::Sub(hn::BitCast(du, hn::Max(c, first)), first_bits), shift);
    i = hn::Min(i, last_cell);
    const auto w = hn::GatherIndex(du, table, hn::BitCast(di, i));
    const VF a = hn::BitCast(df, hn::Add(hn::ShiftLeftSame(i, shift), first_bits));
    const VF threshold = hn::Mul(
        a, hn::Mul(hn::ConvertTo(df, hn::BitCast(di, hn::And(w, fraction_mask))), fraction_unit));
    const auto above = hn::Ge(c, threshold);
    const VF bound = hn::Add(noise, floor_noise);
    const auto clear =
        hn::Or(hn::Lt(hn::Add(c, bound), lowest), hn::Gt(hn::Sub(c, bound), highest));
    const auto unsure =
        hn::Or(hn::Le(hn::Abs(hn::Sub(c, threshold)), bound), hn::Gt(bound, hn::Mul(a, margin)));
    near = hn::Or(near, hn::AndNot(clear, unsure));
    if constexpr (Undecided) near = hn::Or(near, hn::RebindMask(df, hn::TestBit(w, undecided)));
    const VI code = hn::BitCast(di, hn::ShiftRight<CodeThresholds::kCodeShift>(w));
    return hn::Sub(code, hn::VecFromMask(di, hn::RebindMask(di, above)));
  };

  HWY_ALIGN std::int32_t near_lanes[HWY_MAX_BYTES / sizeof(float)];
  std::size_t x = 0;
  for (; x + n <= width; x += n) {
    V8 c0, c1, c2, c3;
    if constexpr (In == 4) {
      hn::LoadInterleaved4(d8, src + 4 * x, c0, c1, c2, c3);
    } else {
      hn::LoadInterleaved3(d8, src + 3 * x, c0, c1, c2);
      c3 = hn::Set(d8, 0xFF);
    }
    const VF r = hn::GatherIndex(df, plan.decode,
                                 hn::PromoteTo(di, PickSource(p.source_rgb[0], c0, c1, c2, c3)));
    const VF g = hn::GatherIndex(df, plan.decode,
                                 hn::PromoteTo(di, PickSource(p.source_rgb[1], c0, c1, c2, c3)));
    const VF b = hn::GatherIndex(df, plan.decode,
                                 hn::PromoteTo(di, PickSource(p.source_rgb[2], c0, c1, c2, c3)));
    auto near = hn::FirstN(df, 0);
    const V8 R = hn::DemoteTo(d8, channel(0, r, g, b, near));
    const V8 G = hn::DemoteTo(d8, channel(1, r, g, b, near));
    const V8 B = hn::DemoteTo(d8, channel(2, r, g, b, near));
    const V8 o0 = PickByte(d8, p.destination[0], R, G, B, c0, c1, c2, c3);
    const V8 o1 = PickByte(d8, p.destination[1], R, G, B, c0, c1, c2, c3);
    const V8 o2 = PickByte(d8, p.destination[2], R, G, B, c0, c1, c2, c3);
    if constexpr (Out == 4) {
      const V8 o3 = PickByte(d8, p.destination[3], R, G, B, c0, c1, c2, c3);
      hn::StoreInterleaved4(o0, o1, o2, o3, d8, dst + 4 * x);
    } else {
      hn::StoreInterleaved3(o0, o1, o2, d8, dst + 3 * x);
    }
    if (HWY_UNLIKELY(!hn::AllFalse(df, near))) {
      hn::Store(hn::VecFromMask(di, hn::RebindMask(di, near)), di, near_lanes);
      redo_exactly(t, src_bytes + In * x, dst_bytes + Out * x, near_lanes, n, p);
    }
  }
  transform_pixels(t, src_bytes + In * x, dst_bytes + Out * x, width - x, p);
}

// Tables without undecided cells (the common curves) skip the flag's test.
template <std::size_t In, std::size_t Out>
void Transform8(const Transform& t, const std::byte* s, std::byte* d, std::size_t w, const P& p) {
  if (t.eight_bit_plan().thresholds->undecided_cells() == 0)
    Transform8Rows<In, Out, false>(t, s, d, w, p);
  else
    Transform8Rows<In, Out, true>(t, s, d, w, p);
}

void Transform8_33(const Transform& t, const std::byte* s, std::byte* d, std::size_t w,
                   const P& p) {
  Transform8<3, 3>(t, s, d, w, p);
}
void Transform8_34(const Transform& t, const std::byte* s, std::byte* d, std::size_t w,
                   const P& p) {
  Transform8<3, 4>(t, s, d, w, p);
}
void Transform8_43(const Transform& t, const std::byte* s, std::byte* d, std::size_t w,
                   const P& p) {
  Transform8<4, 3>(t, s, d, w, p);
}
void Transform8_44(const Transform& t, const std::byte* s, std::byte* d, std::size_t w,
                   const P& p) {
  Transform8<4, 4>(t, s, d, w, p);
}

}  // namespace colourconv::fb::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace colourconv::fb::detail {
namespace {

HWY_EXPORT(Transform8_33);
HWY_EXPORT(Transform8_34);
HWY_EXPORT(Transform8_43);
HWY_EXPORT(Transform8_44);

bool rgb_bytes(const PixelFormat& f) {
  if (f.packing != Packing::Bytes || f.sample != SampleType::Unsigned || !f.is_rgb()) return false;
  for (std::size_t i = 0; i < f.channel_count; ++i)
    if (f.fields[i].bits != 8) return false;
  const std::size_t bytes = f.bytes_per_pixel();
  return bytes == 3 || bytes == 4;
}

}  // namespace

std::optional<Transform8Path> find_transform8_path(const PixelFormat& src, const PixelFormat& dst,
                                                   const Transform& transform,
                                                   const SimdTarget& target) {
  if (transform.eight_bit_plan().thresholds == nullptr || !rgb_bytes(src) || !rgb_bytes(dst))
    return std::nullopt;
  // Straight alpha copied, or none written; a pre-multiplied source needs
  // its colours divided first (the general path).
  if (src.alpha == AlphaKind::Premultiplied || dst.alpha == AlphaKind::Premultiplied)
    return std::nullopt;
  Transform8Params p;
  p.in_bytes = static_cast<std::uint8_t>(src.bytes_per_pixel());
  p.out_bytes = static_cast<std::uint8_t>(dst.bytes_per_pixel());
  constexpr Channel kRGB[3] = {Channel::R, Channel::G, Channel::B};
  for (std::size_t c = 0; c < 3; ++c)
    p.source_rgb[c] = static_cast<std::uint8_t>(src.field(kRGB[c])->shift / 8);
  p.destination.fill(P::kOpaqueByte);
  for (std::size_t j = 0; j < p.out_bytes; ++j) {
    const ChannelField* d = nullptr;
    for (std::size_t i = 0; i < dst.channel_count; ++i)
      if (dst.fields[i].shift / 8 == j) d = &dst.fields[i];
    if (d == nullptr || d->channel == Channel::X) continue;
    if (d->channel == Channel::A) {
      if (const ChannelField* a = src.field(Channel::A))
        p.destination[j] = static_cast<std::uint8_t>(P::kFromSource + a->shift / 8);
      continue;
    }
    for (std::uint8_t c = 0; c < 3; ++c)
      if (d->channel == kRGB[c]) p.destination[j] = c;
  }
  const std::size_t i = dispatch_index(target.bits);
  Transform8Kernel kernel = p.in_bytes == 3
                                ? (p.out_bytes == 3 ? HWY_DISPATCH_TABLE(Transform8_33)[i]
                                                    : HWY_DISPATCH_TABLE(Transform8_34)[i])
                                : (p.out_bytes == 3 ? HWY_DISPATCH_TABLE(Transform8_43)[i]
                                                    : HWY_DISPATCH_TABLE(Transform8_44)[i]);
  return Transform8Path{kernel_name({src.name, dst.name, "transform"}, target), kernel, p};
}

}  // namespace colourconv::fb::detail
#endif  // HWY_ONCE
