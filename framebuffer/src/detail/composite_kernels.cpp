// The compositing kernels, written once with Highway and compiled for every
// target (simd_targets.hpp). This file is included once per target by
// foreach_target.h.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "detail/composite_kernels.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <algorithm>
#include <cstdint>

#include "colourconv/fb/composite.hpp"
#include "colourconv/fb/premultiply.hpp"
#include "colourconv/fb/sample_rules.hpp"
#include "detail/composite_kernels.hpp"
#include "detail/simd_targets.hpp"

#ifndef COLOURCONV_COMPOSITE_KERNELS_ONCE
#define COLOURCONV_COMPOSITE_KERNELS_ONCE
namespace colourconv::fb::detail {
namespace {

// One pixel, the reference the vectors reproduce: the general path's
// arithmetic (premultiply exactly, then the operator) on Rgba8, with an
// opaque background read as alpha 255 (the operators the opaque kernels
// take leave 255 there, where un-pre-multiplying changes nothing). The three
// colour bytes are treated alike, so R, G, B and B, G, R rows both pass
// through unchanged in order.
template <bool FgPre, int BgBytes>
void composite_pixel(CompositeOperator op, const std::uint8_t* f, std::uint8_t* b) noexcept {
  const Rgba8 fg{f[0], f[1], f[2], f[3]};
  const Rgba8 s = FgPre ? fg : premultiply(fg);
  const Rgba8 d{b[0], b[1], b[2], BgBytes == 4 ? b[3] : std::uint8_t{255}};
  const Rgba8 r = composite(op, s, d);
  b[0] = r.r, b[1] = r.g, b[2] = r.b;
  if constexpr (BgBytes == 4) b[3] = r.a;
}

// One pixel onto a straight-alpha background, the general path's float
// arithmetic exactly: codes to c/255, both sides pre-multiplied, the
// operator, the result un-pre-multiplied and rounded back (float_to_code);
// a pixel the composite leaves unchanged keeps its bytes, as the general
// path keeps them.
template <bool FgPre>
void composite_straight_pixel(CompositeOperator op, const std::uint8_t* f,
                              std::uint8_t* b) noexcept {
  const auto value = [](std::uint8_t c) { return code_to_float(c, 8); };
  const float fa = value(f[3]), ba = value(b[3]);
  const RgbaF s = FgPre ? RgbaF{value(f[0]), value(f[1]), value(f[2]), fa}
                        : RgbaF{premultiply(value(f[0]), fa), premultiply(value(f[1]), fa),
                                premultiply(value(f[2]), fa), fa};
  const RgbaF d{premultiply(value(b[0]), ba), premultiply(value(b[1]), ba),
                premultiply(value(b[2]), ba), ba};
  const RgbaF r = composite(op, s, d);
  if (r.r == d.r && r.g == d.g && r.b == d.b && r.a == d.a) return;
  b[0] = static_cast<std::uint8_t>(float_to_code(unpremultiply(r.r, r.a), 8));
  b[1] = static_cast<std::uint8_t>(float_to_code(unpremultiply(r.g, r.a), 8));
  b[2] = static_cast<std::uint8_t>(float_to_code(unpremultiply(r.b, r.a), 8));
  b[3] = static_cast<std::uint8_t>(float_to_code(r.a, 8));
}

}  // namespace
}  // namespace colourconv::fb::detail
#endif

HWY_BEFORE_NAMESPACE();
namespace colourconv::fb::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// round(x·y/255) in 16- or 32-bit lanes: Blinn's multiply (t = x·y + 128 ≤
// 65153 and t + (t >> 8) ≤ 65407 both fit 16 bits), exactly multiply_255.
template <class D, class V>
HWY_INLINE V Multiply255(D d, V x, V y) {
  const V t = hn::Add(hn::Mul(x, y), hn::Set(d, 128));
  return hn::ShiftRight<8>(hn::Add(t, hn::ShiftRight<8>(t)));
}

