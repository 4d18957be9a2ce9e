// Tests for colour/src/illuminant.cpp: the tabulated CIE illuminants, CIE
// daylight for any CCT, Planckian radiators, names, and the CIE 15 white
// points. Reference figures are from data/README.md and the CIE and
// colour-science sources cited beside them.
#include "colourconv/colorimetry/illuminant.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "colour/printers.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

// CIE 15 / ITS-90 second radiation constant (constants.md §3).
constexpr double kC2 = 1.4388e-2;

Illuminant named(std::string_view name) {
  Result<Illuminant> i = illuminant_by_name(name);
  EXPECT_TRUE(i.ok()) << name << ": " << (i.ok() ? "" : i.error().message);
  return i.ok() ? std::move(i).value() : Illuminant{};
}

// Planck's law relative to 560 nm, written out here independently of the
// library: S(λ)/S(560) = (560/λ)⁵ (exp(c2/(560 nm·T)) − 1)/(exp(c2/(λT)) − 1).
double planck_relative(double wl_nm, double T, double c2 = kC2) {
  return 100 * std::pow(560 / wl_nm, 5) * (std::exp(c2 / (560e-9 * T)) - 1) /
         (std::exp(c2 / (wl_nm * 1e-9 * T)) - 1);
}

TEST(IlluminantNames, AreTheFixedNamesInStableOrder) {
  EXPECT_EQ(illuminant_names(),
            (std::vector<std::string>{"A", "C", "D50", "D55", "D65", "D75", "E", "F1", "F2", "F3",
                                      "F4", "F5", "F6", "F7", "F8", "F9", "F10", "F11", "F12"}));
}

TEST(IlluminantByName, ResolvesEveryListedNameInAnyCase) {
  for (const std::string& name : illuminant_names()) {
    const Illuminant upper = named(name);
    EXPECT_EQ(upper.name, name);
    EXPECT_FALSE(upper.spd.empty()) << name;
    std::string lower = name;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const Illuminant l = named(lower);
    EXPECT_EQ(l.name, name);
    EXPECT_EQ(l.spd.values(), upper.spd.values()) << name;
  }
}

// Sprague for regular data, except the D-series daylight
// illuminants, which the CIE interpolates linearly.
TEST(IlluminantByName, DaylightIsLinearAndTheOthersSprague) {
  for (const std::string& name : illuminant_names()) {
    const Illuminant i = named(name);
    const bool d_series = name.front() == 'D';
    EXPECT_EQ(i.daylight, d_series) << name;
    EXPECT_FALSE(i.planckian) << name;
    if (d_series) {
      EXPECT_EQ(i.spd.interpolation(), Interpolation::linear) << name;
    } else if (name != "E") {
      EXPECT_EQ(i.spd.interpolation(), Interpolation::sprague) << name;
    }
  }
}

// illuminant.hpp: the nominal D50…D75 are defined on c2 = 1.4380e-2, so the
// actual CCT is nominal × 1.4388/1.4380 (CIE 15).
TEST(IlluminantByName, DSeriesCarryTheirActualCCT) {
  EXPECT_EQ(named("D50").defining_CCT_K, 5000 * kNominalToActualCCT);
  EXPECT_EQ(named("D55").defining_CCT_K, 5500 * kNominalToActualCCT);
  EXPECT_EQ(named("D65").defining_CCT_K, 6500 * kNominalToActualCCT);
  EXPECT_EQ(named("D75").defining_CCT_K, 7500 * kNominalToActualCCT);
  EXPECT_FALSE(named("A").defining_CCT_K.has_value());
  EXPECT_FALSE(named("F2").defining_CCT_K.has_value());
}

