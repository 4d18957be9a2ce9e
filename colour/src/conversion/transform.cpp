#include "colourconv/conversion/transform.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <type_traits>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace colourconv {
namespace {

template <typename T>
T quantise(double v, double max) noexcept {
  if (!(v > 0)) return 0;  // also NaN
  if (v >= 1) return static_cast<T>(max);
  return static_cast<T>(std::lround(v * max));
}

std::shared_ptr<const std::vector<float>> decode_table(const TransferFunction& t, int codes) {
  auto table = std::make_shared<std::vector<float>>(static_cast<std::size_t>(codes));
  for (int i = 0; i < codes; ++i)
    (*table)[static_cast<std::size_t>(i)] =
        static_cast<float>(t.decode(i / static_cast<double>(codes - 1)));
  return table;
}

// The double-precision Conversion, pixel by pixel: the path for pairs the
// plan does not compile. Integer samples are codes of full scale `max_in` /
// `max_out`; float samples are taken as they are (scale 1, not quantised).
template <typename In, typename Out>
void per_pixel(const Conversion& conversion, std::span<const In> in, std::span<Out> out,
               std::size_t pixels, double max_in, double max_out) noexcept {
  const std::size_t nin = conversion.from().channels(), nout = conversion.to().channels();
  double v[4];
  for (std::size_t p = 0; p < pixels; ++p) {
    for (std::size_t c = 0; c < nin; ++c) v[c] = in[nin * p + c] / max_in;
    const ConvertedColour r = conversion.apply(std::span<const double>(v, nin));
    for (std::size_t c = 0; c < nout; ++c) {
      if constexpr (std::is_floating_point_v<Out>)
        out[nout * p + c] = static_cast<Out>(r.values[c]);
      else
        out[nout * p + c] = quantise<Out>(r.values[c], max_out);
    }
  }
}

// --- The CMY/CMYK path ------------------------------------------------------
//
// Pixels go through in blocks of planar float: the input samples become RGB
// (encoded, or linear when a decoding table read them), the RGB stage maps
// them to the target's encoded RGB unless both ends share it, the output
// stage computes RGB, CMY or CMYK (and, for integer samples, the code
// rounding) in place, and a last loop interleaves the planes into samples.
// The output stage is written once over kLanes floats with the compiler's
// vector extensions, every value computed and then chosen by a mask, with no
// branch per pixel; the block is padded to whole vectors, so it never sees a
// partial one. Sums, products, the division and the min/max selects are
// IEEE operations lane by lane (and not contracted, -ffp-contract=off), so
// each lane computes exactly what the formula does in scalar float. Float
// RGB → float CMYK over the same space, the common case, has the stages
// fused (RGB_to_CMYK_fused, measured in tests/bench/transform_bench.cpp).

constexpr std::size_t kBlock = 256;
constexpr std::size_t kLanes = 4;
static_assert(kBlock % kLanes == 0);
using Lanes = float __attribute__((vector_size(sizeof(float) * kLanes)));

// Up to four planes of kBlock pixels: R, G, B, then C, M, Y, K in place.
struct Planes {
  float v[4][kBlock];
};

Lanes load(const float* p) noexcept {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
void store(float* p, Lanes v) noexcept {
  std::memcpy(p, &v, sizeof v);
}
Lanes splat(float x) noexcept {
  return Lanes{} + x;
}
// a < b ? a : b lane by lane, so b where either is NaN: what SSE's minps
// computes, in one instruction (the compiler emits a compare and three
// logical operations for the select when one side is a constant). The
// larger likewise (maxps).
#if defined(__SSE__)
static_assert(sizeof(Lanes) == sizeof(__m128));
#endif
Lanes min(Lanes a, Lanes b) noexcept {
#if defined(__SSE__)
  return _mm_min_ps(a, b);
#else
  return a < b ? a : b;
#endif
}
Lanes max(Lanes a, Lanes b) noexcept {
#if defined(__SSE__)
  return _mm_max_ps(a, b);
#else
  return a > b ? a : b;
#endif
}

// A value as a sample: float as it is; for codes of full scale `full`, v
// clamped to 0–1 (NaN to 0) times full plus ½, which the packing truncates:
// rounded to nearest.
template <typename Out>
Lanes to_sample(Lanes v, float full) noexcept {
  if constexpr (std::is_floating_point_v<Out>) {
    return v;
  } else {
    const Lanes code = min(v, splat(1)) * full + 0.5f;
    return v > 0 ? code : Lanes{};
  }
}

// code/255 as float for each 8-bit code (one correctly rounded division).
struct Unit8 {
  float v[256];
  constexpr Unit8() : v() {
    for (int i = 0; i < 256; ++i) v[i] = static_cast<float>(i) / 255.0f;
  }
};
constexpr Unit8 kUnit8;

// A sample as float: integer codes divided by their full scale (8-bit codes
// by table), float as it is.
template <typename In>
float unit(In v, float max) noexcept {
  if constexpr (std::is_floating_point_v<In>)
    return static_cast<float>(v);
  else if constexpr (std::is_same_v<In, std::uint8_t>)
    return kUnit8.v[v];
  else
    return static_cast<float>(v) / max;
}

template <typename In>
void read_RGB(const In* s, std::size_t n, float max, Planes& p) noexcept {
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) p.v[c][i] = unit(s[3 * i + static_cast<std::size_t>(c)], max);
}

// Integer RGB through a decoding table: linear values.
template <typename In>
void read_RGB_decoded(const In* s, std::size_t n, const float* table, Planes& p) noexcept {
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) p.v[c][i] = table[s[3 * i + static_cast<std::size_t>(c)]];
}

