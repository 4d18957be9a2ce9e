// Tests for colour/src/colorimetry.cpp: spectra to CIE XYZ by summation.
//
// Two methods are pinned, each to the reference value it should give
// (data/README.md): the CIE 15:2004 Table T.3 method (5 nm over 380–780 nm,
// the 1 nm observer read at 5 nm, the illuminant's own table) reproduces
// data/whitepoints.csv, and the library's default 1 nm summation over
// 360–830 nm gives the 1 nm figures quoted in data/README.md. Reflectances
// are synthetic, of known formula, and their XYZ is computed independently by
// the plain loop of reference_sums.hpp.
#include "colourconv/colorimetry/tristimulus.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "colour/printers.hpp"
#include "colour/reference_sums.hpp"
#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/models/lab.hpp"
#include "colourconv/models/rgb_space.hpp"
#include "colourconv/models/transfer.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;
using Formula = std::function<double(double)>;

const Spectrum& illuminant_spd(std::string_view name) {
  static std::map<std::string, Spectrum, std::less<>> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    Result<Illuminant> i = illuminant_by_name(name);
    EXPECT_TRUE(i.ok()) << name;
    it = cache.emplace(std::string(name), i.ok() ? i->spd : Spectrum()).first;
  }
  return it->second;
}

const Observer& observer(int degrees) {
  return degrees == 2 ? cie1931_2deg() : cie1964_10deg();
}

xy white_xy(std::string_view name, int degrees, const WavelengthGrid& grid) {
  const Result<XYZ> w = illuminant_white_XYZ(illuminant_spd(name), observer(degrees), grid);
  EXPECT_TRUE(w.ok()) << name;
  return w.ok() ? XYZ_to_xy(*w, {}) : xy{};
}

WavelengthGrid table_t3_grid() {
  return WavelengthGrid::from_range(380, 780, 5).value();
}

// A spectrum tabulated from `f` at start, start + step, ..., end.
Spectrum tabulated(const Formula& f, double start, double end, double step) {
  std::vector<double> v;
  for (double wl = start; wl <= end + 1e-9; wl += step) v.push_back(f(wl));
  return Spectrum("synthetic", start, step, std::move(v));
}

double gaussian(double wl, double centre, double sigma) {
  const double z = (wl - centre) / sigma;
  return std::exp(-0.5 * z * z);
}
double sigmoid(double wl, double edge, double width) {
  return 1 / (1 + std::exp(-(wl - edge) / width));
}

struct Synthetic {
  const char* name;
  Formula R;
};

// Reflectance factors of known formula (λ in nm).
std::vector<Synthetic> synthetic_reflectances() {
  return {
      {"green bump 0.1 + 0.7 G(530, 30)",
       [](double wl) { return 0.1 + 0.7 * gaussian(wl, 530, 30); }},
      {"red bump 0.05 + 0.6 G(620, 25)",
       [](double wl) { return 0.05 + 0.6 * gaussian(wl, 620, 25); }},
      {"two bumps 0.3 G(450, 20) + 0.5 G(600, 40)",
       [](double wl) { return 0.3 * gaussian(wl, 450, 20) + 0.5 * gaussian(wl, 600, 40); }},
      {"rising edge 0.05 + 0.85 S(590, 12)",
       [](double wl) { return 0.05 + 0.85 * sigmoid(wl, 590, 12); }},
      {"falling edge 0.9 − 0.8 S(480, 15)",
       [](double wl) { return 0.9 - 0.8 * sigmoid(wl, 480, 15); }},
      {"flat grey 0.5", [](double) { return 0.5; }},
      {"flat grey 0.18", [](double) { return 0.18; }},
  };
}

void expect_xyz_near(const XYZ& actual, const XYZ& expected, double tolerance,
                     const std::string& what) {
  EXPECT_NEAR(actual.X, expected.X, tolerance) << what;
  EXPECT_NEAR(actual.Y, expected.Y, tolerance) << what;
  EXPECT_NEAR(actual.Z, expected.Z, tolerance) << what;
}

// ---- Data integrity: the CIE 15 Table T.3 method -----------------------

struct WhiteRow {
  const char* name;
  int degrees;
  double tolerance;
};

