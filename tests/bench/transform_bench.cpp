// Pixel transforms beside lcms2's cmsDoTransform and OpenColorIO's CPU
// processor doing the same work on the same pixels in the same run, and the
// Transform's RGB → CMYK beside a naive scalar loop of the same formula.
// Items per second are pixels.
#include <benchmark/benchmark.h>
#include <lcms2.h>

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "colourconv/conversion/transform.hpp"
#include "colourconv/fb/convert.hpp"

namespace {

using namespace colourconv;
namespace OCIO = OCIO_NAMESPACE;

constexpr std::size_t kPixels = 1 << 20;  // 1 Mpx

std::vector<std::uint8_t> random_bytes(std::size_t n) {
  std::mt19937 random(42);
  std::uniform_int_distribution<int> code(0, 255);
  std::vector<std::uint8_t> v(n);
  for (auto& b : v) b = static_cast<std::uint8_t>(code(random));
  return v;
}

std::vector<float> random_floats(std::size_t n) {
  std::mt19937 random(43);
  std::uniform_real_distribution<float> unit(0, 1);
  std::vector<float> v(n);
  for (float& f : v) f = unit(random);
  return v;
}

Transform transform(const char* from, const char* to, const ConversionOptions& o = {}) {
  return Transform::make(colour_space_by_name(from).value(), colour_space_by_name(to).value(), o)
      .value();
}

void pixels_per_second(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(kPixels));
}

// The ICC D50 white of lcms2 (cmsD50_XYZ), as the Lab white for both sides.
ConversionOptions icc_d50() {
  ConversionOptions o;
  const cmsCIEXYZ* d50 = cmsD50_XYZ();
  const double sum = d50->X + d50->Y + d50->Z;
  o.white = {d50->X / sum, d50->Y / sum};
  return o;
}

cmsHPROFILE adobe_rgb_profile() {
  cmsCIExyY white{0.3127, 0.3290, 1};
  cmsCIExyYTRIPLE primaries{{0.64, 0.33, 1}, {0.21, 0.71, 1}, {0.15, 0.06, 1}};
  cmsToneCurve* gamma = cmsBuildGamma(nullptr, 563.0 / 256.0);
  cmsToneCurve* curves[3] = {gamma, gamma, gamma};
  cmsHPROFILE p = cmsCreateRGBProfile(&white, &primaries, curves);
  cmsFreeToneCurve(gamma);
  return p;
}

// --- 8-bit sRGB → Lab (float) ---------------------------------------------

void BM_colourconv_sRGB8_to_Lab_float(benchmark::State& state) {
  const Transform t = transform("srgb", "lab", icc_d50());
  const std::vector<std::uint8_t> in = random_bytes(3 * kPixels);
  std::vector<float> out(3 * kPixels);
  for (auto _ : state) {
    t.apply(std::span<const std::uint8_t>(in), std::span<float>(out));
    benchmark::DoNotOptimize(out.data());
  }
  pixels_per_second(state);
}
BENCHMARK(BM_colourconv_sRGB8_to_Lab_float)->Unit(benchmark::kMillisecond);

void BM_lcms2_sRGB8_to_Lab_float(benchmark::State& state) {
  cmsHPROFILE srgb = cmsCreate_sRGBProfile();
  cmsHPROFILE lab = cmsCreateLab4Profile(nullptr);
  cmsHTRANSFORM x =
      cmsCreateTransform(srgb, TYPE_RGB_8, lab, TYPE_Lab_FLT, INTENT_RELATIVE_COLORIMETRIC, 0);
  const std::vector<std::uint8_t> in = random_bytes(3 * kPixels);
  std::vector<float> out(3 * kPixels);
  for (auto _ : state) {
    cmsDoTransform(x, in.data(), out.data(), static_cast<cmsUInt32Number>(kPixels));
    benchmark::DoNotOptimize(out.data());
  }
  cmsDeleteTransform(x);
  cmsCloseProfile(lab);
  cmsCloseProfile(srgb);
  pixels_per_second(state);
}
BENCHMARK(BM_lcms2_sRGB8_to_Lab_float)->Unit(benchmark::kMillisecond);

// --- float RGB → XYZ ---------------------------------------------------------

// The Transform on float pixels, `from` → `to`.
void float_transform(benchmark::State& state, const char* from, const char* to) {
  const Transform t = transform(from, to);
  const std::vector<float> in = random_floats(3 * kPixels);
  std::vector<float> out(3 * kPixels);
  for (auto _ : state) {
    t.apply(std::span<const float>(in), std::span<float>(out));
    benchmark::DoNotOptimize(out.data());
  }
  pixels_per_second(state);
}

