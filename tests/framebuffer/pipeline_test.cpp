// Pipeline: the plan's optimiser (which ops remain), prebuilt plans against
// convert(), threads 1 against N for every format pair, the row codecs'
// specialised entries against the general one, and the checks a run makes
// of its views.
#include "colourconv/fb/pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "colourconv/conversion/transform.hpp"
#include "colourconv/fb/convert.hpp"
#include "colourconv/fb/half.hpp"
#include "detail/format_table.hpp"
#include "detail/pixel_codec.hpp"

namespace colourconv::fb {
namespace {

using namespace formats;

RgbSpace space(std::string_view name) {
  Result<RgbSpace> s = rgb_space_by_name(name);
  EXPECT_TRUE(s) << name;
  return *s;
}

Palette palette_of(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Rgba8> entries;
  for (std::size_t i = 0; i < n; ++i)
    entries.push_back({static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()),
                       static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng())});
  return *Palette::make(std::move(entries));
}

// Random bytes in every row and its padding; indices kept within `palette`.
Image random_image(const PixelFormat& f, std::size_t w, std::size_t h, std::uint32_t seed,
                   const Palette* palette) {
  Result<Image> image = Image::make(w, h, f, row_bytes(f, w) + 5);
  EXPECT_TRUE(image);
  std::mt19937 rng(seed);
  for (std::byte& b : image->bytes()) b = static_cast<std::byte>(rng());
  if (f.is_float())  // finite samples in a range around 0–1: NaN bytes compare unequal
    for (std::size_t y = 0; y < h; ++y) {
      std::byte* row = image->view().row(y);
      for (std::size_t i = 0; i < row_bytes(f, w) / (f.sample == SampleType::Half ? 2 : 4); ++i) {
        const float v = static_cast<float>(rng() % 1400) / 1000.0f - 0.2f;
        if (f.sample == SampleType::Half) {
          const std::uint16_t hv = float_to_half(v);
          std::memcpy(row + 2 * i, &hv, 2);
        } else {
          std::memcpy(row + 4 * i, &v, 4);
        }
      }
    }
  if (palette) {
    image->set_palette(*palette);
    const std::size_t n = palette->size();
    const detail::RowCodec& codec = detail::general_row_codec();
    std::vector<std::uint8_t> indices(w);
    for (std::size_t y = 0; y < h; ++y) {
      for (std::uint8_t& i : indices) i = static_cast<std::uint8_t>(rng() % n);
      codec.pack_indices(f, indices.data(), w, image->view().row(y));
    }
  }
  return std::move(*image);
}

// --- the optimiser ---------------------------------------------------------------------

std::vector<std::string> ops_of(const PixelFormat& sf, const RgbSpace& ss, const PixelFormat& df,
                                const RgbSpace& ds, const PipelineOptions& o = {}) {
  const auto pal = std::make_shared<const Palette>(palette_of(16, 1));
  const ImageDescription src{sf, ss, sf.is_indexed() ? pal : nullptr};
  const ImageDescription dst{df, ds, df.is_indexed() ? pal : nullptr};
  Result<Pipeline> p = Pipeline::make(src, dst, o);
  EXPECT_TRUE(p) << (p ? "" : p.error().message);
  return p ? p->ops() : std::vector<std::string>{};
}

using Ops = std::vector<std::string>;

TEST(PipelineOptimiser, RemovesIdentitiesAndCancelsPairs) {
  const RgbSpace srgb = sRGB_space(), p3 = space("display-p3");
  PipelineOptions general;
  general.fast_paths = false;
  // Same space, same alpha: the samples stay integers.
  EXPECT_EQ(ops_of(RGBA8888_PRE, srgb, BGRA8888_PRE, srgb, general),
            (Ops{"unpack:RGBA8888_PRE", "rescale-codes", "pack:BGRA8888_PRE"}));
  // A change of space between pre-multiplied ends: divide, convert, multiply.
  EXPECT_EQ(ops_of(RGBA8888_PRE, srgb, RGBA8888_PRE, p3),
            (Ops{"unpack:RGBA8888_PRE", "unpremultiply", "transform", "premultiply",
                 "pack:RGBA8888_PRE"}));
  // An opaque source needs no premultiply; a float pair no integers.
  EXPECT_EQ(ops_of(RGB32F, srgb, RGBA32F_PRE, srgb), (Ops{"unpack:RGB32F", "pack:RGBA32F_PRE"}));
  EXPECT_EQ(ops_of(RGB888, srgb, GREY8, srgb), (Ops{"unpack:RGB888", "luma", "pack:GREY8"}));
  // Equal palettes: indices straight across.
  EXPECT_EQ(ops_of(INDEXED8, srgb, INDEXED4, srgb),
            (Ops{"unpack:INDEXED8", "indices", "pack:INDEXED4"}));
  EXPECT_EQ(ops_of(RGB888, srgb, INDEXED8, srgb),
            (Ops{"unpack:RGB888", "to-rgb888", "nearest8", "pack:INDEXED8"}));
  EXPECT_EQ(ops_of(RGB888, srgb, INDEXED8, srgb, general),
            (Ops{"unpack:RGB888", "nearest", "pack:INDEXED8"}));
  // A palette's alpha is straight: a pre-multiplied destination multiplies it.
  EXPECT_EQ(ops_of(INDEXED8, srgb, RGBA8888_PRE, srgb),
            (Ops{"unpack:INDEXED8", "premultiply", "pack:RGBA8888_PRE"}));
}