// data/whitepoints.csv: CIE 15:2004 Table T.3 (A, C, D50, D55, D65, D75,
// 5 decimals), Table T.8.1 (F2, F7, F11 2°, 4 decimals) and the rows for F2,
// F7, F11 10° computed by the T.3 method (5 decimals). E is 1/3 by definition
// and is not a T.3 result; it is tested at 1 nm below.
TEST(IlluminantWhite, Cie15TableT3MethodReproducesWhitepointsCsv) {
  std::vector<WhiteRow> rows;
  for (const char* name : {"A", "C", "D50", "D55", "D65", "D75"})
    for (int degrees : {2, 10}) rows.push_back({name, degrees, test::kTable5Decimals});
  for (const char* name : {"F2", "F7", "F11"}) {
    rows.push_back({name, 2, test::kTable4Decimals});
    rows.push_back({name, 10, test::kTable5Decimals});
  }
  for (const WhiteRow& row : rows) {
    const std::optional<xy> reference = cie15_white_point(row.name, row.degrees);
    ASSERT_TRUE(reference.has_value()) << row.name << " " << row.degrees;
    const xy c = white_xy(row.name, row.degrees, table_t3_grid());
    EXPECT_NEAR(c.x, reference->x, row.tolerance) << row.name << " " << row.degrees << "°";
    EXPECT_NEAR(c.y, reference->y, row.tolerance) << row.name << " " << row.degrees << "°";
  }
}

// The values the issue names: D65 (0.31272, 0.32903), A (0.44758, 0.40745),
// C (0.31006, 0.31616), CIE 15:2004 Table T.3 (data/whitepoints.csv).
TEST(IlluminantWhite, Cie15TableT3MethodGivesTheIssueValues) {
  const xy d65 = white_xy("D65", 2, table_t3_grid());
  EXPECT_NEAR(d65.x, 0.31272, test::kTable5Decimals);
  EXPECT_NEAR(d65.y, 0.32903, test::kTable5Decimals);
  const xy a = white_xy("A", 2, table_t3_grid());
  EXPECT_NEAR(a.x, 0.44758, test::kTable5Decimals);
  EXPECT_NEAR(a.y, 0.40745, test::kTable5Decimals);
  const xy c = white_xy("C", 2, table_t3_grid());
  EXPECT_NEAR(c.x, 0.31006, test::kTable5Decimals);
  EXPECT_NEAR(c.y, 0.31616, test::kTable5Decimals);
}

// data/README.md self-checks (b), (c), (d) at 5 nm over 380–780 nm:
// D65 X = 95.04, Z = 108.88, x = 0.312721, y = 0.329031; A x = 0.447575,
// y = 0.407446; C X = 98.0717, Z = 118.2249, x = 0.310062, y = 0.316159.
TEST(IlluminantWhite, Cie15TableT3MethodGivesTheReadme6DecimalFigures) {
  const Result<XYZ> d65 =
      illuminant_white_XYZ(illuminant_spd("D65"), cie1931_2deg(), table_t3_grid());
  ASSERT_TRUE(d65.ok());
  EXPECT_NEAR(d65->X, 0.9504, test::kQuotedXYZ100_2Decimals);
  EXPECT_NEAR(d65->Z, 1.0888, test::kQuotedXYZ100_2Decimals);
  EXPECT_NEAR(XYZ_to_xy(*d65, {}).x, 0.312721, test::kQuoted6Decimals);
  EXPECT_NEAR(XYZ_to_xy(*d65, {}).y, 0.329031, test::kQuoted6Decimals);
  const xy a = white_xy("A", 2, table_t3_grid());
  EXPECT_NEAR(a.x, 0.447575, test::kQuoted6Decimals);
  EXPECT_NEAR(a.y, 0.407446, test::kQuoted6Decimals);
  const Result<XYZ> c = illuminant_white_XYZ(illuminant_spd("C"), cie1931_2deg(), table_t3_grid());
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c->X, 0.980717, test::kQuotedXYZ100_4Decimals);
  EXPECT_NEAR(c->Z, 1.182249, test::kQuotedXYZ100_4Decimals);
  EXPECT_NEAR(XYZ_to_xy(*c, {}).x, 0.310062, test::kQuoted6Decimals);
  EXPECT_NEAR(XYZ_to_xy(*c, {}).y, 0.316159, test::kQuoted6Decimals);
}