// Src-over, Lanes(d16) pixels a step: the samples de-interleaved into one
// vector a channel, widened to 16 bits; s + round(d·(255 − α_s)/255), at
// most 255 (composite()'s saturating src-over), narrowed and interleaved
// back. (Not noexcept: Highway's dispatch table takes plain function
// types.)
template <bool FgPre, int BgBytes>
void SrcOverRow(const std::byte* fg_bytes, std::byte* bg_bytes, std::size_t width) {
  const auto* HWY_RESTRICT fg = reinterpret_cast<const std::uint8_t*>(fg_bytes);
  auto* HWY_RESTRICT bg = reinterpret_cast<std::uint8_t*>(bg_bytes);
  const hn::ScalableTag<std::uint16_t> d16;
  const hn::Rebind<std::uint8_t, decltype(d16)> d8;
  using V = hn::Vec<decltype(d16)>;
  const std::size_t n = hn::Lanes(d16);
  const V full = hn::Set(d16, 255);
  const auto over = [&](V s, V d, V inverse) {
    return hn::Min(hn::Add(s, Multiply255(d16, d, inverse)), full);
  };
  std::size_t x = 0;
  for (; x + n <= width; x += n) {
    hn::Vec<decltype(d8)> r8, g8, b8, a8;
    hn::LoadInterleaved4(d8, fg + 4 * x, r8, g8, b8, a8);
    V r = hn::PromoteTo(d16, r8), g = hn::PromoteTo(d16, g8), b = hn::PromoteTo(d16, b8);
    const V a = hn::PromoteTo(d16, a8);
    if constexpr (!FgPre) {
      r = Multiply255(d16, r, a), g = Multiply255(d16, g, a), b = Multiply255(d16, b, a);
    }
    const V inverse = hn::Sub(full, a);
    hn::Vec<decltype(d8)> dr8, dg8, db8, da8;
    if constexpr (BgBytes == 4) {
      hn::LoadInterleaved4(d8, bg + 4 * x, dr8, dg8, db8, da8);
    } else {
      hn::LoadInterleaved3(d8, bg + 3 * x, dr8, dg8, db8);
    }
    const auto narrow = [&](V v) { return hn::TruncateTo(d8, v); };
    const auto out_r = narrow(over(r, hn::PromoteTo(d16, dr8), inverse));
    const auto out_g = narrow(over(g, hn::PromoteTo(d16, dg8), inverse));
    const auto out_b = narrow(over(b, hn::PromoteTo(d16, db8), inverse));
    if constexpr (BgBytes == 4) {
      const auto out_a = narrow(over(a, hn::PromoteTo(d16, da8), inverse));
      hn::StoreInterleaved4(out_r, out_g, out_b, out_a, d8, bg + 4 * x);
    } else {
      hn::StoreInterleaved3(out_r, out_g, out_b, d8, bg + 3 * x);
    }
  }
  for (; x < width; ++x)
    composite_pixel<FgPre, BgBytes>(CompositeOperator::SrcOver, fg + 4 * x, bg + BgBytes * x);
}

