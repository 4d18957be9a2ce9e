// Tests for colour/src/spectrum.cpp: wavelength grids, Spectrum evaluation
// (Sprague and linear interpolation, end-value extrapolation), irregular
// samples and the extrapolated spans.
#include "colourconv/colorimetry/spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "tolerances.hpp"

namespace colourconv {
namespace {

using test::kDoubleRounding;

// Samples of f at start, start + step, ..., end.
std::vector<double> samples_of(const std::function<double(double)>& f, double start, double end,
                               double step) {
  std::vector<double> v;
  for (double wl = start; wl <= end + 1e-9; wl += step) v.push_back(f(wl));
  return v;
}

double gaussian(double wl, double centre, double sigma) {
  const double z = (wl - centre) / sigma;
  return std::exp(-0.5 * z * z);
}

TEST(WavelengthGrid, FromRangeCountsBothEnds) {
  const WavelengthGrid g = WavelengthGrid::from_range(380, 780, 5).value();
  EXPECT_EQ(g.start_nm, 380);
  EXPECT_EQ(g.step_nm, 5);
  EXPECT_EQ(g.count, 81u);
  EXPECT_EQ(g.end_nm(), 780);
  EXPECT_EQ(g[1], 385);
}

// CIE 15:2018 §7.1: 360–830 nm at 1 nm.
TEST(WavelengthGrid, Cie15SummationGridIs360To830At1nm) {
  const WavelengthGrid g = cie15_summation_grid();
  EXPECT_EQ(g.start_nm, 360);
  EXPECT_EQ(g.step_nm, 1);
  EXPECT_EQ(g.count, 471u);
  EXPECT_EQ(g.end_nm(), 830);
}

TEST(Spectrum, ReportsItsGrid) {
  const Spectrum s("s", 400, 10, {1, 2, 3, 4, 5, 6, 7});
  EXPECT_EQ(s.name(), "s");
  EXPECT_EQ(s.start_nm(), 400);
  EXPECT_EQ(s.step_nm(), 10);
  EXPECT_EQ(s.end_nm(), 460);
  EXPECT_EQ(s.size(), 7u);
  EXPECT_FALSE(s.empty());
  EXPECT_EQ(s.interpolation(), Interpolation::sprague);
  EXPECT_FALSE(s.resampled_from_irregular());
}

TEST(Spectrum, SpragueReturnsTheSamplesAtSampleWavelengths) {
  const std::vector<double> v =
      samples_of([](double wl) { return gaussian(wl, 550, 30); }, 380, 780, 5);
  const Spectrum s("g", 380, 5, v);
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(s.at(380 + 5.0 * i), v[i]) << i;
}

// CIE 167:2005: Sprague's fifth-order interpolation reproduces polynomials of
// degree up to 4 exactly where its six-point stencil lies within the data,
// i.e. outside the first two and last two intervals.
TEST(Spectrum, SpragueReproducesPolynomialsUpToDegreeFourInTheInterior) {
  const double start = 380, step = 5, end = 780;
  for (int degree = 0; degree <= 4; ++degree) {
    auto p = [degree](double wl) {
      const double x = (wl - 580) / 100;  // of order 1 over the range
      double value = 0.3, power = 1;
      for (int k = 1; k <= degree; ++k) value += (power *= x) * (k % 2 ? 0.25 : -0.4);
      return value;
    };
    const Spectrum s("p", start, step, samples_of(p, start, end, step));
    ASSERT_EQ(s.interpolation(), Interpolation::sprague);
    for (double wl = start + 2 * step; wl <= end - 2 * step; wl += 0.25)
      ASSERT_NEAR(s.at(wl), p(wl), kDoubleRounding) << "degree " << degree << " at " << wl;
  }
}

// The CIE 167 boundary points extrapolate linear data exactly, so a straight
// line is reproduced over the whole range, end intervals included.
TEST(Spectrum, SpragueReproducesAStraightLineEverywhere) {
  auto line = [](double wl) { return 0.2 + 0.003 * (wl - 400); };
  const Spectrum s("line", 400, 10, samples_of(line, 400, 700, 10));
  for (double wl = 400; wl <= 700; wl += 0.5)
    ASSERT_NEAR(s.at(wl), line(wl), kDoubleRounding) << wl;
}

// CIE 167:2005 Table V, as implemented by colour-science SpragueInterpolator.
TEST(Spectrum, SpragueBoundaryCoefficientsAreTheCie167Values) {
  constexpr std::array<std::array<double, 6>, 4> kCie167{{
      {884, -1960, 3033, -2648, 1080, -180},
      {508, -540, 488, -367, 144, -24},
      {-24, 144, -367, 488, -540, 508},
      {-180, 1080, -2648, 3033, -1960, 884},
  }};
  EXPECT_EQ(kSpragueBoundaryCoefficients209, kCie167);
}

TEST(Spectrum, SpragueBoundaryRowsSumTo209) {
  for (const auto& row : kSpragueBoundaryCoefficients209) {
    double sum = 0;
    for (double c : row) sum += c;
    EXPECT_EQ(sum, 209);
  }
}

// Each row, applied to samples a + b·k (k = 0..5 within its six), gives the
// line's value at the point it stands for: k = −2, −1 before the first six
// samples, k = 6, 7 after the last six.
TEST(Spectrum, SpragueBoundaryRowsExtrapolateLinearDataExactly) {
  const double target[4] = {-2, -1, 6, 7};
  const double a = 0.7, b = -0.15;
  for (int r = 0; r < 4; ++r) {
    double sum = 0;
    for (int k = 0; k < 6; ++k) sum += kSpragueBoundaryCoefficients209[r][k] * (a + b * k);
    EXPECT_NEAR(sum / 209, a + b * target[r], kDoubleRounding) << "row " << r;
  }
}

// colour-science SpragueInterpolator docstring:
// y = [5.9200, 9.3700, 10.8135, 4.5100, 69.5900, 27.8007, 86.0500] at
// x = 0..6 gives f(0.5) = 7.2185025..., f(0.25) = 6.7295161...,
// f(0.75) = 7.8140625... (these fall in the first interval, so they exercise
// the boundary points too).
TEST(Spectrum, SpragueMatchesTheColourScienceExample) {
  const Spectrum s("cs", 0, 1, {5.9200, 9.3700, 10.8135, 4.5100, 69.5900, 27.8007, 86.0500});
  ASSERT_EQ(s.interpolation(), Interpolation::sprague);
  EXPECT_NEAR(s.at(0.5), 7.2185025, test::kTruncated7Decimals);
  EXPECT_NEAR(s.at(0.25), 6.7295161, test::kTruncated7Decimals);
  EXPECT_NEAR(s.at(0.75), 7.8140625, test::kTruncated7Decimals);
}

// Test function: f(λ) = 0.2 + 0.5 G(λ; 450, 40) + 0.3 G(λ; 600, 40), where
// G(λ; c, σ) = exp(−(λ − c)²/(2σ²)), sampled every 10 nm over 360–830 nm
// and interpolated to 1 nm. Its curvature is moderate (σ = 40 nm is four
// sample steps; linear interpolation would be off by ~4e-3), so Sprague must
// stay within 1e-4 (tolerances.hpp) outside the first two and last two intervals,
// where the CIE 167 boundary points (exact only for straight lines) take over.
TEST(Spectrum, SpragueFrom10nmFollowsASmoothCurveWithin1e4) {
  auto f = [](double wl) {
    return 0.2 + 0.5 * gaussian(wl, 450, 40) + 0.3 * gaussian(wl, 600, 40);
  };
  const Spectrum s("smooth", 360, 10, samples_of(f, 360, 830, 10));
  double worst = 0;
  for (int wl = 380; wl <= 810; ++wl) worst = std::max(worst, std::abs(s.at(wl) - f(wl)));
  EXPECT_LT(worst, test::kSprague10nmSmooth);
}

TEST(Spectrum, LinearIsExactAtSamplesAndLinearBetween) {
  const std::vector<double> v{0.1, 0.5, 0.2, 0.9, 0.4, 0.3, 0.8, 0.6};
  const Spectrum s("lin", 400, 10, v, Interpolation::linear);
  ASSERT_EQ(s.interpolation(), Interpolation::linear);
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(s.at(400 + 10.0 * i), v[i]);
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
    for (double t : {0.1, 0.25, 0.5, 0.9})
      EXPECT_NEAR(s.at(400 + 10 * (i + t)), v[i] + t * (v[i + 1] - v[i]), kDoubleRounding);
}

// spectrum.hpp: Sprague needs at least six samples; with fewer, linear.
TEST(Spectrum, FewerThanSixSamplesFallBackToLinear) {
  const Spectrum five("five", 400, 10, {0.1, 0.5, 0.2, 0.9, 0.4});
  EXPECT_EQ(five.interpolation(), Interpolation::linear);
  EXPECT_NEAR(five.at(415), 0.5 + 0.5 * (0.2 - 0.5), kDoubleRounding);
  const Spectrum six("six", 400, 10, {0.1, 0.5, 0.2, 0.9, 0.4, 0.3});
  EXPECT_EQ(six.interpolation(), Interpolation::sprague);
}

// CIE 15:2018 §7.2.2: beyond its range a spectrum repeats its end values; it
// never becomes zero.
TEST(Spectrum, ExtrapolatesByRepeatingTheEndValues) {
  for (Interpolation method : {Interpolation::linear, Interpolation::sprague}) {
    const Spectrum s("s", 400, 10, {0.25, 0.5, 0.2, 0.9, 0.4, 0.3, 0.75}, method);
    EXPECT_EQ(s.at(399.5), 0.25);
    EXPECT_EQ(s.at(360), 0.25);
    EXPECT_EQ(s.at(0), 0.25);
    EXPECT_EQ(s.at(460.5), 0.75);
    EXPECT_EQ(s.at(830), 0.75);
  }
}

TEST(Spectrum, SingleSampleIsConstant) {
  const Spectrum s("one", 555, 1, {0.42});
  EXPECT_EQ(s.at(360), 0.42);
  EXPECT_EQ(s.at(555), 0.42);
  EXPECT_EQ(s.at(830), 0.42);
}

// Batch equals single: sample() is at() at each grid point.
TEST(Spectrum, SampleEqualsAtOnEveryGridPoint) {
  const Spectrum s("g", 380, 5,
                   samples_of([](double wl) { return gaussian(wl, 520, 25); }, 380, 780, 5));
  const WavelengthGrid grid = WavelengthGrid::from_range(350.5, 840.5, 0.7).value();
  const std::vector<double> batch = s.sample(grid);
  ASSERT_EQ(batch.size(), grid.count);
  for (std::size_t i = 0; i < grid.count; ++i) EXPECT_EQ(batch[i], s.at(grid[i])) << grid[i];
}

TEST(Spectrum, ResampledHoldsTheSampledValues) {
  const Spectrum s("g", 380, 10,
                   samples_of([](double wl) { return gaussian(wl, 520, 40); }, 380, 780, 10));
  const WavelengthGrid grid = WavelengthGrid::from_range(360, 830, 1).value();
  const Spectrum r = s.resampled(grid);
  EXPECT_EQ(r.start_nm(), 360);
  EXPECT_EQ(r.step_nm(), 1);
  EXPECT_EQ(r.size(), 471u);
  EXPECT_EQ(r.values(), s.sample(grid));
  EXPECT_EQ(r.interpolation(), Interpolation::sprague);
  EXPECT_EQ(r.name(), "g");
}

TEST(Spectrum, WithInterpolationKeepsTheSamples) {
  const std::vector<double> v{0.1, 0.5, 0.2, 0.9, 0.4, 0.3, 0.8};
  const Spectrum sprague("s", 400, 10, v);
  const Spectrum linear = sprague.with_interpolation(Interpolation::linear);
  EXPECT_EQ(linear.interpolation(), Interpolation::linear);
  EXPECT_EQ(linear.values(), v);
  EXPECT_NEAR(linear.at(405), 0.3, kDoubleRounding);
  EXPECT_NE(sprague.at(405), linear.at(405));
}

TEST(Spectrum, RenamedChangesOnlyTheName) {
  const Spectrum s("old", 400, 10, {1, 2, 3});
  const Spectrum r = s.renamed("new");
  EXPECT_EQ(r.name(), "new");
  EXPECT_EQ(r.values(), s.values());
  EXPECT_EQ(r.start_nm(), 400);
}

TEST(Spectrum, ScaledMultipliesEverySample) {
  const Spectrum s("s", 400, 10, {0.1, 0.5, 0.2, 0.9, 0.4, 0.3});
  const Spectrum r = s.scaled(4);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(r.values()[i], 4 * s.values()[i]);
  EXPECT_EQ(r.interpolation(), s.interpolation());
}

// The product lives on this spectrum's grid; the other is evaluated there.
TEST(Spectrum, MultipliedEvaluatesTheOtherOnThisGrid) {
  const Spectrum a("a", 400, 5, samples_of([](double wl) { return 0.5 + wl / 1000; }, 400, 500, 5));
  const Spectrum b("b", 380, 10,
                   samples_of([](double wl) { return gaussian(wl, 450, 30); }, 380, 520, 10));
  const Spectrum p = a.multiplied(b);
  EXPECT_EQ(p.start_nm(), a.start_nm());
  EXPECT_EQ(p.step_nm(), a.step_nm());
  ASSERT_EQ(p.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(p.values()[i], a.values()[i] * b.at(400 + 5.0 * i)) << i;
}

TEST(SpectrumFromSamples, EvenlySpacedSamplesAreKept) {
  const std::vector<double> wl{400, 410, 420, 430, 440, 450};
  const std::vector<double> v{0.1, 0.5, 0.2, 0.9, 0.4, 0.3};
  const Result<Spectrum> s = Spectrum::from_samples("even", wl, v);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_FALSE(s->resampled_from_irregular());
  EXPECT_EQ(s->start_nm(), 400);
  EXPECT_EQ(s->step_nm(), 10);
  EXPECT_EQ(s->values(), v);
  EXPECT_EQ(s->interpolation(), Interpolation::sprague);
}

// spectrum.hpp: unevenly spaced data is resampled linearly onto 1 nm from
// ceil(first) to floor(last).
TEST(SpectrumFromSamples, IrregularSamplesAreResampledLinearlyTo1nm) {
  const std::vector<double> wl{400.4, 402.5, 410, 420.75};
  const std::vector<double> v{1.0, 2.0, 0.5, 4.0};
  const Result<Spectrum> s = Spectrum::from_samples("irregular", wl, v);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_TRUE(s->resampled_from_irregular());
  EXPECT_EQ(s->interpolation(), Interpolation::linear);
  EXPECT_EQ(s->start_nm(), 401);
  EXPECT_EQ(s->step_nm(), 1);
  EXPECT_EQ(s->end_nm(), 420);
  // The piecewise-linear curve through the samples, evaluated independently.
  auto polyline = [&](double x) {
    std::size_t j = 0;
    while (j + 2 < wl.size() && wl[j + 1] < x) ++j;
    return v[j] + (x - wl[j]) / (wl[j + 1] - wl[j]) * (v[j + 1] - v[j]);
  };
  for (int x = 401; x <= 420; ++x) EXPECT_NEAR(s->at(x), polyline(x), kDoubleRounding) << x;
}

TEST(SpectrumFromSamples, RejectsMismatchedEmptyAndNonIncreasingInput) {
  const std::vector<double> three{400, 410, 420};
  const std::vector<double> two{1, 2};
  EXPECT_FALSE(Spectrum::from_samples("m", three, two).ok());
  EXPECT_FALSE(Spectrum::from_samples("e", std::vector<double>{}, std::vector<double>{}).ok());
  const std::vector<double> decreasing{400, 420, 410};
  const std::vector<double> repeated{400, 400, 410};
  const std::vector<double> values{1, 2, 3};
  EXPECT_FALSE(Spectrum::from_samples("d", decreasing, values).ok());
  EXPECT_FALSE(Spectrum::from_samples("r", repeated, values).ok());
}

TEST(SpectrumFromSamples, RejectsIrregularSamplesWithinOneNanometre) {
  const std::vector<double> wl{400.1, 400.4, 400.5};
  const std::vector<double> v{1, 2, 3};
  EXPECT_FALSE(Spectrum::from_samples("narrow", wl, v).ok());
}

TEST(ExtrapolatedSpans, ReportBothEndsOfAShortSpectrum) {
  const Spectrum s("r", 400, 10, std::vector<double>(31, 0.5));  // 400–700 nm
  const std::vector<WavelengthSpan> spans = extrapolated_spans(s, cie15_summation_grid());
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0].from_nm, 360);
  EXPECT_EQ(spans[0].to_nm, 400);
  EXPECT_EQ(spans[1].from_nm, 700);
  EXPECT_EQ(spans[1].to_nm, 830);
}

TEST(ExtrapolatedSpans, ReportOnlyTheMissingEnd) {
  const Spectrum s("r", 380, 5, std::vector<double>(105, 0.5));  // 380–900 nm
  const std::vector<WavelengthSpan> spans = extrapolated_spans(s, cie15_summation_grid());
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_EQ(spans[0].from_nm, 360);
  EXPECT_EQ(spans[0].to_nm, 380);
}

TEST(ExtrapolatedSpans, NoneWhenTheSpectrumCoversTheGrid) {
  EXPECT_TRUE(
      extrapolated_spans(Spectrum("r", 360, 1, std::vector<double>(471, 1)), cie15_summation_grid())
          .empty());
  EXPECT_TRUE(
      extrapolated_spans(Spectrum("r", 300, 5, std::vector<double>(121, 1)), cie15_summation_grid())
          .empty());
}

// spectrum.hpp: a grid needs finite bounds, end ≥ start, a positive step and
// at most 10⁷ points.
TEST(WavelengthGrid, FromRangeRefusesDegenerateGrids) {
  EXPECT_FALSE(WavelengthGrid::from_range(380, 780, 0).ok());
  EXPECT_FALSE(WavelengthGrid::from_range(380, 780, -5).ok());
  EXPECT_FALSE(WavelengthGrid::from_range(780, 380, 5).ok());
  EXPECT_FALSE(WavelengthGrid::from_range(380, INFINITY, 5).ok());
  EXPECT_FALSE(WavelengthGrid::from_range(NAN, 780, 5).ok());
  EXPECT_FALSE(WavelengthGrid::from_range(0, 1e9, 1).ok());
  const Result<WavelengthGrid> g = WavelengthGrid::from_range(380, 780, 5);
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g->count, 81u);
  EXPECT_EQ(g->end_nm(), 780);
}