// data/README.md, illuminants_f1_f12.csv: at 5 nm over 380–780 nm, F2 gives
// (0.37207, 0.37512), F7 (0.31285, 0.32917) and F11 (0.38054, 0.37692).
TEST(IlluminantWhite, Cie15TableT3MethodGivesTheReadmeFluorescentFigures) {
  const struct {
    const char* name;
    double x, y;
  } rows[] = {{"F2", 0.37207, 0.37512}, {"F7", 0.31285, 0.32917}, {"F11", 0.38054, 0.37692}};
  for (const auto& row : rows) {
    const xy c = white_xy(row.name, 2, table_t3_grid());
    EXPECT_NEAR(c.x, row.x, test::kTable5Decimals) << row.name;
    EXPECT_NEAR(c.y, row.y, test::kTable5Decimals) << row.name;
  }
}

// The library's sum on the 5 nm grid is the plain CIE 15 sum of the tables.
TEST(IlluminantWhite, On5nmGridEqualsThePlainSum) {
  for (const char* name : {"A", "D65", "D50"})
    for (int degrees : {2, 10}) {
      const test::PlainSums s = test::plain_sums([](double) { return 1.0; }, illuminant_spd(name),
                                                 observer(degrees), 380, 780, 5);
      const Result<XYZ> w =
          illuminant_white_XYZ(illuminant_spd(name), observer(degrees), table_t3_grid());
      ASSERT_TRUE(w.ok());
      expect_xyz_near(*w, {s.X / s.Y, 1, s.Z / s.Y}, kDoubleRounding, name);
    }
}

// ---- Data integrity: 1 nm summation over 360–830 nm (the default) ------

struct OneNmWhite {
  const char* name;
  int degrees;
  double x, y;
};

// data/README.md self-checks (b), (c) and the D50 and whitepoints.csv
// sections, 1 nm over 360–830 nm: D65 (0.312727, 0.329023), A (0.447574,
// 0.407439), D50 (0.345684, 0.358504); 10°: D65 (0.313824, 0.330999),
// A (0.451174, 0.405937); E (0.333314, 0.333288) 2° and (0.333296, 0.333335) 10°.
TEST(IlluminantWhite, OneNmSummationGivesTheReadmeChromaticities) {
  const OneNmWhite rows[] = {
      {"D65", 2, 0.312727, 0.329023}, {"A", 2, 0.447574, 0.407439},
      {"D50", 2, 0.345684, 0.358504}, {"D65", 10, 0.313824, 0.330999},
      {"A", 10, 0.451174, 0.405937},  {"E", 2, 0.333314, 0.333288},
      {"E", 10, 0.333296, 0.333335},
  };
  for (const OneNmWhite& row : rows) {
    const xy c = white_xy(row.name, row.degrees, cie15_summation_grid());
    EXPECT_NEAR(c.x, row.x, test::kQuoted6Decimals) << row.name << " " << row.degrees << "°";
    EXPECT_NEAR(c.y, row.y, test::kQuoted6Decimals) << row.name << " " << row.degrees << "°";
  }
}

// data/README.md, 1 nm over 360–830 nm, Y = 100: D65 X = 95.0471,
// Z = 108.8829; A X = 109.8503, Z = 35.5849; D50 X = 96.4241, Z = 82.5128;
// D65 10° X = 94.8111, Z = 107.3047.
TEST(IlluminantWhite, OneNmSummationGivesTheReadmeTristimulusValues) {
  const struct {
    const char* name;
    int degrees;
    double X, Z;
  } rows[] = {{"D65", 2, 0.950471, 1.088829},
              {"A", 2, 1.098503, 0.355849},
              {"D50", 2, 0.964241, 0.825128},
              {"D65", 10, 0.948111, 1.073047}};
  for (const auto& row : rows) {
    const Result<XYZ> w = illuminant_white_XYZ(illuminant_spd(row.name), observer(row.degrees));
    ASSERT_TRUE(w.ok());
    EXPECT_NEAR(w->X, row.X, test::kQuotedXYZ100_4Decimals) << row.name << " " << row.degrees;
    EXPECT_EQ(w->Y, 1) << row.name;
    EXPECT_NEAR(w->Z, row.Z, test::kQuotedXYZ100_4Decimals) << row.name << " " << row.degrees;
  }
}

// ---- Reflectances --------------------------------------------------------