void BM_colourconv_sRGB_float_to_XYZ(benchmark::State& state) {
  float_transform(state, "srgb", "xyz");
}
BENCHMARK(BM_colourconv_sRGB_float_to_XYZ)->Unit(benchmark::kMillisecond);

void BM_lcms2_sRGB_float_to_XYZ(benchmark::State& state) {
  cmsHPROFILE srgb = cmsCreate_sRGBProfile();
  cmsHPROFILE xyz = cmsCreateXYZProfile();
  cmsHTRANSFORM x =
      cmsCreateTransform(srgb, TYPE_RGB_FLT, xyz, TYPE_XYZ_FLT, INTENT_RELATIVE_COLORIMETRIC, 0);
  const std::vector<float> in = random_floats(3 * kPixels);
  std::vector<float> out(3 * kPixels);
  for (auto _ : state) {
    cmsDoTransform(x, in.data(), out.data(), static_cast<cmsUInt32Number>(kPixels));
    benchmark::DoNotOptimize(out.data());
  }
  cmsDeleteTransform(x);
  cmsCloseProfile(xyz);
  cmsCloseProfile(srgb);
  pixels_per_second(state);
}
BENCHMARK(BM_lcms2_sRGB_float_to_XYZ)->Unit(benchmark::kMillisecond);

// OpenColorIO's inverse of its built-in XYZ → sRGB display transform: sRGB
// (float) → XYZ D65, the same work.
void BM_OCIO_sRGB_float_to_XYZ(benchmark::State& state) {
  OCIO::ConstConfigRcPtr config = OCIO::Config::CreateRaw();
  OCIO::BuiltinTransformRcPtr b = OCIO::BuiltinTransform::Create();
  b->setStyle("DISPLAY - CIE-XYZ-D65_to_sRGB");
  b->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
  OCIO::ConstCPUProcessorRcPtr cpu = config->getProcessor(b)->getDefaultCPUProcessor();
  const std::vector<float> in = random_floats(3 * kPixels);
  std::vector<float> out(in);
  for (auto _ : state) {
    state.PauseTiming();
    out = in;  // OCIO works in place
    state.ResumeTiming();
    OCIO::PackedImageDesc image(out.data(), static_cast<long>(kPixels), 1, 3);
    cpu->apply(image);
    benchmark::DoNotOptimize(out.data());
  }
  pixels_per_second(state);
}
BENCHMARK(BM_OCIO_sRGB_float_to_XYZ)->Unit(benchmark::kMillisecond);

// --- float linear RGB → XYZ, the matrix alone --------------------------------------

void BM_colourconv_linear_float_to_XYZ(benchmark::State& state) {
  float_transform(state, "srgb-linear", "xyz");
}
BENCHMARK(BM_colourconv_linear_float_to_XYZ)->Unit(benchmark::kMillisecond);

// OpenColorIO's MatrixTransform with the same matrix (the Transform's own,
// so that both do the same arithmetic).
void BM_OCIO_matrix_float_to_XYZ(benchmark::State& state) {
  const Conversion c =
      Conversion::make(*colour_space_by_name("srgb-linear"), *colour_space_by_name("xyz")).value();
  double m44[16] = {};
  const Matrix3 m =
      RGB_to_XYZ_matrix(c.from().rgb, ConversionOptions{}.white, ConversionOptions{}.adaptation);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m44[4 * i + j] = m[i][j];
  m44[15] = 1;
  OCIO::MatrixTransformRcPtr matrix = OCIO::MatrixTransform::Create();
  matrix->setMatrix(m44);
  OCIO::ConstCPUProcessorRcPtr cpu =
      OCIO::Config::CreateRaw()->getProcessor(matrix)->getDefaultCPUProcessor();
  const std::vector<float> in = random_floats(3 * kPixels);
  std::vector<float> out(in);
  for (auto _ : state) {
    state.PauseTiming();
    out = in;  // OCIO works in place
    state.ResumeTiming();
    OCIO::PackedImageDesc image(out.data(), static_cast<long>(kPixels), 1, 3);
    cpu->apply(image);
    benchmark::DoNotOptimize(out.data());
  }
  pixels_per_second(state);
}
BENCHMARK(BM_OCIO_matrix_float_to_XYZ)->Unit(benchmark::kMillisecond);

// --- 8-bit RGB → 8-bit RGB, 4096² images -----------------------------------------
//
// convert() on RGB888 images on one thread, at the best SIMD target and at
// Highway's fallback, beside lcms2's cmsDoTransform of the same pixels with
// default flags (its 8-bit matrix-shaper optimisation) between profiles built
// from the same primaries and curves.

constexpr std::size_t kSide = 4096;

