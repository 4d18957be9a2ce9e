#include "detail/fast_paths.hpp"

#include <immintrin.h>

// GCC 12's AVX-512 intrinsics pass a deliberately undefined merge source
// (`__m512i __Y = __Y;`) that its own -Wuninitialized then reports where they
// are inlined: GCC bug 105593, fixed in GCC 13. Silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <cstring>
#include <string>

#include "colourconv/fb/sample_rules.hpp"

namespace colourconv::fb::detail {

namespace {

// round(v·31/255) and round(v·63/255) for every 8-bit v (the narrowing rule
// of sample_rules.hpp), as a multiply, an add and a shift that fit 16-bit
// lanes: found by exhaustive search over v = 0–255 and checked again by the
// tests against rescale_code.
constexpr std::uint32_t kTo5Mul = 249, kTo5Add = 1014, kTo5Shift = 11;
constexpr std::uint32_t kTo6Mul = 253, kTo6Add = 505, kTo6Shift = 10;

constexpr std::uint8_t u8(std::byte b) {
  return static_cast<std::uint8_t>(b);
}

// --- scalar kernels: the reference ---------------------------------------------

template <std::size_t From, std::size_t To>
void permute_scalar(const std::byte* src, std::byte* dst, std::size_t width,
                    const KernelParams& p) noexcept {
  for (std::size_t x = 0; x < width; ++x, src += From, dst += To)
    for (std::size_t j = 0; j < To; ++j)
      dst[j] = p.source_byte[j] == kOpaque ? std::byte{0xFF} : src[p.source_byte[j]];
}

void to565_scalar(const std::byte* src, std::byte* dst, std::size_t width,
                  const KernelParams& p) noexcept {
  for (std::size_t x = 0; x < width; ++x, src += 3, dst += 2) {
    const std::uint32_t hi = rescale_code(u8(src[p.source_byte[0]]), 8, 5),
                        mid = rescale_code(u8(src[p.source_byte[1]]), 8, 6),
                        lo = rescale_code(u8(src[p.source_byte[2]]), 8, 5);
    const std::uint32_t w = hi << 11 | mid << 5 | lo;
    dst[0] = std::byte(w & 0xFF), dst[1] = std::byte(w >> 8);
  }
}

void u8_to_f32_scalar(const std::byte* src, std::byte* dst, std::size_t width,
                      const KernelParams& p) noexcept {
  const std::size_t n = width * p.source_byte[0];
  for (std::size_t i = 0; i < n; ++i) {
    const float f = code_to_float(u8(src[i]), 8);
    std::memcpy(dst + 4 * i, &f, 4);
  }
}

void f32_to_u8_scalar(const std::byte* src, std::byte* dst, std::size_t width,
                      const KernelParams& p) noexcept {
  const std::size_t n = width * p.source_byte[0];
  for (std::size_t i = 0; i < n; ++i) {
    float f;
    std::memcpy(&f, src + 4 * i, 4);
    dst[i] = std::byte(float_to_code(f, 8));
  }
}

// --- AVX2 ----------------------------------------------------------------------

// pshufb control for `pixels` pixels of `from` bytes to `to` bytes within one
// 128-bit lane; 0x80 zeroes a byte, and `opaque` collects the bytes to set.
struct LaneShuffle {
  alignas(64) std::uint8_t control[64];
  alignas(64) std::uint8_t opaque[64];
};

LaneShuffle lane_shuffle(const KernelParams& p, std::size_t from, std::size_t to,
                         std::size_t pixels, std::size_t lanes) {
  LaneShuffle s{};
  std::memset(s.control, 0x80, sizeof s.control);
  for (std::size_t lane = 0; lane < lanes; ++lane)
    for (std::size_t px = 0; px < pixels; ++px)
      for (std::size_t j = 0; j < to; ++j) {
        const std::size_t at = 16 * lane + to * px + j;
        if (p.source_byte[j] == kOpaque)
          s.opaque[at] = 0xFF;
        else
          s.control[at] = static_cast<std::uint8_t>(from * px + p.source_byte[j]);
      }
  return s;
}

// Two 128-bit loads into one 256-bit register: the first at p, the second at q.
__attribute__((target("avx2"))) inline __m256i load_two(const std::byte* p,
                                                        const std::byte* q) noexcept {
  return _mm256_inserti128_si256(
      _mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))),
      _mm_loadu_si128(reinterpret_cast<const __m128i*>(q)), 1);
}