// spectrum.hpp: wavelengths outside 1–100000 nm and non-finite values are
// refused, so that resampling irregular data to 1 nm stays bounded.
TEST(Spectrum, FromSamplesRefusesWavelengthsOutsideTheDomainAndNonFiniteValues) {
  const std::vector<double> v{0.5, 0.5};
  for (double last : {1e20, 1e300, 100001.0}) {
    const std::vector<double> wl{400, last};
    const Result<Spectrum> s = Spectrum::from_samples("s", wl, v);
    ASSERT_FALSE(s.ok()) << last;
    EXPECT_NE(s.error().message.find("expected 1–100000 nm"), std::string::npos)
        << s.error().message;
  }
  const std::vector<double> wl{400, 500};
  EXPECT_FALSE(Spectrum::from_samples("s", wl, std::vector<double>{0.5, NAN}).ok());
  EXPECT_FALSE(Spectrum::from_samples("s", wl, std::vector<double>{INFINITY, 0.5}).ok());
  // An irregular spectrum across the whole domain resamples to at most
  // 10⁵ points.
  const std::vector<double> wide{1, 2, 100000};
  const Result<Spectrum> s = Spectrum::from_samples("wide", wide, std::vector<double>{1, 1, 1});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->size(), 100000u);
}

}  // namespace
}  // namespace colourconv
