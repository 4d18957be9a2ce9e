// Tests for colour/src/dominant_wavelength.cpp: the spectral locus, dominant
// and complementary wavelength, excitation purity (CIE 15:2018 §9.1–9.2).
//
// Reference values: the colour-science dominant_wavelength,
// complementary_wavelength and excitation_purity docstrings
// (colour/colorimetry/dominant.py). colour-science reports the nearest 1 nm
// locus sample; this library interpolates between samples, so wavelengths
// are compared within half a sample. Its purple line may differ from ours
// (380–780 nm), so the purple boundary point is not compared.
#include "colourconv/colorimetry/dominant_wavelength.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "colour/printers.hpp"
#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

// The white of the colour-science examples (constants.md §10).
constexpr xy kWhite{0.3127, 0.3290};

// The locus point at a tabulated wavelength, computed here from the table:
// x = x̄/(x̄ + ȳ + z̄), y = ȳ/(x̄ + ȳ + z̄).
xy locus_xy(const Observer& o, int wl) {
  const double X = o.x_bar.at(wl), Y = o.y_bar.at(wl), Z = o.z_bar.at(wl);
  return {X / (X + Y + Z), Y / (X + Y + Z)};
}

double distance(const xy& a, const xy& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

DominantWavelength dominant(const xy& colour, const Observer& o = cie1931_2deg()) {
  const Result<DominantWavelength> r = dominant_wavelength(colour, kWhite, o);
  EXPECT_TRUE(r.ok()) << colour.x << ", " << colour.y << ": " << (r.ok() ? "" : r.error().message);
  return r.ok() ? *r : DominantWavelength{};
}

TEST(SpectralLocus, IsTheObserversChromaticityAt1nm) {
  for (const Observer* o : {&cie1931_2deg(), &cie1964_10deg()}) {
    const std::vector<LocusPoint> locus = spectral_locus(*o);
    ASSERT_EQ(locus.size(), 471u);
    for (std::size_t i = 0; i < locus.size(); ++i) {
      const int wl = 360 + static_cast<int>(i);
      EXPECT_EQ(locus[i].wavelength_nm, wl);
      EXPECT_NEAR(locus[i].chromaticity.x, locus_xy(*o, wl).x, kDoubleRounding);
      EXPECT_NEAR(locus[i].chromaticity.y, locus_xy(*o, wl).y, kDoubleRounding);
    }
  }
}

TEST(SpectralLocus, HonoursTheRange) {
  const std::vector<LocusPoint> locus =
      spectral_locus(cie1931_2deg(), kPurpleLineShort_nm, kPurpleLineLong_nm);
  ASSERT_EQ(locus.size(), 401u);
  EXPECT_EQ(locus.front().wavelength_nm, 380);
  EXPECT_EQ(locus.back().wavelength_nm, 780);
}

// By the definitions (CIE 15:2004): the dominant wavelength of a spectral
// point is its wavelength, and its excitation purity is 1.
TEST(DominantWavelength, OfSpectralPointsIsTheirWavelength) {
  for (const Observer* o : {&cie1931_2deg(), &cie1964_10deg()})
    for (int wl : {450, 480, 500, 520, 550, 580, 600, 650}) {
      const DominantWavelength d = dominant(locus_xy(*o, wl), *o);
      EXPECT_EQ(d.kind, WavelengthKind::dominant) << o->name << " " << wl;
      EXPECT_NEAR(d.wavelength_nm, wl, test::kLocusVertexWavelength_nm) << o->name;
      EXPECT_NEAR(d.excitation_purity, 1, test::kSpectralPointPurity) << o->name << " " << wl;
      EXPECT_NEAR(distance(d.spectral_point, locus_xy(*o, wl)), 0, kDoubleRounding) << wl;
      EXPECT_NEAR(distance(d.boundary_point, locus_xy(*o, wl)), 0, kDoubleRounding) << wl;
    }
}

// Halfway from the white to a spectral point: the same wavelength, purity ½.
TEST(DominantWavelength, PurityIsTheFractionOfTheWayToTheLocus) {
  for (int wl : {470, 530, 610}) {
    const xy s = locus_xy(cie1931_2deg(), wl);
    for (double f : {0.25, 0.5, 0.9}) {
      const DominantWavelength d =
          dominant({kWhite.x + f * (s.x - kWhite.x), kWhite.y + f * (s.y - kWhite.y)});
      EXPECT_EQ(d.kind, WavelengthKind::dominant);
      EXPECT_NEAR(d.wavelength_nm, wl, test::kLocusVertexWavelength_nm);
      EXPECT_NEAR(d.excitation_purity, f, test::kSpectralPointPurity) << wl << " " << f;
    }
  }
}

// colour-science dominant_wavelength([0.54369557, 0.32107944], (0.3127, 0.3290))
// = 616 nm at (0.6835474..., 0.3162840...); excitation_purity = 0.6228856...
TEST(DominantWavelength, MatchesTheColourScienceExample) {
  const DominantWavelength d = dominant({0.54369557, 0.32107944});
  EXPECT_EQ(d.kind, WavelengthKind::dominant);
  EXPECT_NEAR(d.wavelength_nm, 616, test::kNearestSample_nm);
  EXPECT_NEAR(d.boundary_point.x, 0.6835474, test::kTruncated7Decimals);
  EXPECT_NEAR(d.boundary_point.y, 0.3162840, test::kTruncated7Decimals);
  EXPECT_NEAR(d.excitation_purity, 0.6228856, test::kTruncated7Decimals);
}

// A purple halfway between the white and the middle of the purple line.
// dominant_wavelength.hpp: the purple line runs from 380 nm to the reddest
// point of the locus. For 1931 that is CIE 15's 780 nm point to six decimals;
// for 1964 it is where the locus turns back along x + y = 1, near 701 nm.
TEST(DominantWavelength, PurpleLineEnds) {
  const PurpleLine p1931 = purple_line(cie1931_2deg());
  EXPECT_EQ(p1931.short_end.wavelength_nm, 380);
  EXPECT_LT(distance(p1931.long_end.chromaticity, locus_xy(cie1931_2deg(), 780)),
            test::kFoldedLocusChromaticity);
  const PurpleLine p1964 = purple_line(cie1964_10deg());
  EXPECT_EQ(p1964.short_end.wavelength_nm, 380);
  EXPECT_NEAR(p1964.long_end.wavelength_nm, 701, 2);
  for (int wl = 600; wl <= 780; ++wl)
    EXPECT_LE(locus_xy(cie1964_10deg(), wl).x,
              p1964.long_end.chromaticity.x + test::kFoldedLocusChromaticity)
        << wl;
}

TEST(DominantWavelength, PurpleIsComplementary) {
  const PurpleLine line = purple_line(cie1931_2deg());
  const xy a = line.short_end.chromaticity, b = line.long_end.chromaticity;
  const xy middle{(a.x + b.x) / 2, (a.y + b.y) / 2};
  const xy purple{(kWhite.x + middle.x) / 2, (kWhite.y + middle.y) / 2};
  const DominantWavelength d = dominant(purple);
  EXPECT_EQ(d.kind, WavelengthKind::complementary);
  // dominant_wavelength.hpp: B is on the purple line and the purity is
  // relative to it.
  EXPECT_NEAR(distance(d.boundary_point, middle), 0, kDoubleRounding);
  EXPECT_NEAR(d.excitation_purity, 0.5, test::kSpectralPointPurity);
  // λc is on the other side of the white: white, colour and the spectral
  // point are collinear, and the white lies between them.
  const xy s = d.spectral_point;
  const double cross =
      (purple.x - kWhite.x) * (s.y - kWhite.y) - (purple.y - kWhite.y) * (s.x - kWhite.x);
  EXPECT_NEAR(cross, 0, kDoubleRounding);
  EXPECT_LT((purple.x - kWhite.x) * (s.x - kWhite.x) + (purple.y - kWhite.y) * (s.y - kWhite.y), 0);
  EXPECT_GT(d.wavelength_nm, 480);
  EXPECT_LT(d.wavelength_nm, 580);
}

// colour-science dominant_wavelength([0.37605506, 0.24452225], (0.3127, 0.3290))
// = −509 (complementary), complementary_wavelength gives the locus point
// (0.0104096..., 0.7320745...).
TEST(DominantWavelength, PurpleMatchesTheColourScienceExample) {
  const DominantWavelength d = dominant({0.37605506, 0.24452225});
  EXPECT_EQ(d.kind, WavelengthKind::complementary);
  EXPECT_NEAR(d.wavelength_nm, 509, test::kNearestSample_nm);
  EXPECT_NEAR(d.spectral_point.x, 0.0104096, test::kTruncated7Decimals);
  EXPECT_NEAR(d.spectral_point.y, 0.7320745, test::kTruncated7Decimals);
}

// dominant_wavelength.hpp: within 1e-4 of the white in u'v' a colour is
// achromatic: purity 0 and no wavelength.
TEST(DominantWavelength, WhiteIsAchromatic) {
  const DominantWavelength d = dominant(kWhite);
  EXPECT_EQ(d.kind, WavelengthKind::achromatic);
  EXPECT_EQ(d.excitation_purity, 0);
  EXPECT_EQ(d.wavelength_nm, 0);
}

TEST(DominantWavelength, AchromaticRadiusIs1e4InUvPrime) {
  const uv_prime w = xy_to_uv_prime(kWhite);
  for (double angle : {0.0, 1.0, 2.5, 4.0}) {
    const double c = std::cos(angle), s = std::sin(angle);
    const xy inside = uv_prime_to_xy(
        {w.u + 0.9 * kAchromaticRadius_uv_prime * c, w.v + 0.9 * kAchromaticRadius_uv_prime * s});
    const xy outside = uv_prime_to_xy(
        {w.u + 1.1 * kAchromaticRadius_uv_prime * c, w.v + 1.1 * kAchromaticRadius_uv_prime * s});
    EXPECT_EQ(dominant(inside).kind, WavelengthKind::achromatic) << angle;
    EXPECT_NE(dominant(outside).kind, WavelengthKind::achromatic) << angle;
    EXPECT_GT(dominant(outside).excitation_purity, 0) << angle;
  }
}

TEST(DominantWavelength, NonFiniteInputIsAnError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(dominant_wavelength({nan, 0.3}, kWhite, cie1931_2deg()).ok());
  EXPECT_FALSE(dominant_wavelength({0.3, inf}, kWhite, cie1931_2deg()).ok());
  EXPECT_FALSE(dominant_wavelength({0.4, 0.3}, {nan, 0.3}, cie1931_2deg()).ok());
}

TEST(DominantWavelength, WhiteOutsideTheLocusIsAnError) {
  EXPECT_FALSE(dominant_wavelength({0.3, 0.3}, {0.8, 0.8}, cie1931_2deg()).ok());
  EXPECT_FALSE(dominant_wavelength({0.3, 0.3}, {0.05, 0.05}, cie1931_2deg()).ok());
}

// dominant_wavelength.hpp: where the locus folds back on itself (the 1931
// locus is constant to six decimals beyond about 699 nm) the shortest
// wavelength with that chromaticity is reported. The 720 nm point is such a
// point: its λd is at most 720 nm, and the locus there is its chromaticity.
TEST(DominantWavelength, FoldedRedEndReportsTheShortestWavelength) {
  const xy p720 = locus_xy(cie1931_2deg(), 720);
  const DominantWavelength d = dominant(p720);
  EXPECT_EQ(d.kind, WavelengthKind::dominant)
      << "λ " << d.wavelength_nm << ", purity " << d.excitation_purity;
  EXPECT_LE(d.wavelength_nm, 720);
  EXPECT_NEAR(distance(d.spectral_point, p720), 0, test::kFoldedLocusChromaticity);
  EXPECT_NEAR(d.excitation_purity, 1, test::kFoldedLocusPurity);
}

// By definition a monochromatic stimulus has excitation purity 1 and a
// dominant wavelength (CIE 15:2018 §9.2). Sweep every tabulated wavelength of
// the purple line's span, 380–780 nm; where the locus folds back (1931 beyond
// ~699 nm, see above) the reported wavelength may be shorter but must have
// the same chromaticity.
void expect_every_spectral_point_dominant(const Observer& o) {
  std::vector<int> failed;
  std::string first;
  for (int wl = 380; wl <= 780; ++wl) {
    const xy p = locus_xy(o, wl);
    const Result<DominantWavelength> r = dominant_wavelength(p, kWhite, o);
    ASSERT_TRUE(r.ok()) << wl;
    const bool ok = r->kind == WavelengthKind::dominant &&
                    r->wavelength_nm <= wl + test::kLocusVertexWavelength_nm &&
                    distance(r->spectral_point, p) <= test::kFoldedLocusChromaticity &&
                    std::abs(r->excitation_purity - 1) <= test::kFoldedLocusPurity;
    if (ok) continue;
    if (failed.empty())
      first = std::to_string(wl) + " nm gives " +
              (r->kind == WavelengthKind::dominant ? "dominant " : "complementary ") +
              std::to_string(r->wavelength_nm) + " nm, purity " +
              std::to_string(r->excitation_purity);
    failed.push_back(wl);
  }
  // The failing wavelengths as ranges, e.g. "380, 699-717, 720".
  std::ostringstream ranges;
  for (std::size_t i = 0; i < failed.size(); ++i) {
    std::size_t j = i;
    while (j + 1 < failed.size() && failed[j + 1] == failed[j] + 1) ++j;
    ranges << (i ? ", " : "") << failed[i];
    if (j > i) ranges << "-" << failed[j];
    i = j;
  }
  EXPECT_TRUE(failed.empty()) << o.name << ": " << failed.size() << " of 401 spectral points fail ("
                              << ranges.str() << " nm); the first: " << first;
}

TEST(DominantWavelength, EverySpectralPointIsDominantWithPurityOne1931) {
  expect_every_spectral_point_dominant(cie1931_2deg());
}

// The 1964 locus beyond 560 nm lies on x + y = 1 (z̄10 = 0, data/README.md);
// it reaches its reddest point near 701 nm and comes back towards 657 nm's
// chromaticity by 780 nm.
TEST(DominantWavelength, EverySpectralPointIsDominantWithPurityOne1964) {
  expect_every_spectral_point_dominant(cie1964_10deg());
}

// dominant_wavelength.hpp: a chromaticity beyond the boundary is no real
// colour; it is flagged, and its purity exceeds 1. Everything on or inside
// the boundary is not flagged.
TEST(DominantWavelength, ColoursOutsideTheLocusAreFlagged) {
  const DominantWavelength beyond_red = dominant({0.8, 0.2});
  EXPECT_TRUE(beyond_red.outside_locus);
  EXPECT_GT(beyond_red.excitation_purity, 1);
  const DominantWavelength beyond_green = dominant({0.05, 0.9});
  EXPECT_TRUE(beyond_green.outside_locus);
  for (int wl = 400; wl <= 700; wl += 10)
    EXPECT_FALSE(dominant(locus_xy(cie1931_2deg(), wl)).outside_locus) << wl;
  EXPECT_FALSE(dominant({0.4, 0.4}).outside_locus);
}

// A user's table may end in rows of zeros; they have no chromaticity and
// must not become points of the locus (an all-zero row used to map to
// (1/3, 1/3) and closed the boundary through the white).
TEST(SpectralLocus, RowsWithoutChromaticityAreLeftOut) {
  const Observer& o = cie1931_2deg();
  std::vector<double> x = o.x_bar.values(), y = o.y_bar.values(), z = o.z_bar.values();
  for (std::size_t i = x.size() - 50; i < x.size(); ++i) x[i] = y[i] = z[i] = 0;  // 781–830 nm
  const Observer padded{"padded", 0, Spectrum("x", o.x_bar.start_nm(), 1, x),
                        Spectrum("y", o.y_bar.start_nm(), 1, y),
                        Spectrum("z", o.z_bar.start_nm(), 1, z)};
  const std::vector<LocusPoint> locus = spectral_locus(padded);
  EXPECT_EQ(locus.back().wavelength_nm, 780);
  const Result<DominantWavelength> d = dominant_wavelength(locus_xy(o, 600), kWhite, padded);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_NEAR(d->wavelength_nm, 600, test::kLocusVertexWavelength_nm);
}

}  // namespace
}  // namespace colourconv
