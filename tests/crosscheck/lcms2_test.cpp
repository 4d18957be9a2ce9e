// Cross-check of the double-precision Conversion (colour/conversion/colour_space.hpp)
// against Little CMS 2 (linked into this test only): sRGB → XYZ and Lab
// relative to the ICC PCS white D50 (Bradford), and sRGB → Adobe RGB (1998)
// and → Rec.2020, in float, 8-bit and 16-bit.
//
// What lcms2 is given: its own sRGB profile (cmsCreate_sRGBProfile: IEC
// primaries, D65 = (0.3127, 0.3290), parametric curve type 4 with
// γ 2.4, a = 1/1.055, b = 0.055/1.055, c = 1/12.92, d = 0.04045); Adobe RGB and
// Rec.2020 built with cmsCreateRGBProfile from the primaries and white of our
// RgbSpace and the curves the standards give (cmsBuildGamma 563/256 for
// Adobe RGB §4.3.1.2, 2.4 for the BT.1886 EOTF our rec2020 uses), so those two
// check the matrix derivation and the conversion plan, not the primaries;
// cmsCreateXYZProfile and cmsCreateLab4Profile(D50) for the PCS. lcms2 adapts
// every RGB profile to its D50 cmsD50_XYZ() = (0.9642, 1, 0.8249) by Bradford,
// so our conversions are made with options.white = that XYZ as xy and
// Bradford adaptation.
//
// How lcms2 computes (src/cmsopt.c, cmslut.c): float transforms run the full
// pipeline with each stage's output stored as a float (no lossy
// optimisation applies to float); 8-bit RGB → RGB by default runs the
// matrix-shaper optimisation in 1.14 fixed point (input curves tabulated to
// 1/16384, the matrix in 1.14, the output curve tabulated on 16385 linear
// steps, then 16 → 8 bits); 16-bit RGB → RGB by default is resampled into a
// 33³ CLUT with 16-bit nodes, interpolated tetrahedrally; cmsFLAGS_NOOPTIMIZE
// runs the float pipeline for 8 and 16 bits too, quantising only at the end.
//
// Metric for encoded RGB: lcms2's output is decoded with our exact inverse
// transfer function and compared with our linear result in linear light, so
// one tolerance per pipeline holds across the whole range — in encoded units
// a linear error δ near black is amplified by the curve's slope, unboundedly
// for a pure gamma. For integer outputs the code c stands for the interval
// (c ± rounding)/max, and the test is that our linear value is within δ of
// the decoded interval. The plain encoded differences (against our double
// result rounded to the nearest code) are printed beside them.
//
// Our pixel pipeline, Transform (colour/conversion/transform.hpp: float
// arithmetic, tables for integer samples), is compared with lcms2 in the same
// metrics: for integer outputs both codes stand for linear-light intervals,
// each widened by its own side's rounding, and the two intervals must lie
// within the sum of the two sides' linear errors; for float outputs the two
// decoded values within that sum. Our side's budgets are the ones
// transform.hpp documents (tests/tolerances.hpp, kTransform*), lcms2's the
// kLcms2* above. Also printed: how many colours the two give identically.
#include <lcms2.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "colourconv/conversion/colour_space.hpp"
#include "colourconv/conversion/transform.hpp"
#include "colourconv/models/lab.hpp"
#include "crosscheck/samples.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::Triple;
using test::Worst;

struct ProfileCloser {
  void operator()(void* p) const noexcept { cmsCloseProfile(p); }
};
using Profile = std::unique_ptr<void, ProfileCloser>;
struct TransformDeleter {
  void operator()(void* t) const noexcept { cmsDeleteTransform(t); }
};
using CmsTransform = std::unique_ptr<void, TransformDeleter>;  // Transform is ours

Profile rgb_profile(const RgbSpace& s, cmsToneCurve* curve) {
  const cmsCIExyY white{s.white.x, s.white.y, 1};
  const cmsCIExyYTRIPLE primaries{
      {s.red.x, s.red.y, 1}, {s.green.x, s.green.y, 1}, {s.blue.x, s.blue.y, 1}};
  cmsToneCurve* curves[3] = {curve, curve, curve};
  Profile p(cmsCreateRGBProfile(&white, &primaries, curves));
  cmsFreeToneCurve(curve);
  return p;
}

struct Target {
  std::string name;  // our RGB space; name + "-linear" is its linear form
  Profile profile;
};