// CMY → encoded RGB: R = 1 − C.
template <typename In>
void read_CMY(const In* s, std::size_t n, float max, Planes& p) noexcept {
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) p.v[c][i] = 1 - unit(s[3 * i + static_cast<std::size_t>(c)], max);
}

// CMYK → encoded RGB, CMYK_to_CMY's inverse of each generation then
// R = 1 − C: normalised (1 − K)(1 − C'), textbook (1 − K) − C', none 1 − C'.
template <BlackGeneration G, typename In>
void read_CMYK(const In* s, std::size_t n, float max, Planes& p) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const float w = 1 - unit(s[4 * i + 3], max);
    for (int c = 0; c < 3; ++c) {
      const float ink = unit(s[4 * i + static_cast<std::size_t>(c)], max);
      if constexpr (G == BlackGeneration::normalised)
        p.v[c][i] = w * (1 - ink);
      else if constexpr (G == BlackGeneration::textbook)
        p.v[c][i] = w - ink;
      else
        p.v[c][i] = 1 - ink;
    }
  }
}

// Encoded (or, with `linear`, already decoded) RGB of the source space →
// encoded RGB of the target's: the transfer functions in double, the folded
// matrix in float, as the matrix path does.
void to_target_RGB(Planes& p, std::size_t n, bool linear, const float* m,
                   const TransferFunction& decode, const TransferFunction& encode) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    float v[3] = {p.v[0][i], p.v[1][i], p.v[2][i]};
    if (!linear)
      for (float& x : v) x = static_cast<float>(decode.decode(x));
    for (int k = 0; k < 3; ++k) {
      const float o = (m[3 * k] * v[0] + m[3 * k + 1] * v[1]) + m[3 * k + 2] * v[2];
      p.v[k][i] = static_cast<float>(encode.encode(o));
    }
  }
}

// Encoded RGB → RGB or CMY samples, in place; `padded` is a whole number of
// vectors.
template <bool CMY, typename Out>
void finish_RGB(Planes& p, std::size_t padded, float full) noexcept {
  for (std::size_t i = 0; i < padded; i += kLanes)
    for (auto& plane : {p.v[0], p.v[1], p.v[2]}) {
      const Lanes v = load(plane + i);
      store(plane + i, to_sample<Out>(CMY ? 1 - v : v, full));
    }
}

struct BlackCurve {
  float base, slope;  // w = 1 − K = min(base + slope·max, 1)
};

struct Inks {
  Lanes C, M, Y, K;
};

