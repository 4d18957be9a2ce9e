// Tests for colour/src/temperature.cpp: the computed Planckian locus, CCT and
// Duv (Ohno 2013 refined to the perpendicular foot) and the inverse.
//
// Reference values: A ≈ 2855.5 K from its spectrum, D65 ≈ 6502.7 K from its
// 1 nm spectrum and ≈ 6504.3 K from xy (0.3127, 0.3290), the figures the
// suite requires; colour-science uv_to_CCT_Ohno2013 docstring
// (colour/temperature/ohno2013.py). The built-in observers' loci are cached, so
// the sweeps below are fast.
#include "colourconv/temperature/cct.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "colourconv/colorimetry/illuminant.hpp"
#include "colourconv/colorimetry/tristimulus.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

// CIE 15 / ITS-90 second radiation constant (constants.md §3).
constexpr double kC2 = 1.4388e-2;

// The CIE 1960 uv of a Planckian radiator, computed here with a plain loop:
// M(λ, T) = λ⁻⁵/(exp(c2/(λT)) − 1) summed against the observer's 1 nm table
// over 360–830 nm (temperature.hpp).
uv plain_planck_uv(double T, const Observer& o) {
  double X = 0, Y = 0, Z = 0;
  for (std::size_t i = 0; i < o.y_bar.size(); ++i) {
    const double lambda = (o.y_bar.start_nm() + static_cast<double>(i)) * 1e-9;
    const double M = std::pow(lambda, -5) / (std::exp(kC2 / (lambda * T)) - 1);
    X += M * o.x_bar.values()[i];
    Y += M * o.y_bar.values()[i];
    Z += M * o.z_bar.values()[i];
  }
  const double d = X + 15 * Y + 3 * Z;
  return {4 * X / d, 6 * Y / d};
}

// 60 temperatures, evenly spaced in log T from 1000 K to 40000 K.
std::vector<double> log_spaced_temperatures() {
  std::vector<double> T;
  for (int i = 0; i < 60; ++i) T.push_back(1000 * std::pow(40.0, i / 59.0));
  return T;
}

const PlanckianLocus& locus(const Observer& o) {
  return &o == &cie1931_2deg() ? planckian_locus_1931() : planckian_locus_1964();
}

TEST(PlanckianLocus, IsPlancksLawSummedWithTheObserver) {
  for (const Observer* o : {&cie1931_2deg(), &cie1964_10deg()})
    for (double T : {1000.0, 2856.0, 4000.0, 6504.0, 10000.0, 40000.0}) {
      const uv expected = plain_planck_uv(T, *o);
      const uv actual = locus(*o).at(T);
      EXPECT_NEAR(actual.u, expected.u, kDoubleRounding) << T;
      EXPECT_NEAR(actual.v, expected.v, kDoubleRounding) << T;
    }
}

// The analytic derivative against a central difference of at().
TEST(PlanckianLocus, DerivativeMatchesAFiniteDifference) {
  const PlanckianLocus& l = planckian_locus_1931();
  for (double T : {1000.0, 3000.0, 6500.0, 20000.0}) {
    const double h = T * 1e-5;
    const uv d = l.derivative(T);
    const uv a = l.at(T + h), b = l.at(T - h);
    const double du = (a.u - b.u) / (2 * h), dv = (a.v - b.v) / (2 * h);
    const double slope = std::hypot(du, dv);
    EXPECT_NEAR(d.u, du, test::kCentralDifference * slope) << T;
    EXPECT_NEAR(d.v, dv, test::kCentralDifference * slope) << T;
  }
}

TEST(PlanckianLocus, BuiltInLociAreBuiltOnce) {
  EXPECT_EQ(&planckian_locus_1931(), &planckian_locus_1931());
  EXPECT_EQ(&planckian_locus_1964(), &planckian_locus_1964());
}

// Planckian xy from 1000 K to 40000 K back to CCT within 0.1 K and
// Duv within 1e-5.
TEST(CCT, PlanckianChromaticitiesRoundTrip) {
  for (const Observer* o : {&cie1931_2deg(), &cie1964_10deg()})
    for (double T : log_spaced_temperatures()) {
      const xy c = uv_to_xy(locus(*o).at(T));
      const Result<CCT_Duv> r = xy_to_CCT_Duv(c, *o);
      ASSERT_TRUE(r.ok()) << T << ": " << r.error().message;
      EXPECT_NEAR(r->CCT_K, T, test::kCCT_K) << o->name;
      EXPECT_NEAR(r->Duv, 0, test::kDuv) << o->name << " " << T;
    }
}