// Each synthetic reflectance tabulated at 1 nm over 360–830 nm: the library's
// integration equals the plain 1 nm loop.
TEST(ReflectanceToXYZ, SyntheticReflectancesAt1nmMatchThePlainSum) {
  for (const char* ill : {"D65", "A"})
    for (int degrees : {2, 10})
      for (const Synthetic& r : synthetic_reflectances()) {
        const Result<Tristimulus> t =
            reflectance_to_XYZ(tabulated(r.R, 360, 830, 1), illuminant_spd(ill), observer(degrees));
        ASSERT_TRUE(t.ok()) << t.error().message;
        const XYZ expected =
            test::plain_reflectance_XYZ(r.R, illuminant_spd(ill), observer(degrees));
        expect_xyz_near(
            t->value, expected, kDoubleRounding,
            std::string(r.name) + " under " + ill + ", " + std::to_string(degrees) + "°");
        EXPECT_TRUE(t->extrapolated.empty()) << r.name;
      }
}

// The same spectra sampled every 10 nm (360–830 nm) and interpolated
// by the default method (Sprague) land within 5e-4 of the 1 nm result.
TEST(ReflectanceToXYZ, TenNmSamplingWithSpragueIsWithin5e4OfThe1nmResult) {
  for (int degrees : {2, 10})
    for (const Synthetic& r : synthetic_reflectances()) {
      const Spectrum s10 = tabulated(r.R, 360, 830, 10);
      ASSERT_EQ(s10.interpolation(), Interpolation::sprague);
      const Result<Tristimulus> t =
          reflectance_to_XYZ(s10, illuminant_spd("D65"), observer(degrees));
      ASSERT_TRUE(t.ok()) << t.error().message;
      const XYZ expected =
          test::plain_reflectance_XYZ(r.R, illuminant_spd("D65"), observer(degrees));
      expect_xyz_near(t->value, expected, test::kInterpolated10nmXYZ,
                      std::string(r.name) + ", " + std::to_string(degrees) + "°");
    }
}

TEST(ReflectanceToXYZ, FlatGreyIsTheWhiteScaled) {
  for (int degrees : {2, 10}) {
    const Result<XYZ> white = illuminant_white_XYZ(illuminant_spd("D65"), observer(degrees));
    const Result<Tristimulus> grey =
        reflectance_to_XYZ(Spectrum("grey", 360, 1, std::vector<double>(471, 0.5)),
                           illuminant_spd("D65"), observer(degrees));
    ASSERT_TRUE(white.ok() && grey.ok());
    EXPECT_NEAR(grey->value.Y, 0.5, kDoubleRounding);
    expect_xyz_near(grey->value, {0.5 * white->X, 0.5 * white->Y, 0.5 * white->Z}, kDoubleRounding,
                    "grey 0.5");
    const xy g = XYZ_to_xy(grey->value, {});
    const xy w = XYZ_to_xy(*white, {});
    EXPECT_NEAR(g.x, w.x, kDoubleRounding);
    EXPECT_NEAR(g.y, w.y, kDoubleRounding);
  }
}

// The perfect reflecting diffuser (R ≡ 1) under each illuminant.
std::vector<std::string> perfect_reflector_illuminants() {
  std::vector<std::string> names = illuminant_names();
  names.push_back("daylight:5000");
  names.push_back("planck:3000");
  return names;
}

const Spectrum& perfect_reflector() {
  static const Spectrum s("perfect", 360, 1, std::vector<double>(471, 1.0));
  return s;
}

// colorimetry.hpp: with R ≡ 1 the sums are bit for bit those of the white.
TEST(PerfectReflector, EqualsTheIlluminantWhiteExactly) {
  for (const std::string& name : perfect_reflector_illuminants())
    for (int degrees : {2, 10}) {
      const Result<XYZ> white = illuminant_white_XYZ(illuminant_spd(name), observer(degrees));
      const Result<Tristimulus> t =
          reflectance_to_XYZ(perfect_reflector(), illuminant_spd(name), observer(degrees));
      ASSERT_TRUE(white.ok() && t.ok()) << name;
      EXPECT_EQ(t->value, *white) << name << " " << degrees << "°";
      EXPECT_EQ(t->value.Y, 1) << name << " " << degrees << "°";
    }
}