Target target(const std::string& name) {
  const RgbSpace s = rgb_space_by_name(name).value();
  if (name == "adobe-rgb") return {name, rgb_profile(s, cmsBuildGamma(nullptr, 563.0 / 256))};
  return {name, rgb_profile(s, cmsBuildGamma(nullptr, 2.4))};  // rec2020: BT.1886
}

CmsTransform transform(const Profile& from, cmsUInt32Number from_format, const Profile& to,
                       cmsUInt32Number to_format, cmsUInt32Number flags) {
  return CmsTransform(cmsCreateTransform(from.get(), from_format, to.get(), to_format,
                                         INTENT_RELATIVE_COLORIMETRIC, flags));
}

// The ICC PCS white as lcms2 holds it, as the xy our Conversion takes.
xy lcms2_D50() {
  const cmsCIEXYZ* w = cmsD50_XYZ();
  return XYZ_to_xy(XYZ{w->X, w->Y, w->Z}, {});
}

ConversionOptions at_lcms2_D50() {
  ConversionOptions o;
  o.white = lcms2_D50();
  o.adaptation = AdaptationMethod::bradford;
  return o;
}

Conversion plan(const std::string& from, const std::string& to,
                const ConversionOptions& options = {}) {
  return Conversion::make(test::space(from), test::space(to), options).value();
}

// Our pixel pipeline for the same pair and options.
Transform pixels(const std::string& from, const std::string& to,
                 const ConversionOptions& options = {}) {
  return Transform::make(test::space(from), test::space(to), options).value();
}

double max_abs_difference(const Triple& a, const Triple& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// The linear-light interval an integer code c of `max_code` stands for,
// widened by `rounding` codes. Integer outputs are clipped to 0–max_code (by
// lcms2 and by our Transform), so the end codes also stand for everything
// beyond them.
constexpr double kInfinity = std::numeric_limits<double>::infinity();
struct LinearInterval {
  double lo, hi;
};
LinearInterval code_interval(const TransferFunction& tf, double c, double max_code,
                             double rounding) {
  return {c == 0 ? -kInfinity : tf.decode((c - rounding) / max_code),
          c == max_code ? kInfinity : tf.decode((c + rounding) / max_code)};
}

// How far (in linear light) our linear value L lies outside the interval an
// integer code c of `max_code` stands for, widened by `rounding` codes.
double linear_distance_to_code(const TransferFunction& tf, double L, double c, double max_code,
                               double rounding) {
  const LinearInterval i = code_interval(tf, c, max_code, rounding);
  return std::max({0.0, i.lo - L, L - i.hi});
}

// How far apart (in linear light) the intervals of two codes lie, each
// widened by its own side's rounding; 0 where they overlap. If each side's
// code is its rounding of a linear value within δ of the exact one, this is
// at most the sum of the two δ.
double linear_distance_between_codes(const TransferFunction& tf, double a, double a_rounding,
                                     double b, double b_rounding, double max_code) {
  const LinearInterval i = code_interval(tf, a, max_code, a_rounding),
                       j = code_interval(tf, b, max_code, b_rounding);
  return std::max({0.0, i.lo - j.hi, j.lo - i.hi});
}

TEST(Lcms2, UsesTheICCD50) {
  const cmsCIEXYZ* w = cmsD50_XYZ();
  std::printf("[crosscheck] lcms2 %d, cmsD50_XYZ = (%.10g, %.10g, %.10g), as xy (%.15g, %.15g)\n",
              cmsGetEncodedCMMversion(), w->X, w->Y, w->Z, lcms2_D50().x, lcms2_D50().y);
  EXPECT_EQ(w->X, cmsD50X);
  EXPECT_EQ(w->Y, cmsD50Y);
  EXPECT_EQ(w->Z, cmsD50Z);
}

// sRGB → XYZ relative to D50 (the ICC PCS), float in, double out.
TEST(Lcms2, SRGBToXYZD50Float) {
  const std::vector<Triple> colours = test::seeded_float_colours(100000, 2024);
  Profile srgb(cmsCreate_sRGBProfile()), xyz(cmsCreateXYZProfile());
  const CmsTransform t = transform(srgb, TYPE_RGB_FLT, xyz, TYPE_XYZ_DBL, 0);
  ASSERT_TRUE(t);
  std::vector<float> in;
  for (const Triple& c : colours) in.insert(in.end(), {float(c[0]), float(c[1]), float(c[2])});
  std::vector<cmsCIEXYZ> out(colours.size());
  cmsDoTransform(t.get(), in.data(), out.data(), static_cast<cmsUInt32Number>(colours.size()));

  const Conversion ours = plan("srgb", "xyz", at_lcms2_D50());
  Worst worst;
  for (std::size_t i = 0; i < colours.size(); ++i)
    worst.update(max_abs_difference(test::apply(ours, colours[i]), {out[i].X, out[i].Y, out[i].Z}),
                 colours[i]);
  worst.print("lcms2 sRGB -> XYZ D50, float", "XYZ (Y_W = 1)");
  EXPECT_LE(worst.error, test::kLcms2Float32Linear);

  // Our float pixel pipeline: each side within its budget of the exact XYZ.
  std::vector<float> pipeline(in.size());
  pixels("srgb", "xyz", at_lcms2_D50()).apply(std::span<const float>(in), pipeline);
  Worst transform_error;
  std::size_t identical = 0;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const float* p = &pipeline[3 * i];
    transform_error.update(max_abs_difference({p[0], p[1], p[2]}, {out[i].X, out[i].Y, out[i].Z}),
                           colours[i]);
    // lcms2's double output holds a float stage's value: compare as floats.
    identical += p[0] == float(out[i].X) && p[1] == float(out[i].Y) && p[2] == float(out[i].Z);
  }
  transform_error.print("lcms2 sRGB -> XYZ D50, float, vs our Transform", "XYZ (Y_W = 1)");
  std::printf("[crosscheck] %-58s %zu of %zu colours equal as floats\n",
              "lcms2 sRGB -> XYZ D50, float, vs our Transform", identical, colours.size());
  EXPECT_LE(transform_error.error, test::kTransformFloatXYZ + test::kLcms2Float32Linear);
}