// Points off the locus at Duv ±0.02 and ±0.05.
TEST(CCT, OffLocusPointsRoundTrip) {
  for (const Observer* o : {&cie1931_2deg(), &cie1964_10deg()})
    for (double T : log_spaced_temperatures())
      for (double Duv : {-0.05, -0.02, 0.02, 0.05}) {
        const uv c = locus(*o).CCT_Duv_to_uv({T, Duv});
        const Result<CCT_Duv> r = locus(*o).uv_to_CCT_Duv(c);
        ASSERT_TRUE(r.ok()) << T << " " << Duv << ": " << r.error().message;
        EXPECT_NEAR(r->CCT_K, T, test::kCCT_K) << o->name << " Duv " << Duv;
        EXPECT_NEAR(r->Duv, Duv, test::kDuv) << o->name << " " << T;
      }
}

TEST(CCT, XyFormsRoundTrip) {
  for (double T : {2000.0, 4500.0, 9000.0})
    for (double Duv : {-0.03, 0.0, 0.01}) {
      const xy c = CCT_Duv_to_xy({T, Duv}, cie1931_2deg());
      const Result<CCT_Duv> r = xy_to_CCT_Duv(c, cie1931_2deg());
      ASSERT_TRUE(r.ok());
      EXPECT_NEAR(r->CCT_K, T, test::kCCT_K);
      EXPECT_NEAR(r->Duv, Duv, test::kDuv);
    }
}

// temperature.hpp: Duv is the signed distance along the normal, positive
// above the locus (greater v).
TEST(CCT, OffsetIsAtDistanceDuvAlongTheNormalAbove) {
  const PlanckianLocus& l = planckian_locus_1931();
  for (double T : {1500.0, 3000.0, 6500.0, 15000.0})
    for (double Duv : {-0.02, 0.01, 0.04}) {
      const uv p = l.at(T);
      const uv d = l.derivative(T);
      const uv c = l.CCT_Duv_to_uv({T, Duv});
      EXPECT_NEAR(std::hypot(c.u - p.u, c.v - p.v), std::abs(Duv), kDoubleRounding);
      EXPECT_NEAR(((c.u - p.u) * d.u + (c.v - p.v) * d.v) / std::hypot(d.u, d.v), 0,
                  kDoubleRounding);
      EXPECT_EQ(c.v > p.v, Duv > 0) << T << " " << Duv;
    }
}

// Illuminant A from its spectrum ≈ 2855.5 K.
TEST(CCT, IlluminantAFromItsSpectrum) {
  const Result<Illuminant> a = illuminant_by_name("A");
  ASSERT_TRUE(a.ok());
  const Result<Tristimulus> t = emission_to_XYZ(a->spd, cie1931_2deg());
  ASSERT_TRUE(t.ok());
  const Result<CCT_Duv> r = xy_to_CCT_Duv(XYZ_to_xy(t->value, {}), cie1931_2deg());
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->CCT_K, 2855.5, test::kQuotedCCT_K);
}

// A is Planck's law with c2 = 1.435e-2 at 2848 K (data/README.md), the same
// curve as c2 = 1.4388e-2 at 2848 × 1.4388/1.435 K; its table is that curve
// to 6 significant figures, so its CCT is that temperature and Duv is 0.
TEST(CCT, IlluminantAIsOnTheLocusAtItsDefiningTemperature) {
  const Result<Illuminant> a = illuminant_by_name("A");
  ASSERT_TRUE(a.ok());
  const Result<Tristimulus> t = emission_to_XYZ(a->spd, cie1931_2deg());
  ASSERT_TRUE(t.ok());
  const Result<CCT_Duv> r = xy_to_CCT_Duv(XYZ_to_xy(t->value, {}), cie1931_2deg());
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->CCT_K, 2848 * 1.4388 / 1.435, test::kCCT_K);
  EXPECT_NEAR(r->Duv, 0, test::kDuv);
}

// D65 from its 1 nm spectrum ≈ 6502.7 K, above the locus.
TEST(CCT, D65FromIts1nmSpectrum) {
  const Result<Illuminant> d65 = illuminant_by_name("D65");
  ASSERT_TRUE(d65.ok());
  const Result<Tristimulus> t = emission_to_XYZ(d65->spd, cie1931_2deg());
  ASSERT_TRUE(t.ok());
  const Result<CCT_Duv> r = xy_to_CCT_Duv(XYZ_to_xy(t->value, {}), cie1931_2deg());
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->CCT_K, 6502.7, test::kQuotedCCT_K);
  EXPECT_GT(r->Duv, 0);
}