// Encoded RGB → CMYK: CMY_to_CMYK's formulas over R, G, B and w = 1 − K
// (transform.hpp). K₀ = 0 while n ≤ S is w = 1, and the ramp above it
// reaches 1 at max = 1 − S and rises with max, so w is the ramp capped at 1;
// at least max, K₀ ≤ n.
template <BlackGeneration G>
Inks separate(Lanes r, Lanes g, Lanes b, BlackCurve black) noexcept {
  const Lanes zero{}, one = splat(1);
  // Clamped to 0–1 with the bound first, so that NaN goes through.
  r = min(one, max(zero, r)), g = min(one, max(zero, g)), b = min(one, max(zero, b));
  // 0, or NaN when a component is: added to w it makes all four NaN.
  const Lanes undefined = (r + g + b) * 0.0f;
  Lanes w = one, scale = one;
  if constexpr (G != BlackGeneration::none) {
    const Lanes top = max(max(r, g), b);
    w = max(min(black.base + black.slope * top, one), top);
    if constexpr (G == BlackGeneration::normalised) {
      const Lanes reciprocal = one / w;  // +Inf at w = 0, not chosen
      scale = w > 0 ? reciprocal : zero;
    }
  }
  w += undefined;
  return {(w - r) * scale, (w - g) * scale, (w - b) * scale, one - w};
}

// Encoded RGB → CMYK samples in place.
template <BlackGeneration G, typename Out>
void finish_CMYK(Planes& p, std::size_t padded, BlackCurve black, float full) noexcept {
  for (std::size_t i = 0; i < padded; i += kLanes) {
    const Inks k = separate<G>(load(p.v[0] + i), load(p.v[1] + i), load(p.v[2] + i), black);
    store(p.v[0] + i, to_sample<Out>(k.C, full));
    store(p.v[1] + i, to_sample<Out>(k.M, full));
    store(p.v[2] + i, to_sample<Out>(k.Y, full));
    store(p.v[3] + i, to_sample<Out>(k.K, full));
  }
}

// The fast path of float RGB → float CMYK over the same space (the
// benchmark's case, where the stages' planes cost a quarter of the time):
// the three stages fused, four pixels at a time, r0 g0 b0 r1 | g1 b1 r2 g2 |
// b2 r3 g3 b3 shuffled into R, G, B and C, M, Y, K transposed into pixels.
// The same separate() on the same floats: bit for bit the staged path
// (tested against 8-bit input, which takes the staged path). Returns the
// pixels done, a multiple of four; the rest go the staged way.
template <BlackGeneration G>
std::size_t RGB_to_CMYK_fused(const float* s, float* d, std::size_t pixels,
                              BlackCurve black) noexcept {
  static_assert(kLanes == 4);
  std::size_t i = 0;
  for (; i + kLanes <= pixels; i += kLanes) {
    const Lanes a = load(s + 3 * i), c = load(s + 3 * i + 4), e = load(s + 3 * i + 8);
    const Inks k = separate<G>(
        __builtin_shufflevector(__builtin_shufflevector(a, c, 0, 3, 6, 1), e, 0, 1, 2, 5),
        __builtin_shufflevector(__builtin_shufflevector(a, c, 1, 4, 7, 2), e, 0, 1, 2, 6),
        __builtin_shufflevector(__builtin_shufflevector(a, c, 2, 5, 0, 0), e, 0, 1, 4, 7), black);
    const Lanes cm_low = __builtin_shufflevector(k.C, k.M, 0, 4, 1, 5),
                yk_low = __builtin_shufflevector(k.Y, k.K, 0, 4, 1, 5),
                cm_high = __builtin_shufflevector(k.C, k.M, 2, 6, 3, 7),
                yk_high = __builtin_shufflevector(k.Y, k.K, 2, 6, 3, 7);
    store(d + 4 * i, __builtin_shufflevector(cm_low, yk_low, 0, 1, 4, 5));
    store(d + 4 * i + 4, __builtin_shufflevector(cm_low, yk_low, 2, 3, 6, 7));
    store(d + 4 * i + 8, __builtin_shufflevector(cm_high, yk_high, 0, 1, 4, 5));
    store(d + 4 * i + 12, __builtin_shufflevector(cm_high, yk_high, 2, 3, 6, 7));
  }
  return i;
}