void convert_8bit(benchmark::State& state, const char* from, const char* to, fb::SimdLevel level) {
  fb::Image src = *fb::Image::make(kSide, kSide, fb::formats::RGB888);
  std::mt19937 random(7);
  for (auto& b : src.bytes()) b = static_cast<std::byte>(random());
  src.set_space(*rgb_space_by_name(from));
  fb::Image dst = *fb::Image::make(kSide, kSide, fb::formats::RGB888);
  dst.set_space(*rgb_space_by_name(to));
  fb::ConvertOptions options;
  options.simd = level;
  options.threads = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fb::convert(std::as_const(src).view(), dst.view(), options));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kSide * kSide));
}
BENCHMARK_CAPTURE(convert_8bit, sRGB_to_AdobeRGB, "srgb", "adobe-rgb", fb::SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_8bit, sRGB_to_AdobeRGB_scalar, "srgb", "adobe-rgb", fb::SimdLevel::Scalar)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_8bit, sRGB_to_DisplayP3, "srgb", "display-p3", fb::SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_8bit, sRGB_to_DisplayP3_scalar, "srgb", "display-p3",
                  fb::SimdLevel::Scalar)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_8bit, sRGB_to_Rec2020, "srgb", "rec2020", fb::SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_8bit, sRGB_to_Rec2020_scalar, "srgb", "rec2020", fb::SimdLevel::Scalar)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_8bit, DisplayP3_to_sRGB, "display-p3", "srgb", fb::SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_8bit, DisplayP3_to_sRGB_scalar, "display-p3", "srgb",
                  fb::SimdLevel::Scalar)
    ->Unit(benchmark::kMillisecond);

cmsHPROFILE rgb_profile(const cmsCIExyYTRIPLE& primaries, cmsToneCurve* curve) {
  cmsCIExyY white{0.3127, 0.3290, 1};
  cmsToneCurve* curves[3] = {curve, curve, curve};
  cmsHPROFILE p = cmsCreateRGBProfile(&white, &primaries, curves);
  cmsFreeToneCurve(curve);
  return p;
}

// IEC 61966-2-1's curve as lcms2's parametric type 4, the parameters
// cmsCreate_sRGBProfile uses.
cmsToneCurve* srgb_curve() {
  const cmsFloat64Number p[5] = {2.4, 1 / 1.055, 0.055 / 1.055, 1 / 12.92, 0.04045};
  return cmsBuildParametricToneCurve(nullptr, 4, p);
}

cmsHPROFILE profile_named(const std::string& name) {
  if (name == "srgb") return cmsCreate_sRGBProfile();
  if (name == "adobe-rgb") return adobe_rgb_profile();
  if (name == "display-p3")
    return rgb_profile({{0.680, 0.320, 1}, {0.265, 0.690, 1}, {0.150, 0.060, 1}}, srgb_curve());
  // rec2020: BT.1886 with a zero black, a pure 2.4 power.
  return rgb_profile({{0.708, 0.292, 1}, {0.170, 0.797, 1}, {0.131, 0.046, 1}},
                     cmsBuildGamma(nullptr, 2.4));
}

void lcms2_8bit(benchmark::State& state, const char* from, const char* to) {
  cmsHPROFILE source = profile_named(from);
  cmsHPROFILE target = profile_named(to);
  cmsHTRANSFORM x =
      cmsCreateTransform(source, TYPE_RGB_8, target, TYPE_RGB_8, INTENT_RELATIVE_COLORIMETRIC, 0);
  const std::vector<std::uint8_t> in = random_bytes(3 * kSide * kSide);
  std::vector<std::uint8_t> out(3 * kSide * kSide);
  for (auto _ : state) {
    cmsDoTransform(x, in.data(), out.data(), static_cast<cmsUInt32Number>(kSide * kSide));
    benchmark::DoNotOptimize(out.data());
  }
  cmsDeleteTransform(x);
  cmsCloseProfile(target);
  cmsCloseProfile(source);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kSide * kSide));
}
BENCHMARK_CAPTURE(lcms2_8bit, sRGB_to_AdobeRGB, "srgb", "adobe-rgb")->Unit(benchmark::kMillisecond);

// 16-bit sRGB → 16-bit Adobe RGB, RGB161616 images, beside lcms2's TYPE_RGB_16.
void convert_16bit(benchmark::State& state, fb::SimdLevel level) {
  fb::Image src = *fb::Image::make(kSide, kSide, fb::formats::RGB161616);
  std::mt19937 random(7);
  for (auto& b : src.bytes()) b = static_cast<std::byte>(random());
  fb::Image dst = *fb::Image::make(kSide, kSide, fb::formats::RGB161616);
  dst.set_space(*rgb_space_by_name("adobe-rgb"));
  fb::ConvertOptions options;
  options.simd = level;
  options.threads = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fb::convert(std::as_const(src).view(), dst.view(), options));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kSide * kSide));
}
BENCHMARK_CAPTURE(convert_16bit, sRGB_to_AdobeRGB, fb::SimdLevel::Best)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(convert_16bit, sRGB_to_AdobeRGB_scalar, fb::SimdLevel::Scalar)
    ->Unit(benchmark::kMillisecond);