// A perfect reflector comes out at L* = 100, a* = b* = 0 exactly.
TEST(PerfectReflector, IsLab100_0_0Exactly) {
  for (const std::string& name : perfect_reflector_illuminants())
    for (int degrees : {2, 10}) {
      const Result<XYZ> white = illuminant_white_XYZ(illuminant_spd(name), observer(degrees));
      const Result<Tristimulus> t =
          reflectance_to_XYZ(perfect_reflector(), illuminant_spd(name), observer(degrees));
      ASSERT_TRUE(white.ok() && t.ok()) << name;
      EXPECT_EQ(XYZ_to_Lab(t->value, *white), (Lab{100, 0, 0})) << name << " " << degrees << "°";
    }
}

// rgb_space.hpp: XYZ equal to the source white gives exactly (1, 1, 1) after
// Bradford adaptation to the space's white.
TEST(PerfectReflector, IsLinearSRGBOneExactly) {
  for (const std::string& name : perfect_reflector_illuminants())
    for (int degrees : {2, 10}) {
      const Result<XYZ> white = illuminant_white_XYZ(illuminant_spd(name), observer(degrees));
      const Result<Tristimulus> t =
          reflectance_to_XYZ(perfect_reflector(), illuminant_spd(name), observer(degrees));
      ASSERT_TRUE(white.ok() && t.ok()) << name;
      const Vector3 rgb = XYZ_to_linear_RGB(sRGB_space(), *white)(t->value);
      EXPECT_EQ(rgb, (Vector3{{1, 1, 1}}))
          << name << " " << degrees << "° gives " << rgb[0] << ", " << rgb[1] << ", " << rgb[2];
    }
}

// Its sRGB value is exactly (1, 1, 1) after Bradford adaptation;
// the encoded value, sRGB_encode of the linear one, must be exactly 1 too.
TEST(PerfectReflector, IsEncodedSRGBOneExactly) {
  int cases = 0, failures = 0;
  std::string first;
  for (const std::string& name : perfect_reflector_illuminants())
    for (int degrees : {2, 10}) {
      const Result<XYZ> white = illuminant_white_XYZ(illuminant_spd(name), observer(degrees));
      const Result<Tristimulus> t =
          reflectance_to_XYZ(perfect_reflector(), illuminant_spd(name), observer(degrees));
      ASSERT_TRUE(white.ok() && t.ok()) << name;
      const Vector3 rgb = XYZ_to_linear_RGB(sRGB_space(), *white)(t->value);
      for (int i = 0; i < 3; ++i, ++cases) {
        const double encoded = sRGB_encode(rgb[i]);
        if (encoded == 1.0) continue;
        if (failures++ == 0) {
          char text[96];
          std::snprintf(text, sizeof text, "%s %d° channel %d: linear %.17g, encoded %.17g",
                        name.c_str(), degrees, i, rgb[i], encoded);
          first = text;
        }
      }
    }
  EXPECT_EQ(failures, 0) << "of " << cases << " channels; the first: " << first;
}

// ---- Extrapolation ---------------------------------------------------------

// A reflectance tabulated only over 400–700 nm at 1 nm: R(λ) = 0.1 + 0.7 S(600, 20).
const Formula kShortReflectance = [](double wl) { return 0.1 + 0.7 * sigmoid(wl, 600, 20); };

// CIE 15:2018 §7.2.2: it is extended by its end values over 360–400 and
// 700–830 nm, never by zeros.
TEST(ReflectanceToXYZ, ExtendsAShortSpectrumByItsEndValues) {
  const Spectrum short_r = tabulated(kShortReflectance, 400, 700, 1);
  const Result<Tristimulus> t = reflectance_to_XYZ(short_r, illuminant_spd("D65"), cie1931_2deg());
  ASSERT_TRUE(t.ok()) << t.error().message;
  const Formula end_values = [](double wl) {
    return kShortReflectance(std::clamp(wl, 400.0, 700.0));
  };
  const Formula zero_filled = [](double wl) {
    return wl < 400 || wl > 700 ? 0.0 : kShortReflectance(wl);
  };
  const XYZ expected =
      test::plain_reflectance_XYZ(end_values, illuminant_spd("D65"), cie1931_2deg());
  const XYZ zeros = test::plain_reflectance_XYZ(zero_filled, illuminant_spd("D65"), cie1931_2deg());
  expect_xyz_near(t->value, expected, kDoubleRounding, "end values");
  // The two readings differ by far more than the tolerance, so the check
  // above tells them apart.
  EXPECT_GT(std::abs(expected.X - zeros.X), 1e3 * kDoubleRounding);
}