__attribute__((target("avx2"))) void permute44_avx2(const std::byte* src, std::byte* dst,
                                                    std::size_t width,
                                                    const KernelParams& p) noexcept {
  const LaneShuffle s = lane_shuffle(p, 4, 4, 4, 2);
  const __m256i control = _mm256_load_si256(reinterpret_cast<const __m256i*>(s.control));
  const __m256i opaque = _mm256_load_si256(reinterpret_cast<const __m256i*>(s.opaque));
  std::size_t x = 0;
  for (; x + 8 <= width; x += 8) {
    const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(src + 4 * x));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + 4 * x),
                        _mm256_or_si256(_mm256_shuffle_epi8(v, control), opaque));
  }
  permute_scalar<4, 4>(src + 4 * x, dst + 4 * x, width - x, p);
}

__attribute__((target("avx2"))) void permute33_avx2(const std::byte* src, std::byte* dst,
                                                    std::size_t width,
                                                    const KernelParams& p) noexcept {
  const LaneShuffle s = lane_shuffle(p, 3, 3, 4, 2);
  const __m256i control = _mm256_load_si256(reinterpret_cast<const __m256i*>(s.control));
  const __m256i compact = _mm256_setr_epi32(0, 1, 2, 4, 5, 6, 7, 7);
  std::size_t x = 0;
  // 8 pixels (24 bytes) a step from 28 bytes read; the 32-byte store runs 8
  // bytes into the next step's pixels, which that step (or the tail) rewrites.
  for (; x + 11 <= width; x += 8) {
    const __m256i v = load_two(src + 3 * x, src + 3 * x + 12);
    const __m256i t = _mm256_permutevar8x32_epi32(_mm256_shuffle_epi8(v, control), compact);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + 3 * x), t);
  }
  permute_scalar<3, 3>(src + 3 * x, dst + 3 * x, width - x, p);
}

__attribute__((target("avx2"))) void permute34_avx2(const std::byte* src, std::byte* dst,
                                                    std::size_t width,
                                                    const KernelParams& p) noexcept {
  const LaneShuffle s = lane_shuffle(p, 3, 4, 4, 2);
  const __m256i control = _mm256_load_si256(reinterpret_cast<const __m256i*>(s.control));
  const __m256i opaque = _mm256_load_si256(reinterpret_cast<const __m256i*>(s.opaque));
  std::size_t x = 0;
  for (; x + 10 <= width; x += 8) {
    const __m256i v = load_two(src + 3 * x, src + 3 * x + 12);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + 4 * x),
                        _mm256_or_si256(_mm256_shuffle_epi8(v, control), opaque));
  }
  permute_scalar<3, 4>(src + 3 * x, dst + 4 * x, width - x, p);
}

__attribute__((target("avx2"))) void permute43_avx2(const std::byte* src, std::byte* dst,
                                                    std::size_t width,
                                                    const KernelParams& p) noexcept {
  const LaneShuffle s = lane_shuffle(p, 4, 3, 4, 2);
  const __m256i control = _mm256_load_si256(reinterpret_cast<const __m256i*>(s.control));
  const __m256i compact = _mm256_setr_epi32(0, 1, 2, 4, 5, 6, 7, 7);
  std::size_t x = 0;
  for (; x + 11 <= width; x += 8) {
    const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(src + 4 * x));
    const __m256i t = _mm256_permutevar8x32_epi32(_mm256_shuffle_epi8(v, control), compact);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + 3 * x), t);
  }
  permute_scalar<4, 3>(src + 4 * x, dst + 3 * x, width - x, p);
}