// The planes interleaved as samples: float as they are, codes truncated
// (finish_* added the ½ that makes it rounding).
template <std::size_t Channels, typename Out>
void pack(const Planes& p, std::size_t n, Out* d) noexcept {
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < Channels; ++c) {
      if constexpr (std::is_floating_point_v<Out>)
        d[Channels * i + c] = p.v[c][i];
      else
        d[Channels * i + c] = static_cast<Out>(static_cast<std::int32_t>(p.v[c][i]));
    }
}

// f(std::integral_constant<BlackGeneration, g>), so that the loops above are
// compiled once per generation.
template <typename F>
void with_generation(BlackGeneration g, F&& f) {
  switch (g) {
    case BlackGeneration::normalised:
      f(std::integral_constant<BlackGeneration, BlackGeneration::normalised>{});
      return;
    case BlackGeneration::textbook:
      f(std::integral_constant<BlackGeneration, BlackGeneration::textbook>{});
      return;
    case BlackGeneration::none:
      f(std::integral_constant<BlackGeneration, BlackGeneration::none>{});
      return;
  }
}

bool over_device_rgb(SpaceKind k) noexcept {
  return k == SpaceKind::RGB || k == SpaceKind::CMY || k == SpaceKind::CMYK;
}

// Whether going from encoded RGB of `a` through XYZ to encoded RGB of `b`
// is the identity up to rounding: the same primaries and white (the
// adaptations there and back cancel) and the same transfer function, decoded
// and re-encoded exactly. The camera OETFs' two segments do not meet
// (transfer.hpp), so encode(decode(v)) moves v inside the gap: kept.
bool round_trip_is_identity(const RgbSpace& a, const RgbSpace& b) noexcept {
  const TransferKind t = a.transfer.kind();
  return same_encoding(a, b) && t != TransferKind::rec709_OETF && t != TransferKind::rec2020_OETF;
}

}  // namespace

struct Transform::SixteenBit {
  std::once_flag once;
  std::vector<double> decode;  // code → linear
  // The linear values between codes 0 and 1 and between 65534 and 65535.
  double lowest = 0, highest = 0;
};

const Transform::SixteenBit& Transform::sixteen_bit() const {
  SixteenBit& s = *sixteen_;
  std::call_once(s.once, [&] {
    s.decode.resize(65536);
    for (std::size_t i = 0; i < 65536; ++i) s.decode[i] = decode_.decode(i / 65535.0);
    s.lowest = encode_.decode(0.5 / 65535);
    s.highest = encode_.decode(65534.5 / 65535);
  });
  return s;
}

namespace {

// An upper bound of the encoding's elasticity V·E′(V)/E(V) over (0, 1]: how
// far a relative error in V can move E, relatively. Powers V^(1/γ) have
// 1/γ; a linear segment 1. sRGB above its segment, (1.055/2.4)·p/(1.055p −
// 0.055) with p = V^(1/2.4), is below 1 and falls from 0.99 at the break;
// L* above its segment, (116/3)·c/(116c − 16) with c = ∛V, is 1 at the break
// and falls; HLG's square root has ½ and its logarithm 12aV/((12V − b)·E),
// ½ at the break and falling; PQ's is m₁m₂·(c₂p/(c₁ + c₂p) − c₃p/(1 + c₃p))
// with p = V^m₁, below m₁m₂.
double elasticity_bound(const TransferFunction& t) noexcept {
  switch (t.kind()) {
    case TransferKind::BT1886:
      return 1 / 2.4;
    case TransferKind::gamma:
      return std::max(1.0, 1 / t.gamma());
    case TransferKind::adobe_RGB:
      return 256.0 / 563.0;
    case TransferKind::PQ:
      return 2610.0 / 16384.0 * (2523.0 / 4096.0 * 128.0);
    case TransferKind::HLG:
      return 0.5;
    default:  // linear, sRGB, ProPhoto, L*, and the camera OETFs' segments
      return 1;
  }
}

}  // namespace