// D65 from xy (0.3127, 0.3290) ≈ 6504.3 K, above the locus.
TEST(CCT, D65FromItsRoundedChromaticity) {
  const Result<CCT_Duv> r = xy_to_CCT_Duv({0.3127, 0.3290}, cie1931_2deg());
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->CCT_K, 6504.3, test::kQuotedCCT_K);
  EXPECT_GT(r->Duv, 0);
}

// colour-science uv_to_CCT_Ohno2013([0.1978, 0.3122]) = [6507.47..., 3.22334...e-3]
// (constants.md §9). Their table is 0.1 % spaced and their CMFs stop at
// 780 nm; ours is 1 % spaced and summed to 830 nm, hence a few kelvin.
TEST(CCT, Ohno2013TableEstimateMatchesColourScience) {
  const Result<CCT_Duv> r = planckian_locus_1931().uv_to_CCT_Duv_Ohno2013_table({0.1978, 0.3122});
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->CCT_K, 6507.47, test::kOhnoTableCCT_K);
  EXPECT_NEAR(r->Duv, 3.22334e-3, test::kDuv);
}

TEST(CCT, RefinedResultIsCloseToTheColourScienceOhno2013Example) {
  const Result<CCT_Duv> r = planckian_locus_1931().uv_to_CCT_Duv({0.1978, 0.3122});
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->CCT_K, 6507.47, test::kOhnoTableCCT_K);
  EXPECT_NEAR(r->Duv, 3.22334e-3, test::kDuv);
}

// temperature.hpp: the refined CCT is the foot of the perpendicular.
TEST(CCT, RefinedResultIsTheFootOfThePerpendicular) {
  const PlanckianLocus& l = planckian_locus_1931();
  for (const uv c : {uv{0.1978, 0.3122}, uv{0.25, 0.33}, uv{0.22, 0.30}}) {
    const Result<CCT_Duv> r = l.uv_to_CCT_Duv(c);
    ASSERT_TRUE(r.ok());
    const uv p = l.at(r->CCT_K);
    const uv d = l.derivative(r->CCT_K);
    EXPECT_NEAR(((c.u - p.u) * d.u + (c.v - p.v) * d.v) / std::hypot(d.u, d.v), 0, kDoubleRounding);
    EXPECT_NEAR(std::abs(r->Duv), std::hypot(c.u - p.u, c.v - p.v), kDoubleRounding);
  }
}

// temperature.hpp: fails when the closest Planckian temperature is outside
// kMin_K…kMax_K, or for a non-finite chromaticity.
TEST(CCT, OutOfTableRangeOrNonFiniteIsAnError) {
  const PlanckianLocus& l = planckian_locus_1931();
  EXPECT_FALSE(l.uv_to_CCT_Duv(l.at(300)).ok());
  EXPECT_FALSE(l.uv_to_CCT_Duv(l.at(200000)).ok());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(l.uv_to_CCT_Duv({nan, 0.3}).ok());
  EXPECT_FALSE(l.uv_to_CCT_Duv({0.2, inf}).ok());
  EXPECT_FALSE(l.uv_to_CCT_Duv_Ohno2013_table({nan, nan}).ok());
  EXPECT_FALSE(xy_to_CCT_Duv({nan, 0.3}, cie1931_2deg()).ok());
}

// temperature.hpp: another observer gets a locus built for the call; with
// the same tables it gives the same numbers as the cached locus.
TEST(CCT, UserObserverGivesTheSameResultAsTheBuiltIn) {
  const Observer copy = cie1931_2deg();
  ASSERT_NE(&copy, &cie1931_2deg());
  const Result<CCT_Duv> a = xy_to_CCT_Duv({0.3127, 0.3290}, copy);
  const Result<CCT_Duv> b = xy_to_CCT_Duv({0.3127, 0.3290}, cie1931_2deg());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->CCT_K, b->CCT_K);
  EXPECT_EQ(a->Duv, b->Duv);
  EXPECT_EQ(CCT_Duv_to_xy({5000, 0.01}, copy), CCT_Duv_to_xy({5000, 0.01}, cie1931_2deg()));
}

// cct.hpp: CCT means something within 0.05 of the locus in uv (CIE 15,
// Ohno 2014), the limits included.
TEST(CCT, IsMeaningfulWithinFiveHundredthsOfTheLocus) {
  EXPECT_TRUE(CCT_is_meaningful({6500, 0.05}));
  EXPECT_TRUE(CCT_is_meaningful({6500, -0.05}));
  EXPECT_TRUE(CCT_is_meaningful({6500, 0}));
  EXPECT_FALSE(CCT_is_meaningful({6500, 0.0501}));
  EXPECT_FALSE(CCT_is_meaningful({6500, -0.0501}));
  EXPECT_FALSE(CCT_is_meaningful({6500, NAN}));
}

}  // namespace
}  // namespace colourconv