__attribute__((target("avx2"))) void to565_avx2(const std::byte* src, std::byte* dst,
                                                std::size_t width, const KernelParams& p) noexcept {
  // Per lane of 4 pixels: words 0–3 the high field's bytes and 4–7 the
  // middle's (first shuffle), words 0–3 the low field's (second).
  alignas(32) std::uint8_t hm[32], lo[32];
  std::memset(hm, 0x80, sizeof hm);
  std::memset(lo, 0x80, sizeof lo);
  for (int lane = 0; lane < 2; ++lane)
    for (int px = 0; px < 4; ++px) {
      hm[16 * lane + 2 * px] = static_cast<std::uint8_t>(3 * px + p.source_byte[0]);
      hm[16 * lane + 8 + 2 * px] = static_cast<std::uint8_t>(3 * px + p.source_byte[1]);
      lo[16 * lane + 2 * px] = static_cast<std::uint8_t>(3 * px + p.source_byte[2]);
    }
  const __m256i hm_control = _mm256_load_si256(reinterpret_cast<const __m256i*>(hm));
  const __m256i lo_control = _mm256_load_si256(reinterpret_cast<const __m256i*>(lo));
  const __m256i hm_mul = _mm256_setr_epi16(249, 249, 249, 249, 253, 253, 253, 253, 249, 249, 249,
                                           249, 253, 253, 253, 253);
  const __m256i hm_add = _mm256_setr_epi16(1014, 1014, 1014, 1014, 505, 505, 505, 505, 1014, 1014,
                                           1014, 1014, 505, 505, 505, 505);
  // The field shifted into place as a multiply: ·2^11 for the high, ·2^5 for the middle.
  const __m256i hm_place = _mm256_setr_epi16(2048, 2048, 2048, 2048, 32, 32, 32, 32, 2048, 2048,
                                             2048, 2048, 32, 32, 32, 32);
  const __m256i to5_mul = _mm256_set1_epi16(kTo5Mul), to5_add = _mm256_set1_epi16(kTo5Add);
  const __m256i gather = _mm256_setr_epi32(0, 1, 4, 5, 0, 1, 4, 5);
  std::size_t x = 0;
  for (; x + 10 <= width; x += 8) {
    const __m256i v = load_two(src + 3 * x, src + 3 * x + 12);
    const __m256i a =
        _mm256_add_epi16(_mm256_mullo_epi16(_mm256_shuffle_epi8(v, hm_control), hm_mul), hm_add);
    const __m256i fields =
        _mm256_blend_epi16(_mm256_srli_epi16(a, kTo5Shift), _mm256_srli_epi16(a, kTo6Shift), 0xF0);
    const __m256i placed = _mm256_mullo_epi16(fields, hm_place);
    const __m256i high_mid = _mm256_or_si256(placed, _mm256_srli_si256(placed, 8));
    const __m256i low = _mm256_srli_epi16(
        _mm256_add_epi16(_mm256_mullo_epi16(_mm256_shuffle_epi8(v, lo_control), to5_mul), to5_add),
        kTo5Shift);
    const __m256i w = _mm256_permutevar8x32_epi32(_mm256_or_si256(high_mid, low), gather);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + 2 * x), _mm256_castsi256_si128(w));
  }
  to565_scalar(src + 3 * x, dst + 2 * x, width - x, p);
}

__attribute__((target("avx2"))) void u8_to_f32_avx2(const std::byte* src, std::byte* dst,
                                                    std::size_t width,
                                                    const KernelParams& p) noexcept {
  const std::size_t n = width * p.source_byte[0];
  const __m256 scale = _mm256_set1_ps(255.0f);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256i v =
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(src + i)));
    _mm256_storeu_ps(reinterpret_cast<float*>(dst + 4 * i),
                     _mm256_div_ps(_mm256_cvtepi32_ps(v), scale));
  }
  KernelParams one{{1, 0, 0, 0}};
  u8_to_f32_scalar(src + i, dst + 4 * i, n - i, one);
}