// sRGB → CIELAB relative to D50, float in, double out. Two views: lcms2's Lab
// taken back to XYZ by our exact inverse (within the float pipeline's XYZ
// error), and ΔE*ab itself.
TEST(Lcms2, SRGBToLabD50Float) {
  const std::vector<Triple> colours = test::seeded_float_colours(100000, 2025);
  Profile srgb(cmsCreate_sRGBProfile()), lab(cmsCreateLab4Profile(nullptr));
  const CmsTransform t = transform(srgb, TYPE_RGB_FLT, lab, TYPE_Lab_DBL, 0);
  ASSERT_TRUE(t);
  std::vector<float> in;
  for (const Triple& c : colours) in.insert(in.end(), {float(c[0]), float(c[1]), float(c[2])});
  std::vector<cmsCIELab> out(colours.size());
  cmsDoTransform(t.get(), in.data(), out.data(), static_cast<cmsUInt32Number>(colours.size()));

  const Conversion to_lab = plan("srgb", "lab", at_lcms2_D50());
  const Conversion to_xyz = plan("srgb", "xyz", at_lcms2_D50());
  const XYZ white = xy_to_XYZ(lcms2_D50());
  Worst delta_e, in_xyz;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const Triple ours = test::apply(to_lab, colours[i]);
    const Lab theirs{out[i].L, out[i].a, out[i].b};
    delta_e.update(std::hypot(ours[0] - theirs.L, ours[1] - theirs.a, ours[2] - theirs.b),
                   colours[i]);
    const XYZ back = Lab_to_XYZ(theirs, white);
    in_xyz.update(max_abs_difference(test::apply(to_xyz, colours[i]), {back.X, back.Y, back.Z}),
                  colours[i]);
  }
  delta_e.print("lcms2 sRGB -> Lab D50, float", "dE*ab");
  in_xyz.print("lcms2 sRGB -> Lab D50, float, taken back to XYZ", "XYZ");
  EXPECT_LE(in_xyz.error, test::kLcms2Float32Linear);
  EXPECT_LE(delta_e.error, test::kLcms2Float32Lab);

  // Our float pixel pipeline, in ΔE*ab: transform.hpp documents its Lab
  // error in Lab units, so the XYZ view would only restate that bound.
  std::vector<float> pipeline(in.size());
  pixels("srgb", "lab", at_lcms2_D50()).apply(std::span<const float>(in), pipeline);
  Worst transform_delta_e;
  std::size_t identical = 0;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const float* p = &pipeline[3 * i];
    transform_delta_e.update(std::hypot(p[0] - out[i].L, p[1] - out[i].a, p[2] - out[i].b),
                             colours[i]);
    identical += p[0] == float(out[i].L) && p[1] == float(out[i].a) && p[2] == float(out[i].b);
  }
  transform_delta_e.print("lcms2 sRGB -> Lab D50, float, vs our Transform", "dE*ab");
  std::printf("[crosscheck] %-58s %zu of %zu colours equal as floats\n",
              "lcms2 sRGB -> Lab D50, float, vs our Transform", identical, colours.size());
  EXPECT_LE(transform_delta_e.error, test::kTransformFloatLabDeltaE + test::kLcms2Float32Lab);
}