// data/README.md "Files": the range and step of each table.
TEST(IlluminantByName, TablesHaveTheirPublishedRanges) {
  for (const char* name : {"A", "D50", "D65"}) {
    const Illuminant i = named(name);
    EXPECT_EQ(i.spd.start_nm(), 300) << name;
    EXPECT_EQ(i.spd.step_nm(), 1) << name;
    EXPECT_EQ(i.spd.end_nm(), 830) << name;
  }
  for (const char* name : {"C", "D55", "D75"}) {
    const Illuminant i = named(name);
    EXPECT_EQ(i.spd.start_nm(), 300) << name;
    EXPECT_EQ(i.spd.step_nm(), 5) << name;
    EXPECT_EQ(i.spd.end_nm(), 780) << name;
  }
  for (const char* name :
       {"F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9", "F10", "F11", "F12"}) {
    const Illuminant i = named(name);
    EXPECT_EQ(i.spd.start_nm(), 380) << i.name;
    EXPECT_EQ(i.spd.step_nm(), 5) << i.name;
    EXPECT_EQ(i.spd.end_nm(), 780) << i.name;
  }
}

// data/README.md: A, D65 and D50 are normalised to 100 at 560 nm.
TEST(IlluminantByName, TabulatedIlluminantsAre100At560nm) {
  for (const char* name : {"A", "D50", "D65"}) EXPECT_EQ(named(name).spd.at(560), 100) << name;
}

// data/README.md, illuminant_d65.csv: the CIE metadata sum 40852.204 and the
// sample row 419 nm = 93.2372.
TEST(IlluminantByName, D65MatchesTheCieMetadata) {
  const Spectrum& s = named("D65").spd;
  EXPECT_NEAR(std::accumulate(s.values().begin(), s.values().end(), 0.0), 40852.204,
              test::kQuoted3Decimals);
  EXPECT_EQ(s.at(419), 93.2372);
}

// data/README.md, illuminant_a.csv: the metadata sample row 419 nm = 20.647.
TEST(IlluminantByName, AMatchesTheCieMetadataSampleRow) {
  EXPECT_EQ(named("A").spd.at(419), 20.647);
}

// data/README.md, illuminant_a.csv: the file equals
// 100 (560/λ)⁵ (e^(1.435e7/(2848·560)) − 1)/(e^(1.435e7/(2848 λ)) − 1)
// to 6 significant figures.
TEST(IlluminantByName, AIsTheCieFormulaTo6SignificantFigures) {
  const Spectrum& s = named("A").spd;
  for (int wl = 300; wl <= 830; ++wl) {
    const double formula = 100 * std::pow(560.0 / wl, 5) *
                           (std::exp(1.435e7 / (2848.0 * 560)) - 1) /
                           (std::exp(1.435e7 / (2848.0 * wl)) - 1);
    EXPECT_NEAR(s.at(wl) / formula, 1, test::kSixSignificantFigures) << wl;
  }
}

// The A formula is Planck's law with c2 = 1.435e-2 at 2848 K, which is the
// same curve as c2 = 1.4388e-2 at 2848 × 1.4388/1.435 K: the library's
// Planckian radiator at that temperature reproduces the A table.
TEST(PlanckianSpd, AtTheEquivalentTemperatureReproducesIlluminantA) {
  const Result<Spectrum> p = planckian_spd(2848 * 1.4388 / 1.435);
  ASSERT_TRUE(p.ok()) << p.error().message;
  const Spectrum& a = named("A").spd;
  for (int wl = 300; wl <= 830; ++wl)
    EXPECT_NEAR(p->at(wl) / a.at(wl), 1, test::kSixSignificantFigures) << wl;
}

TEST(IlluminantByName, CIsZeroAt300To315nm) {
  // data/README.md, illuminant_c.csv: "The values are 0 at 300–315 nm."
  const Spectrum& c = named("C").spd;
  for (int wl = 300; wl <= 315; wl += 5) EXPECT_EQ(c.at(wl), 0) << wl;
  EXPECT_GT(c.at(320), 0);
}

TEST(IlluminantByName, EIsEqualEnergy) {
  const Spectrum& e = named("E").spd;
  ASSERT_FALSE(e.empty());
  const double first = e.values().front();
  EXPECT_GT(first, 0);
  for (double v : e.values()) EXPECT_EQ(v, first);
  EXPECT_LE(e.start_nm(), 360);
  EXPECT_GE(e.end_nm(), 830);
}

TEST(IlluminantByName, DaylightAtAnActualTemperature) {
  const Result<Spectrum> reference = daylight_spd(6500);
  ASSERT_TRUE(reference.ok());
  for (const char* name : {"daylight:6500", "DAYLIGHT:6500", "D:6500", "d:6500"}) {
    const Illuminant i = named(name);
    EXPECT_TRUE(i.daylight) << name;
    EXPECT_FALSE(i.planckian) << name;
    EXPECT_EQ(i.defining_CCT_K, 6500.0) << name;
    EXPECT_EQ(i.spd.values(), reference->values()) << name;
  }
}

