#include "colourconv/models/cmyk.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "colourconv/name_table.hpp"

namespace colourconv {
namespace {

constexpr NameTable<BlackGeneration, 4> kNames{
    "CMYK black generation",
    {{{"normalised", BlackGeneration::normalised},
      {"textbook", BlackGeneration::textbook},
      {"none", BlackGeneration::none},
      {"normalized", BlackGeneration::normalised, true}}}};

// The largest total coverage, as a fraction: four inks at 100 %.
constexpr double kMaxTotal = 4;
// Bound on the ulp nudges that push a rounded total back under the limit;
// in practice one or two suffice, and the fallback (full GCR, or s = 0) is
// known to meet the limit.
constexpr int kMaxNudges = 16;

// A value in [lo, hi]; NaN takes the fallback.
double clamped(double v, double lo, double hi, double fallback) noexcept {
  return std::isnan(v) ? fallback : std::clamp(v, lo, hi);
}

// The separation of CMY c (in 0–1) with black K (0 ≤ K ≤ min(C, M, Y)).
CMYK separate(const CMY& c, double K, BlackGeneration generation) noexcept {
  switch (generation) {
    case BlackGeneration::normalised: {
      if (K >= 1) return {0, 0, 0, 1};
      const double w = 1 - K;
      return {(c.C - K) / w, (c.M - K) / w, (c.Y - K) / w, K};
    }
    case BlackGeneration::textbook:
      return {c.C - K, c.M - K, c.Y - K, K};
    case BlackGeneration::none:
      break;
  }
  return {c.C, c.M, c.Y, 0};
}

double total(const CMYK& c) noexcept {
  return c.C + c.M + c.Y + c.K;
}

// K₀: the fraction F of n = min(C, M, Y), on a linear ramp from the black
// start S (K = 0 at n ≤ S) to K = F at n = 1.
double black_amount(double n, double fraction, double start) noexcept {
  if (n <= start || start >= 1) return 0;
  return std::min(n, fraction * (n - start) / (1 - start));
}

// The least K ≥ 0 at which the separation's total is `limit`, for a colour
// whose full-GCR total meets the limit and whose total at K₀ does not.
double K_at_limit(const CMY& c, double limit, BlackGeneration generation) noexcept {
  if (generation == BlackGeneration::textbook) return (c.C + c.M + c.Y - limit) / 2;
  // Normalised: total = 4 − w − Σ/w with w = 1 − K and Σ = R + G + B; the
  // smaller root of w² − (4 − L)w + Σ, in the form without cancellation.
  const double sum_rgb = (1 - c.C) + (1 - c.M) + (1 - c.Y);
  const double b = kMaxTotal - limit;
  const double D = std::max(0.0, b * b - 4 * sum_rgb);
  const double denominator = b + std::sqrt(D);
  const double w = denominator > 0 ? 2 * sum_rgb / denominator : 0;
  return 1 - w;
}

}  // namespace

CMY RGB_to_CMY(const RGB& c) noexcept {
  return {1 - c.R, 1 - c.G, 1 - c.B};
}

RGB CMY_to_RGB(const CMY& c) noexcept {
  return {1 - c.C, 1 - c.M, 1 - c.Y};
}

Result<BlackGeneration> black_generation_by_name(std::string_view name) {
  return kNames.parse(name);
}

std::string_view name_of(BlackGeneration generation) noexcept {
  return kNames.name(generation);
}

std::vector<std::string> black_generation_names() {
  return kNames.names();
}

Result<CMYKOptions> check_CMYK_options(const CMYKOptions& options) {
  const auto in = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
  if (!in(options.black_fraction, 0, 1))
    return Error{fmt::format("black fraction {} is out of range; expected a number in 0–1",
                             options.black_fraction)};
  if (!in(options.black_start, 0, 1))
    return Error{fmt::format("black start {} is out of range; expected a number in 0–1",
                             options.black_start)};
  if (options.ink_limit_percent && !in(*options.ink_limit_percent, 0, 100 * kMaxTotal))
    return Error{fmt::format("ink limit {} % is out of range; expected a number in 0–400",
                             *options.ink_limit_percent)};
  return options;
}

CMYKResult CMY_to_CMYK(const CMY& c, const CMYKOptions& options) noexcept {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (std::isnan(c.C) || std::isnan(c.M) || std::isnan(c.Y)) return {{nan, nan, nan, nan}};

  const BlackGeneration generation = options.generation;
  const CMY x{std::clamp(c.C, 0.0, 1.0), std::clamp(c.M, 0.0, 1.0), std::clamp(c.Y, 0.0, 1.0)};
  CMYKResult result;
  result.colour_changed = !(x == c);

  const double n = std::min({x.C, x.M, x.Y});
  const double K0 = generation == BlackGeneration::none
                        ? 0
                        : black_amount(n, clamped(options.black_fraction, 0, 1, 1),
                                       clamped(options.black_start, 0, 1, 0));
  result.value = separate(x, K0, generation);
  if (!options.ink_limit_percent) return result;
  const double limit =
      clamped(*options.ink_limit_percent, 0, 100 * kMaxTotal, 100 * kMaxTotal) / 100;
  if (total(result.value) <= limit) return result;
  result.ink_limited = true;

  // The least ink this colour can be printed with: full GCR (none: no black).
  const double K_full = generation == BlackGeneration::none ? 0 : n;
  const CMYK full = separate(x, K_full, generation);
  if (total(full) <= limit) {
    // Raise K to meet the limit, keeping the colour.
    double K = std::clamp(K_at_limit(x, limit, generation), K0, n);
    CMYK s = separate(x, K, generation);
    for (int i = 0; i < kMaxNudges && total(s) > limit && K < n; ++i) {
      K = std::nextafter(K, n);
      s = separate(x, K, generation);
    }
    result.value = total(s) <= limit ? s : full;
    return result;
  }

  // No separation of this colour meets the limit: keep the hue and
  // min(C, M, Y), reduce the saturation. At full GCR the chromatic inks scale
  // by s (none: C = n + s·(C − n)), and the total is linear in s between the
  // grey's total and the full-GCR total.
  result.colour_changed = true;
  const CMYK grey = generation == BlackGeneration::none ? CMYK{n, n, n, 0} : CMYK{0, 0, 0, n};
  const double grey_total = total(grey);
  if (grey_total > limit) {
    // Even the grey is too much (limits below 100 %): lighten the grey.
    if (generation != BlackGeneration::none) {
      result.value = {0, 0, 0, limit};
      return result;
    }
    double v = limit / 3;
    for (int i = 0; i < kMaxNudges && v + v + v > limit; ++i) v = std::nextafter(v, 0.0);
    result.value = {v, v, v, 0};
    return result;
  }
  const auto desaturated = [&](double s) {
    return CMYK{grey.C + s * (full.C - grey.C), grey.M + s * (full.M - grey.M),
                grey.Y + s * (full.Y - grey.Y), grey.K};
  };
  double s = (limit - grey_total) / (total(full) - grey_total);
  CMYK d = desaturated(s);
  for (int i = 0; i < kMaxNudges && total(d) > limit && s > 0; ++i) {
    s = std::nextafter(s, 0.0);
    d = desaturated(s);
  }
  result.value = total(d) <= limit ? d : grey;
  return result;
}

CMY CMYK_to_CMY(const CMYK& c, BlackGeneration generation) noexcept {
  switch (generation) {
    case BlackGeneration::normalised:
      return {c.C * (1 - c.K) + c.K, c.M * (1 - c.K) + c.K, c.Y * (1 - c.K) + c.K};
    case BlackGeneration::textbook:
      return {c.C + c.K, c.M + c.K, c.Y + c.K};
    case BlackGeneration::none:
      break;
  }
  return {c.C, c.M, c.Y};
}

}  // namespace colourconv
