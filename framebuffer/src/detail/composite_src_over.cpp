#include "detail/composite_src_over.hpp"

#include <immintrin.h>

#include <algorithm>
#include <cstring>

#include "colourconv/fb/composite.hpp"
#include "colourconv/fb/premultiply.hpp"

namespace colourconv::fb::detail {

namespace {

Rgba8 load_pixel(const std::byte* p) noexcept {
  return {static_cast<std::uint8_t>(p[0]), static_cast<std::uint8_t>(p[1]),
          static_cast<std::uint8_t>(p[2]), static_cast<std::uint8_t>(p[3])};
}

void store_pixel(std::byte* p, const Rgba8& c) noexcept {
  p[0] = std::byte{c.r}, p[1] = std::byte{c.g}, p[2] = std::byte{c.b}, p[3] = std::byte{c.a};
}

// --- scalar: the reference -----------------------------------------------------

// The three colour bytes are treated alike, so R, G, B and B, G, R rows both
// pass through Rgba8 unchanged in order.
template <bool FgPre>
void src_over_scalar(const std::byte* fg, std::byte* bg, std::size_t width) noexcept {
  for (std::size_t x = 0; x < width; ++x, fg += 4, bg += 4) {
    const Rgba8 s = FgPre ? load_pixel(fg) : premultiply(load_pixel(fg));
    store_pixel(bg, composite(CompositeOperator::SrcOver, s, load_pixel(bg)));
  }
}

// --- AVX2: 8 pixels a step -----------------------------------------------------

// round(x·y/255) on 32 byte lanes: Blinn's multiply in 16-bit lanes
// (t = x·y + 128 ≤ 65153 and t + (t >> 8) ≤ 65407 both fit), exactly
// multiply_255. Unpacking and packing work within the same 128-bit halves,
// so the bytes come back in their places.
__attribute__((target("avx2"))) inline __m256i multiply_255_avx2(__m256i x, __m256i y) noexcept {
  const __m256i zero = _mm256_setzero_si256(), bias = _mm256_set1_epi16(128);
  __m256i lo = _mm256_add_epi16(
      _mm256_mullo_epi16(_mm256_unpacklo_epi8(x, zero), _mm256_unpacklo_epi8(y, zero)), bias);
  __m256i hi = _mm256_add_epi16(
      _mm256_mullo_epi16(_mm256_unpackhi_epi8(x, zero), _mm256_unpackhi_epi8(y, zero)), bias);
  lo = _mm256_srli_epi16(_mm256_add_epi16(lo, _mm256_srli_epi16(lo, 8)), 8);
  hi = _mm256_srli_epi16(_mm256_add_epi16(hi, _mm256_srli_epi16(hi, 8)), 8);
  return _mm256_packus_epi16(lo, hi);
}

template <bool FgPre>
__attribute__((target("avx2"))) void src_over_avx2(const std::byte* fg, std::byte* bg,
                                                   std::size_t width) noexcept {
  // Each pixel's byte 3 (its alpha) copied to all four of its bytes.
  const __m256i spread_alpha =
      _mm256_setr_epi8(3, 3, 3, 3, 7, 7, 7, 7, 11, 11, 11, 11, 15, 15, 15, 15, 3, 3, 3, 3, 7, 7, 7,
                       7, 11, 11, 11, 11, 15, 15, 15, 15);
  const __m256i alpha_bytes = _mm256_set1_epi32(static_cast<int>(0xFF000000u));
  const __m256i ones = _mm256_set1_epi8(-1);
  std::size_t x = 0;
  for (; x + 8 <= width; x += 8) {
    __m256i s = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(fg + 4 * x));
    const __m256i d = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(bg + 4 * x));
    const __m256i as = _mm256_shuffle_epi8(s, spread_alpha);
    if constexpr (!FgPre) s = _mm256_blendv_epi8(multiply_255_avx2(s, as), s, alpha_bytes);
    // s + round(d·(255 − α_s)/255), saturated: composite()'s src-over.
    const __m256i r = _mm256_adds_epu8(s, multiply_255_avx2(d, _mm256_xor_si256(as, ones)));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(bg + 4 * x), r);
  }
  src_over_scalar<FgPre>(fg + 4 * x, bg + 4 * x, width - x);
}