__attribute__((target("avx2"))) void f32_to_u8_avx2(const std::byte* src, std::byte* dst,
                                                    std::size_t width,
                                                    const KernelParams& p) noexcept {
  const std::size_t n = width * p.source_byte[0];
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f),
               scale = _mm256_set1_ps(255.0f), half = _mm256_set1_ps(0.5f);
  const __m256i gather = _mm256_setr_epi32(0, 4, 0, 4, 0, 4, 0, 4);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 f = _mm256_loadu_ps(reinterpret_cast<const float*>(src + 4 * i));
    // max(f, 0) returns its second operand for NaN, as float_to_code's f > 0 test.
    const __m256 x = _mm256_min_ps(_mm256_max_ps(f, zero), one);
    const __m256i c = _mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(x, scale), half));
    const __m256i words = _mm256_packus_epi32(c, c);
    const __m256i bytes = _mm256_packus_epi16(words, words);
    const __m256i both = _mm256_permutevar8x32_epi32(bytes, gather);
    _mm_storel_epi64(reinterpret_cast<__m128i*>(dst + i), _mm256_castsi256_si128(both));
  }
  KernelParams one_channel{{1, 0, 0, 0}};
  f32_to_u8_scalar(src + 4 * i, dst + i, n - i, one_channel);
}

// --- AVX-512 (F, BW, VL, VBMI) -------------------------------------------------

#define COLOURCONV_AVX512 __attribute__((target("avx512f,avx512bw,avx512vl,avx512vbmi")))

constexpr __mmask64 bytes_mask(std::size_t n) noexcept {
  return n >= 64 ? ~__mmask64{0} : (__mmask64{1} << n) - 1;
}

// vpermb index: destination byte `to`·px + j of 16 pixels from source byte
// `from`·px + source_byte[j]; kOpaque bytes collected in `opaque`.
struct Permutation {
  alignas(64) std::uint8_t index[64];
  alignas(64) std::uint8_t opaque[64];
};

Permutation permutation(const KernelParams& p, std::size_t from, std::size_t to) {
  Permutation s{};
  for (std::size_t px = 0; px < 16; ++px)
    for (std::size_t j = 0; j < to; ++j) {
      const std::size_t at = to * px + j;
      if (p.source_byte[j] == kOpaque)
        s.opaque[at] = 0xFF;
      else
        s.index[at] = static_cast<std::uint8_t>(from * px + p.source_byte[j]);
    }
  return s;
}

// The main loops load and store whole unmasked vectors — masked memory
// operations are several times slower — reading and writing up to 16 bytes
// beyond the step's pixels while they stay inside the row; the next step
// rewrites what was stored beyond. The tail is masked.
template <std::size_t From, std::size_t To>
COLOURCONV_AVX512 void permute_avx512(const std::byte* src, std::byte* dst, std::size_t width,
                                      const KernelParams& p) noexcept {
  const Permutation s = permutation(p, From, To);
  const __m512i index = _mm512_load_si512(s.index), opaque = _mm512_load_si512(s.opaque);
  constexpr std::size_t kRoom = (64 + (From < To ? From : To) - 1) / (From < To ? From : To);
  std::size_t x = 0;
  for (; x + kRoom <= width; x += 16) {
    const __m512i v = _mm512_loadu_si512(src + From * x);
    _mm512_storeu_si512(dst + To * x, _mm512_or_si512(_mm512_permutexvar_epi8(index, v), opaque));
  }
  for (; x < width; x += 16) {
    const std::size_t n = width - x < 16 ? width - x : 16;
    const __m512i v = _mm512_maskz_loadu_epi8(bytes_mask(From * n), src + From * x);
    const __m512i t = _mm512_or_si512(_mm512_permutexvar_epi8(index, v), opaque);
    _mm512_mask_storeu_epi8(dst + To * x, bytes_mask(To * n), t);
  }
}