TEST(ReflectanceToXYZ, ReportsTheExtrapolatedSpans) {
  const Result<Tristimulus> t = reflectance_to_XYZ(tabulated(kShortReflectance, 400, 700, 1),
                                                   illuminant_spd("D65"), cie1931_2deg());
  ASSERT_TRUE(t.ok());
  ASSERT_EQ(t->extrapolated.size(), 2u);
  EXPECT_EQ(t->extrapolated[0].from_nm, 360);
  EXPECT_EQ(t->extrapolated[0].to_nm, 400);
  EXPECT_EQ(t->extrapolated[1].from_nm, 700);
  EXPECT_EQ(t->extrapolated[1].to_nm, 830);
}

TEST(ReflectanceToXYZ, FailsWithoutOverlapOrWithoutLuminousPower) {
  const Spectrum infrared("ir", 900, 10, std::vector<double>(11, 0.5));
  EXPECT_FALSE(reflectance_to_XYZ(infrared, illuminant_spd("D65"), cie1931_2deg()).ok());
  EXPECT_FALSE(reflectance_to_XYZ(Spectrum(), illuminant_spd("D65"), cie1931_2deg()).ok());
  const Spectrum dark("dark", 300, 10, std::vector<double>(54, 0.0));
  EXPECT_FALSE(reflectance_to_XYZ(perfect_reflector(), dark, cie1931_2deg()).ok());
  EXPECT_FALSE(illuminant_white_XYZ(dark, cie1931_2deg()).ok());
}

// ---- Emission ------------------------------------------------------------

TEST(EmissionToXYZ, IsNormalisedToYOneAndEqualsTheWhite) {
  for (int degrees : {2, 10}) {
    const Result<Tristimulus> e = emission_to_XYZ(illuminant_spd("D65"), observer(degrees));
    const Result<XYZ> w = illuminant_white_XYZ(illuminant_spd("D65"), observer(degrees));
    ASSERT_TRUE(e.ok() && w.ok());
    EXPECT_EQ(e->value.Y, 1);
    expect_xyz_near(e->value, *w, kDoubleRounding, "D65 emission");
  }
}

TEST(EmissionToXYZ, DoesNotDependOnTheScaleOfTheSpectrum) {
  const Result<Tristimulus> a = emission_to_XYZ(illuminant_spd("A"), cie1931_2deg());
  const Result<Tristimulus> b = emission_to_XYZ(illuminant_spd("A").scaled(37.5), cie1931_2deg());
  ASSERT_TRUE(a.ok() && b.ok());
  expect_xyz_near(a->value, b->value, kDoubleRounding, "scaled A");
}

TEST(EmissionToXYZ, ReportsTheExtrapolatedSpans) {
  const Result<Tristimulus> e = emission_to_XYZ(illuminant_spd("F2"), cie1931_2deg());
  ASSERT_TRUE(e.ok());
  ASSERT_EQ(e->extrapolated.size(), 2u);  // F2 is tabulated over 380–780 nm
  EXPECT_EQ(e->extrapolated[0].from_nm, 360);
  EXPECT_EQ(e->extrapolated[0].to_nm, 380);
  EXPECT_EQ(e->extrapolated[1].from_nm, 780);
  EXPECT_EQ(e->extrapolated[1].to_nm, 830);
}

TEST(EmissionToXYZ, NonPositiveTotalIsAnError) {
  EXPECT_FALSE(
      emission_to_XYZ(Spectrum("zero", 360, 1, std::vector<double>(471, 0.0)), cie1931_2deg())
          .ok());
  EXPECT_FALSE(
      emission_to_XYZ(Spectrum("neg", 360, 1, std::vector<double>(471, -1.0)), cie1931_2deg())
          .ok());
  EXPECT_FALSE(emission_to_XYZ_absolute(Spectrum("zero", 360, 1, std::vector<double>(471, 0.0)),
                                        cie1931_2deg())
                   .ok());
  EXPECT_FALSE(
      emission_to_XYZ(Spectrum("ir", 900, 1, std::vector<double>(10, 1.0)), cie1931_2deg()).ok());
}