// Any operator, Lanes(d32) pixels a step in 32-bit lanes, where
// c_A·F_A + c_B·F_B (up to 2·255²) fits: round(n/255) = ⌊(n + 127)/255⌋ is
// (t + ⌊t/2⁸⌋ + ⌊t/2¹⁶⌋) >> 8 with t = n + 128, exact for every n to 2·255²
// (checked over all of them), then at most 255.
template <bool FgPre, int BgBytes>
void OperatorRow(const std::byte* fg_bytes, std::byte* bg_bytes, std::size_t width,
                 const CompositeFactors& k) {
  const auto* HWY_RESTRICT fg = reinterpret_cast<const std::uint8_t*>(fg_bytes);
  auto* HWY_RESTRICT bg = reinterpret_cast<std::uint8_t*>(bg_bytes);
  const hn::ScalableTag<std::int32_t> d32;
  const hn::Rebind<std::uint8_t, decltype(d32)> d8;
  using V = hn::Vec<decltype(d32)>;
  using V8 = hn::Vec<decltype(d8)>;
  const std::size_t n = hn::Lanes(d32);
  const V full = hn::Set(d32, 255), rounding = hn::Set(d32, 128);
  const V a_constant = hn::Set(d32, 255 * k.a_constant), a_slope = hn::Set(d32, k.a_slope);
  const V b_constant = hn::Set(d32, 255 * k.b_constant), b_slope = hn::Set(d32, k.b_slope);
  const auto divide_255 = [&](V v) {
    const V t = hn::Add(v, rounding);
    return hn::ShiftRight<8>(hn::Add(hn::Add(t, hn::ShiftRight<8>(t)), hn::ShiftRight<16>(t)));
  };
  std::size_t x = 0;
  for (; x + n <= width; x += n) {
    V8 r8, g8, b8, a8, dr8, dg8, db8, da8;
    hn::LoadInterleaved4(d8, fg + 4 * x, r8, g8, b8, a8);
    V r = hn::PromoteTo(d32, r8), g = hn::PromoteTo(d32, g8), b = hn::PromoteTo(d32, b8);
    const V a = hn::PromoteTo(d32, a8);
    if constexpr (!FgPre) {
      r = Multiply255(d32, r, a), g = Multiply255(d32, g, a), b = Multiply255(d32, b, a);
    }
    V da = full;
    if constexpr (BgBytes == 4) {
      hn::LoadInterleaved4(d8, bg + 4 * x, dr8, dg8, db8, da8);
      da = hn::PromoteTo(d32, da8);
    } else {
      hn::LoadInterleaved3(d8, bg + 3 * x, dr8, dg8, db8);
    }
    const V fa = hn::Add(a_constant, hn::Mul(a_slope, da));
    const V fb = hn::Add(b_constant, hn::Mul(b_slope, a));
    const auto mix = [&](V c_a, V8 c_b) {
      const V sum = hn::Add(hn::Mul(c_a, fa), hn::Mul(hn::PromoteTo(d32, c_b), fb));
      return hn::DemoteTo(d8, hn::Min(divide_255(sum), full));
    };
    const V8 out_r = mix(r, dr8), out_g = mix(g, dg8), out_b = mix(b, db8);
    if constexpr (BgBytes == 4) {
      const V sum = hn::Add(hn::Mul(a, fa), hn::Mul(da, fb));
      const V8 out_a = hn::DemoteTo(d8, hn::Min(divide_255(sum), full));
      hn::StoreInterleaved4(out_r, out_g, out_b, out_a, d8, bg + 4 * x);
    } else {
      hn::StoreInterleaved3(out_r, out_g, out_b, d8, bg + 3 * x);
    }
  }
  for (; x < width; ++x) composite_pixel<FgPre, BgBytes>(k.op, fg + 4 * x, bg + BgBytes * x);
}