TEST(PipelineOptimiser, PaletteAlphaIsPremultipliedForAPremultipliedDestination) {
  const Palette palette = *Palette::make({{200, 100, 50, 128}});
  Result<Image> src = Image::make(1, 1, INDEXED8);
  ASSERT_TRUE(src);
  src->set_palette(palette);
  Result<Image> dst = Image::make(1, 1, RGBA8888_PRE);
  ASSERT_TRUE(dst);
  ASSERT_TRUE(convert(std::as_const(*src).view(), dst->view()));
  const std::byte* p = dst->view().row(0);
  // round(200·128/255) = round(100.39) = 100, round(100·128/255) = round(50.20) = 50,
  // round(50·128/255) = round(25.10) = 25.
  EXPECT_EQ(static_cast<int>(p[0]), 100);
  EXPECT_EQ(static_cast<int>(p[1]), 50);
  EXPECT_EQ(static_cast<int>(p[2]), 25);
  EXPECT_EQ(static_cast<int>(p[3]), 128);
}

// --- threads, prebuilt plans ----------------------------------------------------------

// Every pair of formats, across spaces for a sample of them: a prebuilt plan
// run on 1, 2 and 3 threads writes exactly what convert() writes on one.
// The image is 150 rows of 37 pixels (strips of 64, 64 and 22 rows).
TEST(PipelineThreads, EveryFormatPairWritesTheSameBytesOnEveryThreadCount) {
  const std::size_t w = 37, h = 150;
  const Palette small = palette_of(2, 7), big = palette_of(200, 8);
  const RgbSpace p3 = space("display-p3");
  int pair = 0;
  for (const PixelFormat& sf : pixel_formats())
    for (const PixelFormat& df : pixel_formats()) {
      ++pair;
      const Palette* sp = sf.is_indexed() ? &small : nullptr;
      const Palette* dp = df.is_indexed() ? (df.bits_per_pixel == 8 ? &big : &small) : nullptr;
      const Image src = random_image(sf, w, h, static_cast<std::uint32_t>(pair), sp);
      // Every seventh pair changes space as well. Rows and padding start
      // with known bytes: padding is never written, and a sub-byte row's
      // bits after its last pixel keep their values.
      const auto blank = [&] {
        Result<Image> image = Image::make(w, h, df, row_bytes(df, w) + 3);
        EXPECT_TRUE(image);
        if (dp) image->set_palette(*dp);
        if (pair % 7 == 0) image->set_space(p3);
        std::fill(image->bytes().begin(), image->bytes().end(), std::byte{0xC3});
        for (std::size_t y = 0; y < h; ++y)
          std::fill_n(image->view().row(y), row_bytes(df, w), std::byte{0x5A});
        return std::move(*image);
      };
      Image expected = blank();
      ConvertOptions one;
      one.threads = 1;
      Result<ConvertReport> serial = convert(src.view(), expected.view(), one);
      ASSERT_TRUE(serial) << sf.name << " -> " << df.name << ": " << serial.error().message;

      Result<Pipeline> plan = Pipeline::make(src.view(), std::as_const(expected).view());
      ASSERT_TRUE(plan);
      EXPECT_EQ(plan->path(), serial->path);
      for (unsigned threads : {1u, 2u, 3u}) {
        Image got = blank();
        ASSERT_TRUE(plan->run(src.view(), got.view(), {threads, nullptr}));
        ASSERT_TRUE(std::equal(got.bytes().begin(), got.bytes().end(), expected.bytes().begin()))
            << sf.name << " -> " << df.name << " on " << threads << " threads";
      }
    }
}