class Lcms2RGB : public ::testing::TestWithParam<std::string> {};

// sRGB → target, float in and out: full float pipeline.
TEST_P(Lcms2RGB, Float) {
  const Target to = target(GetParam());
  const TransferFunction tf = rgb_space_by_name(to.name)->transfer;
  const std::vector<Triple> colours = test::seeded_float_colours(100000, 2026);
  Profile srgb(cmsCreate_sRGBProfile());
  const CmsTransform t = transform(srgb, TYPE_RGB_FLT, to.profile, TYPE_RGB_FLT, 0);
  ASSERT_TRUE(t);
  std::vector<float> in, out(3 * colours.size());
  for (const Triple& c : colours) in.insert(in.end(), {float(c[0]), float(c[1]), float(c[2])});
  cmsDoTransform(t.get(), in.data(), out.data(), static_cast<cmsUInt32Number>(colours.size()));

  const Conversion encoded = plan("srgb", to.name), linear = plan("srgb", to.name + "-linear");
  Worst in_linear, in_encoded;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const Triple e = test::apply(encoded, colours[i]), L = test::apply(linear, colours[i]);
    double lin = 0, enc = 0;
    for (int k = 0; k < 3; ++k) {
      const double theirs = out[3 * i + k];
      lin = std::max(lin, std::abs(tf.decode(theirs) - L[k]));
      enc = std::max(enc, std::abs(theirs - e[k]));
    }
    in_linear.update(lin, colours[i]);
    in_encoded.update(enc, colours[i]);
  }
  in_linear.print("lcms2 sRGB -> " + to.name + ", float, linear light", "");
  in_encoded.print("lcms2 sRGB -> " + to.name + ", float, encoded", "");
  EXPECT_LE(in_linear.error, test::kLcms2Float32Linear);

  // Our float pixel pipeline against lcms2, both decoded by our exact inverse.
  std::vector<float> pipeline(in.size());
  pixels("srgb", to.name).apply(std::span<const float>(in), pipeline);
  Worst transform_linear;
  std::size_t identical = 0;
  for (std::size_t i = 0; i < colours.size(); ++i) {
    double lin = 0;
    bool same = true;
    for (std::size_t k = 0; k < 3; ++k) {
      const float ours = pipeline[3 * i + k], theirs = out[3 * i + k];
      lin = std::max(lin, std::abs(tf.decode(ours) - tf.decode(theirs)));
      same = same && ours == theirs;
    }
    transform_linear.update(lin, colours[i]);
    identical += same;
  }
  const std::string what = "lcms2 sRGB -> " + to.name + ", float, vs our Transform";
  transform_linear.print(what + ", linear light", "");
  std::printf("[crosscheck] %-58s %zu of %zu colours identical\n", what.c_str(), identical,
              colours.size());
  EXPECT_LE(transform_linear.error, test::kTransformFloatLinear + test::kLcms2Float32Linear);
}

