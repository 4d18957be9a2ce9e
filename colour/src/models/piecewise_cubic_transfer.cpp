#include "colourconv/models/piecewise_cubic_transfer.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <tuple>
#include <utility>

namespace colourconv {
namespace {

// Below the promise of 2·10⁻⁷, so that the points between probes, which the
// tests reach, keep to the promise.
constexpr double kProbeBound = 1e-7;
constexpr int kProbes = 33;

// The cubic through f at the Chebyshev nodes of [−½, ½], as monomial
// coefficients in t, by Gaussian elimination on the 4×4 Vandermonde system.
template <typename F>
std::array<double, 4> chebyshev_cubic(F f) {
  double a[4][5];
  for (int k = 0; k < 4; ++k) {
    const double t = 0.5 * std::cos((2 * k + 1) * std::numbers::pi / 8);
    double p = 1;
    for (int j = 0; j < 4; ++j, p *= t) a[k][j] = p;
    a[k][4] = f(t);
  }
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
    for (int j = 0; j < 5; ++j) std::swap(a[c][j], a[pivot][j]);
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double q = a[r][c] / a[c][c];
      for (int j = c; j < 5; ++j) a[r][j] -= q * a[c][j];
    }
  }
  return {a[0][4] / a[0][0], a[1][4] / a[1][1], a[2][4] / a[2][2], a[3][4] / a[3][3]};
}

// The table at 2^m segments an octave, and how many from 2⁻¹² to 1 are
// marked.
std::pair<std::shared_ptr<PiecewiseCubicTransfer::Table>, int> build_at(
    const TransferFunction& curve, bool encode, int m) {
  using P = PiecewiseCubicTransfer;
  auto table = std::make_shared<P::Table>();
  table->segments_per_octave_log2 = m;
  table->shift = static_cast<std::uint32_t>(23 - m);
  const int per_octave = 1 << m;
  const int n = (P::kHighestExponent - P::kLowestExponent) * per_octave;
  table->segments = static_cast<std::uint32_t>(n);
  for (auto* v : {&table->c0, &table->c0lo, &table->c1, &table->c2, &table->c3}) v->resize(n);
  auto f = [&](double x) { return encode ? curve.encode(x) : curve.decode(x); };
  int marked_in_unit = 0;
  for (int s = 0; s < n; ++s) {
    const int exponent = P::kLowestExponent + s / per_octave;
    const int j = s % per_octave;
    const double scale = std::ldexp(1.0, exponent);
    auto x_at = [&](double t) { return scale * (1 + (j + 0.5 + t) / per_octave); };
    const std::array<double, 4> c = chebyshev_cubic([&](double t) { return f(x_at(t)); });
    const float c0 = static_cast<float>(c[0]);
    table->c0[s] = c0;
    table->c0lo[s] = static_cast<float>(c[0] - c0);
    table->c1[s] = static_cast<float>(c[1]);
    table->c2[s] = static_cast<float>(c[2]);
    table->c3[s] = static_cast<float>(c[3]);
    // The probes, in float as operator() computes: t = −½ + k/32 are floats
    // of the segment exactly (k = 32 is the next segment's first, t = ½).
    bool in_range = true, fits = true;
    for (int k = 0; k < kProbes && in_range && fits; ++k) {
      const double t = -0.5 + k / double(kProbes - 1);
      const double exact = f(x_at(t));
      const float y = P::cubic(*table, static_cast<std::uint32_t>(s), static_cast<float>(t));
      // At least 2⁻¹⁰⁰, so that c0lo, 2⁻²⁴ of it, is a normal float too.
      in_range =
          std::abs(exact) >= 0x1p-100 && std::abs(exact) <= std::numeric_limits<float>::max() / 2;
      fits = std::abs(y - exact) <= kProbeBound * std::abs(exact);
    }
    if (!in_range || !fits) table->c1[s] = std::numeric_limits<float>::quiet_NaN();
    if (in_range && !fits && exponent >= -12 && exponent < 0) ++marked_in_unit;
  }
  return {table, marked_in_unit};
}

std::shared_ptr<const PiecewiseCubicTransfer::Table> build(const TransferFunction& curve,
                                                           bool encode) {
  constexpr int kFinestLog2 = 7;
  for (int m = 4;; ++m) {
    auto [table, marked] = build_at(curve, encode, m);
    if (marked <= PiecewiseCubicTransfer::kMarkedAllowed || m == kFinestLog2) return table;
  }
}

// One table per curve and direction, built on first use.
std::shared_ptr<const PiecewiseCubicTransfer::Table> shared_table(const TransferFunction& curve,
                                                                  bool encode) {
  static std::mutex mutex;
  static std::map<std::tuple<TransferKind, double, bool>,
                  std::shared_ptr<const PiecewiseCubicTransfer::Table>>
      tables;
  const std::lock_guard lock(mutex);
  auto& entry = tables[{curve.kind(), curve.gamma(), encode}];
  if (!entry) entry = build(curve, encode);
  return entry;
}

}  // namespace

PiecewiseCubicTransfer::PiecewiseCubicTransfer(const TransferFunction& curve, bool encode)
    : curve_(curve), encode_(encode) {
  if (!curve.is_linear()) table_ = shared_table(curve, encode);
}

PiecewiseCubicTransfer PiecewiseCubicTransfer::encoding(const TransferFunction& curve) {
  return PiecewiseCubicTransfer(curve, true);
}

PiecewiseCubicTransfer PiecewiseCubicTransfer::decoding(const TransferFunction& curve) {
  return PiecewiseCubicTransfer(curve, false);
}

float PiecewiseCubicTransfer::exact(float x) const noexcept {
  return static_cast<float>(encode_ ? curve_.encode(x) : curve_.decode(x));
}

}  // namespace colourconv