TEST(PipelineThreads, TheFirstBadIndexInRasterOrderIsReported) {
  const Palette palette = palette_of(4, 3);
  Result<Image> src = Image::make(10, 200, INDEXED8);
  ASSERT_TRUE(src);
  src->set_palette(palette);
  // Bad indices in the last strip and, later in its row, the first.
  src->view().row(190)[2] = std::byte{9};
  src->view().row(70)[8] = std::byte{7};
  src->view().row(70)[9] = std::byte{5};
  Result<Image> dst = Image::make(10, 200, RGB888);
  ASSERT_TRUE(dst);
  for (unsigned threads : {1u, 2u, 4u}) {
    ConvertOptions o;
    o.threads = threads;
    Result<ConvertReport> r = convert(std::as_const(*src).view(), dst->view(), o);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message, "pixel (8, 70) has index 7, beyond the palette's 4 entries");
  }
}

TEST(PipelineThreads, ProgressRisesToOne) {
  Result<Image> src = Image::make(50, 1000, RGB888), dst = Image::make(50, 1000, BGR888);
  ASSERT_TRUE(src && dst);
  std::vector<double> seen;
  ConvertOptions o;
  o.threads = 2;
  o.progress = [&](double f) { seen.push_back(f); };
  ASSERT_TRUE(convert(std::as_const(*src).view(), dst->view(), o));
  ASSERT_GE(seen.size(), 1000u / 64);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
}

TEST(PipelineRun, RefusesViewsThatDoNotMatchThePlan) {
  Result<Image> a = Image::make(4, 4, RGB888), b = Image::make(4, 4, RGBA8888);
  ASSERT_TRUE(a && b);
  Result<Pipeline> plan = Pipeline::make(std::as_const(*a).view(), std::as_const(*b).view());
  ASSERT_TRUE(plan);
  Result<Image> wrong = Image::make(4, 4, BGR888);
  ASSERT_TRUE(wrong);
  Result<RunReport> r = plan->run(std::as_const(*wrong).view(), b->view());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "the source image is BGR888, the plan's source is RGB888");
  Result<RunReport> s =
      plan->run(std::as_const(*a).view().with_space(space("display-p3")), b->view());
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message, "the source image is in display-p3, the plan's source in srgb");
  Result<Image> small = Image::make(4, 3, RGBA8888);
  ASSERT_TRUE(small);
  EXPECT_FALSE(plan->run(std::as_const(*a).view(), small->view()));
}

// --- the row codecs --------------------------------------------------------------------

// Each format's own entry of the unpack and pack tables against the general
// entry, on random rows (every code of small fields appears).
// The float route decodes samples that are still codes from a table of the
// transform's own decodings (Transform::decode_sample): for every code of
// 8-, 6/5- and 4-bit sources, Display P3 → sRGB float, its output is
// Transform::apply(float) of the unpacked samples, bit for bit.
TEST(PipelineFloatRoute, DecodingCodesByTableIsTheTransformsOwnDecoding) {
  const RgbSpace p3 = *rgb_space_by_name("display-p3");
  const auto rgb = [](const RgbSpace& space) {
    ColourSpace c;
    c.kind = SpaceKind::RGB, c.name = space.name, c.rgb = space;
    return c;
  };
  const Transform t = *Transform::make(rgb(p3), rgb(sRGB_space()));
  for (const PixelFormat& f : {formats::RGB888, formats::RGB565, formats::RGBA4444}) {
    SCOPED_TRACE(std::string(f.name));
    // Every code of every channel: 2^16 pixels of random bytes cover the
    // 256, 64, 32 and 16 codes of each channel many times over.
    Image src = *Image::make(256, 256, f);
    std::mt19937 rng(5);
    for (std::byte& b : src.bytes()) b = static_cast<std::byte>(rng());
    src.set_space(p3);
    Image dst = *Image::make(256, 256, formats::RGBA32F);
    const Pipeline plan = *Pipeline::make(ImageDescription::of(std::as_const(src).view()),
                                          ImageDescription::of(std::as_const(dst).view()));
    EXPECT_EQ(plan.path(), "general/float");
    EXPECT_EQ(plan.ops(),
              (std::vector<std::string>{"unpack:" + std::string(f.name), "decode-codes-by-table",
                                        "transform", "pack:RGBA32F"}));
    ASSERT_TRUE(convert(plan, std::as_const(src).view(), dst.view()));
    const detail::RowCodec& codec = detail::row_codec(f);
    std::vector<float> rgba(4 * 256), in(3 * 256), want(3 * 256);
    for (std::size_t y = 0; y < 256; ++y) {
      codec.unpack_float(f, nullptr, std::as_const(src).view().row(y), 256, rgba.data());
      for (std::size_t x = 0; x < 256; ++x)
        for (int i = 0; i < 3; ++i) in[3 * x + i] = rgba[4 * x + i];
      t.apply(std::span<const float>(in), std::span<float>(want));
      const auto* got = reinterpret_cast<const float*>(std::as_const(dst).view().row(y));
      for (std::size_t x = 0; x < 256; ++x)
        for (int i = 0; i < 3; ++i)
          ASSERT_EQ(std::bit_cast<std::uint32_t>(got[4 * x + i]),
                    std::bit_cast<std::uint32_t>(want[3 * x + i]))
              << "pixel " << x << "," << y << " channel " << i;
    }
  }
}

