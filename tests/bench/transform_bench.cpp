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
#include <vector>

#include "colourconv/conversion/transform.hpp"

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

void BM_colourconv_sRGB_float_to_XYZ(benchmark::State& state) {
  const Transform t = transform("srgb", "xyz");
  const std::vector<float> in = random_floats(3 * kPixels);
  std::vector<float> out(3 * kPixels);
  for (auto _ : state) {
    t.apply(std::span<const float>(in), std::span<float>(out));
    benchmark::DoNotOptimize(out.data());
  }
  pixels_per_second(state);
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

// --- 8-bit sRGB → 8-bit Adobe RGB -----------------------------------------------

void BM_colourconv_sRGB8_to_AdobeRGB8(benchmark::State& state) {
  const Transform t = transform("srgb", "adobe-rgb");
  const std::vector<std::uint8_t> in = random_bytes(3 * kPixels);
  std::vector<std::uint8_t> out(3 * kPixels);
  for (auto _ : state) {
    t.apply(std::span<const std::uint8_t>(in), std::span<std::uint8_t>(out));
    benchmark::DoNotOptimize(out.data());
  }
  pixels_per_second(state);
}
BENCHMARK(BM_colourconv_sRGB8_to_AdobeRGB8)->Unit(benchmark::kMillisecond);

void BM_lcms2_sRGB8_to_AdobeRGB8(benchmark::State& state) {
  cmsHPROFILE srgb = cmsCreate_sRGBProfile();
  cmsHPROFILE adobe = adobe_rgb_profile();
  cmsHTRANSFORM x =
      cmsCreateTransform(srgb, TYPE_RGB_8, adobe, TYPE_RGB_8, INTENT_RELATIVE_COLORIMETRIC, 0);
  const std::vector<std::uint8_t> in = random_bytes(3 * kPixels);
  std::vector<std::uint8_t> out(3 * kPixels);
  for (auto _ : state) {
    cmsDoTransform(x, in.data(), out.data(), static_cast<cmsUInt32Number>(kPixels));
    benchmark::DoNotOptimize(out.data());
  }
  cmsDeleteTransform(x);
  cmsCloseProfile(adobe);
  cmsCloseProfile(srgb);
  pixels_per_second(state);
}
BENCHMARK(BM_lcms2_sRGB8_to_AdobeRGB8)->Unit(benchmark::kMillisecond);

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