Result<Transform> Transform::make(const ColourSpace& from, const ColourSpace& to,
                                  const ConversionOptions& options) {
  Result<Conversion> c = Conversion::make(from, to, options);
  if (!c) return c.error();
  Transform t;
  t.conversion_ = *c;
  // The CMY/CMYK path: RGB, CMY or CMYK at both ends, not RGB at both, and
  // no ink limit to meet.
  if (over_device_rgb(from.kind) && over_device_rgb(to.kind) &&
      (from.kind != SpaceKind::RGB || to.kind != SpaceKind::RGB) &&
      !(to.kind == SpaceKind::CMYK && options.cmyk.ink_limit_percent)) {
    t.compiled_ = t.device_ = true;
    t.same_rgb_ = round_trip_is_identity(from.rgb, to.rgb);
    const Matrix3 m = XYZ_to_RGB_matrix(to.rgb, options.white, options.adaptation) *
                      RGB_to_XYZ_matrix(from.rgb, options.white, options.adaptation);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) t.matrix_[3 * i + j] = static_cast<float>(m[i][j]);
    t.decode_ = from.rgb.transfer;
    t.encode_ = to.rgb.transfer;
    if (from.kind == SpaceKind::RGB && !t.same_rgb_) {
      t.decode8_ = decode_table(t.decode_, 256);
      t.decode16_ = decode_table(t.decode_, 65536);
    }
    // Options were checked by Conversion::make when the target is CMYK; a
    // CMYK source uses only the generation.
    const CMYKOptions& k = options.cmyk;
    t.generation_ = k.generation;
    // w = 1 − K₀ = 1 − F·(n − S)/(1 − S) with n = 1 − max is
    // (1 − F) + F·max/(1 − S) above the start; no black at S = 1.
    const double F = k.black_fraction, S = k.black_start;
    t.black_base_ = S < 1 ? static_cast<float>(1 - F) : 1.0f;
    t.black_slope_ = S < 1 ? static_cast<float>(F / (1 - S)) : 0.0f;
    return t;
  }
  // The matrix path: RGB in, RGB or XYZ out.
  if (from.kind == SpaceKind::RGB &&
      (to.kind == SpaceKind::RGB || to.kind == SpaceKind::XYZ || to.kind == SpaceKind::Lab)) {
    t.compiled_ = true;
    t.to_lab_ = to.kind == SpaceKind::Lab;
    const XYZ white = xy_to_XYZ(options.white);
    t.to_rgb_ = to.kind == SpaceKind::RGB;
    // To XYZ relative to W (for XYZ and Lab), and on to the target's RGB.
    const Matrix3 to_hub = RGB_to_XYZ_matrix(from.rgb, options.white, options.adaptation);
    const Matrix3 m =
        t.to_rgb_ ? XYZ_to_RGB_matrix(to.rgb, options.white, options.adaptation) * to_hub : to_hub;
    // For Lab, each row over the white's component: X/Xₙ, Y/Yₙ, Z/Zₙ.
    const double row_scale[3] = {t.to_lab_ ? 1 / white.X : 1, t.to_lab_ ? 1 / white.Y : 1,
                                 t.to_lab_ ? 1 / white.Z : 1};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        t.matrix_[3 * i + j] = static_cast<float>(m[i][j] * row_scale[i]);
        t.matrix_d_[3 * i + j] = m[i][j];
      }
    if (t.to_lab_)
      t.lab_lightness_ = PiecewiseCubicTransfer::encoding(TransferFunction(TransferKind::Lstar));
    t.decode_ = from.rgb.transfer;
    t.encode_ = t.to_rgb_ ? to.rgb.transfer : TransferFunction();
    t.decode_float_ = PiecewiseCubicTransfer::decoding(t.decode_);
    t.encode_float_ = PiecewiseCubicTransfer::encoding(t.encode_);
    const TransferKind e = t.encode_.kind();
    if (!t.to_lab_ && e != TransferKind::rec709_OETF && e != TransferKind::rec2020_OETF)
      t.sixteen_ = std::make_shared<SixteenBit>();
    t.decode8_ = decode_table(t.decode_, 256);
    // The float 16-bit decoding serves only the camera OETFs' 16-bit path;
    // the others tabulate theirs in double on first use (sixteen_bit()).
    if (!t.sixteen_ && !t.to_lab_) t.decode16_ = decode_table(t.decode_, 65536);
    if (t.to_rgb_) {
      // The error bound of transform.hpp, row by row: 2⁻²⁰ of each term of S,
      // and 2⁻⁴⁰ of each decoded sample for the double path's own rounding
      // (through the unfolded matrices, entries up to about 3, a few 2⁻⁵³ of
      // the pixel, not of S, which cancellation can make tiny).
      for (int i = 0; i < 9; ++i) t.noise_[i] = std::fabs(t.matrix_[i]) * 0x1p-20f + 0x1p-40f;
      if (std::optional<CodeThresholds> c = CodeThresholds::make(t.encode_))
        t.thresholds8_ = std::make_shared<const CodeThresholds>(std::move(*c));
    }
  }
  return t;
}