// Onto a straight-alpha background in float lanes, a pixel a lane: the
// operations of composite_straight_pixel in its order, so the same floats.
template <bool FgPre>
void StraightRow(const std::byte* fg_bytes, std::byte* bg_bytes, std::size_t width,
                 const CompositeFactors& k) {
  const auto* HWY_RESTRICT fg = reinterpret_cast<const std::uint8_t*>(fg_bytes);
  auto* HWY_RESTRICT bg = reinterpret_cast<std::uint8_t*>(bg_bytes);
  const hn::ScalableTag<float> df;
  const hn::Rebind<std::int32_t, decltype(df)> di;
  const hn::Rebind<std::uint8_t, decltype(df)> d8;
  using VF = hn::Vec<decltype(df)>;
  using V8 = hn::Vec<decltype(d8)>;
  const std::size_t n = hn::Lanes(df);
  const VF k255 = hn::Set(df, 255.0f), one = hn::Set(df, 1.0f), zero = hn::Zero(df),
           half = hn::Set(df, 0.5f);
  const VF a_constant = hn::Set(df, static_cast<float>(k.a_constant)),
           a_slope = hn::Set(df, static_cast<float>(k.a_slope)),
           b_constant = hn::Set(df, static_cast<float>(k.b_constant)),
           b_slope = hn::Set(df, static_cast<float>(k.b_slope));
  const auto value = [&](V8 c) { return hn::Div(hn::ConvertTo(df, hn::PromoteTo(di, c)), k255); };
  // float_to_code(v, 8): v > 0 else 0, below 1 else 1, ⌊255·v + ½⌋.
  const auto code = [&](VF v) {
    const VF low = hn::IfThenElse(hn::Gt(v, zero), v, zero);
    const VF x = hn::IfThenElse(hn::Lt(low, one), low, one);
    return hn::ConvertTo(di, hn::Add(hn::Mul(x, k255), half));
  };
  std::size_t x = 0;
  for (; x + n <= width; x += n) {
    V8 r8, g8, b8, a8, dr8, dg8, db8, da8;
    hn::LoadInterleaved4(d8, fg + 4 * x, r8, g8, b8, a8);
    hn::LoadInterleaved4(d8, bg + 4 * x, dr8, dg8, db8, da8);
    const VF fa = value(a8), ba = value(da8);
    VF fr = value(r8), fgr = value(g8), fb = value(b8);
    if constexpr (!FgPre) fr = hn::Mul(fr, fa), fgr = hn::Mul(fgr, fa), fb = hn::Mul(fb, fa);
    const VF br = hn::Mul(value(dr8), ba), bgr = hn::Mul(value(dg8), ba),
             bb = hn::Mul(value(db8), ba);
    // composite(): c_A·F_A + c_B·F_B, and for `plus` at most 1.
    const VF factor_a = hn::Add(a_constant, hn::Mul(a_slope, ba));
    const VF factor_b = hn::Add(b_constant, hn::Mul(b_slope, fa));
    const auto mix = [&](VF c_a, VF c_b) {
      const VF v = hn::Add(hn::Mul(c_a, factor_a), hn::Mul(c_b, factor_b));
      return k.plus ? hn::Min(v, one) : v;
    };
    const VF orr = mix(fr, br), org = mix(fgr, bgr), orb = mix(fb, bb), ora = mix(fa, ba);
    const auto keep = hn::RebindMask(di, hn::And(hn::And(hn::Eq(orr, br), hn::Eq(org, bgr)),
                                                 hn::And(hn::Eq(orb, bb), hn::Eq(ora, ba))));
    // unpremultiply(): c/α where α > 0, else 0.
    const auto covered = hn::Gt(ora, zero);
    const auto straight = [&](VF c) { return hn::IfThenElseZero(covered, hn::Div(c, ora)); };
    const auto out = [&](V8 old, VF v) {
      return hn::DemoteTo(d8, hn::IfThenElse(keep, hn::PromoteTo(di, old), code(v)));
    };
    const V8 out_r = out(dr8, straight(orr)), out_g = out(dg8, straight(org)),
             out_b = out(db8, straight(orb)), out_a = out(da8, ora);
    hn::StoreInterleaved4(out_r, out_g, out_b, out_a, d8, bg + 4 * x);
  }
  for (; x < width; ++x) composite_straight_pixel<FgPre>(k.op, fg + 4 * x, bg + 4 * x);
}

// The exported kernels, one signature (the factors unused by src-over's).
void SrcOverStraightOntoPremultiplied(const std::byte* fg, std::byte* bg, std::size_t w,
                                      const CompositeFactors&) {
  SrcOverRow<false, 4>(fg, bg, w);
}
void SrcOverPremultipliedOntoPremultiplied(const std::byte* fg, std::byte* bg, std::size_t w,
                                           const CompositeFactors&) {
  SrcOverRow<true, 4>(fg, bg, w);
}
void SrcOverStraightOntoOpaque(const std::byte* fg, std::byte* bg, std::size_t w,
                               const CompositeFactors&) {
  SrcOverRow<false, 3>(fg, bg, w);
}
void SrcOverPremultipliedOntoOpaque(const std::byte* fg, std::byte* bg, std::size_t w,
                                    const CompositeFactors&) {
  SrcOverRow<true, 3>(fg, bg, w);
}
void OperatorStraightOntoPremultiplied(const std::byte* fg, std::byte* bg, std::size_t w,
                                       const CompositeFactors& k) {
  OperatorRow<false, 4>(fg, bg, w, k);
}
void OperatorPremultipliedOntoPremultiplied(const std::byte* fg, std::byte* bg, std::size_t w,
                                            const CompositeFactors& k) {
  OperatorRow<true, 4>(fg, bg, w, k);
}
void OperatorStraightOntoOpaque(const std::byte* fg, std::byte* bg, std::size_t w,
                                const CompositeFactors& k) {
  OperatorRow<false, 3>(fg, bg, w, k);
}
void OperatorPremultipliedOntoOpaque(const std::byte* fg, std::byte* bg, std::size_t w,
                                     const CompositeFactors& k) {
  OperatorRow<true, 3>(fg, bg, w, k);
}
void StraightOntoStraight(const std::byte* fg, std::byte* bg, std::size_t w,
                          const CompositeFactors& k) {
  StraightRow<false>(fg, bg, w, k);
}
void PremultipliedOntoStraight(const std::byte* fg, std::byte* bg, std::size_t w,
                               const CompositeFactors& k) {
  StraightRow<true>(fg, bg, w, k);
}

}  // namespace colourconv::fb::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace colourconv::fb::detail {
namespace {

HWY_EXPORT(SrcOverStraightOntoPremultiplied);
HWY_EXPORT(SrcOverPremultipliedOntoPremultiplied);
HWY_EXPORT(SrcOverStraightOntoOpaque);
HWY_EXPORT(SrcOverPremultipliedOntoOpaque);
HWY_EXPORT(OperatorStraightOntoPremultiplied);
HWY_EXPORT(OperatorPremultipliedOntoPremultiplied);
HWY_EXPORT(OperatorStraightOntoOpaque);
HWY_EXPORT(OperatorPremultipliedOntoOpaque);
HWY_EXPORT(StraightOntoStraight);
HWY_EXPORT(PremultipliedOntoStraight);

bool four_bytes(const PixelFormat& f) {
  using namespace formats;
  return f == RGBA8888 || f == BGRA8888 || f == RGBA8888_PRE || f == BGRA8888_PRE;
}

bool opaque_three_bytes(const PixelFormat& f) {
  return f == formats::RGB888 || f == formats::BGR888;
}

// Whether α_o is 1 wherever α_B is: α_A·F_A(1) + F_B(α_A) = 1 for every α_A
// (in 8 bits too: the sum is then 255·255 exactly). Onto an opaque row the
// other operators leave a translucent result, which the general path
// un-pre-multiplies before dropping its alpha.
bool keeps_opaque(CompositeOperator op) {
  using enum CompositeOperator;
  return op == SrcOver || op == DstOver || op == SrcAtop || op == Dst || op == Plus;
}

}  // namespace