// --- an opaque three-byte background -----------------------------------------

// An opaque background is a pre-multiplied one whose alpha is 255, and
// src-over onto it leaves alpha 255, where un-pre-multiplying changes
// nothing: so the four-byte kernel runs on the row widened, a block at a
// time, and the colour bytes are taken back.
template <SrcOverKernel Four>
void src_over_opaque(const std::byte* fg, std::byte* bg, std::size_t width) noexcept {
  constexpr std::size_t kBlock = 256;
  alignas(64) std::byte wide[4 * kBlock];
  for (std::size_t x = 0; x < width; x += kBlock) {
    const std::size_t n = std::min(kBlock, width - x);
    std::byte* b = bg + 3 * x;
    for (std::size_t i = 0; i < n; ++i) {
      wide[4 * i] = b[3 * i], wide[4 * i + 1] = b[3 * i + 1], wide[4 * i + 2] = b[3 * i + 2];
      wide[4 * i + 3] = std::byte{255};
    }
    Four(fg + 4 * x, wide, n);
    for (std::size_t i = 0; i < n; ++i)
      b[3 * i] = wide[4 * i], b[3 * i + 1] = wide[4 * i + 1], b[3 * i + 2] = wide[4 * i + 2];
  }
}

struct Kernels {
  SrcOverKernel scalar, avx2;
};

template <bool FgPre, bool OpaqueBg>
constexpr Kernels kernels() {
  if constexpr (OpaqueBg)
    return {src_over_opaque<src_over_scalar<FgPre>>, src_over_opaque<src_over_avx2<FgPre>>};
  else
    return {src_over_scalar<FgPre>, src_over_avx2<FgPre>};
}

bool four_bytes(const PixelFormat& f) {
  using namespace formats;
  return f == RGBA8888 || f == BGRA8888 || f == RGBA8888_PRE || f == BGRA8888_PRE;
}

bool opaque_three_bytes(const PixelFormat& f) {
  return f == formats::RGB888 || f == formats::BGR888;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return out;
}

}  // namespace

std::optional<SrcOverPath> find_src_over_kernel(const PixelFormat& fg, const PixelFormat& bg,
                                                SimdLevel level) {
  const bool opaque = opaque_three_bytes(bg);
  if (!four_bytes(fg) || !(four_bytes(bg) || opaque)) return std::nullopt;
  // The same colour order: R at byte 0 on both sides, or B on both.
  if (fg.fields[0].channel != bg.fields[0].channel) return std::nullopt;
  // A straight background composites in float (composite.hpp).
  if (!opaque && bg.alpha != AlphaKind::Premultiplied) return std::nullopt;
  const bool pre = fg.alpha == AlphaKind::Premultiplied;
  const Kernels k = opaque ? (pre ? kernels<true, true>() : kernels<false, true>())
                           : (pre ? kernels<true, false>() : kernels<false, false>());
  SimdLevel have = cpu_simd_level();
  if (level != SimdLevel::Best && level < have) have = level;
  // AVX-512 machines run the AVX2 kernel: it is bound by memory (about 80 %
  // of memcpy's speed), and a 512-bit version measured slower (0.69×).
  const bool avx2 = have == SimdLevel::AVX2 || have == SimdLevel::AVX512;
  // Built with += (g++ 12 reports a false -Wrestrict in operator+ chains).
  std::string name = "src-over-";
  name += lower(fg.name);
  if (bg != fg) {
    name += '-';
    name += lower(bg.name);
  }
  name += avx2 ? "/avx2" : "/scalar";
  return SrcOverPath{name, avx2 ? k.avx2 : k.scalar};
}

}  // namespace colourconv::fb::detail