TEST(RowCodec, EverySpecialisedEntryEqualsTheGeneralOne) {
  const detail::RowCodec& general = detail::general_row_codec();
  const Palette palette = palette_of(256, 5);
  const std::size_t w = 61;
  std::mt19937 rng(11);
  for (const PixelFormat& f : pixel_formats()) {
    const detail::RowCodec& own = detail::row_codec(f);
    ASSERT_NE(&own, &general) << f.name;
    const Image image = random_image(f, w, 1, rng(), f.is_indexed() ? &palette : nullptr);
    const std::byte* row = image.view().row(0);
    std::vector<float> fa(4 * w), fb(4 * w);
    ASSERT_EQ(own.unpack_float(f, &palette, row, w, fa.data()),
              general.unpack_float(f, &palette, row, w, fb.data()));
    EXPECT_EQ(0, std::memcmp(fa.data(), fb.data(), 4 * fa.size())) << f.name;
    std::vector<std::uint32_t> ia(4 * w), ib(4 * w);
    ASSERT_EQ(own.unpack_integer(f, &palette, row, w, ia.data()),
              general.unpack_integer(f, &palette, row, w, ib.data()));
    EXPECT_EQ(ia, ib) << f.name;

    const std::size_t n = row_bytes(f, w) + 2;
    std::vector<std::byte> pa(n, std::byte{0x33}), pb(n, std::byte{0x33});
    if (f.is_indexed()) {
      std::vector<std::uint8_t> idx(w), ia8(w), ib8(w);
      for (auto& i : idx) i = static_cast<std::uint8_t>(rng() % (1u << f.bits_per_pixel));
      own.pack_indices(f, idx.data(), w, pa.data());
      general.pack_indices(f, idx.data(), w, pb.data());
      EXPECT_EQ(pa, pb) << f.name;
      own.unpack_indices(f, pa.data(), w, ia8.data());
      general.unpack_indices(f, pa.data(), w, ib8.data());
      EXPECT_EQ(ia8, idx) << f.name;
      EXPECT_EQ(ib8, idx) << f.name;
      continue;
    }
    own.pack_float(f, fa.data(), w, pa.data());
    general.pack_float(f, fa.data(), w, pb.data());
    EXPECT_EQ(pa, pb) << f.name;
    const std::array<int, 4> bits = detail::integer_bits(f);
    own.pack_integer(f, bits, ia.data(), w, pa.data());
    general.pack_integer(f, bits, ia.data(), w, pb.data());
    EXPECT_EQ(pa, pb) << f.name;
  }
}

// A caller's own descriptor (not a built-in) goes through the general entry
// and converts as the built-in of the same layout does.
TEST(RowCodec, ACustomDescriptorConvertsAsTheBuiltInOfItsLayout) {
  PixelFormat custom = RGB565;
  custom.name = "MY565";
  EXPECT_EQ(&detail::row_codec(custom), &detail::general_row_codec());
  const Image src = random_image(RGB888, 9, 9, 4, nullptr);
  Result<Image> a = Image::make(9, 9, RGB565), b = Image::make(9, 9, custom);
  ASSERT_TRUE(a && b);
  ConvertOptions general;
  general.fast_paths = false;
  ASSERT_TRUE(convert(src.view(), a->view(), general));
  ASSERT_TRUE(convert(src.view(), b->view(), general));
  EXPECT_TRUE(std::equal(a->bytes().begin(), a->bytes().end(), b->bytes().begin()));
}

}  // namespace
}  // namespace colourconv::fb