// colorimetry.hpp: absolute X = Km Σ P x̄ Δλ with Km = 683.002 lm/W (CIE 018:2019,
// constants.md §4). P = 1 W/nm at every wavelength: Y = Km Σ ȳ Δλ, the sum
// taken here by a plain loop over the table.
TEST(EmissionToXYZAbsolute, ScalesBy683_002TimesTheStep) {
  EXPECT_EQ(kKm_lm_per_W, 683.002);
  const Spectrum flat("flat", 360, 1, std::vector<double>(471, 1.0));
  const test::PlainSums s1 =
      test::plain_sums([](double) { return 1.0; }, flat, cie1931_2deg(), 360, 830, 1);
  // The sums are ~100 and Km ~683, so rounding scales by Km.
  const Result<Tristimulus> a1 = emission_to_XYZ_absolute(flat, cie1931_2deg());
  ASSERT_TRUE(a1.ok());
  EXPECT_NEAR(a1->value.X, 683.002 * s1.X, 683 * kDoubleRounding);
  EXPECT_NEAR(a1->value.Y, 683.002 * s1.Y, 683 * kDoubleRounding);
  EXPECT_NEAR(a1->value.Z, 683.002 * s1.Z, 683 * kDoubleRounding);
  // On a 5 nm grid Δλ = 5 nm.
  const test::PlainSums s5 =
      test::plain_sums([](double) { return 1.0; }, flat, cie1931_2deg(), 380, 780, 5);
  const Result<Tristimulus> a5 = emission_to_XYZ_absolute(flat, cie1931_2deg(), table_t3_grid());
  ASSERT_TRUE(a5.ok());
  EXPECT_NEAR(a5->value.Y, 683.002 * 5 * s5.Y, 683 * kDoubleRounding);
}

// tristimulus.hpp: reflectance_to_XYZ is one use of the plan; a plan used
// many times gives the same numbers bit for bit.
TEST(ReflectanceIntegrator, EqualsTheOneShotFunction) {
  const Result<ReflectanceIntegrator> plan =
      ReflectanceIntegrator::make(illuminant_spd("D65"), cie1931_2deg());
  ASSERT_TRUE(plan.ok());
  for (double centre : {450.0, 550.0, 650.0}) {
    const Spectrum r = tabulated([&](double wl) { return gaussian(wl, centre, 30); }, 380, 780, 5);
    const Result<Tristimulus> a = (*plan)(r);
    const Result<Tristimulus> b = reflectance_to_XYZ(r, illuminant_spd("D65"), cie1931_2deg());
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->value, b->value) << centre;
  }
  EXPECT_EQ(plan->white(), *illuminant_white_XYZ(illuminant_spd("D65"), cie1931_2deg()));
}

// The illuminant's own extrapolation is reported too: F2 is tabulated
// 380–780 nm (data/README.md), D65 300–830 nm.
TEST(ReflectanceIntegrator, ReportsTheIlluminantsExtrapolatedSpan) {
  const Spectrum grey = tabulated([](double) { return 0.5; }, 360, 830, 10);
  const Result<Tristimulus> f2 = reflectance_to_XYZ(grey, illuminant_spd("F2"), cie1931_2deg());
  ASSERT_TRUE(f2.ok());
  ASSERT_EQ(f2->illuminant_extrapolated.size(), 2u);
  EXPECT_EQ(f2->illuminant_extrapolated[0].from_nm, 360);
  EXPECT_EQ(f2->illuminant_extrapolated[0].to_nm, 380);
  EXPECT_EQ(f2->illuminant_extrapolated[1].from_nm, 780);
  EXPECT_EQ(f2->illuminant_extrapolated[1].to_nm, 830);
  EXPECT_TRUE(f2->extrapolated.empty());
  const Result<Tristimulus> d65 = reflectance_to_XYZ(grey, illuminant_spd("D65"), cie1931_2deg());
  EXPECT_TRUE(d65->illuminant_extrapolated.empty());
}

// Values whose sums overflow a double are an error, not infinite XYZ.
TEST(Tristimulus, OverflowingSpectraAreErrors) {
  const Spectrum huge = tabulated([](double) { return 1e308; }, 380, 780, 5);
  const Result<Tristimulus> r = reflectance_to_XYZ(huge, illuminant_spd("D65"), cie1931_2deg());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("too large"), std::string::npos) << r.error().message;
  EXPECT_FALSE(emission_to_XYZ(huge, cie1931_2deg()).ok());
  EXPECT_FALSE(emission_to_XYZ_absolute(huge, cie1931_2deg()).ok());
  EXPECT_FALSE(ReflectanceIntegrator::make(huge, cie1931_2deg()).ok());
}

}  // namespace
}  // namespace colourconv