// sRGB → target, 8-bit in and out, with the default optimisation (1.14
// fixed-point matrix-shaper) and with cmsFLAGS_NOOPTIMIZE (float pipeline).
TEST_P(Lcms2RGB, EightBit) {
  const Target to = target(GetParam());
  const TransferFunction tf = rgb_space_by_name(to.name)->transfer;
  const auto codes = test::every_8bit_code_on_a_grid();
  Profile srgb(cmsCreate_sRGBProfile());
  const Conversion encoded = plan("srgb", to.name), linear = plan("srgb", to.name + "-linear");
  std::vector<std::uint8_t> in;
  for (const auto& c : codes) in.insert(in.end(), c.begin(), c.end());
  std::vector<std::uint8_t> pipeline(in.size());
  pixels("srgb", to.name).apply(std::span<const std::uint8_t>(in), pipeline);

  struct Mode {
    const char* name;
    cmsUInt32Number flags;
    double delta;
  };
  for (const Mode mode : {Mode{"default (1.14 fixed point)", 0, test::kLcms2Fixed14Linear},
                          Mode{"NOOPTIMIZE", cmsFLAGS_NOOPTIMIZE, test::kLcms2Float32Linear}}) {
    const CmsTransform t = transform(srgb, TYPE_RGB_8, to.profile, TYPE_RGB_8, mode.flags);
    ASSERT_TRUE(t);
    std::vector<std::uint8_t> out(3 * codes.size());
    cmsDoTransform(t.get(), in.data(), out.data(), static_cast<cmsUInt32Number>(codes.size()));

    Worst in_linear, in_codes, transform_linear, transform_codes;
    std::size_t exact = 0, identical = 0;
    for (std::size_t i = 0; i < codes.size(); ++i) {
      const Triple rgb{codes[i][0] / 255.0, codes[i][1] / 255.0, codes[i][2] / 255.0};
      const Triple e = test::apply(encoded, rgb), L = test::apply(linear, rgb);
      const Triple at{codes[i][0] * 1.0, codes[i][1] * 1.0, codes[i][2] * 1.0};
      double lin = 0, code = 0, t_lin = 0, t_code = 0;
      for (int k = 0; k < 3; ++k) {
        const double theirs = out[3 * i + k], mine = pipeline[3 * i + k];
        lin = std::max(
            lin, linear_distance_to_code(tf, L[k], theirs, 255, test::kLcms2Rounding16To8Codes));
        code = std::max(code, std::abs(theirs - test::quantise(e[k], 255)));
        // Our code stands for its ½-code interval (a linear value within
        // kTransform8Linear of the exact one, rounded), lcms2's for its
        // 16 → 8-bit double rounding; the intervals lie within the sum of
        // the two linear errors.
        t_lin = std::max(
            t_lin, linear_distance_between_codes(tf, mine, test::kTransformRoundingCodes, theirs,
                                                 test::kLcms2Rounding16To8Codes, 255));
        t_code = std::max(t_code, std::abs(theirs - mine));
      }
      exact += code == 0;
      identical += t_code == 0;
      in_linear.update(lin, at);
      in_codes.update(code, at);
      transform_linear.update(t_lin, at);
      transform_codes.update(t_code, at);
    }
    const std::string what = "lcms2 sRGB -> " + to.name + ", 8-bit " + mode.name;
    in_linear.print(what + ", linear light beyond the code", "");
    in_codes.print(what + ", codes", "codes");
    std::printf("[crosscheck] %-58s %zu of %zu colours equal to our rounded result\n", what.c_str(),
                exact, codes.size());
    EXPECT_LE(in_linear.error, mode.delta) << what;

    const std::string vs = what + ", vs our Transform";
    transform_linear.print(vs + ", linear light between the codes", "");
    transform_codes.print(vs + ", codes", "codes");
    std::printf("[crosscheck] %-58s %zu of %zu colours code-identical\n", vs.c_str(), identical,
                codes.size());
    EXPECT_LE(transform_linear.error, test::kTransform8Linear + mode.delta) << vs;
  }
}

// lcms2's default 16-bit RGB → RGB transform: a 33³ CLUT of 16-bit nodes,
// tetrahedral interpolation (cmsopt.c OptimizeByResampling, cmsintrp.c
// TetrahedralInterp16). Modelled here with our own double results at the same
// nodes, rounded to 16 bits, and the same interpolation in double.
double our_clut_prediction(const std::vector<Triple>& nodes, int n, const Triple& code,
                           int channel) {
  const double cell = 65535.0 / (n - 1);
  int i0[3];
  double f[3];
  for (int k = 0; k < 3; ++k) {
    const double p = code[k] / cell;
    i0[k] = std::min(static_cast<int>(p), n - 2);
    f[k] = p - i0[k];
  }
  auto at = [&](int a, int b, int c) {
    return nodes[(static_cast<std::size_t>(i0[0] + a) * n + (i0[1] + b)) * n + (i0[2] + c)]
                [channel];
  };
  // Walk from the cell's origin to its far corner along the axes in order of
  // decreasing fraction (the tetrahedron that holds the point).
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int a, int b) { return f[a] > f[b]; });
  int step[3] = {0, 0, 0};
  double v = at(0, 0, 0), previous = v;
  for (int s = 0; s < 3; ++s) {
    step[order[s]] = 1;
    const double next = at(step[0], step[1], step[2]);
    v += f[order[s]] * (next - previous);
    previous = next;
  }
  return v;
}