COLOURCONV_AVX512 void to565_avx512(const std::byte* src, std::byte* dst, std::size_t width,
                                    const KernelParams& p) noexcept {
  // Words 0–15 the high field's source bytes, 16–31 the middle's; another
  // permutation for the low field.
  alignas(64) std::uint8_t hm[64] = {}, lo[64] = {};
  for (int px = 0; px < 16; ++px) {
    hm[2 * px] = static_cast<std::uint8_t>(3 * px + p.source_byte[0]);
    hm[32 + 2 * px] = static_cast<std::uint8_t>(3 * px + p.source_byte[1]);
    lo[2 * px] = static_cast<std::uint8_t>(3 * px + p.source_byte[2]);
  }
  constexpr __mmask64 even_bytes = 0x5555555555555555ull;
  const __m512i hm_index = _mm512_load_si512(hm), lo_index = _mm512_load_si512(lo);
  const __m512i mul = _mm512_inserti64x4(_mm512_set1_epi16(kTo5Mul), _mm256_set1_epi16(kTo6Mul), 1);
  const __m512i add = _mm512_inserti64x4(_mm512_set1_epi16(kTo5Add), _mm256_set1_epi16(kTo6Add), 1);
  const __m512i shift =
      _mm512_inserti64x4(_mm512_set1_epi16(kTo5Shift), _mm256_set1_epi16(kTo6Shift), 1);
  const __m256i to5_mul = _mm256_set1_epi16(kTo5Mul), to5_add = _mm256_set1_epi16(kTo5Add);
  for (std::size_t x = 0; x < width; x += 16) {
    const std::size_t n = width - x < 16 ? width - x : 16;
    // Whole 64-byte loads while they stay in the row (22 pixels); masked after.
    const __m512i v = width - x >= 22 ? _mm512_loadu_si512(src + 3 * x)
                                      : _mm512_maskz_loadu_epi8(bytes_mask(3 * n), src + 3 * x);
    const __m512i a = _mm512_maskz_permutexvar_epi8(even_bytes, hm_index, v);
    const __m512i fields =
        _mm512_srlv_epi16(_mm512_add_epi16(_mm512_mullo_epi16(a, mul), add), shift);
    const __m256i low_bytes =
        _mm512_castsi512_si256(_mm512_maskz_permutexvar_epi8(even_bytes, lo_index, v));
    const __m256i low = _mm256_srli_epi16(
        _mm256_add_epi16(_mm256_mullo_epi16(low_bytes, to5_mul), to5_add), kTo5Shift);
    const __m256i w =
        _mm256_or_si256(_mm256_or_si256(_mm256_slli_epi16(_mm512_castsi512_si256(fields), 11),
                                        _mm256_slli_epi16(_mm512_extracti64x4_epi64(fields, 1), 5)),
                        low);
    if (n == 16)
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + 2 * x), w);
    else
      _mm256_mask_storeu_epi16(dst + 2 * x, static_cast<__mmask16>((1u << n) - 1), w);
  }
}

COLOURCONV_AVX512 void u8_to_f32_avx512(const std::byte* src, std::byte* dst, std::size_t width,
                                        const KernelParams& p) noexcept {
  const std::size_t n = width * p.source_byte[0];
  const __m512 scale = _mm512_set1_ps(255.0f);
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m512i v =
        _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i)));
    _mm512_storeu_ps(dst + 4 * i, _mm512_div_ps(_mm512_cvtepi32_ps(v), scale));
  }
  if (i < n) {
    const __mmask16 m = static_cast<__mmask16>((1u << (n - i)) - 1);
    const __m512i v = _mm512_cvtepu8_epi32(_mm_maskz_loadu_epi8(m, src + i));
    _mm512_mask_storeu_ps(dst + 4 * i, m, _mm512_div_ps(_mm512_cvtepi32_ps(v), scale));
  }
}

// float_to_code for 8 bits on 16 lanes.
COLOURCONV_AVX512 inline __m512i float_codes_avx512(__m512 f) noexcept {
  const __m512 x = _mm512_min_ps(_mm512_max_ps(f, _mm512_setzero_ps()), _mm512_set1_ps(1.0f));
  return _mm512_cvttps_epi32(
      _mm512_add_ps(_mm512_mul_ps(x, _mm512_set1_ps(255.0f)), _mm512_set1_ps(0.5f)));
}