template <typename In, typename Out>
void Transform::apply_device(std::span<const In> in, std::span<Out> out, float max_in,
                             float max_out) const noexcept {
  const std::size_t nin = conversion_.from().channels(), nout = conversion_.to().channels();
  const std::size_t pixels = std::min(in.size() / nin, out.size() / nout);
  const SpaceKind from = conversion_.from().kind, to = conversion_.to().kind;
  const BlackCurve black{black_base_, black_slope_};
  // Integer RGB into another space: decoded by table on the way in.
  const float* table = nullptr;
  if constexpr (std::is_same_v<In, std::uint8_t>)
    table = decode8_ ? decode8_->data() : nullptr;
  else if constexpr (std::is_same_v<In, std::uint16_t>)
    table = decode16_ ? decode16_->data() : nullptr;
  std::size_t done = 0;
  if constexpr (std::is_same_v<In, float> && std::is_same_v<Out, float>) {
    if (from == SpaceKind::RGB && same_rgb_ && to == SpaceKind::CMYK)
      with_generation(generation_, [&](auto g) {
        done = RGB_to_CMYK_fused<decltype(g)::value>(in.data(), out.data(), pixels, black);
      });
  }
  Planes p;
  for (std::size_t first = done; first < pixels; first += kBlock) {
    const std::size_t n = std::min(kBlock, pixels - first);
    const std::size_t padded = (n + kLanes - 1) / kLanes * kLanes;
    const In* s = in.data() + nin * first;
    Out* d = out.data() + nout * first;
    bool linear = false;
    if (from == SpaceKind::RGB && table) {
      if constexpr (!std::is_floating_point_v<In>) read_RGB_decoded(s, n, table, p);
      linear = true;
    } else if (from == SpaceKind::RGB) {
      read_RGB(s, n, max_in, p);
    } else if (from == SpaceKind::CMY) {
      read_CMY(s, n, max_in, p);
    } else {
      with_generation(generation_, [&](auto g) { read_CMYK<decltype(g)::value>(s, n, max_in, p); });
    }
    if (!same_rgb_) to_target_RGB(p, n, linear, matrix_, decode_, encode_);
    for (int c = 0; c < 3; ++c) std::fill(p.v[c] + n, p.v[c] + padded, 0.0f);  // the padding
    if (to == SpaceKind::CMYK) {
      with_generation(generation_, [&](auto g) {
        finish_CMYK<decltype(g)::value, Out>(p, padded, black, max_out);
      });
      pack<4>(p, n, d);
    } else {
      if (to == SpaceKind::CMY)
        finish_RGB<true, Out>(p, padded, max_out);
      else
        finish_RGB<false, Out>(p, padded, max_out);
      pack<3>(p, n, d);
    }
  }
}