std::optional<CompositePath> find_composite_kernel(CompositeOperator op, const PixelFormat& fg,
                                                   const PixelFormat& bg, SimdLevel level) {
  return find_composite_kernel(op, fg, bg, simd_target_for(level));
}

std::optional<CompositePath> find_composite_kernel(CompositeOperator op, const PixelFormat& fg,
                                                   const PixelFormat& bg,
                                                   const SimdTarget& target) {
  const bool opaque = opaque_three_bytes(bg);
  if (!four_bytes(fg) || !(four_bytes(bg) || opaque)) return std::nullopt;
  if (opaque && !keeps_opaque(op)) return std::nullopt;
  // The same colour order: R at byte 0 on both sides, or B on both.
  if (fg.fields[0].channel != bg.fields[0].channel) return std::nullopt;
  const bool pre = fg.alpha == AlphaKind::Premultiplied;
  const bool straight = !opaque && bg.alpha != AlphaKind::Premultiplied;
  const bool src_over = op == CompositeOperator::SrcOver;
  const std::size_t i = dispatch_index(target.bits);
  CompositeKernel kernel = nullptr;
  if (straight)
    kernel = pre ? HWY_DISPATCH_TABLE(PremultipliedOntoStraight)[i]
                 : HWY_DISPATCH_TABLE(StraightOntoStraight)[i];
  else if (src_over && opaque)
    kernel = pre ? HWY_DISPATCH_TABLE(SrcOverPremultipliedOntoOpaque)[i]
                 : HWY_DISPATCH_TABLE(SrcOverStraightOntoOpaque)[i];
  else if (src_over)
    kernel = pre ? HWY_DISPATCH_TABLE(SrcOverPremultipliedOntoPremultiplied)[i]
                 : HWY_DISPATCH_TABLE(SrcOverStraightOntoPremultiplied)[i];
  else if (opaque)
    kernel = pre ? HWY_DISPATCH_TABLE(OperatorPremultipliedOntoOpaque)[i]
                 : HWY_DISPATCH_TABLE(OperatorStraightOntoOpaque)[i];
  else
    kernel = pre ? HWY_DISPATCH_TABLE(OperatorPremultipliedOntoPremultiplied)[i]
                 : HWY_DISPATCH_TABLE(OperatorStraightOntoPremultiplied)[i];
  const std::string_view name = composite_operator_name(op);
  return CompositePath{bg == fg ? kernel_name({name, fg.name}, target)
                                : kernel_name({name, fg.name, bg.name}, target),
                       kernel, composite_factors(op)};
}

}  // namespace colourconv::fb::detail
#endif  // HWY_ONCE