COLOURCONV_AVX512 void f32_to_u8_avx512(const std::byte* src, std::byte* dst, std::size_t width,
                                        const KernelParams& p) noexcept {
  const std::size_t n = width * p.source_byte[0];
  std::size_t i = 0;
  for (; i + 16 <= n; i += 16)
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i),
                     _mm512_cvtepi32_epi8(float_codes_avx512(_mm512_loadu_ps(src + 4 * i))));
  if (i < n) {
    const __mmask16 m = static_cast<__mmask16>((1u << (n - i)) - 1);
    _mm512_mask_cvtepi32_storeu_epi8(dst + i, m,
                                     float_codes_avx512(_mm512_maskz_loadu_ps(m, src + 4 * i)));
  }
}

#undef COLOURCONV_AVX512

// --- choosing ------------------------------------------------------------------

struct Kernels {
  RowKernel scalar, avx2, avx512;
};

bool all_8bit_bytes(const PixelFormat& f) {
  if (f.packing != Packing::Bytes || f.sample != SampleType::Unsigned) return false;
  for (std::size_t i = 0; i < f.channel_count; ++i)
    if (f.fields[i].bits != 8) return false;
  return true;
}

std::string lower_name(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return out;
}

}  // namespace
}  // namespace colourconv::fb::detail

namespace colourconv::fb {

SimdLevel cpu_simd_level() noexcept {
  static const SimdLevel level = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512vbmi"))
      return SimdLevel::AVX512;
    if (__builtin_cpu_supports("avx2")) return SimdLevel::AVX2;
    return SimdLevel::Scalar;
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
                                       SimdLevel wanted) {
  KernelParams params;
  Kernels k{};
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
    if (sb == 3 && db == 3)
      k = {permute_scalar<3, 3>, permute33_avx2, permute_avx512<3, 3>};
    else if (sb == 4 && db == 4)
      k = {permute_scalar<4, 4>, permute44_avx2, permute_avx512<4, 4>};
    else if (sb == 3)
      k = {permute_scalar<3, 4>, permute34_avx2, permute_avx512<3, 4>};
    else
      k = {permute_scalar<4, 3>, permute43_avx2, permute_avx512<4, 3>};
  } else if (colour_pair && all_8bit_bytes(src) && sb == 3 && dst.packing == Packing::Word &&
             dst.bits_per_pixel == 16 && !dst.has_alpha() && dst.fields[0].bits == 5 &&
             dst.fields[1].bits == 6 && dst.fields[2].bits == 5) {
    for (std::size_t j = 0; j < 3; ++j)
      params.source_byte[j] =
          static_cast<std::uint8_t>(src.field(dst.fields[j].channel)->shift / 8);
    k = {to565_scalar, to565_avx2, to565_avx512};
  } else if (src.channel_count == dst.channel_count && src.alpha == dst.alpha &&
             src.field(Channel::X) == nullptr && !src.is_indexed() &&
             ((all_8bit_bytes(src) && dst.sample == SampleType::Float) ||
              (src.sample == SampleType::Float && all_8bit_bytes(dst)))) {
    for (std::size_t j = 0; j < src.channel_count; ++j)
      if (src.fields[j].channel != dst.fields[j].channel) return std::nullopt;
    params.source_byte[0] = src.channel_count;
    if (src.sample == SampleType::Float)
      k = {f32_to_u8_scalar, f32_to_u8_avx2, f32_to_u8_avx512};
    else
      k = {u8_to_f32_scalar, u8_to_f32_avx2, u8_to_f32_avx512};
  } else {
    return std::nullopt;
  }

  SimdLevel level = cpu_simd_level();
  if (wanted != SimdLevel::Best && wanted < level) level = wanted;
  const RowKernel kernel = level == SimdLevel::AVX512 ? k.avx512
                           : level == SimdLevel::AVX2 ? k.avx2
                                                      : k.scalar;
  return FastPath{
      lower_name(src.name) + "-" + lower_name(dst.name) + "/" + std::string(simd_level_name(level)),
      kernel, params};
}

}  // namespace colourconv::fb::detail