TEST_P(Lcms2RGB, SixteenBit) {
  const Target to = target(GetParam());
  const TransferFunction tf = rgb_space_by_name(to.name)->transfer;
  const auto codes = test::seeded_16bit_codes(100000, 2027);
  Profile srgb(cmsCreate_sRGBProfile());
  const Conversion encoded = plan("srgb", to.name), linear = plan("srgb", to.name + "-linear");
  std::vector<std::uint16_t> in;
  for (const auto& c : codes) in.insert(in.end(), c.begin(), c.end());
  const auto as_triple = [](const std::array<std::uint16_t, 3>& c) {
    return Triple{c[0] * 1.0, c[1] * 1.0, c[2] * 1.0};
  };
  const auto unit = [](const std::array<std::uint16_t, 3>& c) {
    return Triple{c[0] / 65535.0, c[1] / 65535.0, c[2] / 65535.0};
  };
  std::vector<std::uint16_t> pipeline(in.size());
  const Transform ours = pixels("srgb", to.name);
  ours.apply(std::span<const std::uint16_t>(in), pipeline);

  // NOOPTIMIZE: the float pipeline, quantised once at the end.
  {
    const CmsTransform t =
        transform(srgb, TYPE_RGB_16, to.profile, TYPE_RGB_16, cmsFLAGS_NOOPTIMIZE);
    ASSERT_TRUE(t);
    std::vector<std::uint16_t> out(in.size());
    cmsDoTransform(t.get(), in.data(), out.data(), static_cast<cmsUInt32Number>(codes.size()));
    Worst in_linear, in_codes, transform_linear, transform_codes;
    std::size_t identical = 0;
    for (std::size_t i = 0; i < codes.size(); ++i) {
      const Triple e = test::apply(encoded, unit(codes[i])),
                   L = test::apply(linear, unit(codes[i]));
      double lin = 0, code = 0, t_lin = 0, t_code = 0;
      for (int k = 0; k < 3; ++k) {
        const double theirs = out[3 * i + k], mine = pipeline[3 * i + k];
        lin = std::max(
            lin, linear_distance_to_code(tf, L[k], theirs, 65535, test::kLcms2Rounding16Codes));
        code = std::max(code, std::abs(theirs - test::quantise(e[k], 65535)));
        // Our code stands for 65535·v ± (1 + ½) (documented within 1 code
        // of the nearest), lcms2's for its float result ± its rounding.
        t_lin =
            std::max(t_lin, linear_distance_between_codes(
                                tf, mine, test::kTransform16Codes + test::kTransformRoundingCodes,
                                theirs, test::kLcms2Rounding16Codes, 65535));
        t_code = std::max(t_code, std::abs(theirs - mine));
      }
      identical += t_code == 0;
      in_linear.update(lin, as_triple(codes[i]));
      in_codes.update(code, as_triple(codes[i]));
      transform_linear.update(t_lin, as_triple(codes[i]));
      transform_codes.update(t_code, as_triple(codes[i]));
    }
    const std::string what = "lcms2 sRGB -> " + to.name + ", 16-bit NOOPTIMIZE";
    in_linear.print(what + ", linear light beyond the code", "");
    in_codes.print(what + ", codes", "codes");
    EXPECT_LE(in_linear.error, test::kLcms2Float32Linear) << what;

    const std::string vs = what + ", vs our Transform";
    transform_linear.print(vs + ", linear light between the codes", "");
    transform_codes.print(vs + ", codes", "codes");
    std::printf("[crosscheck] %-58s %zu of %zu colours code-identical\n", vs.c_str(), identical,
                codes.size());
    EXPECT_LE(transform_linear.error, test::kLcms2Float32Linear) << vs;
  }

  // Default: the 33³ CLUT.
  {
    const CmsTransform t = transform(srgb, TYPE_RGB_16, to.profile, TYPE_RGB_16, 0);
    ASSERT_TRUE(t);
    std::vector<std::uint16_t> out(in.size());
    cmsDoTransform(t.get(), in.data(), out.data(), static_cast<cmsUInt32Number>(codes.size()));
    constexpr int n = 33;  // _cmsReasonableGridpointsByColorspace for RGB, no flags
    std::vector<Triple> nodes;
    nodes.reserve(n * n * n);
    const auto node = [](int i) { return std::floor(i * 65535.0 / (n - 1) + 0.5) / 65535.0; };
    for (int r = 0; r < n; ++r)
      for (int g = 0; g < n; ++g)
        for (int b = 0; b < n; ++b) {
          const Triple e = test::apply(encoded, {node(r), node(g), node(b)});
          nodes.push_back({test::quantise(e[0], 65535), test::quantise(e[1], 65535),
                           test::quantise(e[2], 65535)});
        }
    Worst against_model, against_exact;
    for (std::size_t i = 0; i < codes.size(); ++i) {
      const Triple e = test::apply(encoded, unit(codes[i]));
      double model = 0, exact = 0;
      for (int k = 0; k < 3; ++k) {
        const double theirs = out[3 * i + k];
        model = std::max(model,
                         std::abs(theirs - our_clut_prediction(nodes, n, as_triple(codes[i]), k)));
        exact = std::max(exact, std::abs(theirs - test::quantise(e[k], 65535)));
      }
      against_model.update(model, as_triple(codes[i]));
      against_exact.update(exact, as_triple(codes[i]));
    }
    const std::string what = "lcms2 sRGB -> " + to.name + ", 16-bit default (33^3 CLUT)";
    against_model.print(what + " vs our nodes interpolated", "codes");
    against_exact.print(what + " vs our exact result", "codes");
    EXPECT_LE(against_model.error, test::kLcms2Clut16Codes) << what;

    // Our Transform: no error budget of lcms2's interpolation between nodes
    // in linear light is known here (above: over a thousand codes near black
    // from our exact result), so the direct comparison is printed, and the
    // assertion is on the CLUT model with nodes made by our Transform at the
    // node codes. Those nodes are within kTransform16Codes of the rounded
    // exact ones, and tetrahedral weights are non-negative and sum to 1, so
    // the model moves by at most that much.
    std::vector<std::uint16_t> node_codes;
    node_codes.reserve(3 * nodes.size());
    for (int r = 0; r < n; ++r)
      for (int g = 0; g < n; ++g)
        for (int b = 0; b < n; ++b)
          for (const int c : {r, g, b})
            node_codes.push_back(static_cast<std::uint16_t>(node(c) * 65535 + 0.5));
    std::vector<std::uint16_t> node_values(node_codes.size());
    ours.apply(std::span<const std::uint16_t>(node_codes), node_values);
    std::vector<Triple> our_nodes;
    our_nodes.reserve(nodes.size());
    for (std::size_t j = 0; j < nodes.size(); ++j)
      our_nodes.push_back(
          {node_values[3 * j] * 1.0, node_values[3 * j + 1] * 1.0, node_values[3 * j + 2] * 1.0});
    Worst against_our_model, transform_linear, transform_codes;
    std::size_t identical = 0;
    for (std::size_t i = 0; i < codes.size(); ++i) {
      double model = 0, t_lin = 0, t_code = 0;
      for (int k = 0; k < 3; ++k) {
        const double theirs = out[3 * i + k], mine = pipeline[3 * i + k];
        model = std::max(
            model, std::abs(theirs - our_clut_prediction(our_nodes, n, as_triple(codes[i]), k)));
        t_lin =
            std::max(t_lin, linear_distance_between_codes(
                                tf, mine, test::kTransform16Codes + test::kTransformRoundingCodes,
                                theirs, test::kLcms2Rounding16Codes, 65535));
        t_code = std::max(t_code, std::abs(theirs - mine));
      }
      identical += t_code == 0;
      against_our_model.update(model, as_triple(codes[i]));
      transform_linear.update(t_lin, as_triple(codes[i]));
      transform_codes.update(t_code, as_triple(codes[i]));
    }
    const std::string vs = what + ", vs our Transform";
    against_our_model.print(vs + "'s nodes interpolated", "codes");
    transform_linear.print(vs + ", linear light between the codes", "");
    transform_codes.print(vs + ", codes", "codes");
    std::printf("[crosscheck] %-58s %zu of %zu colours code-identical\n", vs.c_str(), identical,
                codes.size());
    EXPECT_LE(against_our_model.error, test::kLcms2Clut16Codes + test::kTransform16Codes) << vs;
  }
}

INSTANTIATE_TEST_SUITE_P(CrossCheck, Lcms2RGB, ::testing::Values("adobe-rgb", "rec2020"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace colourconv