TEST(IlluminantByName, PlanckianAtATemperature) {
  const Result<Spectrum> reference = planckian_spd(3000);
  ASSERT_TRUE(reference.ok());
  for (const char* name : {"planck:3000", "Planck:3000", "blackbody:3000", "3000K", "3000k"}) {
    const Illuminant i = named(name);
    EXPECT_TRUE(i.planckian) << name;
    EXPECT_FALSE(i.daylight) << name;
    EXPECT_EQ(i.defining_CCT_K, 3000.0) << name;
    EXPECT_EQ(i.spd.values(), reference->values()) << name;
  }
}

TEST(IlluminantByName, BadNamesAreErrorsThatNameTheInput) {
  for (const char* name : {"D66", "daylight:abc", "daylight:1000", "daylight:30000", "-5K", "K",
                           "planck:", "planck:-1", "0K", "F13", ""}) {
    const Result<Illuminant> i = illuminant_by_name(name);
    ASSERT_FALSE(i.ok()) << "'" << name << "' was accepted";
    EXPECT_NE(i.error().message.find(std::string("'") + name + "'"), std::string::npos)
        << i.error().message;
    EXPECT_NE(i.error().message.find("expected"), std::string::npos) << i.error().message;
  }
}

// colour-science CCT_to_xy_CIE_D docstring (constants.md §2 and §9):
// CCT_to_xy_CIE_D(6504.38938305) = (0.3127077..., 0.3291128...).
TEST(DaylightXy, MatchesTheColourScienceExample) {
  const Result<xy> c = daylight_xy(6504.38938305);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_NEAR(c->x, 0.3127077, test::kTruncated7Decimals);
  EXPECT_NEAR(c->y, 0.3291128, test::kTruncated7Decimals);
}

// CIE 15:2004 §3.1 (constants.md §2): y_D = −3.000 x_D² + 2.870 x_D − 0.275 on
// both branches of x_D(T).
TEST(DaylightXy, LiesOnTheDaylightLocus) {
  for (double T : {4000.0, 5003.0, 6504.0, 7000.0, 7001.0, 10000.0, 25000.0}) {
    const Result<xy> c = daylight_xy(T);
    ASSERT_TRUE(c.ok()) << T;
    EXPECT_NEAR(c->y, -3.0 * c->x * c->x + 2.870 * c->x - 0.275, kDoubleRounding) << T;
  }
}

TEST(DaylightXy, OutsideFourThousandToTwentyFiveThousandKelvinIsAnError) {
  for (double T : {3999.0, 25001.0, 0.0, -6500.0, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity()}) {
    EXPECT_FALSE(daylight_xy(T).ok()) << T;
    EXPECT_FALSE(daylight_spd(T).ok()) << T;
  }
  EXPECT_TRUE(daylight_xy(4000).ok());
  EXPECT_TRUE(daylight_xy(25000).ok());
}

// illuminant.hpp: the basis is used at its 10 nm points, 300–830 nm, and the
// result is interpolated linearly.
TEST(DaylightSpd, IsTabulatedEvery10nmAndLinear) {
  const Result<Spectrum> s = daylight_spd(6500);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->start_nm(), 300);
  EXPECT_EQ(s->step_nm(), 10);
  EXPECT_EQ(s->end_nm(), 830);
  EXPECT_EQ(s->interpolation(), Interpolation::linear);
}

// data/README.md, illuminant_d50.csv: the CIE 15 method (nominal T ×
// 1.4388/1.4380, M1 and M2 rounded to 3 decimals, the 10 nm basis,
// linear interpolation) reproduces the CIE's 1 nm D50 within 0.0005 at all
// 531 wavelengths.
TEST(DaylightSpd, ReproducesTheCie1nmD50Table) {
  const Result<Spectrum> d = daylight_spd(5000 * kNominalToActualCCT);
  ASSERT_TRUE(d.ok());
  const Spectrum& table = named("D50").spd;
  double worst = 0;
  for (int wl = 300; wl <= 830; ++wl) worst = std::max(worst, std::abs(d->at(wl) - table.at(wl)));
  EXPECT_LE(worst, test::kDaylightTable3Decimals);
}