void BM_lcms2_16bit_sRGB_to_AdobeRGB(benchmark::State& state) {
  cmsHPROFILE srgb = cmsCreate_sRGBProfile();
  cmsHPROFILE target = adobe_rgb_profile();
  cmsHTRANSFORM x =
      cmsCreateTransform(srgb, TYPE_RGB_16, target, TYPE_RGB_16, INTENT_RELATIVE_COLORIMETRIC, 0);
  const std::vector<std::uint8_t> in = random_bytes(6 * kSide * kSide);
  std::vector<std::uint8_t> out(in.size());
  for (auto _ : state) {
    cmsDoTransform(x, in.data(), out.data(), static_cast<cmsUInt32Number>(kSide * kSide));
    benchmark::DoNotOptimize(out.data());
  }
  cmsDeleteTransform(x);
  cmsCloseProfile(target);
  cmsCloseProfile(srgb);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kSide * kSide));
}
BENCHMARK(BM_lcms2_16bit_sRGB_to_AdobeRGB)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(lcms2_8bit, sRGB_to_DisplayP3, "srgb", "display-p3")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(lcms2_8bit, sRGB_to_Rec2020, "srgb", "rec2020")->Unit(benchmark::kMillisecond);
// Wide to narrow, where out-of-gamut colours clamp: a Display P3 image shown on sRGB.
BENCHMARK_CAPTURE(lcms2_8bit, DisplayP3_to_sRGB, "display-p3", "srgb")
    ->Unit(benchmark::kMillisecond);

// --- RGB → CMYK ----------------------------------------------------------------

// The Transform, float in and out, sRGB → CMYK over sRGB (the defaults:
// normalised, full black, no start, no ink limit), as the naive loop below.
void BM_colourconv_RGB_to_CMYK(benchmark::State& state) {
  const Transform t = transform("srgb", "cmyk");
  const std::vector<float> in = random_floats(3 * kPixels);
  std::vector<float> out(4 * kPixels);
  for (auto _ : state) {
    t.apply(std::span<const float>(in), std::span<float>(out));
    benchmark::DoNotOptimize(out.data());
  }
  pixels_per_second(state);
}
BENCHMARK(BM_colourconv_RGB_to_CMYK)->Unit(benchmark::kMillisecond);

// The same in 8 bits: RGB888 → CMYK 8-bit codes.
void BM_colourconv_RGB8_to_CMYK8(benchmark::State& state) {
  const Transform t = transform("srgb", "cmyk");
  const std::vector<std::uint8_t> in = random_bytes(3 * kPixels);
  std::vector<std::uint8_t> out(4 * kPixels);
  for (auto _ : state) {
    t.apply(std::span<const std::uint8_t>(in), std::span<std::uint8_t>(out));
    benchmark::DoNotOptimize(out.data());
  }
  pixels_per_second(state);
}
BENCHMARK(BM_colourconv_RGB8_to_CMYK8)->Unit(benchmark::kMillisecond);

// And back: float CMYK → sRGB.
void BM_colourconv_CMYK_to_RGB(benchmark::State& state) {
  const Transform t = transform("cmyk", "srgb");
  const std::vector<float> in = random_floats(4 * kPixels);
  std::vector<float> out(3 * kPixels);
  for (auto _ : state) {
    t.apply(std::span<const float>(in), std::span<float>(out));
    benchmark::DoNotOptimize(out.data());
  }
  pixels_per_second(state);
}
BENCHMARK(BM_colourconv_CMYK_to_RGB)->Unit(benchmark::kMillisecond);

// The baseline: the normalised formula written inline, no options, no checks.
void BM_naive_RGB_to_CMYK(benchmark::State& state) {
  const std::vector<float> in = random_floats(3 * kPixels);
  std::vector<float> out(4 * kPixels);
  for (auto _ : state) {
    for (std::size_t p = 0; p < kPixels; ++p) {
      const float c = 1 - in[3 * p], m = 1 - in[3 * p + 1], y = 1 - in[3 * p + 2];
      const float k = std::min({c, m, y});
      const float w = k < 1 ? 1 / (1 - k) : 0;
      out[4 * p] = (c - k) * w, out[4 * p + 1] = (m - k) * w, out[4 * p + 2] = (y - k) * w,
              out[4 * p + 3] = k;
    }
    benchmark::DoNotOptimize(out.data());
  }
  pixels_per_second(state);
}
BENCHMARK(BM_naive_RGB_to_CMYK)->Unit(benchmark::kMillisecond);

}  // namespace