void Transform::apply(std::span<const std::uint8_t> in,
                      std::span<std::uint8_t> out) const noexcept {
  if (device_) return apply_device(in, out, 255, 255);
  const std::size_t nin = conversion_.from().channels(), nout = conversion_.to().channels();
  const std::size_t pixels = std::min(in.size() / nin, out.size() / nout);
  if (thresholds8_) {
    const float* d = decode8_->data();
    const float* m = matrix_;
    const float* n = noise_;
    const CodeThresholds& thresholds = *thresholds8_;
    for (std::size_t p = 0; p < pixels; ++p) {
      const float r = d[in[3 * p]], g = d[in[3 * p + 1]], b = d[in[3 * p + 2]];
      bool near = false;
      for (int i = 0; i < 3; ++i) {
        const float v = (m[3 * i] * r + m[3 * i + 1] * g) + m[3 * i + 2] * b;
        const float noise = (n[3 * i] * r + n[3 * i + 1] * g) + n[3 * i + 2] * b;
        const CodeThresholds::Decision c = thresholds.decide(std::clamp(v, 0.0f, 1.0f), noise);
        out[3 * p + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(c.code);
        near |= c.near;
      }
      if (near) apply_exactly(&in[3 * p], &out[3 * p]);
    }
    return;
  }
  per_pixel(conversion_, in, out, pixels, 255.0, 255);
}

void Transform::apply_exactly(const std::uint8_t* in, std::uint8_t* out) const noexcept {
  per_pixel(conversion_, std::span<const std::uint8_t>(in, 3), std::span<std::uint8_t>(out, 3), 1,
            255.0, 255);
}

void Transform::apply(std::span<const std::uint16_t> in,
                      std::span<std::uint16_t> out) const noexcept {
  if (device_) return apply_device(in, out, 65535, 65535);
  const std::size_t nin = conversion_.from().channels(), nout = conversion_.to().channels();
  const std::size_t pixels = std::min(in.size() / nin, out.size() / nout);
  if (sixteen_) {
    // transform.hpp: the code of the double value v, which is within
    // 2⁻⁴⁶·S + 2⁻⁴⁴·(x₀ + x₁ + x₂) of the double path's V (S = |m₀|x₀ +
    // |m₁|x₁ + |m₂|x₂: the folded sums are within a few 2⁻⁵³·S, and the
    // double path's own, through two matrices, within a few 2⁻⁵³ of the
    // pixel, which cancellation can make much larger than S). Code 0 or 65535 where v ± that bound
    // lies beyond the first or last threshold; else round(65535·E(v)),
    // unless 65535·E(v) lies within twice the largest move the bound can
    // make, 65535·E·K·bound/(v − bound) by the elasticity bound K, of a
    // half code: there the double Conversion decides.
    const SixteenBit& s = sixteen_bit();
    const double* d = s.decode.data();
    const double* m = matrix_d_;
    const double K = elasticity_bound(encode_);
    for (std::size_t p = 0; p < pixels; ++p) {
      const double r = d[in[3 * p]], g = d[in[3 * p + 1]], b = d[in[3 * p + 2]];
      bool near = false;
      for (int i = 0; i < 3; ++i) {
        const double v = (m[3 * i] * r + m[3 * i + 1] * g) + m[3 * i + 2] * b;
        const double bound = 0x1p-46 * ((std::fabs(m[3 * i] * r) + std::fabs(m[3 * i + 1] * g)) +
                                        std::fabs(m[3 * i + 2] * b)) +
                             0x1p-44 * ((r + g) + b);
        std::uint16_t code = 0;
        if (v + bound < s.lowest) {
          code = 0;
        } else if (v - bound > s.highest) {
          code = 65535;
        } else {
          const double move = 2 * (K * bound / (v - bound));
          // First the float cubic on float(v): within 2·10⁻⁷ of E(float(v))
          // (piecewise_cubic_transfer.hpp), which is within K·2⁻²⁴ of E(v)
          // relatively; both doubled for the rounding of the bounds
          // themselves. Where that leaves the half code in doubt, E(v) in
          // double.
          const double y_float = v >= 0x1p-100 ? 65535.0 * encode_float_(static_cast<float>(v)) : 0;
          if (y_float > 0 && std::fabs(y_float - std::floor(y_float) - 0.5) >
                                 y_float * (move + 4e-7 + K * 0x1p-23) + 0x1p-30) {
            code = static_cast<std::uint16_t>(std::min(std::floor(y_float + 0.5), 65535.0));
          } else {
            const double e = encode_.encode(v), y = 65535 * e;
            code = quantise<std::uint16_t>(e, 65535);
            near |= !(std::fabs(y - std::floor(y) - 0.5) > y * move + 0x1p-30);
          }
          near |= !(v > 2 * bound);
        }
        out[3 * p + static_cast<std::size_t>(i)] = code;
      }
      if (near)
        per_pixel(conversion_, in.subspan(3 * p, 3), out.subspan(3 * p, 3), 1, 65535.0, 65535);
    }
    return;
  }
  if (compiled_ && !to_lab_) {
    // Into a camera OETF: the encoding computed from the float value.
    const float* d = decode16_->data();
    const float* m = matrix_;
    for (std::size_t p = 0; p < pixels; ++p) {
      const float r = d[in[nin * p]], g = d[in[nin * p + 1]], b = d[in[nin * p + 2]];
      for (int i = 0; i < 3; ++i) {
        const double v = (m[3 * i] * r + m[3 * i + 1] * g) + m[3 * i + 2] * b;
        out[3 * p + static_cast<std::size_t>(i)] =
            quantise<std::uint16_t>(encode_.encode(v), 65535);
      }
    }
    return;
  }
  per_pixel(conversion_, in, out, pixels, 65535.0, 65535);
}

void Transform::finish(float r, float g, float b, float* out) const noexcept {
  const float* m = matrix_;
  float v[3];
  for (int i = 0; i < 3; ++i) v[i] = (m[3 * i] * r + m[3 * i + 1] * g) + m[3 * i + 2] * b;
  if (!to_lab_) {
    for (int i = 0; i < 3; ++i) out[i] = encode_float_(v[i]);
    return;
  }
  // CIELAB as models/lab.cpp, over l = L*(t)/100 of each t = X/Xₙ, Y/Yₙ,
  // Z/Zₙ (the matrix rows are divided by the white): L*(t) = 116 f(t) − 16,
  // so f(t₀) − f(t₁) = 100 (l₀ − l₁)/116, and a* = 500 (f₀ − f₁),
  // b* = 200 (f₁ − f₂). l is the lstar curve's piecewise cubic for t > 0
  // (within 2·10⁻⁷ of it), and κt/100 at and below 0, where models/lab.cpp
  // keeps to the linear segment (the curve would mirror the cube root).
  constexpr float kKappa = 24389.0f / 27.0f;
  float l[3];
  for (int i = 0; i < 3; ++i) l[i] = v[i] > 0 ? lab_lightness_(v[i]) : kKappa / 100 * v[i];
  out[0] = 100 * l[1];
  out[1] = 50000.0f / 116 * (l[0] - l[1]);
  out[2] = 20000.0f / 116 * (l[1] - l[2]);
}

void Transform::apply(std::span<const float> in, std::span<float> out) const noexcept {
  if (device_) return apply_device(in, out, 1, 1);
  const std::size_t nin = conversion_.from().channels(), nout = conversion_.to().channels();
  const std::size_t pixels = std::min(in.size() / nin, out.size() / nout);
  if (compiled_) {
    for (std::size_t p = 0; p < pixels; ++p)
      finish(decode_sample(in[3 * p]), decode_sample(in[3 * p + 1]), decode_sample(in[3 * p + 2]),
             &out[3 * p]);
    return;
  }
  per_pixel(conversion_, in, out, pixels, 1.0, 1);
}

void Transform::apply_decoded(std::span<const float> linear, std::span<float> out) const noexcept {
  if (!matrix_path()) return;
  const std::size_t pixels = std::min(linear.size(), out.size()) / 3;
  for (std::size_t p = 0; p < pixels; ++p)
    finish(linear[3 * p], linear[3 * p + 1], linear[3 * p + 2], &out[3 * p]);
}

void Transform::apply(std::span<const std::uint8_t> in, std::span<float> out) const noexcept {
  if (device_) return apply_device(in, out, 255, 1);
  const std::size_t nin = conversion_.from().channels(), nout = conversion_.to().channels();
  const std::size_t pixels = std::min(in.size() / nin, out.size() / nout);
  if (compiled_) {
    const float* d = decode8_->data();
    for (std::size_t p = 0; p < pixels; ++p)
      finish(d[in[3 * p]], d[in[3 * p + 1]], d[in[3 * p + 2]], &out[3 * p]);
    return;
  }
  per_pixel(conversion_, in, out, pixels, 255.0, 1);
}

}  // namespace colourconv