// The CIE's 1 nm D65 is the linear interpolation of its 10 nm table
// (spectrum.hpp); the CIE 15 method reproduces it within 0.001 everywhere.
TEST(DaylightSpd, ReproducesTheCie1nmD65Table) {
  const Result<Spectrum> d = daylight_spd(6500 * kNominalToActualCCT);
  ASSERT_TRUE(d.ok());
  const Spectrum& table = named("D65").spd;
  double worst = 0;
  for (int wl = 300; wl <= 830; ++wl) worst = std::max(worst, std::abs(d->at(wl) - table.at(wl)));
  EXPECT_LE(worst, test::kDaylightD65File);
  RecordProperty("max_abs_deviation_D65", std::to_string(worst));
}

// data/README.md, daylight_basis_s0_s1_s2.csv: the method reproduces the D55
// and D75 columns of CIE 15:2004 Table T.1 to 3 decimals.
TEST(DaylightSpd, ReproducesTableT1D55AndD75) {
  for (auto [name, nominal] : {std::pair{"D55", 5500.0}, std::pair{"D75", 7500.0}}) {
    const Result<Spectrum> d = daylight_spd(nominal * kNominalToActualCCT);
    ASSERT_TRUE(d.ok());
    const Spectrum& table = named(name).spd;
    for (int wl = 300; wl <= 780; wl += 5)
      EXPECT_NEAR(d->at(wl), table.at(wl), test::kDaylightTable3Decimals) << name << " " << wl;
  }
}

TEST(PlanckianSpd, Is100At560nm) {
  for (double T : {1000.0, 2856.0, 6500.0, 20000.0}) {
    const Result<Spectrum> s = planckian_spd(T);
    ASSERT_TRUE(s.ok()) << T;
    EXPECT_DOUBLE_EQ(s->at(560), 100) << T;
  }
}

// illuminant.hpp: 300–830 nm at 1 nm, Planck's law with c2 = 1.4388e-2 m·K.
TEST(PlanckianSpd, FollowsPlancksLaw) {
  for (double T : {1000.0, 2856.0, 6500.0, 20000.0}) {
    const Result<Spectrum> s = planckian_spd(T);
    ASSERT_TRUE(s.ok()) << T;
    EXPECT_EQ(s->start_nm(), 300);
    EXPECT_EQ(s->step_nm(), 1);
    EXPECT_EQ(s->end_nm(), 830);
    for (int wl = 300; wl <= 830; ++wl) {
      const double expected = planck_relative(wl, T);
      EXPECT_NEAR(s->at(wl), expected, kDoubleRounding * expected) << T << " K, " << wl << " nm";
    }
  }
}

TEST(PlanckianSpd, NonPositiveOrNonFiniteTemperatureIsAnError) {
  for (double T : {0.0, -100.0, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity()})
    EXPECT_FALSE(planckian_spd(T).ok()) << T;
}

// data/whitepoints.csv (CIE 15:2004 Table T.3): D65 2° = (0.31272, 0.32903),
// A 10° = (0.45117, 0.40594).
TEST(Cie15WhitePoint, ReturnsTheTabulatedValues) {
  const std::optional<xy> d65 = cie15_white_point("D65", 2);
  ASSERT_TRUE(d65.has_value());
  EXPECT_EQ(*d65, (xy{0.31272, 0.32903}));
  const std::optional<xy> a10 = cie15_white_point("a", 10);
  ASSERT_TRUE(a10.has_value());
  EXPECT_EQ(*a10, (xy{0.45117, 0.40594}));
}

TEST(Cie15WhitePoint, UntabulatedEntriesAreEmpty) {
  EXPECT_FALSE(cie15_white_point("F1", 2).has_value());  // T.8.1 rows are F2, F7, F11 only
  EXPECT_FALSE(cie15_white_point("D65", 5).has_value());
  EXPECT_FALSE(cie15_white_point("D66", 2).has_value());
}

}  // namespace
}  // namespace colourconv
